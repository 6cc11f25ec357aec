#pragma once
// Blade section properties vs radius (seed Part I section 2.1) and the root geometry the
// structural model needs. SI units: radius in m from the rotation axis, mass per length kg/m,
// stiffnesses N m^2, inertias kg m (per length), offsets m. Tabulated at stations; properties
// vary linearly between stations, and a station given twice (the same r) is a step change
// (the first value applies inboard of it, the second outboard).
#include <string>
#include <vector>

namespace rotorcraft::structure {

struct SectionTable {
  std::vector<double> r;             // m, non-decreasing; repeated r = step
  std::vector<double> mass;          // kg/m
  std::vector<double> EI_flap;       // N m^2, about the section's chordwise principal axis
  std::vector<double> EI_lag;        // N m^2, about the normal principal axis
  std::vector<double> GJ;            // N m^2
  std::vector<double> I_theta;       // kg m, polar mass moment of inertia per length
  std::vector<double> twist;         // rad, elastic-axis twist (pitch = collective + twist)
  std::vector<double> cg;            // m, centre of gravity aft of the elastic axis (optional:
                                     // empty = on the axis)
};

// The blade: section table, rotor radius R (m; the table must reach it) and structural damping.
struct BladeStructure {
  double radius = 1.0;
  SectionTable sections;
  double structural_damping = 0.0;  // g, fraction of the stiffness (loss factor)
};

// Interpolated properties at radius r (m): linear between stations; at a repeated station the
// outboard value when `outboard` (the default for a query exactly at a step), else inboard.
struct SectionAt {
  double mass, EI_flap, EI_lag, GJ, I_theta, twist;
  double cg = 0;
};
SectionAt section_at(const SectionTable& t, double r, bool outboard = true);

// Checks the table (sizes, ordering, positive mass and stiffnesses, finite values, reaching R)
// and throws InputError naming `key` + the field, the value and what is allowed.
void validate(const BladeStructure& b, const std::string& key = "rotor.blade.structure");

// Radii inside (lo, hi) where the table has a station (step changes and kinks): the
// quadrature splits its panels there.
std::vector<double> breakpoints(const SectionTable& t, double lo, double hi);

// A uniform blade (every property constant from 0 to R), for tests and simple cases.
BladeStructure uniform_blade(double radius, double mass, double EI_flap, double EI_lag,
                             double GJ, double I_theta, double twist = 0.0);

}  // namespace rotorcraft::structure
