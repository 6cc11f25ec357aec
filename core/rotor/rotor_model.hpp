#pragma once
// The nondimensional rotor model (seed normalisation: density rho, rotor radius R, rotor speed
// Omega), built once from the SI case at one boundary (io::rotor_model, core/io/case_rotor_model.cpp). Immutable after
// construction; solvers keep their buffers elsewhere.
//
// Units inside: lengths / R, velocities / (Omega R), time * Omega (so d/dt -> d/dpsi), section
// forces per unit span / (rho (Omega R)^2 R), masses per unit span / (rho R^2), inertias about a
// hinge / (rho R^5). Then the flap equation reads I* (beta'' + nu^2 beta) = int (r - e) f_z dr
// and I* = a c_mean / gamma (Lock number gamma = rho a c R^4 / I_b).
#include <memory>
#include <string>
#include <vector>

#include "core/aero/radial_point.hpp"
#include "core/airfoil/airfoil_table.hpp"
#include "core/rotor/rotor_options.hpp"

namespace rotorcraft::rotor {

// The blade section types live in core/aero (below rotor); the rotor names stay.
using RadialAirfoil = aero::RadialAirfoil;
using RadialPoint = aero::RadialPoint;

// One rigid hinged degree of freedom (flap or lag) about a hinge at offset e.
struct HingeDof {
  double e = 0;            // hinge offset / R
  double inertia = 0;      // I* = int m* (r - e)^2 dr over the blade outboard of the hinge
  double first_moment = 0; // S* = int m* (r - e) dr
  double mass = 0;         // M* = int m* dr
  double spring = 0;       // K / (I Omega^2): hinge spring per unit inertia
  double damper = 0;       // C / (I Omega): viscous damper per unit inertia
  double nu2 = 0;          // rotating natural frequency squared, per rev^2
};

struct RotorModel {
  std::string name;
  int blades = 0;
  rotor::Rotation rotation = rotor::Rotation::counterclockwise;
  rotor::HubType hub_type = rotor::HubType::articulated;
  // Dimensional reference values (kept for output only)
  double radius = 0, omega = 0, density = 0, speed_of_sound = 0, gravity = 0;
  double tip_speed = 0;
  // Nondimensional parameters
  double tip_mach = 0;
  double sigma = 0;         // solidity N c_mean / (pi R)
  double c_mean = 0;        // mean chord / R (average over 0..1)
  double lock_number = 0;
  double lock_lift_slope = 5.73;
  double root_cutout = 0;
  double tip_loss = 1;
  double precone = 0;       // rad
  double pitch_flap = 0;    // K_P = tan(delta3)
  bool yawed_flow = true;
  bool radial_drag = true;
  rotor::SectionModel section_model = rotor::SectionModel::table;
  double linear_lift_slope = 5.73, linear_drag = 0.0;
  bool has_lag = false;
  HingeDof flap;
  HingeDof lag;
  std::vector<RadialPoint> points;       // lifting points then tip (drag-only) points
  // Tables referenced by the points; shared so that copies of the model stay valid.
  std::vector<std::shared_ptr<const airfoil::AirfoilTable>> airfoils;
  std::vector<double> airfoil_r;
  // Harmonics a flap degree of freedom may carry: all (articulated, hingeless), n = pN +- 1
  // plus the fixed coning (gimballed), odd (teetering). See flap_harmonic_allowed.
  bool flap_harmonic_allowed(int n) const;
};

}  // namespace rotorcraft::rotor
