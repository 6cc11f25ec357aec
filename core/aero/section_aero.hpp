#pragma once
// Blade section aerodynamics, seed Part I section 2.4: lifting line with quasi-steady table
// coefficients. Velocities of the air seen by the section (normalised by Omega R): u_T in the
// blade drag direction (positive when the air meets the leading edge), u_P normal to the hub
// plane (positive down through the blade), u_R radially outward.
//   U = sqrt(u_T^2 + u_P^2), phi = atan2(u_P, u_T), alpha = theta + theta_ZL - phi
//   (all quadrants: reverse flow gives |alpha| > 90 deg and the tables cover +-180 deg),
//   M = M_tip U f_M, L = 1/2 U^2 c c_l, D = 1/2 U^2 c c_d, F_r = (u_R / U) D,
//   M_a = -x_A L + 1/2 U^2 c^2 c_m, F_z = (L u_T - D u_P) / U, F_x = (L u_P + D u_T) / U.
// Yawed flow (swept-wing equivalence): c_l = c_l2D(alpha cos^2 L) / cos^2 L,
// c_d = c_d2D(alpha cos L) / cos L, c_m = c_m2D(alpha cos^2 L), with
// cos L = sqrt((u_T^2 + u_P^2) / (u_T^2 + u_P^2 + u_R^2)).
// No lift outboard of the tip-loss radius B (the point is then not `lifting`).
// Forces per unit span / (rho (Omega R)^2 R) (the density factor 1 is implicit), moment / R.
#include "core/aero/radial_point.hpp"

namespace rotorcraft::aero {

struct SectionLoads {
  double alpha = 0, mach = 0, cl = 0, cd = 0, cm = 0;
  double lift = 0, drag = 0, moment = 0;
  double fz = 0, fx = 0, fr = 0;
};

struct SectionOptions {
  double tip_mach = 0;
  bool yawed_flow = true;
  bool radial_drag = true;
  // Lower bound on cos^2(Lambda) in the yawed-flow correction: near the reverse-flow boundary
  // u_T, u_P -> 0 and the correction would divide by ~0 (our choice; documented in docs).
  double min_cos2_yaw = 0.25;
  // Classical linear small-angle model instead of the tables (io::SectionModel::linear).
  bool linear = false;
  double linear_lift_slope = 5.73;
  double linear_drag = 0.0;
};

// Linear model: alpha = theta + theta_ZL - u_P / u_T, L = 1/2 a c (u_T^2 (theta + theta_ZL) -
// u_P u_T), D = 1/2 c c_d0 u_T^2, F_z = L, F_x = L u_P / u_T + D (small inflow angle).
// theta: pitch of the section (collective + twist + cyclic + couplings), rad, without theta_ZL.
SectionLoads section_loads(const RadialPoint& p, const SectionOptions& options,
                           double theta, double u_T, double u_P, double u_R);

}  // namespace rotorcraft::aero
