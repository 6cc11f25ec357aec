// First-order states in the dynamic interface (core/dynamics/dynamic_component.hpp): a damped
// oscillator forced by a first-order lag state that the oscillator feeds back into,
//     q'' + c q' + k q = x,            x' = (u(psi) - x - kappa q) / tau,
// u = u0 + u1 cos psi + u2 sin 2 psi. Linear with constant coefficients, so its periodic
// solution is known in closed form harmonic by harmonic; the harmonic balance (seed Part II
// section 2.1, extended to first-order states in harmonic_balance.hpp) and time marching are
// checked against it and against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "base/error.hpp"
#include "core/dynamics/dynamic_component.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/time_marching.hpp"

namespace rotorcraft {
namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

struct LagForcedOscillator : dynamics::DynamicComponent {
  using DynamicComponent::forcing;  // the state-free convenience, hidden by the override
  double k = 2.0, c = 0.5, tau = 0.3, kappa = 0.4;
  double u0 = 1.0, u1 = 0.5, u2 = 0.2;
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(1, 1), K = Eigen::MatrixXd::Constant(1, 1, k),
                  C = Eigen::MatrixXd::Constant(1, 1, c),
                  A = Eigen::MatrixXd::Constant(1, 1, 1.0 / tau);  // -df/dx exactly

  int dof_count() const override { return 1; }
  int state_count() const override { return 1; }
  const Eigen::MatrixXd& mass() const override { return M; }
  const Eigen::MatrixXd& stiffness() const override { return K; }
  const Eigen::MatrixXd& damping_estimate() const override { return C; }
  const Eigen::MatrixXd& state_decay_estimate() const override { return A; }
  double u(double psi) const { return u0 + u1 * std::cos(psi) + u2 * std::sin(2.0 * psi); }
  void forcing(double, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& q_dot,
               const Eigen::VectorXd& x, dynamics::Workspace&, Eigen::VectorXd& g) const override {
    g[0] = x[0] - c * q_dot[0];
  }
  void state_rate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                  const Eigen::VectorXd& x, dynamics::Workspace&,
                  Eigen::VectorXd& x_dot) const override {
    x_dot[0] = (u(psi) - x[0] - kappa * q[0]) / tau;
  }
  // Complex harmonic n of u (u = sum u_n e^{i n psi}).
  cd u_harmonic(int n) const {
    if (n == 0) return u0;
    if (n == 1) return u1 / 2.0;
    if (n == 2) return cd(0.0, -u2 / 2.0);
    return 0.0;
  }
  // Harmonic n of (q, x): the 2 x 2 system of the equations at e^{i n psi},
  //   (k - n^2 + i n c Kn) q_n - Kn x_n = 0,
  //   Kn kappa / tau q_n + (i n + Kn / tau) x_n = Kn u_n / tau,
  // with Kn = 1 the continuous solution, with Kn = K_n the harmonic balance's discrete one (its
  // fixed point: (K - n^2 M) beta_n = K_n g_n and i n chi_n = K_n f_n, g and f sampled exactly
  // since every signal here is band-limited to 2/rev < J / 2).
  std::pair<cd, cd> harmonic(int n, double Kn) const {
    const cd a11 = k - n * n + cd(0.0, n * c * Kn), a12 = -Kn;
    const cd a21 = Kn * kappa / tau, a22 = cd(0.0, n) + Kn / tau;
    const cd b2 = Kn * u_harmonic(n) / tau;
    const cd det = a11 * a22 - a12 * a21;
    return {-a12 * b2 / det, a11 * b2 / det};
  }
};

solvers::HarmonicBalanceOptions tight(int J) {
  solvers::HarmonicBalanceOptions o;
  o.azimuth_steps = J;
  o.tolerance = 1e-14;
  o.max_revolutions = 2000;
  return o;
}

// Largest difference of harmonics 0..L of both rows from the closed form with the given K_n.
double max_error(const Eigen::MatrixXcd& y, const LagForcedOscillator& s, int J, bool discrete) {
  double e = 0.0;
  for (int n = 0; n < y.cols(); ++n) {
    const auto [q, x] = s.harmonic(n, discrete ? solvers::smoothing_factor(n, J) : 1.0);
    e = std::max({e, std::abs(y(0, n) - q), std::abs(y(1, n) - x)});
  }
  return e;
}

TEST(FirstOrderStates, HarmonicBalanceIsItsDiscreteClosedForm) {
  const LagForcedOscillator s;
  for (int J : {12, 24, 48}) {
    solvers::HarmonicBalance hb(s, tight(J));
    ASSERT_EQ(hb.state_count(), 1);
    const auto r = hb.solve();
    ASSERT_EQ(r.status, SolverStatus::converged) << "J = " << J;
    // The fixed point is exactly the K_n-smoothed closed form; what is left is the iteration's
    // stopping error: rms change per revolution < 1e-14 with a contraction of about 0.5 per
    // revolution, so 1e-12 is three decades of margin over what remains.
    EXPECT_LT(max_error(hb.coefficients(), s, J, true), 1e-12) << "J = " << J;
    // The residual vanishes there too (same fixed point), to the same level.
    auto w = hb.make_workspace();
    Eigen::VectorXd res;
    hb.residual(hb.coefficients(), w, res);
    EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-12) << "J = " << J;
  }
}

TEST(FirstOrderStates, HarmonicBalanceMatchesTheContinuousClosedForm) {
  const LagForcedOscillator s;
  double previous = 0.0;
  for (int J : {24, 48, 96}) {
    solvers::HarmonicBalance hb(s, tight(J));
    ASSERT_EQ(hb.solve().status, SolverStatus::converged);
    const Eigen::MatrixXcd& y = hb.coefficients();
    // The mean has no smoothing (K_0 = 1): exact to the iteration's stopping error.
    const auto [q0, x0] = s.harmonic(0, 1.0);
    EXPECT_NEAR(y(0, 0).real(), q0.real(), 1e-12);
    EXPECT_NEAR(y(1, 0).real(), x0.real(), 1e-12);
    // Harmonics n >= 1 carry the seed's linear-interpolation representation of the right-hand
    // sides, 1 - K_n = (pi n / J)^2 / 3 + O(J^-4): bounded by (pi n / J)^2 |y_n| (the factor 3 is
    // the margin for the coupling of the two equations through it).
    for (int n = 1; n <= 2; ++n) {
      const auto [qn, xn] = s.harmonic(n, 1.0);
      const double bound = std::pow(pi * n / J, 2);
      EXPECT_LT(std::abs(y(0, n) - qn), bound * std::abs(qn)) << "J = " << J << " n = " << n;
      EXPECT_LT(std::abs(y(1, n) - xn), bound * std::abs(xn)) << "J = " << J << " n = " << n;
    }
    const double err = max_error(y, s, J, false);
    std::printf("J = %3d: max |HB - closed form| = %.3e\n", J, err);
    // Second order: doubling J divides the error by about 4 (3.5 allows the O(J^-4) term).
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.5) << "J = " << J;
    }
    previous = err;
  }
}

TEST(FirstOrderStates, HarmonicBalanceMatchesTimeMarching) {
  const LagForcedOscillator s;
  solvers::TimeMarchingOptions o;
  o.steps_per_revolution = 1440;
  o.tolerance = 1e-12;
  const auto tm = solvers::march_to_periodic(s, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                                             Eigen::VectorXd::Zero(1), 4, o);
  ASSERT_EQ(tm.status, SolverStatus::converged);
  ASSERT_EQ(tm.harmonics.rows(), 2);
  // RK4 with h = 2 pi / 1440: local error O(h^5), global O(h^4) ~ 4e-10 times the solution's
  // fourth derivative (2^4 for the 2/rev part); the trapezoidal harmonics of the band-limited
  // periodic history are exact. So the marched solution is the closed form to 1e-8.
  EXPECT_LT(max_error(tm.harmonics, s, 0, false), 1e-8);
  const int J = 72;
  solvers::HarmonicBalance hb(s, tight(J));
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  // Harmonic balance against time marching: the K_n representation error of the HB alone, the
  // (pi n / J)^2 |y_n| bound above (with J = 72, 1.9e-3 of the 1/rev, 7.6e-3 of the 2/rev
  // amplitude), the time-marching error being five decades smaller.
  for (int n = 0; n <= 2; ++n)
    for (int row = 0; row < 2; ++row) {
      const double bound = std::pow(pi * n / J, 2) * std::abs(tm.harmonics(row, n)) + 1e-8;
      EXPECT_LT(std::abs(hb.coefficients()(row, n) - tm.harmonics(row, n)), bound)
          << "row " << row << " n = " << n;
    }
  // Above 2/rev the solution is zero in both.
  for (int n = 3; n <= 4; ++n)
    for (int row = 0; row < 2; ++row) {
      EXPECT_LT(std::abs(hb.coefficients()(row, n)), 1e-12);
      EXPECT_LT(std::abs(tm.harmonics(row, n)), 1e-8);
    }
  // The states' motion from the harmonics at an azimuth is the marched history there.
  Eigen::VectorXd x;
  hb.evaluate_states(pi / 2, x);
  EXPECT_NEAR(x[0], tm.history(1, 360), 1e-2 * std::abs(x[0]));
}

TEST(FirstOrderStates, StateFreeConvenienceForcingRefusesStates) {
  // The convenience g(psi, q, q') is for components without states (m = 0, the default); a
  // stateful component refuses it, naming the call, instead of reading an empty x.
  const LagForcedOscillator s;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1), g(1);
  EXPECT_THROW(s.forcing(0.0, q, q, g), InputError);
}

}  // namespace
}  // namespace rotorcraft
