#pragma once
// The perturbation equations of one blade about its periodic trim motion at one azimuth (seed
// Part II section 3.1): the blade equations E = M q'' + K q - g and the loads the blade exerts on
// the hub, linear in the blade motion (q, q', q''), the hub motion (a, a', a'': the six
// components of the shaft's translation and rotation, seed section 3.3 alpha) and the
// perturbation inflow z = (lambda_u, lambda_x, lambda_y).
//
// How each term is obtained:
// - d E / d q'' = M: the model's mass matrix, exactly.
// - everything else by differences of the nonlinear model itself (forcing, sections and root
//   loads, rotor/blade_component.hpp): central differences, and one-sided ones for the inputs
//   that enter exactly linearly and not through the air (q'' in the loads, the hub
//   accelerations); the hub's translation and yaw rate have no effect. The trim condition is
//   perturbed by the hub motion and inflow: the air's velocity relative to the hub turned by the
//   shaft rotation and less the hub velocity, the shaft rates, the hub accelerations (body
//   forces in the blade model) and the inflow perturbation. The inertial terms are at most quadratic in the motion
//   and linear in the hub inputs, so central differences give them exactly (to round-off); the
//   aerodynamic terms are the seed's finite increments of angle of attack and Mach number
//   carried through the section velocities. The increment is an option; the tests show the
//   result converged in it.
// Units are the rotor model's (rho, Omega, R): hub translations / R, rotations in rad, loads as
// RootLoads (force / (rho (Omega R)^2 R^2), moment / (rho (Omega R)^2 R^3)).
#include <vector>

#include <Eigen/Core>

#include "core/aero/section_aero.hpp"
#include "core/rotor/blade_component.hpp"

namespace rotorcraft::stability {

constexpr int hub_components = 6;   // x, y, z (/ R), rotation about x, y, z (rad): shaft axes
constexpr int inflow_components = 3;  // lambda_u, lambda_x (r cos psi), lambda_y (r sin psi)

// The inputs in the order of the Jacobian's columns; `collective` is a change of the blade's
// collective pitch (rad), the input of a governor acting on the collective (drive_system.hpp).
enum class Input { q, q_dot, q_ddot, hub, hub_dot, hub_ddot, inflow, collective };

struct BladeLinearisation {
  int dofs = 0;
  // Jacobians, columns (q, q', q'', a, a', a'', z, theta_0):
  Eigen::MatrixXd E;  // dofs x inputs: the blade equations M q'' + K q - g
  Eigen::MatrixXd R;  // 6 x inputs: hub force (x, y, z) and moment (x, y, z), shaft axes
  Eigen::MatrixXd A;  // 3 x inputs: aerodynamic thrust (force z) and moments x, y
  static int input_count(int dofs) {
    return 3 * dofs + 3 * hub_components + inflow_components + 1;
  }
  static int offset(Input in, int dofs);
  static int width(Input in, int dofs);
  // The columns of one input block.
  Eigen::MatrixXd block(const Eigen::MatrixXd& J, Input in) const {
    return J.middleCols(offset(in, dofs), width(in, dofs));
  }
};

// The trim a blade is linearised about: its condition (flight, controls, inflow field) and the
// harmonics of its periodic motion (solvers::HarmonicBalance layout, dofs x (L + 1)).
struct BladeTrim {
  rotor::BladeCondition condition;
  Eigen::MatrixXcd harmonics;
};

// The condition with the hub motion a, a', a'' (6 each) and the inflow perturbation z (3)
// applied (see the header comment).
rotor::BladeCondition perturbed_condition(const rotor::BladeCondition& trim,
                                          const Eigen::Ref<const Eigen::VectorXd>& a,
                                          const Eigen::Ref<const Eigen::VectorXd>& a_dot,
                                          const Eigen::Ref<const Eigen::VectorXd>& a_ddot,
                                          const Eigen::Ref<const Eigen::VectorXd>& z);

// Buffers of one linearisation (one per thread).
// (section_points: the rotor model's radial points.)
struct LinearisationWorkspace {
  LinearisationWorkspace(const rotor::BladeComponent& blade, std::size_t section_points);
  std::unique_ptr<dynamics::Workspace> component;
  std::vector<aero::SectionLoads> sections, base_sections;
  Eigen::VectorXd g, q, q_dot, q_ddot, u, out_base, out_plus, out_minus;
};

// The blade's perturbation equations at azimuth psi about `trim`, central differences of size
// `increment` (analysis units). The collective column only `with_collective` (zero otherwise:
// only a collective governor uses it, and it costs two blade evaluations).
BladeLinearisation linearise_blade(const rotor::BladeComponent& blade, const BladeTrim& trim,
                                   double psi, double increment, LinearisationWorkspace& w,
                                   bool with_collective = false);

}  // namespace rotorcraft::stability
