#include "core/inflow/momentum.hpp"

#include <algorithm>

namespace rotorcraft::inflow {
namespace {

// Residual of the momentum equation in the form 2 lambda_i sqrt(.) - C_T.
double residual(double li, double CT, double mu, double mu_z, const MomentumParameters& p) {
  const double lam = mu_z + li;
  const double k4 = std::pow(p.kappa_hover, 4), kf2 = p.kappa_forward * p.kappa_forward;
  return 2.0 * li * std::sqrt(lam * lam / k4 + mu * mu / kf2) - CT;
}

// Momentum solution; for descent it may have several roots: we take the one reached by Newton
// from the hover (or climb) estimate, with bisection on a bracket as a safeguard.
double momentum_root(double CT, double mu, double mu_z, const MomentumParameters& p) {
  if (CT == 0.0) return 0.0;
  const double lh = p.kappa_hover * std::sqrt(std::abs(CT) / 2.0);
  double li = std::copysign(lh, CT);
  if (mu > 0) li = CT / (2.0 * std::sqrt(mu_z * mu_z / std::pow(p.kappa_hover, 4) +
                                          mu * mu / (p.kappa_forward * p.kappa_forward) +
                                          lh * lh / std::pow(p.kappa_hover, 4)));
  for (int it = 0; it < 60; ++it) {
    const double f = residual(li, CT, mu, mu_z, p);
    const double h = 1e-7 * std::max(std::abs(li), 1e-4);
    const double df = (residual(li + h, CT, mu, mu_z, p) - residual(li - h, CT, mu, mu_z, p)) /
                      (2 * h);
    if (df == 0.0 || !std::isfinite(df)) break;
    double step = f / df;
    // Keep the same sign as C_T (induced velocity follows the thrust).
    if ((li - step) * CT < 0) step = 0.5 * li;
    li -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(li))) return li;
  }
  // Bisection on [0, big] with the sign of C_T.
  double a = 0.0, b = std::copysign(std::max(1.0, 10 * lh), CT);
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    const double fm = residual(m, CT, mu, mu_z, p);
    const double fa = residual(a, CT, mu, mu_z, p);
    if ((fm > 0) == (fa > 0)) a = m;
    else b = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

MomentumResult momentum_inflow(double CT, double mu, double mu_z, const MomentumParameters& p) {
  MomentumResult r;
  const double lh_ideal = std::sqrt(std::abs(CT) / 2.0);
  double li = momentum_root(CT, mu, mu_z, p);
  if (lh_ideal > 0 && p.vortex_ring_curve) {
    // Descent is relative to the thrust direction: reversing C_T and mu_z together is the same
    // flow state upside down, so the region test uses sign(C_T) mu_z.
    const double x = std::copysign(1.0, CT) * mu_z / lh_ideal;
    const double s = mu / lh_ideal;
    if (x > -2.0 && x < 0.0 && s < 1.0) {
      // Vortex-ring / turbulent-wake state: momentum theory not applicable near axial descent.
      const double emp = lh_ideal * (p.kappa_hover - 1.125 * x - 1.372 * x * x -
                                     1.718 * x * x * x - 0.655 * x * x * x * x);
      li = (1.0 - s) * std::copysign(emp, CT) + s * li;
      r.empirical = true;
    }
  }
  r.lambda = mu_z + li;
  if (std::isfinite(p.height_over_R)) {
    const double l2 = r.lambda * r.lambda;
    const double cos2 = (l2 + mu * mu) > 0 ? l2 / (l2 + mu * mu) : 1.0;
    r.ground_factor = 1.0 - cos2 / (16.0 * p.height_over_R * p.height_over_R);
    li *= r.ground_factor;
  }
  r.lambda_i = li;
  r.lambda = mu_z + li;
  return r;
}

double momentum_inflow_slope(double CT, double mu, double mu_z, const MomentumParameters& p) {
  const double h = std::max(1e-6, 1e-3 * std::abs(CT));
  return (momentum_inflow(CT + h, mu, mu_z, p).lambda_i -
          momentum_inflow(CT - h, mu, mu_z, p).lambda_i) /
         (2 * h);
}

void linear_inflow_gradients(double mu_x, double mu_y, double lambda, double CT, double CMx,
                             double CMy, const LinearInflowParameters& p, double& kappa_x,
                             double& kappa_y) {
  const double mu2 = mu_x * mu_x + mu_y * mu_y;
  const double d = std::sqrt(mu2 + lambda * lambda) + std::abs(lambda);
  const double moment_x = CT != 0.0 ? 4.0 * p.f_m * CMx / CT : 0.0;
  const double moment_y = CT != 0.0 ? 4.0 * p.f_m * CMy / CT : 0.0;
  kappa_x = (d > 0 ? p.f_x * mu_x / d : 0.0) - p.f_y * 2.0 * mu_y - moment_y;
  kappa_y = (d > 0 ? -p.f_x * mu_y / d : 0.0) - p.f_y * 2.0 * mu_x + moment_x;
}

}  // namespace rotorcraft::inflow
