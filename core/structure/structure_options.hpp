#pragma once
// Options of the elastic blade's structure (case keys rotor.blade.structure and
// rotor.blade.modes; seed Part I section 2.1). Declared once in visit_fields
// (core/common/options.hpp); the column table is checked as a whole in core/io/case_validate.cpp.
#include <vector>

#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"

namespace rotorcraft::structure {

// Structural section table of an elastic blade: columns at the stations r_over_R (a repeated
// station is a step change). Empty r_over_R: not given (rigid blade). SI units: kg/m, N m^2,
// kg m (polar mass inertia per length), m (offsets aft of the elastic axis).
struct BladeStructureOptions {
  std::vector<double> r_over_R, mass_per_length, EI_flap, EI_lag, GJ;
  std::vector<double> polar_inertia, cg_offset, tension_offset;  // optional columns
  double structural_damping = 0.0;  // loss factor g
  bool given() const { return !r_over_R.empty(); }
};

// Modes of the elastic blade: how many bending and torsion modes the analysis keeps, and the
// modified-Galerkin basis size per direction.
struct ModesOptions {
  int bending = 3;
  int torsion = 1;
  int basis_functions = 16;
  // Collective pitch (deg) at which the modes are computed (the stiffness dyadic turns with the
  // pitch); not given: controls.collective_deg. The modes are not recomputed during the trim.
  double collective_deg = unset;
  // Kinematic pitch-bending couplings K_Pi, one per bending mode kept (added to tan(delta3)
  // times each mode's flap root slope); empty: delta3 only.
  std::vector<double> pitch_coupling;
  bool gravity = true;              // the blades' weight in the equations and loads
  // Recompute the modes at the trimmed collective and trim again (until it moves by less than
  // follow_trim_tolerance_deg, at most 3 times): the stiffness dyadic turns with the pitch.
  bool follow_trim = false;
  double follow_trim_tolerance_deg = 0.1;
};

template <class V>
void visit_fields(BladeStructureOptions& o, V& v) {
  constexpr const char* column = "one value per station";
  v.number_list("r_over_R", o.r_over_R,
                {.required = true, .doc = "stations r/R (repeat one for a step)",
                 .cross = "0 to 1, non-decreasing, ending at 1; a station at most twice"});
  v.number_list("mass_per_length", o.mass_per_length,
                {.unit = "kg/m", .required = true, .doc = "mass per length",
                 .cross = "> 0, one value per station"});
  v.number_list("EI_flap", o.EI_flap,
                {.unit = "N m^2", .required = true, .doc = "flapwise bending stiffness",
                 .cross = "> 0, one value per station", .note = "about the chord line"});
  v.number_list("EI_lag", o.EI_lag,
                {.unit = "N m^2", .required = true, .doc = "chordwise bending stiffness",
                 .cross = "> 0, one value per station"});
  v.number_list("GJ", o.GJ,
                {.unit = "N m^2", .required = true, .doc = "torsion stiffness",
                 .cross = "> 0, one value per station"});
  v.number_list("polar_inertia", o.polar_inertia,
                {.unit = "kg m", .doc = "polar mass moment of inertia per length",
                 .cross = "> 0, one value per station; required for torsion modes",
                 .note = "about the elastic axis: must be >= mass_per_length x cg_offset^2"});
  v.number_list("cg_offset", o.cg_offset,
                {.unit = "m", .doc = "centre of gravity aft of the elastic axis", .cross = column,
                 .note = "inertial and centrifugal pitch-bending coupling "
                         "(`docs/theory/elastic-blade-pitch.md`)"});
  v.number_list("tension_offset", o.tension_offset,
                {.unit = "m", .doc = "tension centre aft of the elastic axis", .cross = column,
                 .note = "read, not used yet"});
  v.number("structural_damping", o.structural_damping,
           {.doc = "structural loss factor g", .cross = ">= 0 (checked with the table)",
            .note = "of the elastic modes, as equivalent viscous damping g nu_k M_k at each "
                    "mode's frequency"});
}

template <class V>
void visit_fields(ModesOptions& o, V& v) {
  v.integer("bending", o.bending,
            {.min = 1, .max = 30, .contract = true, .doc = "coupled flap-lag bending modes"});
  v.integer("torsion", o.torsion, {.min = 0, .max = 20, .contract = true, .doc = "torsion modes"});
  v.integer("basis_functions", o.basis_functions,
            {.min = 1, .max = 30, .doc = "modified-Galerkin functions per direction"});
  v.number("collective_deg", o.collective_deg,
           {.unit = "deg", .min = -90, .max = 90, .nullable = true,
            .doc = "collective pitch of the modes in degrees",
            .note = "not given: `controls.collective_deg`; the modes are not recomputed during "
                    "the trim (`docs/theory/blade-modes.md`)"});
  v.number_list("pitch_coupling", o.pitch_coupling,
                {.doc = "kinematic pitch-bending couplings K_Pi, one per bending mode",
                 .cross = "finite, one per bending mode kept",
                 .note = "added to tan(`delta3_deg`) times each mode's flap root slope (theta = "
                         "theta_con - sum K_Pi q_i); not given: delta3 only"});
  v.boolean("gravity", o.gravity,
            {.doc = "the blades' weight in the elastic blade's equations and loads",
             .note = "`environment.gravity`, shaft tilted by `shaft_angle_deg`; the hub loads "
                     "never include it"});
  v.boolean("follow_trim", o.follow_trim,
            {.doc = "recompute the modes at the trimmed collective and trim again",
             .note = "until the collective moves by less than `follow_trim_tolerance_deg`, at "
                     "most 3 times (`trim_info.stages` lists the passes): the modes turn with the "
                     "pitch"});
  v.number("follow_trim_tolerance_deg", o.follow_trim_tolerance_deg,
           {.unit = "deg", .min = 0, .max = 10, .min_open = true,
            .doc = "follow_trim: collective change below which the modes are not recomputed",
            .note = "a looser tolerance saves mode computations and trims when the loads are "
                    "not sensitive to the pitch of the modes"});
}

}  // namespace rotorcraft::structure
