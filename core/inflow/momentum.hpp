#pragma once
// Momentum-theory induced velocity, seed Part I section 2.4:
//   lambda_i = C_T / (2 sqrt(lambda^2 / kappa_h^4 + mu^2 / kappa_f^2)),  lambda = mu_z + lambda_i,
// iterated (Newton with a bracketing fallback); in the vortex-ring / turbulent-wake region of
// near-axial descent, where momentum theory has no valid solution, the empirical curve of
// Johnson (Helicopter Theory, 1980, section 4.1.2; Rotorcraft Aeromechanics, 2013, eq. 4.19):
//   lambda_i / lambda_h = kappa_h + k1 x + k2 x^2 + k3 x^3 + k4 x^4,  x = mu_z / lambda_h,
//   k1 = -1.125, k2 = -1.372, k3 = -1.718, k4 = -0.655, for -2 < x < 0,
// blended linearly into the momentum solution as mu / lambda_h goes from 0 to 1 (our choice).
// Ground effect: (lambda_i)_IGE = (1 - cos^2(eps) / (16 z^2)) (lambda_i)_OGE with
// cos^2(eps) = lambda^2 / (lambda^2 + mu^2) (eps = 0 in hover, 90 deg at high speed).
// Linear variation: Delta lambda = lambda_i (kappa_x r cos psi + kappa_y r sin psi) with
//   kappa_x = f_x mu_x / (sqrt(mu^2 + lambda^2) + |lambda|) - f_y 2 mu_y - 4 f_m C_My / C_T
//   kappa_y = -f_x mu_y / (sqrt(mu^2 + lambda^2) + |lambda|) - f_y 2 mu_x + 4 f_m C_Mx / C_T.
#include <cmath>

namespace rotorcraft::inflow {

struct MomentumParameters {
  double kappa_hover = 1.15;
  double kappa_forward = 1.0;
  double height_over_R = NAN;  // ground effect when finite
  bool vortex_ring_curve = true;  // false: the momentum root in near-axial descent too
};

struct MomentumResult {
  double lambda_i = 0;         // mean induced inflow (positive down)
  double lambda = 0;           // mu_z + lambda_i
  bool empirical = false;      // the vortex-ring empirical curve was used (weight > 0)
  double ground_factor = 1.0;
};

// mu = in-plane advance ratio magnitude, mu_z = axial component (positive down through the disk,
// i.e. climb), CT = thrust coefficient (any sign).
MomentumResult momentum_inflow(double CT, double mu, double mu_z, const MomentumParameters& p);

// d lambda / d C_T by central difference (for the thrust lag f = lift deficiency estimate).
double momentum_inflow_slope(double CT, double mu, double mu_z, const MomentumParameters& p);

struct LinearInflowParameters {
  double f_x = 1.5, f_y = 1.0, f_m = 1.0;
};

// kappa_x, kappa_y of the linear variation (moments as rotor coefficients; C_Mx, C_My in the
// shaft axes of rotor_solution.hpp: C_Mx = sum r F_z sin psi, C_My = -sum r F_z cos psi).
void linear_inflow_gradients(double mu_x, double mu_y, double lambda, double CT, double CMx,
                             double CMy, const LinearInflowParameters& p, double& kappa_x,
                             double& kappa_y);

}  // namespace rotorcraft::inflow
