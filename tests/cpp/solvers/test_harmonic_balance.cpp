// Harmonic balance (seed Part II section 2.1) against direct time integration of the same
// component, for the classical linear blade and for a nonlinear case with stall and reverse
// flow (mu = 0.4); convergence with the number of azimuth points J and harmonics L.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/io/case_models.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/time_marching.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct Flapping {
  double beta0, beta1c, beta1s, beta2c, beta2s;
};

Flapping from_harmonics(const Eigen::MatrixXcd& b) {
  return {b(0, 0).real(), 2 * b(0, 1).real(), -2 * b(0, 1).imag(), 2 * b(0, 2).real(),
          -2 * b(0, 2).imag()};
}

struct BladeSetup {
  rotor::RotorModel model;
  rotor::FlightCondition flight;
  rotor::ControlAngles controls;
  rotor::InflowField inflow;
};

// The model rotor at mu = 0.4, collective high enough to stall the retreating side, fixed
// uniform inflow; root cut-out 0.1 so that the reverse-flow circle (r < mu) carries load.
BladeSetup stalled_case(int J, int L) {
  io::Case c = testing::model_rotor(0.4);
  c.rotor.blade.root_cutout_over_R = 0.1;
  c.solution.azimuth_steps = J;
  c.solution.harmonics = L;
  BladeSetup s{io::build_rotor_model(c), {}, {}, {}};
  s.flight.mu_x = 0.4;
  s.flight.mu_z = -0.4 * std::sin(6.0 * deg);  // shaft tilted aft 6 deg: windmill-like inflow
  s.controls = {14.0 * deg, 0.0, -6.0 * deg};
  s.inflow.mu_z = s.flight.mu_z;
  s.inflow.lambda_i = 0.01;
  return s;
}

Flapping harmonic_balance(const BladeSetup& s, int J, int L, double* max_alpha = nullptr) {
  rotor::RigidBladeComponent blade(s.model);
  blade.set_condition(s.flight, s.controls, s.inflow);
  solvers::HarmonicBalanceOptions o;
  o.azimuth_steps = J;
  o.harmonics = L;
  o.tolerance = 1e-10;
  o.max_revolutions = 500;
  solvers::HarmonicBalance hb(blade, o);
  const auto r = hb.solve();
  EXPECT_EQ(r.status, SolverStatus::converged) << "J = " << J << " L = " << L;
  if (max_alpha) {
    // Largest |alpha| seen on the lifting span (proves stall and reverse flow are present).
    *max_alpha = 0;
    std::vector<aero::SectionLoads> sec(s.model.points.size());
    Eigen::VectorXd q(1), qd(1), qdd(1);
    for (int j = 0; j < J; ++j) {
      hb.evaluate(hb.azimuth(j), q, qd, qdd);
      blade.sections(hb.azimuth(j), blade.motion(q, qd, qdd), sec);
      for (std::size_t i = 0; i < sec.size(); ++i)
        if (s.model.points[i].lifting) *max_alpha = std::max(*max_alpha, std::abs(sec[i].alpha));
    }
  }
  return from_harmonics(hb.coefficients());
}

Flapping time_marching(const BladeSetup& s) {
  rotor::RigidBladeComponent blade(s.model);
  blade.set_condition(s.flight, s.controls, s.inflow);
  solvers::TimeMarchingOptions o;
  o.steps_per_revolution = 1440;
  o.tolerance = 1e-11;
  const auto r = solvers::march_to_periodic(blade, Eigen::VectorXd::Zero(1),
                                            Eigen::VectorXd::Zero(1), 4, o);
  EXPECT_EQ(r.status, SolverStatus::converged);
  return from_harmonics(r.harmonics);
}

double max_difference(const Flapping& a, const Flapping& b) {
  return std::max({std::abs(a.beta0 - b.beta0), std::abs(a.beta1c - b.beta1c),
                   std::abs(a.beta1s - b.beta1s), std::abs(a.beta2c - b.beta2c),
                   std::abs(a.beta2s - b.beta2s)});
}

TEST(HarmonicBalance, SmoothingFactors) {
  // K_n = (J/(pi n) sin(pi n / J))^2: 1 at n = 0, tends to 1 as J grows, (2/pi)^2 at n = J/2.
  EXPECT_DOUBLE_EQ(solvers::smoothing_factor(0, 24), 1.0);
  EXPECT_NEAR(solvers::smoothing_factor(12, 24), 4.0 / (std::numbers::pi * std::numbers::pi),
              1e-15);
  EXPECT_NEAR(solvers::smoothing_factor(1, 24), 0.9943015, 1e-7);
  EXPECT_EQ(solvers::default_harmonics(24), 8);
}

TEST(HarmonicBalance, NonlinearStallAndReverseFlowMatchesTimeIntegration) {
  const BladeSetup ref_setup = stalled_case(24, 8);
  const Flapping tm = time_marching(ref_setup);
  double max_alpha = 0;
  const Flapping hb = harmonic_balance(stalled_case(72, 24), 72, 24, &max_alpha);
  // The case is genuinely nonlinear: angles of attack beyond the NACA 0012 stall (~15 deg) and
  // in reverse flow (> 90 deg) on the lifting span.
  EXPECT_GT(max_alpha, 90.0 * deg);
  // With J = 72 the harmonic-balance error (the K_n linear-interpolation representation of the
  // forcing, O((pi / J)^2)) is below 0.01 deg for the 0, 1 and 2/rev flapping.
  EXPECT_LT(max_difference(hb, tm), 0.01 * deg)
      << "beta0 " << hb.beta0 / deg << " vs " << tm.beta0 / deg << ", beta1c " << hb.beta1c / deg
      << " vs " << tm.beta1c / deg << ", beta1s " << hb.beta1s / deg << " vs "
      << tm.beta1s / deg;
}

TEST(HarmonicBalance, ConvergesWithAzimuthPoints) {
  const Flapping tm = time_marching(stalled_case(24, 8));
  double previous = INFINITY, err48 = 0;
  for (int J : {12, 24, 48, 96}) {
    const double err = max_difference(harmonic_balance(stalled_case(J, J / 3), J, J / 3), tm);
    // Error falls monotonically with J (about J^-2 for the smoothed interpolation).
    EXPECT_LT(err, previous) << "J = " << J;
    std::printf("J = %3d: max |HB - time integration| = %.6f deg\n", J, err / deg);
    if (J == 48) err48 = err;
    previous = err;
  }
  // Second order in 1/J (measured: 0.30, 0.11, 0.021, 0.0052 deg for J = 12..96): doubling J
  // divides the error by about 4; at J = 96 it is below 0.006 deg.
  EXPECT_GT(err48 / previous, 3.5);
  EXPECT_LT(previous, 0.006 * deg);
}

TEST(HarmonicBalance, ConvergesWithHarmonics) {
  const int J = 96;
  const Flapping tm = time_marching(stalled_case(24, 8));
  const double e2 = max_difference(harmonic_balance(stalled_case(J, 2), J, 2), tm);
  const double e8 = max_difference(harmonic_balance(stalled_case(J, 8), J, 8), tm);
  const double e32 = max_difference(harmonic_balance(stalled_case(J, 32), J, 32), tm);
  EXPECT_LT(e8, e2);
  EXPECT_LE(e32, e8 * 1.05);  // beyond L = J/12 the gain is small; never worse
}

TEST(HarmonicBalance, ClassicalBladeMatchesTimeIntegration) {
  for (double mu : {0.0, 0.1, 0.2, 0.3}) {
    io::Case c = testing::classical_blade(mu);
    c.solution.azimuth_steps = 72;
    BladeSetup s{io::build_rotor_model(c), {}, {}, {}};
    s.flight.mu_x = mu;
    s.controls = {8.0 * deg, 1.0 * deg, -2.0 * deg};
    s.inflow.lambda_i = 0.05;
    const Flapping tm = time_marching(s);
    // Measured at mu = 0.3: 0.0046, 0.0012, 0.00052 deg for J = 24, 48, 72 (second order).
    const Flapping hb = harmonic_balance(s, 72, 24);
    // Linear equation with periodic coefficients: only the K_n smoothing of the 2/rev and
    // higher harmonics separates the two; 1e-3 deg is the requirement, met from J = 72.
    EXPECT_LT(max_difference(hb, tm), 1e-3 * deg) << "mu = " << mu;
  }
}

}  // namespace
}  // namespace rotorcraft
