#pragma once
// The rotor's flexible support (seed Part II section 1.2 and section 4): a wind-tunnel stand, a
// body on its landing gear, or the seed's gimballed body pitching and rolling about a pivot below
// the hub. Its degrees of freedom x_S with mass, damping and stiffness, and the matrix c that
// gives the hub motion alpha = c x_S (shaft axes: x aft, y toward psi = 90 deg, z up; the
// rotations about x, y, z). Roll and pitch turn about the pivot a distance h below the hub, so
// they move the hub by phi e_x x (h e_z) = -h phi e_y and theta e_y x (h e_z) = h theta e_x.
// Nondimensional in the rotor's units: masses / (rho R^3), inertias / (rho R^5), springs /
// (rho Omega^2 R^3) or / (rho Omega^2 R^5), dampers / (rho Omega R^3) or / (rho Omega R^5),
// translations / R.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/aircraft/drive_train.hpp"
#include "core/stability/stability_options.hpp"

namespace rotorcraft::stability {

// First-order states of the fixed system beside the inflow's: the drive train's governor
// (drive_system.hpp), nondimensional like the support,
//     T z_g' = Zx x_S + Zv x_S' + Zz z_g,
// and its output, a throttle or collective change dtheta = out_z z_g + out_x x_S + out_v x_S'
// (an algebraic governor has no states, only out_x and out_v). A throttle drives the support's
// degrees of freedom with the generalised force `throttle` dtheta; a collective the blades.
struct GovernorModel {
  aircraft::GovernorInput input = aircraft::GovernorInput::none;
  Eigen::MatrixXd T, Zx, Zv, Zz;         // ng x ng, ng x n_S, ng x n_S, ng x ng
  Eigen::RowVectorXd out_z, out_x, out_v;  // 1 x ng, 1 x n_S, 1 x n_S
  Eigen::VectorXd throttle;              // n_S
  std::vector<std::string> names;        // "governor", "governor rate"
  int states() const { return static_cast<int>(T.rows()); }
};

// Degrees of freedom x_S of the fixed system: the support's (`dofs`), then any the drive train
// adds (drive_system.hpp: the rotor azimuth, the engine shaft's twist), with their state names
// ("body x", ..., "rotor azimuth").
struct SupportModel {
  std::vector<SupportDof> dofs;
  std::vector<std::string> names;  // "x", ..., "yaw" (the support's own)
  std::vector<std::string> labels;  // every degree of freedom's state name
  Eigen::MatrixXd M, C, K;         // n_S x n_S
  Eigen::MatrixXd c;               // 6 x n_S
  GovernorModel governor;
  // Free flight: the rotor's steady hub force (shaft axes, the blades' sum in the blade
  // linearisation's units, pi (C_H, C_Y, C_T)), which turns with the body: a rotation alpha of
  // the body adds alpha x F0 to the force on its translations.
  bool free_flight = false;
  Eigen::Vector3d steady_force = Eigen::Vector3d::Zero();
  int size() const { return static_cast<int>(M.rows()); }
};

// The support of `options` for a rotor of radius R (m) and speed Omega (rad/s) in air of
// density rho (kg/m^3). Throws InputError naming the key (support.mass.roll, ...) for a listed
// degree of freedom without a positive mass, or a value given for an unlisted one.
SupportModel support_model(const SupportOptions& options, double density, double radius,
                           double omega);

}  // namespace rotorcraft::stability
