#pragma once
// A blade section as the section aerodynamics sees it: its radius, quadrature weight, chord,
// twist and airfoil. Defined here, below the rotor model that builds them (core/rotor keeps
// the names rotor::RadialPoint and rotor::RadialAirfoil as aliases), so that aero does not
// include rotor (scripts/check_layers.py). Nondimensional as the rotor model: lengths / R.
#include "core/airfoil/airfoil_table.hpp"

namespace rotorcraft::aero {

// Airfoil at a radial point: linear interpolation of the coefficients of the two neighbouring
// stations (weight w on `outer`).
struct RadialAirfoil {
  const airfoil::AirfoilTable* inner = nullptr;
  const airfoil::AirfoilTable* outer = nullptr;
  double w = 0.0;
  airfoil::Coefficients evaluate(double alpha, double mach) const;
};

struct RadialPoint {
  double r = 0;            // r / R
  double weight = 0;       // quadrature weight (dr)
  double chord = 0;        // c / R
  double twist = 0;        // rad, added to the collective
  double zero_lift = 0;    // theta_ZL, rad
  double x_A = 0;          // aerodynamic centre aft of the elastic axis, / R
  double tip_relief = 1;   // f_M
  bool lifting = true;     // false outboard of r = B (drag only)
  RadialAirfoil airfoil;
};

}  // namespace rotorcraft::aero
