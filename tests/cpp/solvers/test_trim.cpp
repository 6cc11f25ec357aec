// Trim (seed Part II section 2.3): targets reached to the stated tolerance, the other wind-tunnel
// options, a target that cannot be reached reported as a status, and consistency checks of the
// trimmed solution (energy balance, rotation direction, hub filtering).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/case_models.hpp"
#include "base/error.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TEST(Trim, ModelRotorReachesThrustAndFlappingTargets) {
  for (double mu : {0.0, 0.05, 0.15, 0.3}) {
    io::Case c = testing::model_rotor(mu);
    const auto s = io::solve_case(c, true);
    ASSERT_EQ(s.trim.status, SolverStatus::converged) << "mu " << mu << ": " << s.trim.message;
    // trim.tolerance = 1e-5 applies to C_T/sigma and to angles in radians.
    EXPECT_NEAR(s.hub.CT / s.sigma, 0.08, 1e-5) << "mu " << mu;
    EXPECT_NEAR(s.beta1c, 0.0, 1e-5) << "mu " << mu;
    EXPECT_EQ(s.info.status, SolverStatus::converged);
    EXPECT_LT(s.trim.iterations, 10);
  }
}

TEST(Trim, PowerWithCollective) {
  io::Case c = testing::model_rotor(0.15);
  c.trim.targets = {{io::TrimTarget::CP_over_sigma, 0.004}};
  c.trim.variables = {io::TrimVariable::collective};
  const auto s = io::solve_case(c, true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged) << s.trim.message;
  EXPECT_NEAR(s.CP / s.sigma, 0.004, 1e-5);
}

TEST(Trim, ShaftAngleForPropulsiveForce) {
  io::Case c = testing::model_rotor(0.2);
  c.trim.targets = {{io::TrimTarget::CT_over_sigma, 0.08},
                    {io::TrimTarget::CX_over_sigma, 0.005},
                    {io::TrimTarget::beta1c_deg, 0.0}};
  c.trim.variables = {io::TrimVariable::collective, io::TrimVariable::shaft_angle,
                      io::TrimVariable::cyclic_sin};
  const auto s = io::solve_case(c, true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged) << s.trim.message;
  EXPECT_NEAR(s.CX / s.sigma, 0.005, 1e-5);
  // A propulsive rotor with its tip-path plane kept at the shaft must tilt forward (negative).
  EXPECT_LT(s.shaft_angle, 0.0);
}

TEST(Trim, ThreeTargetsWithBothCyclics) {
  io::Case c = testing::model_rotor(0.25);
  c.trim.targets = {{io::TrimTarget::CT_over_sigma, 0.07},
                    {io::TrimTarget::beta1c_deg, 0.0},
                    {io::TrimTarget::beta1s_deg, 0.0}};
  c.trim.variables = {io::TrimVariable::collective, io::TrimVariable::cyclic_sin,
                      io::TrimVariable::cyclic_cos};
  const auto s = io::solve_case(c, true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged) << s.trim.message;
  EXPECT_NEAR(s.beta1s, 0.0, 1e-5);
  EXPECT_NEAR(s.beta1c, 0.0, 1e-5);
  // Tip-path plane normal to the shaft: TPP and shaft thrust agree.
  EXPECT_NEAR(s.hub.CT_tpp, s.hub.CT, 1e-9);
}

TEST(Trim, UnreachableThrustIsAStatusNotACrash) {
  // C_T/sigma = 0.4 is far beyond the stall of a NACA 0012 rotor (maximum near 0.15).
  io::Case c = testing::model_rotor(0.3);
  c.trim.targets = {{io::TrimTarget::CT_over_sigma, 0.4}, {io::TrimTarget::beta1c_deg, 0.0}};
  c.trim.max_iterations = 15;
  const auto s = io::solve_case(c, true);
  EXPECT_NE(s.trim.status, SolverStatus::converged);
  EXPECT_FALSE(s.trim.message.empty());
  ASSERT_EQ(s.trim.residuals.size(), 2);
  EXPECT_GT(std::abs(s.trim.residuals[0]), 0.1);  // the thrust shortfall is reported
  EXPECT_TRUE(std::isfinite(s.hub.CT));
}

TEST(Trim, VariablesThatDoNotControlTheTargetsAreSingular) {
  io::Case c = testing::model_rotor(0.0);
  // In hover, lateral cyclic does not change the thrust to first order, and the two targets
  // are the same physical quantity.
  c.trim.targets = {{io::TrimTarget::CT, 0.007}, {io::TrimTarget::CT_over_sigma, 0.08}};
  c.trim.variables = {io::TrimVariable::collective, io::TrimVariable::cyclic_cos};
  const auto s = io::solve_case(c, true);
  EXPECT_EQ(s.trim.status, SolverStatus::singular) << to_string(s.trim.status);
}

TEST(Trim, HoverEnergyBalanceAndFigureOfMerit) {
  const auto s = io::solve_case(testing::model_rotor(0.0), true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged);
  // In hover there is no propulsive work: induced + profile power must close the balance. The
  // closure error is the lowest-order velocity u_T = r against the coned blade's moment arm
  // r cos(beta0) in the hub torque: 1 - cos(3.5 deg) = 0.19 %; allow 0.3 %.
  EXPECT_LT(std::abs(s.power.parasite), 3e-3 * s.CP);
  EXPECT_GT(s.figure_of_merit, 0.5);
  EXPECT_LT(s.figure_of_merit, 0.85);
  // Induced power exceeds ideal by about kappa_h = 1.15.
  const double ideal = std::pow(s.hub.CT, 1.5) / std::sqrt(2.0);
  EXPECT_NEAR(s.power.induced / ideal, 1.15, 0.02);
}

TEST(Trim, ForwardFlightParasitePowerIsPropulsiveWork) {
  const auto s = io::solve_case(testing::model_rotor(0.2), true);
  ASSERT_EQ(s.trim.status, SolverStatus::converged);
  // P_parasite = C_P - P_induced - P_profile closes the energy balance; it must equal the work
  // of the propulsive force mu C_X (energy conservation), to a few percent of C_P (the induced
  // power uses the local lambda_i times F_z, an exact local product).
  EXPECT_NEAR(s.power.parasite, 0.2 * s.CX, 0.03 * s.CP);
}

TEST(Trim, ClockwiseRotorMirrorsLateralLoads) {
  io::Case c = testing::model_rotor(0.2);
  c.trim.type = io::TrimType::none;
  c.controls = {12.0, 1.0, -3.0};
  const auto ccw = io::solve_case(c, false);
  c.rotor.rotation = io::Rotation::clockwise;
  const auto cw = io::solve_case(c, false);
  EXPECT_NEAR(cw.hub.CT, ccw.hub.CT, 1e-12);
  EXPECT_NEAR(cw.hub.CH, ccw.hub.CH, 1e-12);
  EXPECT_NEAR(cw.hub.CY, -ccw.hub.CY, 1e-12);
  EXPECT_NEAR(cw.hub.CMx, -ccw.hub.CMx, 1e-12);
  EXPECT_NEAR(cw.hub.CMy, ccw.hub.CMy, 1e-12);
  EXPECT_NEAR(cw.hub.CQ, ccw.hub.CQ, 1e-12);
  EXPECT_NEAR(cw.beta1s, ccw.beta1s, 1e-12);  // flapping is defined in the rotation direction
}

TEST(Trim, HubFiltersAllButMultiplesOfN) {
  io::Case c = testing::model_rotor(0.3);
  c.solution.azimuth_steps = 48;
  const auto s = io::solve_case(c, true);
  // The hub history of a 4-bladed rotor is periodic with 90 deg: shifting by J/4 points
  // reproduces it (all blades identical).
  const auto& h = s.hub.history;
  const int J = static_cast<int>(h.rows());
  for (int j = 0; j < J; ++j)
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(h(j, k), h((j + J / 4) % J, k), 1e-12);
  EXPECT_EQ(s.hub.harmonic_numbers[1], 4);
  EXPECT_GT(std::hypot(s.hub.harmonics_cos(1, 2), s.hub.harmonics_sin(1, 2)), 0.0);
}

}  // namespace
}  // namespace rotorcraft
