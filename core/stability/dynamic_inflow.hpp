#pragma once
// Rotor inflow dynamics for the linearised (stability) analysis, seed Part II section 3.1
// ("Rotor model", inflow dynamics). Derivations: docs/theory/dynamic-inflow.md.
//
// Perturbation inflow over the disk: delta lambda = lambda_u + lambda_x r cos psi +
// lambda_y r sin psi (positive down; psi = 0 aft). Every model is written in one form
//
//     T z' + z = L c,   z = (lambda_u, lambda_x, lambda_y),   c = (C~_T, -C_My, C_Mx),
//
// ' = d/dpsi, with C_Mx, C_My the hub moments in shaft axes (x aft, y toward psi = 90, z up), so
// that -C_My and C_Mx are the cos psi and sin psi first moments of the lift and every diagonal
// gain is positive. C~_T is the thrust net of the hub-velocity change of the mass flow:
//     C~_T = C_T + ct_velocity . (dmu_x, dmu_y, dmu_z),
//     ct_velocity = -(C_T,trim / (mu^2 + lambda^2)) (mu_x, mu_y, lambda)   (kappa_f = kappa_h = 1)
// with mu_z positive down through the disk like lambda. The ground adds
// delta lambda_u = dl_dz delta z (z the hub height over R, up) on the right side, as a forcing
// of the uniform component: T z' + z = L c + (dl_dz delta z, 0, 0).
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string_view>

#include "core/stability/stability_options.hpp"

namespace rotorcraft::stability {

// The case-file names (key stability.inflow_dynamics), in enum order: the enum and its names are
// declared once in stability_options.hpp ("momentum" is the seed's model).
const std::array<std::string_view, 6>& inflow_dynamics_model_names();
std::string_view inflow_dynamics_model_name(InflowDynamicsModel model);
// Throws InputError naming stability.inflow_dynamics, the value and the allowed names.
InflowDynamicsModel parse_inflow_dynamics_model(std::string_view name);

// The trim state the inflow is linearised about (rotor coefficients, velocities over Omega R).
struct InflowDynamicsInput {
  double CT = 0;
  double mu_x = 0, mu_y = 0;    // in-plane hub velocity of the air, shaft axes
  double lambda = 0;            // total inflow mu_z + lambda_i, positive down
  double lambda_i = 0;          // mean induced inflow (in ground effect if height is finite)
  double kappa_x = 0, kappa_y = 0;  // trim linear-inflow gradients (core/inflow/momentum.hpp)
  double height = INFINITY;     // hub height over R above the ground; inf or NaN: no ground
};

struct InflowDynamics {
  InflowDynamicsModel model = InflowDynamicsModel::off;
  Eigen::Matrix3d T = Eigen::Matrix3d::Zero();  // time constants (per rad of psi)
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();  // gains
  Eigen::Vector3d ct_velocity = Eigen::Vector3d::Zero();  // dC~_T / d(mu_x, mu_y, mu_z)
  double dl_dz = 0;   // d lambda_u / d (height over R), > 0: the ground lowers the inflow
  // The seed's momentum-theory quantities (filled for every model but off):
  double dl_dT = 0;   // 1 / (2 V_m)
  double dl_dM = 0;   // 2 / V_T
  double tau_L = 0;   // (8 / (3 pi)) dl_dT
  double tau_M = 0;   // (16 / (45 pi)) dl_dM
  double V_T = 0;     // sqrt(mu^2 + lambda^2)
  double V_m = 0;     // (mu^2 + lambda (lambda + lambda_i)) / V_T, the mass-flow parameter
  double skew = 0;    // wake skew angle chi = atan(mu / |lambda|), rad
  // False for off and quasistatic: no inflow states (quasistatic is z = L c).
  bool has_states() const {
    return model != InflowDynamicsModel::off && model != InflowDynamicsModel::quasistatic;
  }
};

// T and L of `model` about the trim state `in`. off returns zeros without checking `in` (a
// zero-thrust hover is a valid trim when the inflow dynamics are off). Throws InputError for a
// non-finite input, V_T = 0 (hover at zero thrust), V_m <= 0 (vortex-ring state: momentum theory
// gives no gain) or a height <= 1/4 (the ground-effect factor would not be positive).
InflowDynamics inflow_dynamics(InflowDynamicsModel model, const InflowDynamicsInput& in);

// Lift-deficiency functions implied by the quasistatic momentum gains (seed section 3.1):
//   C_thrust = 1 / (1 + (sigma a / 4) dl_dT),   C_moment = 1 / (1 + (sigma a / 16) dl_dM).
// sigma_a = solidity times lift-curve slope. 1 when the model is off (no inflow perturbation).
double lift_deficiency_thrust(double sigma_a, const InflowDynamics& d);
double lift_deficiency_moment(double sigma_a, const InflowDynamics& d);

}  // namespace rotorcraft::stability
