// Hub types with rigid blades: gimballed and teetering rotors (harmonic filtering of the flap
// motion, seed Part II section 2.1), and the rigid lag degree of freedom (mean lag from the
// torque balance about the lag hinge).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/case_models.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

io::Case forward_flight_case(int blades, io::HubType hub, double precone_deg) {
  io::Case c = testing::classical_blade(0.25);
  c.rotor.blades = blades;
  c.rotor.hub.type = hub;
  c.rotor.hub.precone_deg = precone_deg;
  c.controls = {8.0, 0.5, -2.0};
  c.solution.azimuth_steps = 48;
  c.solution.tolerance = 1e-10;
  return c;
}

TEST(HubTypes, GimbalFlapsLikeACentralHingeAtItsOwnConing) {
  // A gimballed rotor tilts like a central-hinge articulated rotor whose coning equals the
  // precone; they differ only in the harmonics the gimbal cannot carry (0 and 3/rev for N = 3).
  io::Case art = forward_flight_case(3, io::HubType::articulated, 0.0);
  const auto a = io::solve_case(art, false);
  ASSERT_EQ(a.info.status, SolverStatus::converged);
  io::Case gim = forward_flight_case(3, io::HubType::gimballed, a.beta0 / deg);
  const auto g = io::solve_case(gim, false);
  ASSERT_EQ(g.info.status, SolverStatus::converged);
  EXPECT_NEAR(g.beta0, a.beta0, 1e-12);  // the coning is the precone, exactly
  // Harmonic 0 and 3 of the gimbal degree of freedom are zero, 1, 2, 4, 5 carried.
  EXPECT_EQ(std::abs(g.dof_harmonics(0, 0)), 0.0);
  EXPECT_EQ(std::abs(g.dof_harmonics(0, 3)), 0.0);
  EXPECT_GT(std::abs(g.dof_harmonics(0, 2)), 0.0);
  // Tilt within 0.02 deg of the articulated rotor (the 3/rev of the articulated blade and the
  // slightly different inflow from the changed thrust).
  EXPECT_NEAR(g.beta1c / deg, a.beta1c / deg, 0.02);
  EXPECT_NEAR(g.beta1s / deg, a.beta1s / deg, 0.02);
}

TEST(HubTypes, TeeterCarriesOnlyOddHarmonics) {
  io::Case c = forward_flight_case(2, io::HubType::teetering, 2.5);
  const auto s = io::solve_case(c, false);
  ASSERT_EQ(s.info.status, SolverStatus::converged);
  EXPECT_NEAR(s.beta0, 2.5 * deg, 1e-12);
  for (int n = 0; n < s.dof_harmonics.cols(); n += 2) EXPECT_EQ(std::abs(s.dof_harmonics(0, n)), 0.0);
  EXPECT_GT(std::abs(s.dof_harmonics(0, 1)), 1e-3);
  EXPECT_GT(std::abs(s.dof_harmonics(0, 3)), 0.0);
}

TEST(HubTypes, TeeterSpringStiffensTheRotor) {
  // A teeter spring K_T acts on the two-blade inertia 2 I: nu^2 = 1 + K_T / (2 I Omega^2).
  io::Case c = forward_flight_case(2, io::HubType::teetering, 0.0);
  c.rotor.hub.flap_spring = 2000.0;
  const auto m = io::build_rotor_model(c);
  const double I = m.flap.inertia * m.density * std::pow(m.radius, 5);
  EXPECT_NEAR(m.flap.nu2, 1.0 + 2000.0 / (2.0 * I * m.omega * m.omega), 1e-12);
}

TEST(HubTypes, LagDegreeOfFreedomBalancesTheTorque) {
  io::Case c = testing::model_rotor(0.2);
  c.rotor.hub.flap_hinge_over_R = 0.05;
  c.rotor.hub.lag_hinge_over_R = 0.05;
  c.rotor.hub.lag = true;
  c.rotor.hub.lag_damper = 0.5;
  const auto s = io::solve_case(c, true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged) << s.trim.message;
  const auto m = io::build_rotor_model(c);
  // Mean lag equation: nu^2 zeta_0 = (1/I*) < int (r - e) F_x dr >, since < beta beta' > = 0
  // for periodic flapping and < zeta' > = 0.
  double moment = 0;
  for (int j = 0; j < s.psi.size(); ++j)
    for (int i = 0; i < s.r.size(); ++i)
      moment += m.points[i].weight * (s.r[i] - m.lag.e) * s.fx(i, j) / s.psi.size();
  EXPECT_GT(s.zeta0, 0.0);  // the blade lags under its drag
  EXPECT_NEAR(s.zeta0 * m.lag.nu2, moment / m.lag.inertia, 1e-6 * std::abs(s.zeta0 * m.lag.nu2));
  EXPECT_NEAR(m.lag.nu2, 1.5 * 0.05 / 0.95, 1e-12);
}

}  // namespace
}  // namespace rotorcraft
