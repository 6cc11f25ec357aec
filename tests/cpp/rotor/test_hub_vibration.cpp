// The airframe's vibratory hub motion in the rotor's periodic solution (rotor::HubVibration,
// seed Part II section 2.1): the classical rigid flapping blade in hover (central hinge, linear
// aerodynamics, no drag, tip loss or cut-out, zero collective, so no thrust or inflow; the
// weight's coning of 6e-4 rad is within the tolerance) obeys
//   beta'' + (gamma / 8) beta' + nu^2 beta = F(psi), with
//   F = -(gamma / 6) z' + (gamma / 8) (theta_mast - h) - arm (g + a_oop) - (S / I) z''
// from the hub's heave z (its velocity adds to u_P uniformly: -gamma/6 per unit; its
// acceleration is the body force -S z'' / I), the shaft's roll and pitch rates (the blade's
// up-velocity r h(psi), h = a_x' sin psi - a_y' cos psi, and the gyroscopic and angular
// accelerations 2 (a_x' cos + a_y' sin) + a_x'' sin - a_y'' cos times the arm 1 + e S / I) and
// the mast-bending pitch theta_mast = d_1c cos psi + d_1s sin psi. The harmonic-balance
// solution must equal this equation's solution harmonic by harmonic (with the seed's
// interpolation factors K_n of the harmonic analysis): an independent derivation of the same
// physics from the hub motion's definition. Tolerance 1e-6 of the largest
// harmonic: the section model's arctangent and the cos(beta) factors are nonlinear at
// beta ~ 1e-3 only at 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "core/inflow/inflow_model.hpp"
#include "core/io/case_models.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {
using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

// No induced inflow (the blade carries no mean thrust here; momentum theory's square root is
// singular at zero thrust and would not settle on the N/rev remainder of the nonlinear terms).
class NoInflow final : public inflow::InflowModel {
 public:
  std::string_view name() const override { return "none (test)"; }
  inflow::SolveInfo solve(inflow::RotorCoupling& rotor, inflow::InflowState& /*state*/,
                  const Monitor& monitor) const override {
    rotor::InflowField field;
    field.mu_z = rotor.flight().mu_z;
    const auto m = rotor.solve_motion(field, monitor);
    inflow::SolveInfo info;
    info.status = m.status;
    return info;
  }
};

TEST(HubVibration, RigidBladeMatchesTheLinearFlapEquation) {
  io::Case c = testing::classical_blade(0.0, 8.0);
  c.controls.collective_deg = 0.0;
  c.controls.cyclic_cos_deg = c.controls.cyclic_sin_deg = 0.0;
  c.solution.azimuth_steps = 48;
  c.solution.harmonics = 12;
  c.solution.tolerance = 1e-12;
  const io::CaseModels models = io::case_models(c);
  solvers::RotorProblem problem = models.rotors[0];
  problem.inflow = std::make_shared<NoInflow>();
  solvers::RotorSolver solver(problem);
  const rotor::RotorModel& m = *models.rotors[0].rotor;
  ASSERT_FALSE(m.has_lag);
  const int N = m.blades;

  auto vib = std::make_shared<rotor::HubVibration>();
  rotor::HubVibration::Amplitude a4, a8;
  a4 << 0.0, 0.0, cd(1e-3, 4e-4), cd(2e-4, -1e-4), cd(-3e-4, 1e-4), 0.0, cd(5e-4, 0.0),
      cd(0.0, -2e-4);
  a8 << 0.0, 0.0, cd(-2e-4, 1e-4), cd(0.0, 5e-5), cd(1e-4, 0.0), 0.0, cd(0.0, 1e-4), 0.0;
  vib->harmonics = {N, 2 * N};
  vib->amplitude = {a4, a8};

  solvers::OperatingPoint op = solver.initial_point();
  op.vibration = vib;
  const auto info = solver.solve(op);
  ASSERT_EQ(info.status, SolverStatus::converged) << info.message;
  const auto sol = solver.solution();

  // The forcing of the linear equation sampled on a fine grid, and its harmonics.
  const double gamma = m.lock_number, S_I = m.flap.first_moment / m.flap.inertia;
  const double arm = 1.0 + m.flap.e * S_I, nu2 = m.flap.nu2;
  ASSERT_NEAR(m.flap.e, 0.0, 1e-12);
  const int K = 720;
  const int J = c.solution.azimuth_steps;
  const int L = 12;
  std::vector<cd> F(L + 1, 0.0);
  for (int k = 0; k < K; ++k) {
    const double psi = 2 * pi * k / K;
    const auto v = vib->at(psi);
    const double h = v.x_dot[3] * std::sin(psi) - v.x_dot[4] * std::cos(psi);
    const double oop = 2.0 * (v.x_dot[3] * std::cos(psi) + v.x_dot[4] * std::sin(psi)) +
                       v.x_ddot[3] * std::sin(psi) - v.x_ddot[4] * std::cos(psi);
    const double mast = v.x[6] * std::cos(psi) + v.x[7] * std::sin(psi);
    const double f = -gamma / 6.0 * v.x_dot[2] + gamma / 8.0 * (mast - h) - arm * oop -
                     S_I * v.x_ddot[2];
    for (int n = 0; n <= L; ++n) F[n] += f * std::polar(1.0, -n * psi) / double(K);
  }
  double largest = 0;
  for (int n = 1; n <= L; ++n) largest = std::max(largest, 2.0 * std::abs(F[n]));
  ASSERT_GT(largest, 1e-5);
  for (int n = 1; n <= L; ++n) {
    // beta = Re(B e^{i n psi}); the solution's complex form is beta_n = B / 2. The seed's
    // harmonic analysis (harmonic_balance.hpp) represents the forcing by the linear
    // interpolation of its J samples: its harmonics carry K_n = (J / (pi n) sin(pi n / J))^2,
    // the aerodynamic damping -i n (gamma / 8) beta_n (part of the forcing) too.
    const double Kn = std::pow(J / (pi * n) * std::sin(pi * n / J), 2);
    const cd expected = 2.0 * Kn * F[n] / cd(nu2 - n * n, n * Kn * gamma / 8.0);
    const cd got = 2.0 * sol.dof_harmonics(0, n);
    EXPECT_LT(std::abs(got - expected), 1e-6 * std::max(largest, std::abs(expected)))
        << "harmonic " << n << ": got " << got << ", expected " << expected;
  }
}

}  // namespace
}  // namespace rotorcraft
