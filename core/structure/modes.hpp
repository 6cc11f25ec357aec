#pragma once
// Blade bending and torsion modes (seed Part I section 2.3) by the modified Galerkin method.
//
// Coupled flap-lag bending of the rotating blade, deflection eta = (w, v) (w out of plane, up;
// v in plane, lead positive), bending moment M = EI eta'' with the stiffness dyadic EI rotated
// by the pitch theta(r) = collective + twist(r):
//     M'' - Omega^2 (T eta')' - Omega^2 m P eta - m omega^2 eta = 0,   T(r) = int_r^R m rho drho,
// P = diag(0, 1) (the in-plane centrifugal term), with the tip free (M = M' = 0) and the root
// at r = e (separately for flap and lag) clamped (eta = eta' = 0) or hinged (eta = 0, M = K_s
// eta'). eta = sum c_i f_i, M = sum d_i f_i'' with f_i the modes of a nonrotating uniform beam
// on [e, R] (clamped-free, or pinned-free plus the rigid rotation about the hinge);
// int f_k (...) and int f_k'' . (...) give C d + D c - omega^2 B c = 0, C^T c - A d = 0, so
// omega^2 are the eigenvalues of B^-1 (C A^-1 C^T + D) (derivation: docs/theory/blade-modes.md).
//
// Torsion (nonrotating): (GJ theta')' - I_theta omega^2 theta = 0... written as Q' + I omega^2
// theta = 0, theta' - Q / GJ = 0 (Q the torque), root theta = 0 or GJ theta' = K_theta theta
// (control-system stiffness), tip Q = 0; the same modified Galerkin with the fixed-free
// functions sin((2n - 1) pi x / 2) (plus the rigid pitch mode with a control spring).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/structure/blade_properties.hpp"

namespace rotorcraft::structure {

enum class RootRestraint { cantilever, hinged };

struct BendingModeOptions {
  RootRestraint root = RootRestraint::cantilever;  // flap (and lag, unless lag_root is given)
  std::optional<RootRestraint> lag_root;           // a different lag root, e.g. a flap hinge
                                                   // with a stiff lag root
  double flap_offset = 0.0;   // m from the rotation axis: where the flap root condition applies
  double lag_offset = 0.0;    // m: the same for lag
  double flap_spring = 0.0;   // N m / rad, hinge spring (hinged root)
  double lag_spring = 0.0;    // N m / rad
  double collective = 0.0;    // rad, root pitch (added to the twist)
  int basis_functions = 16;   // nonrotating uniform-beam functions per direction (elastic);
                              // 16 resolve the root boundary layer of a soft rotating blade
                              // (lambda = 50: modes 1-3 within 0.03 %; 8 give 0.25 %)
  int panels = 64;            // quadrature panels over the span (6 Gauss points each), besides
                              // the splits at every station of the table
  int shape_points = 51;      // radial points of the returned mode shapes
  std::vector<double> shape_radii;  // m; when given, the shapes at these radii instead
};

struct BendingModes {
  Eigen::VectorXd omega;            // natural frequencies, rad/s, ascending
  Eigen::VectorXd per_rev;          // omega / Omega (NaN when Omega = 0)
  Eigen::VectorXd r;                // m, radial points of the shapes
  Eigen::MatrixXd flap, lag;        // (points, modes): w and v, unit deflection at the tip (the
                                    // larger tip component is +1)
  Eigen::MatrixXd flap_slope, lag_slope, flap_curvature, lag_curvature;  // d/dr, d2/dr2
  Eigen::MatrixXd coefficients;     // (basis, modes): c of each mode (flap functions first)
  Eigen::VectorXd generalized_mass; // kg: int m (w^2 + v^2) dr of each normalised mode
  Eigen::VectorXd flap_root_slope;  // dw/dr (1/m) just outboard of the flap root
  Eigen::VectorXd lag_root_slope;   // dv/dr (1/m) just outboard of the lag root
};

// Coupled flap-lag modes at rotor speed Omega (rad/s). Throws InputError for bad options.
BendingModes bending_modes(const BladeStructure& blade, double rotor_speed,
                           const BendingModeOptions& options = {});

struct TorsionModeOptions {
  double offset = 0.0;            // m: the root of the torsion (pitch bearing)
  double control_stiffness = -1;  // N m / rad; < 0: rigid control system (theta(e) = 0)
  int basis_functions = 8;
  int panels = 64;
  int shape_points = 51;
  std::vector<double> shape_radii;  // m; when given, the shapes at these radii (0 inboard of
                                    // the offset)
};

struct TorsionModes {
  Eigen::VectorXd omega;       // rad/s
  Eigen::VectorXd r;           // m
  Eigen::MatrixXd theta;       // (points, modes), unit tip rotation
  Eigen::MatrixXd coefficients;
  Eigen::VectorXd generalized_inertia;  // kg m^2: int I_theta theta^2 dr of each mode
};

TorsionModes torsion_modes(const BladeStructure& blade, const TorsionModeOptions& options = {});

}  // namespace rotorcraft::structure
