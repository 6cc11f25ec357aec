#pragma once
// Options of the rotor (case key rotor): its hub and blade, with the blade's structure and modes
// (the structure module's options). Declared once in visit_fields (core/common/options.hpp);
// checks that involve several keys are in core/io/case_validate.cpp.
#include <string>
#include <vector>

#include "core/airfoil/airfoil_table.hpp"
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"
#include "core/structure/structure_options.hpp"

namespace rotorcraft::rotor {

enum class HubType { articulated, hingeless, gimballed, teetering };
enum class Rotation { counterclockwise, clockwise };
// Section aerodynamics: airfoil tables (section 2.4), or the classical linear small-angle model
// (L = 1/2 a c (u_T^2 theta - u_P u_T), D = 1/2 c c_d0 u_T^2, no stall, compressibility or
// reverse-flow treatment) used for closed-form checks and teaching.
enum class SectionModel { table, linear };

constexpr auto enum_names(HubType) {
  using enum HubType;
  return options::EnumNames<HubType, 4>{"HubType",
                                        {{{"articulated", articulated},
                                          {"hingeless", hingeless},
                                          {"gimballed", gimballed},
                                          {"teetering", teetering}}}};
}
constexpr auto enum_names(Rotation) {
  using enum Rotation;
  return options::EnumNames<Rotation, 2>{
      "Rotation", {{{"counterclockwise", counterclockwise}, {"clockwise", clockwise}}}};
}
constexpr auto enum_names(SectionModel) {
  using enum SectionModel;
  return options::EnumNames<SectionModel, 2>{"SectionModel",
                                             {{{"table", table}, {"linear", linear}}}};
}
inline const char* to_string(HubType t) { return options::name_of(t); }
inline const char* to_string(Rotation r) { return options::name_of(r); }
inline const char* to_string(SectionModel m) { return options::name_of(m); }

struct HubOptions {
  HubType type = HubType::articulated;
  double flap_hinge_over_R = 0.0;
  double lag_hinge_over_R = 0.0;
  double flap_spring = 0.0;         // N m/rad
  double lag_spring = 0.0;          // N m/rad
  double lag_damper = 0.0;          // N m s/rad (linear)
  double precone_deg = 0.0;
  double delta3_deg = 0.0;          // pitch-flap coupling, theta = theta_con - tan(delta3) beta
  bool lag = false;                 // include the rigid lag degree of freedom
  // Hingeless rotors: the equivalent hinge spring may instead be given as a rotating flap/lag
  // frequency (per rev) at the nominal rotor speed; exactly one of spring or frequency.
  double flap_frequency_per_rev = unset;
  double lag_frequency_per_rev = unset;
  // Pitch bearing (the root of the torsion modes) and the control-system stiffness (N m/rad;
  // not given: rigid control system).
  double pitch_bearing_over_R = unset;  // not given: the flap hinge offset
  double control_stiffness = unset;
  double control_damping = 0.0;     // N m s/rad, with control_stiffness (elastic blade)
  // Root geometry of the elastic blade (seed Part I section 2.2): torque offset (elastic axis
  // ahead of the radial line, toward the rotation), gimbal / teeter undersling (blades below the
  // pivot), droop and sweep outboard of the pitch bearing (down, aft).
  double torque_offset_over_R = 0.0;
  double undersling_over_R = 0.0;
  double droop_deg = 0.0;
  double sweep_deg = 0.0;
  // Lag damper relief: the damper moment is lag_damper * zeta' up to this moment (N m), then
  // constant (elastic blade; not given: linear).
  double lag_damper_limit = unset;
};

struct AirfoilStation {
  double r_over_R = 0.0;
  std::string table_name;           // built-in name or path, as given (for messages and output)
  airfoil::AirfoilTable table;      // resolved by the loader
};

struct BladeOptions {
  double root_cutout_over_R = 0.2;
  SectionModel section_model = SectionModel::table;
  double linear_lift_slope = 5.73;  // a (1/rad) of the linear model
  double linear_drag = 0.0;         // c_d0 of the linear model
  RadialTable chord = RadialTable::constant(unset);   // m
  RadialTable twist_deg = RadialTable::constant(0.0); // a constant = linear twist root to tip
  bool twist_is_linear = true;      // true when twist_deg was given as a number
  std::vector<AirfoilStation> airfoils;
  double tip_loss = 0.97;           // B: drag but no lift outboard of r = B R
  double lock_number = unset;       // rigid-blade inertia from the Lock number ...
  RadialTable mass_per_length = RadialTable::constant(unset);  // ... or from kg/m
  double lock_lift_slope = 5.73;    // the lift slope a (1/rad) in the Lock number definition
  RadialTable zero_lift_pitch_deg = RadialTable::constant(0.0); // theta_ZL (section 2.4)
  RadialTable x_A_over_chord = RadialTable::constant(0.0);      // aerodynamic centre aft of EA
  RadialTable tip_relief = RadialTable::constant(1.0);          // f_M = M_eff / M
  bool yawed_flow = true;           // swept-wing equivalence correction (section 2.4)
  bool radial_drag = true;          // F_r = (u_R / U) D
  structure::BladeStructureOptions structure;
  structure::ModesOptions modes;
};

// Where a rotor sits on the aircraft (case key rotor.installation; every rotor of `rotors` has
// one). Body axes: x forward, y right, z down, origin at the aircraft's reference point.
// Which vibratory hub motion a rotor's periodic solution sees (seed Part II section 2.1 and
// Fig. 1; the airframe's modes are airframe.modes): none (the hub held: the airframe still
// responds to the rotor's loads), the motion from its own loads only (the cross-coupling
// suppressed), or the sum over the rotors that turn at its speed.
enum class VibrationFeedback { none, own, all };

constexpr auto enum_names(VibrationFeedback) {
  using enum VibrationFeedback;
  return options::EnumNames<VibrationFeedback, 3>{
      "VibrationFeedback", {{{"none", none}, {"own", own}, {"all", all}}}};
}
inline const char* to_string(VibrationFeedback f) { return options::name_of(f); }

struct InstallationOptions {
  std::vector<double> position = {0.0, 0.0, 0.0};  // m: hub x, y, z
  double shaft_tilt_deg = 0.0;   // aft tilt of the shaft from the body -z axis
  double shaft_cant_deg = 0.0;   // lateral tilt of the shaft, to the right
  double speed_ratio = 1.0;      // rotor speed / the aircraft's reference rotor speed
  // Rotor-rotor interference (seed Part II section 1.2): K_ij of each rotor j's mean induced
  // velocity at this hub, one per rotor of `rotors` (this rotor's own 0); empty: none.
  std::vector<double> interference;
  // Tiltrotor: the nacelle's pivot (m, body axes); given, the rotor tilts with
  // aircraft.nacelle_angle_deg about it (position and shaft_tilt_deg are helicopter mode's).
  std::vector<double> nacelle_pivot;
  VibrationFeedback vibration_feedback = VibrationFeedback::none;
  double azimuth_offset_deg = 0.0;  // the reference blade's azimuth when the first rotor's is 0
};

// One blade that differs from the others (case key rotor.blade_variations): its number 1..N and
// the hub properties that differ; not given: the rotor's. The periodic analyses use the nominal
// blade; the stability analysis solves each dissimilar blade's motion at the trim and analyses
// the rotor in individual-blade coordinates (core/stability).
struct BladeVariationOptions {
  int blade = 0;
  double flap_spring = unset, lag_spring = unset, lag_damper = unset;
  double flap_frequency_per_rev = unset, lag_frequency_per_rev = unset;
  double delta3_deg = unset, control_stiffness = unset, control_damping = unset;
  double lock_number = unset;      // the blade's inertia (rigid blade with a Lock number)
  double pitch_offset_deg = 0.0;   // a mistracked blade: its pitch above the others'
};

template <class V>
void visit_fields(BladeVariationOptions& o, V& v) {
  v.integer("blade", o.blade,
            {.min = 1, .required = true, .doc = "the blade's number, 1 to N",
             .cross = "at most `rotor.blades`; each blade once"});
  v.number("flap_spring", o.flap_spring,
           {.unit = "N m/rad", .min = 0, .nullable = true, .doc = "this blade's flap spring"});
  v.number("lag_spring", o.lag_spring,
           {.unit = "N m/rad", .min = 0, .nullable = true, .doc = "this blade's lag spring"});
  v.number("lag_damper", o.lag_damper,
           {.unit = "N m s/rad", .min = 0, .nullable = true,
            .doc = "this blade's lag damper (0: inoperative)"});
  v.number("flap_frequency_per_rev", o.flap_frequency_per_rev,
           {.unit = "per rev", .min = 0, .min_open = true, .nullable = true,
            .doc = "this blade's rotating flap frequency"});
  v.number("lag_frequency_per_rev", o.lag_frequency_per_rev,
           {.unit = "per rev", .min = 0, .min_open = true, .nullable = true,
            .doc = "this blade's rotating lag frequency"});
  v.number("delta3_deg", o.delta3_deg,
           {.unit = "deg", .min = -90, .max = 90, .min_open = true, .max_open = true,
            .nullable = true, .doc = "this blade's pitch-flap coupling angle"});
  v.number("control_stiffness", o.control_stiffness,
           {.unit = "N m/rad", .min = 0, .nullable = true,
            .doc = "this blade's control-system stiffness"});
  v.number("control_damping", o.control_damping,
           {.unit = "N m s/rad", .min = 0, .nullable = true,
            .doc = "this blade's control-system damping"});
  v.number("lock_number", o.lock_number,
           {.min = 0, .min_open = true, .nullable = true,
            .doc = "this blade's Lock number (its inertia)",
            .note = "rigid blades whose inertia is given by `rotor.blade.lock_number`"});
  v.number("pitch_offset_deg", o.pitch_offset_deg,
           {.unit = "deg", .min = -10, .max = 10,
            .doc = "this blade's pitch above the commanded pitch in degrees (mistracking)"});
}

struct RotorOptions {
  std::string name = "rotor";
  int blades = 4;
  double radius = unset;            // m
  Rotation rotation = Rotation::counterclockwise;
  double tip_speed = unset;         // m/s; exactly one of tip_speed, rpm, omega
  double rpm = unset;
  double omega = unset;             // rad/s
  HubOptions hub;
  BladeOptions blade;
  InstallationOptions installation;
  std::vector<BladeVariationOptions> blade_variations;
};

template <class V>
void visit_fields(HubOptions& o, V& v) {
  v.choice("type", o.type, {.contract = true, .doc = "hub type"});
  v.number("flap_hinge_over_R", o.flap_hinge_over_R,
           {.min = 0, .max = 0.5, .max_open = true, .contract = true,
            .doc = "flap hinge offset as a fraction of the radius"});
  v.number("lag_hinge_over_R", o.lag_hinge_over_R,
           {.min = 0, .max = 0.5, .max_open = true, .contract = true,
            .doc = "lag hinge offset as a fraction of the radius"});
  v.number("flap_spring", o.flap_spring,
           {.unit = "N m/rad", .min = 0, .contract = true, .doc = "flap hinge spring in N m/rad",
            .note = "not with `flap_frequency_per_rev`"});
  v.number("lag_spring", o.lag_spring,
           {.unit = "N m/rad", .min = 0, .contract = true, .doc = "lag hinge spring in N m/rad",
            .note = "not with `lag_frequency_per_rev`"});
  v.number("lag_damper", o.lag_damper,
           {.unit = "N m s/rad", .min = 0, .contract = true,
            .doc = "linear lag damper in N m s/rad"});
  v.number("precone_deg", o.precone_deg,
           {.unit = "deg", .min = -90, .max = 90, .min_open = true, .max_open = true,
            .contract = true, .doc = "precone angle in degrees"});
  v.number("delta3_deg", o.delta3_deg,
           {.unit = "deg", .min = -90, .max = 90, .min_open = true, .max_open = true,
            .contract = true,
            .doc = "pitch-flap coupling angle in degrees (tan(delta3) must exist)",
            .note = "theta = theta_con - tan(delta3) beta"});
  v.boolean("lag", o.lag,
            {.doc = "include the rigid lag degree of freedom",
             .note = "needs a restoring moment: a lag hinge offset, a lag spring or "
                     "`lag_frequency_per_rev`"});
  v.number("flap_frequency_per_rev", o.flap_frequency_per_rev,
           {.unit = "per rev", .min = 0, .min_open = true, .nullable = true,
            .doc = "rotating flap frequency per rev",
            .note = "at the nominal rotor speed, instead of `flap_spring` (hingeless rotors)"});
  v.number("lag_frequency_per_rev", o.lag_frequency_per_rev,
           {.unit = "per rev", .min = 0, .min_open = true, .nullable = true,
            .doc = "rotating lag frequency per rev", .note = "instead of `lag_spring`"});
  v.number("pitch_bearing_over_R", o.pitch_bearing_over_R,
           {.min = 0, .max = 1, .max_open = true, .nullable = true,
            .doc = "pitch bearing offset / R",
            .note = "the root of the torsion modes; not given: `flap_hinge_over_R`"});
  v.number("control_stiffness", o.control_stiffness,
           {.unit = "N m/rad", .min = 0, .nullable = true,
            .doc = "control-system torsional stiffness in N m/rad",
            .note = "at the pitch bearing. Elastic blade: adds the rigid pitch degree of freedom "
                    "p_d (p_0 = p_r + p_d, seed Part II section 2.1) with the torsion modes "
                    "cantilevered at the bearing; `rc.modes` gives the torsion modes with the "
                    "control spring at the root. Not given: rigid control system (p_0 = p_r)"});
  v.number("control_damping", o.control_damping,
           {.unit = "N m s/rad", .min = 0, .doc = "control-system damping in N m s/rad",
            .note = "on p_d' (needs `control_stiffness`)"});
  v.number("torque_offset_over_R", o.torque_offset_over_R,
           {.min = -0.2, .max = 0.2, .max_open = true, .doc = "torque offset / R (small)",
            .note = "elastic blade: the elastic axis ahead of the radial line through the centre "
                    "(toward the rotation)"});
  v.number("undersling_over_R", o.undersling_over_R,
           {.min = -0.2, .max = 0.2, .max_open = true, .doc = "gimbal undersling / R (small)",
            .note = "gimballed / teetering only: elastic blade: the blades below the pivot"});
  v.number("droop_deg", o.droop_deg,
           {.unit = "deg", .min = -20, .max = 20, .max_open = true,
            .doc = "droop in degrees (small angle)",
            .note = "elastic blade: the blade outboard of the pitch bearing drooped (down)"});
  v.number("sweep_deg", o.sweep_deg,
           {.unit = "deg", .min = -20, .max = 20, .max_open = true,
            .doc = "sweep in degrees (small angle)",
            .note = "elastic blade: the blade outboard of the pitch bearing swept (aft)"});
  v.number("lag_damper_limit", o.lag_damper_limit,
           {.unit = "N m", .min = 0, .min_open = true, .nullable = true,
            .doc = "the lag damper's moment limit in N m",
            .note = "elastic blade: the lag damper moment is `lag_damper` zeta' up to this "
                    "moment, then constant (relief valve); not given: linear"});
}

// One airfoil station of rotor.blade.airfoils (declared for the schema and docs; the loader
// resolves `table` into AirfoilStation::table).
template <class V>
void visit_fields(AirfoilStation& o, V& v) {
  v.number("r_over_R", o.r_over_R, {.required = true, .doc = "station r/R"});
  v.text("table", o.table_name, {.required = true, .doc = "built-in name or C81 file path"});
}

template <class V>
void visit_fields(BladeOptions& o, V& v) {
  v.at_most_one_of({"lock_number", "mass_per_length"});
  v.number("root_cutout_over_R", o.root_cutout_over_R,
           {.contract = true, .doc = "root cut-out as a fraction of R",
            .cross = "0 <= value < `tip_loss`"});
  v.choice("section_model", o.section_model,
           {.doc = "section aerodynamics: tables or linear",
            .note = "`table`: airfoil tables; `linear`: classical linear small-angle lift L = 1/2 "
                    "a c (u_T^2 theta - u_P u_T), drag D = 1/2 c c_d0 u_T^2; no stall, "
                    "compressibility or reverse flow: for closed-form checks"});
  v.number("linear_lift_slope", o.linear_lift_slope,
           {.unit = "1/rad", .min = 0, .min_open = true,
            .doc = "lift-curve slope a (1/rad) of the linear section model"});
  v.number("linear_drag", o.linear_drag,
           {.min = 0, .doc = "drag coefficient c_d0 of the linear section model"});
  v.radial_table("chord", o.chord,
                 {.unit = "m", .min = 0, .min_open = true, .required = true, .contract = true,
                  .doc = "blade chord in m"});
  v.radial_table("twist_deg", o.twist_deg,
                 {.unit = "deg", .contract = true, .doc = "blade twist in degrees",
                  .note = "a number: linear twist, 0 at the root, that value at the tip; a table: "
                          "twist vs r/R; |twist| < 90"},
                 options::Flag{"twist_is_linear", o.twist_is_linear});
  v.special("airfoils", o.airfoils,
            {.contract = true,
             .doc = "airfoil stations, a list of {r_over_R, table} (table: a built-in name or a "
                    "C81 file)",
             .cross = "at least one station with `section_model: table`; `r_over_R` in [0, 1] "
                      "strictly increasing",
             .note = "coefficients are interpolated linearly between stations and held outside "
                     "them",
             .kind = "airfoils"});
  v.number("tip_loss", o.tip_loss,
           {.min = 0, .max = 1, .min_open = true, .contract = true,
            .doc = "tip-loss factor B (lift inboard of r = B R)",
            .note = "drag only outboard of r = B R"});
  v.number("lock_number", o.lock_number,
           {.min = 0, .min_open = true, .nullable = true, .contract = true,
            .doc = "blade Lock number gamma = rho a c R^4 / I_b",
            .note = "uniform blade; exactly one of `lock_number`, `mass_per_length` without a "
                    "`structure`; with one, neither is needed, and one given must agree with "
                    "it"});
  v.radial_table("mass_per_length", o.mass_per_length,
                 {.unit = "kg/m", .min = 0, .min_open = true, .nullable = true,
                  .doc = "blade mass per length in kg/m"});
  v.number("lock_lift_slope", o.lock_lift_slope,
           {.unit = "1/rad", .min = 0, .min_open = true,
            .doc = "lift-curve slope a (1/rad) in the Lock number definition"});
  v.radial_table("zero_lift_pitch_deg", o.zero_lift_pitch_deg,
                 {.unit = "deg", .doc = "zero-lift pitch angle in degrees",
                  .note = "theta_ZL (seed Part I section 2.4)"});
  v.radial_table("x_A_over_chord", o.x_A_over_chord,
                 {.doc = "aerodynamic centre aft of the elastic axis, as a fraction of the "
                         "chord"});
  v.radial_table("tip_relief", o.tip_relief,
                 {.min = 0, .max = 1, .min_open = true,
                  .doc = "tip-relief factor f_M = M_eff / M, 0 < f_M <= 1"});
  v.boolean("yawed_flow", o.yawed_flow, {.doc = "swept-wing (yawed flow) equivalence correction"});
  v.boolean("radial_drag", o.radial_drag, {.doc = "radial drag force F_r = (u_R / U) D"});
  v.section("structure", o.structure,
            {.contract = true, .doc = "structural section table of the elastic blade (rc.modes)",
             .note = "given: the solution and trim use the elastic blade in its `modes.bending` "
                     "rotating flap-lag bending modes and `modes.torsion` torsion modes (computed "
                     "once at the case's rotor speed and `controls.collective_deg`; precone cones "
                     "the blade from the centre of rotation), and `rc.modes` / `rc.fan_plot` give "
                     "the modes; the rigid-blade normalisation (flap inertia, Lock number) comes from "
                     "its `mass_per_length` too, so `lock_number` and `mass_per_length` of the "
                     "blade are not needed (given, they must agree with the table within 1e-6)"});
  v.section("modes", o.modes, {.contract = true, .doc = "modes of the elastic blade"});
}

template <class V>
void visit_fields(InstallationOptions& o, V& v) {
  v.number_list("position", o.position,
                {.unit = "m", .doc = "hub position [x, y, z] in body axes in m",
                 .cross = "exactly 3 finite numbers",
                 .note = "x forward, y right, z down from the aircraft's reference point; the "
                         "analysis divides by the first rotor's radius (the aircraft's reference "
                         "length)"});
  v.number("shaft_tilt_deg", o.shaft_tilt_deg,
           {.unit = "deg", .min = -90, .max = 90, .doc = "aft tilt of the shaft in degrees",
            .note = "from the body's upward axis (-z), positive aft (the disc tilted back)"});
  v.number("shaft_cant_deg", o.shaft_cant_deg,
           {.unit = "deg", .min = -90, .max = 90, .doc = "lateral cant of the shaft in degrees",
            .note = "positive to the right"});
  v.number("speed_ratio", o.speed_ratio,
           {.min = 0, .min_open = true,
            .doc = "rotor speed / the aircraft's reference rotor speed",
            .note = "the rotor's own `tip_speed`, `rpm` or `omega` give its speed in the "
                    "analysis today; the aircraft model (free-flight trim) will scale the "
                    "reference rotor speed by this ratio"});
  v.number_list("interference", o.interference,
                {.doc = "K of each rotor's induced velocity at this hub",
                 .cross = "one per rotor of `rotors`, 0 to 2.5, this rotor's own 0",
                 .note = "rotor-rotor interference (free-flight trim): rotor j's mean induced "
                         "velocity K C lambda_j Omega_j R_j along its shaft is added to the "
                         "flow at this hub, C = 1 / max(1, 1 + l) from the distance to j's wake "
                         "boundary (as for the airframe); e.g. a tandem's rear rotor in the "
                         "front rotor's wake, a coaxial's lower rotor (K up to 2: the fully "
                         "developed wake); not given: none"});
  v.number_list("nacelle_pivot", o.nacelle_pivot,
                {.unit = "m", .doc = "tiltrotor nacelle pivot [x, y, z] in body axes in m",
                 .cross = "exactly 3 finite numbers",
                 .note = "given: the rotor tilts about this point (about the body's y axis) with "
                         "`aircraft.nacelle_angle_deg`; `position` and `shaft_tilt_deg` are the "
                         "helicopter-mode (90 deg) installation; not given: a fixed rotor"});
  v.choice("vibration_feedback", o.vibration_feedback,
           {.doc = "the airframe's vibratory hub motion fed back into this rotor",
            .note = "none: the hub is held (the airframe modes of `airframe.modes` still respond "
                    "to the rotor's N/rev loads); own: the hub motion from this rotor's own "
                    "loads (cross-coupling off); all: the motion from every rotor turning at "
                    "this speed (cross-coupling on; seed Part II section 2.1, Fig. 1)"});
  v.number("azimuth_offset_deg", o.azimuth_offset_deg,
           {.unit = "deg", .min = -360, .max = 360,
            .doc = "the reference blade's azimuth when the first rotor's reference blade is at 0",
            .note = "the phase between rotors of the same speed: their N/rev hub loads and hub "
                    "motions add with it in the airframe vibration (a tandem's blade phasing)"});
}

template <class V>
void visit_fields(RotorOptions& o, V& v) {
  v.exactly_one_of({"tip_speed", "rpm", "omega"});
  v.text("name", o.name, {.doc = "rotor name", .cross = "non-empty"});
  v.integer("blades", o.blades,
            {.min = 1, .max = 64, .contract = true, .doc = "number of blades",
             .note = "2 for a teetering hub"});
  v.number("radius", o.radius,
           {.unit = "m", .min = 0, .min_open = true, .required = true, .contract = true,
            .doc = "rotor radius in m"});
  v.choice("rotation", o.rotation,
           {.contract = true, .doc = "direction of rotation seen from above"});
  v.number("tip_speed", o.tip_speed,
           {.unit = "m/s", .min = 0, .min_open = true, .contract = true,
            .doc = "tip speed Omega R in m/s"});
  v.number("rpm", o.rpm,
           {.unit = "rev/min", .min = 0, .min_open = true, .contract = true,
            .doc = "rotor speed in revolutions per minute"});
  v.number("omega", o.omega,
           {.unit = "rad/s", .min = 0, .min_open = true, .contract = true,
            .doc = "rotor speed in rad/s"});
  v.section("hub", o.hub, {.contract = true, .doc = "the rotor hub"});
  v.section("blade", o.blade, {.required = true, .contract = true, .doc = "the blade"});
  v.section_list("blade_variations", o.blade_variations,
                 {.doc = "blades that differ from the others, a list",
                  .note = "e.g. `[{blade: 1, lag_damper: 0.0}]` (one lag damper inoperative); "
                          "used by the stability analysis (individual-blade coordinates); the "
                          "periodic solution and the trim use the nominal blade",
                  .unique = "blade"});
  v.section("installation", o.installation,
            {.doc = "where the rotor sits on the aircraft (body axes)",
             .note = "a wind-tunnel case's rotor is at the origin (the defaults); its shaft angle "
                     "to the wind is `operating.shaft_angle_deg`"});
}

}  // namespace rotorcraft::rotor
