// Momentum-theory inflow (core/inflow/momentum.hpp, seed Part I section 2.4): hover, climb and
// Glauert forward-flight closed forms, the kappa factors, the vortex-ring empirical curve of
// near-axial descent, ground effect, negative thrust and the linear inflow gradients.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/inflow/momentum.hpp"

namespace rotorcraft::inflow {
namespace {

// The momentum root is converged by Newton to |step| < 1e-14, so closed forms hold to a few
// ulps; 1e-10 relative is the tolerance the issue asks for and leaves wide room for rounding.
constexpr double kClosedFormRel = 1e-10;

MomentumParameters params(double kappa_hover, double kappa_forward = 1.0) {
  MomentumParameters p;
  p.kappa_hover = kappa_hover;
  p.kappa_forward = kappa_forward;
  return p;
}

// Johnson's empirical vortex-ring curve, lambda_i / lambda_h as a polynomial in x = mu_z/lambda_h
// (Helicopter Theory 1980, section 4.1.2; Rotorcraft Aeromechanics 2013, eq. 4.19).
double vortex_ring_curve(double kappa, double x) {
  return kappa - 1.125 * x - 1.372 * x * x - 1.718 * x * x * x - 0.655 * x * x * x * x;
}

TEST(MomentumInflow, HoverIsKappaTimesSqrtHalfCT) {
  for (double kappa : {1.0, 1.15}) {
    for (double CT : {0.001, 0.004, 0.008, 0.015}) {
      const MomentumResult r = momentum_inflow(CT, 0.0, 0.0, params(kappa));
      const double expected = kappa * std::sqrt(CT / 2.0);
      EXPECT_NEAR(r.lambda_i, expected, kClosedFormRel * expected)
          << "kappa " << kappa << " CT " << CT;
      EXPECT_NEAR(r.lambda, expected, kClosedFormRel * expected);
      EXPECT_FALSE(r.empirical);
      EXPECT_EQ(r.ground_factor, 1.0);
    }
  }
}

TEST(MomentumInflow, ZeroThrustGivesZeroInflow) {
  const MomentumResult r = momentum_inflow(0.0, 0.1, 0.02, params(1.15));
  EXPECT_EQ(r.lambda_i, 0.0);
  EXPECT_DOUBLE_EQ(r.lambda, 0.02);
}

TEST(MomentumInflow, AxialClimbClosedForm) {
  // lambda = lambda_c / 2 + sqrt((lambda_c / 2)^2 + C_T / 2), kappa_h = 1.
  const double CT = 0.008;
  for (double lc : {0.0, 0.01, 0.03, 0.05, 0.1, 0.2, 0.3}) {
    const MomentumResult r = momentum_inflow(CT, 0.0, lc, params(1.0));
    const double lambda = lc / 2.0 + std::sqrt(lc * lc / 4.0 + CT / 2.0);
    EXPECT_NEAR(r.lambda, lambda, kClosedFormRel * lambda) << "climb ratio " << lc;
    EXPECT_NEAR(r.lambda_i, lambda - lc, kClosedFormRel * lambda) << "climb ratio " << lc;
    EXPECT_FALSE(r.empirical);
  }
}

TEST(MomentumInflow, GlauertForwardFlightMatchesValidationTable) {
  // shared/validation/README.md, "Closed forms": alpha = 0 (mu_z = 0), C_T = 0.008, kappa 1.
  // The reference values are printed to 5 significant digits (rounding error up to 5e-5
  // relative), so 1e-4 relative is the tightest meaningful tolerance; the exact-root check below
  // covers the full precision.
  const double CT = 0.008;
  const std::vector<double> mu = {0.0, 0.05, 0.10, 0.20, 0.30};
  const std::vector<double> lambda_i = {0.063246, 0.054229, 0.037458, 0.019902, 0.013320};
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const MomentumResult r = momentum_inflow(CT, mu[k], 0.0, params(1.0));
    EXPECT_NEAR(r.lambda_i, lambda_i[k], 1e-4 * lambda_i[k]) << "mu " << mu[k];
    // Full precision: the result satisfies the Glauert equation itself.
    const double li = r.lambda_i;
    EXPECT_NEAR(2.0 * li * std::sqrt(li * li + mu[k] * mu[k]), CT, kClosedFormRel * CT);
  }
}

TEST(MomentumInflow, KappaForwardScalingAtHighSpeed) {
  // lambda_i = kappa_f C_T / (2 mu) / sqrt(1 + eps), eps = (kappa_f lambda_i / (kappa_h^2 mu))^2,
  // so lambda_i -> kappa_f C_T / (2 mu) with a relative error below eps / 2.
  const double CT = 0.008;
  for (double kf : {1.0, 1.2}) {
    const MomentumParameters p = params(1.15, kf);
    double previous_error = 1.0;
    for (double mu : {0.2, 0.3, 0.5, 1.0}) {
      const double li = momentum_inflow(CT, mu, 0.0, p).lambda_i;
      const double asymptote = kf * CT / (2.0 * mu);
      const double eps = std::pow(kf * li / (1.15 * 1.15 * mu), 2);
      // Exact form of the identity (to rounding of the converged root).
      EXPECT_NEAR(li, asymptote / std::sqrt(1.0 + eps), kClosedFormRel * li) << "mu " << mu;
      // Asymptote: bound eps / 2 (plus rounding) on the relative error, shrinking with mu.
      const double error = std::abs(li / asymptote - 1.0);
      EXPECT_LE(error, 0.5 * eps + 1e-12) << "kappa_f " << kf << " mu " << mu;
      EXPECT_LT(error, previous_error);
      previous_error = error;
    }
    // At mu = 1 the correction eps / 2 is below 1e-4.
    EXPECT_NEAR(momentum_inflow(CT, 1.0, 0.0, p).lambda_i, kf * CT / 2.0, 1e-4 * kf * CT / 2.0);
  }
  // The ratio between two kappa_f tends to their ratio (1e-3: eps / 2 at mu = 0.3 is 4e-4).
  const double a = momentum_inflow(CT, 0.3, 0.0, params(1.15, 1.2)).lambda_i;
  const double b = momentum_inflow(CT, 0.3, 0.0, params(1.15, 1.0)).lambda_i;
  EXPECT_NEAR(a / b, 1.2, 1e-3 * 1.2);
}

TEST(MomentumInflow, VortexRingCurveAtHalfDescentRate) {
  // x = mu_z / lambda_h = -1, mu = 0: pure empirical curve (blend weight 1). The code evaluates
  // the same polynomial, so agreement is to rounding (1e-12 relative).
  const double CT = 0.008;
  const double lh = std::sqrt(CT / 2.0);
  for (double kappa : {1.0, 1.15}) {
    const MomentumResult r = momentum_inflow(CT, 0.0, -lh, params(kappa));
    const double expected = lh * vortex_ring_curve(kappa, -1.0);
    EXPECT_TRUE(r.empirical);
    EXPECT_NEAR(r.lambda_i, expected, 1e-12 * expected);
    // kappa + 1.125 - 1.372 + 1.718 - 0.655 = kappa + 0.816.
    EXPECT_NEAR(r.lambda_i / lh, kappa + 0.816, 1e-12);
    EXPECT_NEAR(r.lambda, r.lambda_i - lh, 1e-15);
  }
  // Whole range -2 < x < 0 in axial descent follows the curve.
  for (double x = -1.95; x < 0.0; x += 0.1) {
    const MomentumResult r = momentum_inflow(CT, 0.0, x * lh, params(1.0));
    EXPECT_TRUE(r.empirical) << "x " << x;
    EXPECT_NEAR(r.lambda_i, lh * vortex_ring_curve(1.0, x), 1e-12) << "x " << x;
  }
}

TEST(MomentumInflow, MomentumThroughDescentIsSmoothAtHover) {
  // inflow.vortex_ring: momentum: the momentum root in near-axial descent too. Its slope at
  // hover is momentum theory's d lambda_i / d mu_z = -1/2 on both sides (central differences
  // of 1e-6 lambda_h agree to 1e-6), where the empirical curve's is -1.125 below hover: the
  // kink a hover heave derivative would straddle.
  const double CT = 0.008;
  const double lh = std::sqrt(CT / 2.0);
  MomentumParameters p = params(1.0);
  p.vortex_ring_curve = false;
  const double d = 1e-6 * lh;
  auto li = [&](double mu_z) { return momentum_inflow(CT, 0.0, mu_z, p).lambda_i; };
  EXPECT_NEAR((li(d) - li(0.0)) / d, -0.5, 1e-6);
  EXPECT_NEAR((li(0.0) - li(-d)) / d, -0.5, 1e-6);
  EXPECT_FALSE(momentum_inflow(CT, 0.0, -0.5 * lh, p).empirical);
  // The momentum root at x = -1: 2 lambda_i (lambda_i - lambda_h) = C_T, lambda_i / lambda_h =
  // (1 + sqrt(5)) / 2.
  EXPECT_NEAR(li(-lh) / lh, (1.0 + std::sqrt(5.0)) / 2.0, 1e-10);
  p.vortex_ring_curve = true;
  EXPECT_NEAR((li(0.0) - li(-d)) / d, -1.125, 1e-5);
}

TEST(MomentumInflow, VortexRingBlendIsContinuousAtMuEqualLambdaH) {
  // The empirical curve is blended out linearly as mu / lambda_h goes from 0 to 1; beyond that
  // it is pure momentum theory. The induced velocity must be continuous across mu = lambda_h,
  // and across mu -> 0+ (blend weight -> 1).
  const double CT = 0.008;
  const double lh = std::sqrt(CT / 2.0);
  const MomentumParameters p = params(1.15);
  for (double x : {-1.8, -1.5, -1.0, -0.5, -0.2}) {
    const double mu_z = x * lh;
    const double d = 1e-7 * lh;
    const MomentumResult below = momentum_inflow(CT, lh - d, mu_z, p);
    const MomentumResult above = momentum_inflow(CT, lh + d, mu_z, p);
    EXPECT_TRUE(below.empirical) << "x " << x;
    EXPECT_FALSE(above.empirical) << "x " << x;
    // A jump would be O(lambda_h); a continuous function moves by O(d / lambda_h) relative
    // (slope of order 1), so 1e-5 relative separates the two by orders of magnitude.
    EXPECT_NEAR(below.lambda_i, above.lambda_i, 1e-5 * lh) << "x " << x;
    // At mu -> 0+ the blend gives the axial empirical value.
    const MomentumResult axial = momentum_inflow(CT, 0.0, mu_z, p);
    const MomentumResult nearly = momentum_inflow(CT, d, mu_z, p);
    EXPECT_NEAR(axial.lambda_i, nearly.lambda_i, 1e-5 * lh) << "x " << x;
  }
  // And smooth sweeps in mu: no step larger than a generous multiple of the sweep increment.
  for (double x : {-1.5, -1.0, -0.5}) {
    const double dmu = 0.01 * lh;
    double prev = momentum_inflow(CT, 0.0, x * lh, p).lambda_i;
    for (int k = 1; k <= 300; ++k) {
      const double li = momentum_inflow(CT, k * dmu, x * lh, p).lambda_i;
      // |d lambda_i / d mu| stays O(1) here; 20 dmu would flag a root jump of the momentum
      // solution (a jump between branches is O(lambda_h) = 100 dmu).
      EXPECT_LT(std::abs(li - prev), 20.0 * dmu) << "x " << x << " mu " << k * dmu;
      prev = li;
    }
  }
}

TEST(MomentumInflow, NoNaNAnywhereOnTheOperatingGrid) {
  for (double kappa : {1.0, 1.15}) {
    const MomentumParameters p = params(kappa);
    for (int i = 0; i <= 30; ++i) {
      const double mu = 0.3 * i / 30.0;
      for (int j = 0; j <= 60; ++j) {
        const double mu_z = -0.3 + 0.6 * j / 60.0;
        for (int k = 0; k <= 30; ++k) {
          const double CT = -0.01 + 0.03 * k / 30.0;
          const MomentumResult r = momentum_inflow(CT, mu, mu_z, p);
          ASSERT_TRUE(std::isfinite(r.lambda_i)) << "CT " << CT << " mu " << mu << " mu_z " << mu_z;
          ASSERT_TRUE(std::isfinite(r.lambda));
          // Induced velocity follows the thrust (or vanishes with it).
          ASSERT_GE(r.lambda_i * CT, 0.0) << "CT " << CT << " mu " << mu << " mu_z " << mu_z;
          ASSERT_TRUE(std::isfinite(momentum_inflow_slope(CT, mu, mu_z, p)));
        }
      }
    }
  }
}

TEST(MomentumInflow, GroundEffectFactor) {
  const double CT = 0.008;
  MomentumParameters oge = params(1.15);
  for (double z : {0.5, 0.75, 1.0, 2.0}) {
    MomentumParameters ige = oge;
    ige.height_over_R = z;
    // Hover: eps = 0, factor 1 - 1 / (16 z^2) exactly.
    const MomentumResult h = momentum_inflow(CT, 0.0, 0.0, ige);
    const double factor = 1.0 - 1.0 / (16.0 * z * z);
    EXPECT_NEAR(h.ground_factor, factor, 1e-15) << "z " << z;
    const double li_oge = momentum_inflow(CT, 0.0, 0.0, oge).lambda_i;
    EXPECT_NEAR(h.lambda_i, factor * li_oge, kClosedFormRel * li_oge) << "z " << z;
    EXPECT_NEAR(h.lambda, h.lambda_i, 1e-15);
    // Forward flight: factor 1 - cos^2(eps) / (16 z^2), cos^2 eps = lambda^2 / (lambda^2 + mu^2)
    // of the out-of-ground-effect solution, tending to 1 as mu grows.
    double previous = h.ground_factor;
    for (double mu : {0.02, 0.05, 0.1, 0.2, 0.3, 0.5}) {
      const MomentumResult f = momentum_inflow(CT, mu, 0.0, ige);
      const MomentumResult o = momentum_inflow(CT, mu, 0.0, oge);
      const double cos2 = o.lambda * o.lambda / (o.lambda * o.lambda + mu * mu);
      EXPECT_NEAR(f.ground_factor, 1.0 - cos2 / (16.0 * z * z), 1e-14) << "z " << z;
      EXPECT_NEAR(f.lambda_i, f.ground_factor * o.lambda_i, kClosedFormRel * o.lambda_i);
      EXPECT_GT(f.ground_factor, previous) << "z " << z << " mu " << mu;
      previous = f.ground_factor;
    }
    // At mu = 0.5 (lambda ~ 0.009) cos^2 eps ~ 3e-4: within 1e-3 of no ground effect even at
    // z = 0.5.
    EXPECT_NEAR(previous, 1.0, 1e-3) << "z " << z;
  }
}

TEST(MomentumInflow, NegativeThrustGivesNegativeInducedVelocity) {
  const MomentumParameters p = params(1.15);
  const double CT = 0.006;
  // Hover and edgewise flight (mu_z = 0): lambda_i is odd in C_T.
  for (double mu : {0.0, 0.05, 0.1, 0.3}) {
    const double up = momentum_inflow(CT, mu, 0.0, p).lambda_i;
    const double down = momentum_inflow(-CT, mu, 0.0, p).lambda_i;
    EXPECT_LT(down, 0.0) << "mu " << mu;
    EXPECT_NEAR(down, -up, kClosedFormRel * up) << "mu " << mu;
  }
  // Negative thrust with an axial flow: reversing C_T and mu_z mirrors the solution.
  for (double mu_z : {0.02, 0.1}) {
    const double li = momentum_inflow(-CT, 0.1, -mu_z, p).lambda_i;
    EXPECT_LT(li, 0.0);
    EXPECT_NEAR(li, -momentum_inflow(CT, 0.1, mu_z, p).lambda_i, kClosedFormRel * std::abs(li));
  }
}

TEST(MomentumInflow, NegativeThrustMirrorsTheAxialSolution) {
  // Reversing the thrust and the axial flow is the same physical state seen upside down, so
  // lambda_i(-C_T, mu, -mu_z) = -lambda_i(C_T, mu, mu_z) must hold everywhere, including the
  // vortex-ring region: a negative-thrust rotor moving along +mu_z (against its own wake) is in
  // the vortex-ring state, and one moving along -mu_z is in its normal working state. Same
  // equations on both sides, so agreement to the root tolerance (1e-10 relative).
  const double CT = 0.008;
  const double lh = std::sqrt(CT / 2.0);
  const MomentumParameters p = params(1.15);
  for (double x : {-1.5, -1.0, -0.5, 0.5, 1.0}) {
    for (double s : {0.0, 0.5}) {
      const MomentumResult pos = momentum_inflow(CT, s * lh, x * lh, p);
      const MomentumResult neg = momentum_inflow(-CT, s * lh, -x * lh, p);
      EXPECT_NEAR(neg.lambda_i, -pos.lambda_i, kClosedFormRel * std::abs(pos.lambda_i))
          << "mu_z / lambda_h " << x << " (for C_T > 0), mu / lambda_h " << s;
      EXPECT_EQ(neg.empirical, pos.empirical) << "mu_z / lambda_h " << x << ", mu / lambda_h " << s;
    }
  }
}

TEST(MomentumInflow, SlopeMatchesHoverDerivative) {
  // d lambda_i / d C_T = kappa / (2 sqrt(2 C_T)) in hover. Central difference with step
  // 1e-3 C_T: truncation (h^2 / 6) |f'''/f'| ~ 1e-7 relative; 1e-6 leaves room for rounding.
  const double CT = 0.008;
  const double expected = 1.15 / (2.0 * std::sqrt(2.0 * CT));
  EXPECT_NEAR(momentum_inflow_slope(CT, 0.0, 0.0, params(1.15)), expected, 1e-6 * expected);
}

// ---- Linear inflow gradients ------------------------------------------------------------------

TEST(LinearInflowGradients, ZeroInHoverWithoutMoments) {
  const LinearInflowParameters p;
  double kx = 1.0, ky = 1.0;
  linear_inflow_gradients(0.0, 0.0, 0.0632, 0.008, 0.0, 0.0, p, kx, ky);
  EXPECT_EQ(kx, 0.0);
  EXPECT_EQ(ky, 0.0);
  // Degenerate zero-thrust, zero-speed call: no division by zero.
  linear_inflow_gradients(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, p, kx, ky);
  EXPECT_EQ(kx, 0.0);
  EXPECT_EQ(ky, 0.0);
}

TEST(LinearInflowGradients, DreesTypeValuesInForwardFlight) {
  // Edgewise flight along shaft x: kappa_x = f_x mu / (sqrt(mu^2 + lambda^2) + |lambda|)
  //   = f_x tan(chi / 2), chi = atan(mu / lambda) the wake skew angle (Coleman's form with
  //   f_x = 15 pi / 32), and kappa_y = -2 f_y mu (Drees). Formula evaluation: rounding only.
  LinearInflowParameters p;
  p.f_x = 1.5;
  p.f_y = 1.0;
  const double CT = 0.008;
  for (double mu : {0.05, 0.1, 0.2, 0.3}) {
    const double lambda = 0.01 + 0.02 * mu;  // typical magnitudes, positive down
    double kx = 0, ky = 0;
    linear_inflow_gradients(mu, 0.0, lambda, CT, 0.0, 0.0, p, kx, ky);
    const double chi = std::atan2(mu, lambda);
    EXPECT_NEAR(kx, p.f_x * mu / (std::hypot(mu, lambda) + lambda), 1e-14);
    EXPECT_NEAR(kx, p.f_x * std::tan(chi / 2.0), 1e-12);
    EXPECT_NEAR(ky, -2.0 * p.f_y * mu, 1e-15);
    // The sign of lambda does not matter (|lambda| in the formula).
    double kx2 = 0, ky2 = 0;
    linear_inflow_gradients(mu, 0.0, -lambda, CT, 0.0, 0.0, p, kx2, ky2);
    EXPECT_DOUBLE_EQ(kx2, kx);
  }
  // High speed: kappa_x -> f_x (wake skew -> 90 deg); mu / lambda = 1000 gives 1 - 1e-3.
  double kx = 0, ky = 0;
  linear_inflow_gradients(0.3, 0.0, 3e-4, CT, 0.0, 0.0, p, kx, ky);
  EXPECT_NEAR(kx, p.f_x, 1.01e-3 * p.f_x);
  EXPECT_NEAR(ky, -0.6, 1e-15);
  // A lateral wind component rotates the gradient: kappa_y = -f_x mu_y / d, kappa_x = -2 f_y mu_y.
  linear_inflow_gradients(0.0, 0.2, 0.02, CT, 0.0, 0.0, p, kx, ky);
  const double d = std::hypot(0.2, 0.02) + 0.02;
  EXPECT_NEAR(ky, -p.f_x * 0.2 / d, 1e-14);
  EXPECT_NEAR(kx, -2.0 * p.f_y * 0.2, 1e-15);
}

TEST(LinearInflowGradients, HubMomentTerms) {
  // kappa_y gains +4 f_m C_Mx / C_T, kappa_x gains -4 f_m C_My / C_T: a roll moment C_Mx > 0
  // (C_Mx = sum r F_z sin psi: more lift on the psi = 90 deg side) increases the inflow there.
  // Formula evaluation: rounding only.
  LinearInflowParameters p;
  p.f_m = 0.8;
  const double mu = 0.2, lambda = 0.03, CT = 0.008;
  double kx0 = 0, ky0 = 0, kx = 0, ky = 0;
  linear_inflow_gradients(mu, 0.0, lambda, CT, 0.0, 0.0, p, kx0, ky0);
  linear_inflow_gradients(mu, 0.0, lambda, CT, 1e-4, 0.0, p, kx, ky);
  EXPECT_GT(ky, ky0);
  EXPECT_NEAR(ky - ky0, 4.0 * p.f_m * 1e-4 / CT, 1e-14);
  EXPECT_DOUBLE_EQ(kx, kx0);
  linear_inflow_gradients(mu, 0.0, lambda, CT, 0.0, 1e-4, p, kx, ky);
  EXPECT_LT(kx, kx0);
  EXPECT_NEAR(kx - kx0, -4.0 * p.f_m * 1e-4 / CT, 1e-14);
  EXPECT_DOUBLE_EQ(ky, ky0);
  // Hover with a moment: only the moment term remains.
  linear_inflow_gradients(0.0, 0.0, 0.06, CT, 2e-4, -1e-4, p, kx, ky);
  EXPECT_NEAR(ky, 4.0 * p.f_m * 2e-4 / CT, 1e-14);
  EXPECT_NEAR(kx, 4.0 * p.f_m * 1e-4 / CT, 1e-14);
  // Zero thrust: the moment term is dropped rather than dividing by zero.
  linear_inflow_gradients(0.0, 0.0, 0.0, 0.0, 2e-4, 1e-4, p, kx, ky);
  EXPECT_EQ(kx, 0.0);
  EXPECT_EQ(ky, 0.0);
}

}  // namespace
}  // namespace rotorcraft::inflow
