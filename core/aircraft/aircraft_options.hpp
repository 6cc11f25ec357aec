#pragma once
// Case keys of the aircraft (seed Part II section 1): the mass and inertia, the pilot's control
// mixing (section 1.1, v = T_C v_p + v_0), and the airframe's aerodynamic components (section
// 1.2: wing-body, horizontal tail, vertical tail) as tables of force or moment over dynamic
// pressure against angle of attack or sideslip. Declared once here (core/common/options.hpp);
// the translation to the analysis model is core/io/case_aircraft.cpp.
#include <string>
#include <vector>

#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"

namespace rotorcraft::aircraft {

// How the pilot's controls (collective stick, lateral stick, longitudinal stick, pedal,
// throttle) drive the rotor and airframe controls: a preset per configuration or a matrix
// (docs/theory/aircraft.md, "control mixing").
enum class Mixing { automatic, single, main_tail, tandem, side_by_side, tiltrotor, coaxial, matrix };

constexpr auto enum_names(Mixing) {
  using enum Mixing;
  return options::EnumNames<Mixing, 8>{"Mixing",
                                       {{{"auto", automatic},
                                         {"single", single},
                                         {"main_tail", main_tail},
                                         {"tandem", tandem},
                                         {"side_by_side", side_by_side},
                                         {"tiltrotor", tiltrotor},
                                         {"coaxial", coaxial},
                                         {"matrix", matrix}}}};
}
inline const char* to_string(Mixing m) { return options::name_of(m); }

struct InertiaOptions {
  double Ixx = unset, Iyy = unset, Izz = unset, Ixz = 0.0;  // kg m^2, body axes at the c.g.
};

template <class V>
void visit_fields(InertiaOptions& o, V& v) {
  v.number("Ixx", o.Ixx, {.unit = "kg m^2", .min = 0, .min_open = true, .nullable = true,
                          .doc = "roll moment of inertia about the c.g. in kg m^2"});
  v.number("Iyy", o.Iyy, {.unit = "kg m^2", .min = 0, .min_open = true, .nullable = true,
                          .doc = "pitch moment of inertia about the c.g. in kg m^2"});
  v.number("Izz", o.Izz, {.unit = "kg m^2", .min = 0, .min_open = true, .nullable = true,
                          .doc = "yaw moment of inertia about the c.g. in kg m^2"});
  v.number("Ixz", o.Ixz, {.unit = "kg m^2", .doc = "product of inertia Ixz in kg m^2"});
}

struct AircraftOptions {
  double mass = unset;  // kg, gross, rotors included
  InertiaOptions inertia;
  Mixing mixing = Mixing::automatic;
  std::vector<double> mixing_matrix;  // T_C row-major, (3 x rotors + 5) x 5, deg per deg
  // Tiltrotor conversion (seed section 1.1): the nacelle angle of every rotor with an
  // installation.nacelle_pivot, from the body's forward axis up: 90 helicopter mode, 0 airplane.
  double nacelle_angle_deg = 90.0;
  // Seed Part II section 1.3: the engine drives the rotors through the transmission.
  double transmission_efficiency = 1.0;  // rotor shaft power / engine power
  double engine_gear_ratio = unset;      // r_E: engine speed / the first rotor's speed
};

template <class V>
void visit_fields(AircraftOptions& o, V& v) {
  v.number("mass", o.mass,
           {.unit = "kg", .min = 0, .min_open = true, .nullable = true,
            .doc = "gross mass in kg (rotors included)", .cross = "required by `free_flight`"});
  v.section("inertia", o.inertia,
            {.doc = "moments of inertia at the c.g.",
             .note = "used by the gyroscopic term of a steady turn (and the flight dynamics)"});
  v.choice("mixing", o.mixing,
           {.doc = "pilot control mixing preset, or `matrix`",
            .note = "auto: `single` for one rotor, `main_tail` for two rotors of which the second "
                    "is canted more than 45 deg, `tandem` for two rotors one behind the other, "
                    "`side_by_side` for two beside each other (docs/theory/aircraft.md)"});
  v.number_list("mixing_matrix", o.mixing_matrix,
                {.unit = "deg/deg", .doc = "T_C, row-major",
                 .cross = "(3 x number of rotors + 5) rows x 5 columns when `mixing: matrix`",
                 .note = "rows: (collective, cyclic_cos, cyclic_sin) of each rotor in order, then "
                         "flaperon, elevator, aileron, rudder, throttle; columns: collective "
                         "stick, lateral stick, longitudinal stick, pedal, throttle"});
  v.number("nacelle_angle_deg", o.nacelle_angle_deg,
           {.unit = "deg", .min = 0, .max = 95,
            .doc = "tiltrotor nacelle angle in degrees: 90 helicopter mode, 0 airplane mode",
            .note = "tilts every rotor that has an `installation.nacelle_pivot` about that pivot "
                    "(the body's y axis) by nacelle - 90 deg from its installation, which is "
                    "given in helicopter mode"});
  v.number("transmission_efficiency", o.transmission_efficiency,
           {.min = 0, .max = 1, .min_open = true,
            .doc = "the rotors' shaft power over the engine power",
            .note = "engine_power_W = power_W / efficiency; operating.power_available_W is the "
                    "engine's"});
  v.number("engine_gear_ratio", o.engine_gear_ratio,
           {.min = 0, .min_open = true, .nullable = true,
            .doc = "r_E: the engine's speed over the first rotor's speed",
            .note = "given: the summary's engine_torque_Nm (engine power / (r_E Omega_1))"});
}

// Wing-body (section 1.2): lift, drag and pitch moment against angle of attack; side force,
// roll and yaw moment against sideslip; control derivatives of the flaperon and aileron.
struct WingBodyOptions {
  std::vector<double> position = {0.0, 0.0, 0.0};  // m, aerodynamic reference point from c.g.
  std::vector<double> alpha_deg, lift_over_q, drag_over_q, pitch_moment_over_q;
  std::vector<double> beta_deg, side_force_over_q, roll_moment_over_q, yaw_moment_over_q;
  double lift_over_q_per_flaperon_deg = 0.0;           // m^2/deg
  double drag_over_q_per_flaperon_deg = 0.0;           // m^2/deg
  double pitch_moment_over_q_per_flaperon_deg = 0.0;   // m^3/deg
  double roll_moment_over_q_per_aileron_deg = 0.0;     // m^3/deg
  std::vector<double> interference;                   // K per rotor
};

// A tail surface: lift (normal force in its plane) and drag against its angle of attack, with a
// control surface derivative (elevator or rudder).
struct TailOptions {
  std::vector<double> position = {0.0, 0.0, 0.0};
  double incidence_deg = 0.0;
  std::vector<double> angle_deg, lift_over_q, drag_over_q;
  double lift_over_q_per_control_deg = 0.0;  // m^2/deg of the elevator or rudder
  double downwash_factor = 0.0;              // d epsilon / d alpha_WB (or d sigma / d beta_WB)
  std::vector<double> interference;          // K per rotor
};

// An elastic mode of the airframe (seed Part II section 1.2): frequency, generalised mass,
// damping, and its shapes at the hubs and at points of interest (airframe_modes.hpp).
struct ModeHubShapeOptions {
  std::string rotor;
  std::vector<double> shape;  // [x, y, z (m), roll, pitch, yaw (rad)] per unit q, body axes
  double K_MC = 0.0, K_MS = 0.0;  // rad per unit q
};

struct ModePointShapeOptions {
  std::string point;
  std::vector<double> shape;  // [x, y, z] m per unit q, body axes
};

struct AirframeModeOptions {
  std::string name;
  double frequency_hz = unset, generalized_mass_kg = unset, damping_ratio = 0.02;
  std::vector<ModeHubShapeOptions> hub_shapes;
  std::vector<ModePointShapeOptions> point_shapes;
};

template <class V>
void visit_fields(ModeHubShapeOptions& o, V& v) {
  v.text("rotor", o.rotor, {.required = true, .doc = "the rotor's name", .cross = "a rotor of "
                                                                           "`rotors`, once per mode"});
  v.number_list("shape", o.shape,
                {.doc = "the hub's modal displacement [x, y, z, roll, pitch, yaw] per unit modal "
                        "coordinate",
                 .cross = "6 finite numbers: m, m, m, rad, rad, rad",
                 .note = "body axes (x forward, y right, z down); roll, pitch, yaw about them"});
  v.number("K_MC", o.K_MC,
           {.unit = "rad", .doc = "mast-bending pitch feedback K_MC per unit modal coordinate",
            .note = "Delta theta_mast = -q (K_MC cos psi + K_MS sin psi), psi the blade's azimuth "
                    "in the rotor's own sense of rotation (seed Part II section 1.2)"});
  v.number("K_MS", o.K_MS,
           {.unit = "rad", .doc = "mast-bending pitch feedback K_MS per unit modal coordinate"});
}

template <class V>
void visit_fields(ModePointShapeOptions& o, V& v) {
  v.text("point", o.point, {.required = true, .doc = "the point's name (e.g. pilot seat)",
                            .cross = "once per mode"});
  v.number_list("shape", o.shape,
                {.unit = "m", .doc = "the point's modal displacement [x, y, z] per unit modal "
                                     "coordinate, body axes",
                 .cross = "3 finite numbers"});
}

template <class V>
void visit_fields(AirframeModeOptions& o, V& v) {
  v.text("name", o.name, {.required = true, .doc = "the mode's name", .cross = "non-empty"});
  v.number("frequency_hz", o.frequency_hz,
           {.unit = "Hz", .min = 0, .min_open = true, .nullable = true, .required = true,
            .doc = "natural frequency in Hz"});
  v.number("generalized_mass_kg", o.generalized_mass_kg,
           {.unit = "kg", .min = 0, .min_open = true, .nullable = true, .required = true,
            .doc = "generalised mass in kg (for the shapes' normalisation)"});
  v.number("damping_ratio", o.damping_ratio,
           {.min = 0, .max = 1, .max_open = true, .doc = "structural damping ratio"});
  v.section_list("hub_shapes", o.hub_shapes,
                 {.doc = "the mode's shape at the hubs, one element per rotor it moves",
                  .note = "a rotor not listed is not moved by the mode and does not excite it",
                  .unique = "rotor"});
  v.section_list("point_shapes", o.point_shapes,
                 {.doc = "the mode's shape at the points where the vibration is wanted",
                  .unique = "point"});
}

struct AirframeOptions {
  WingBodyOptions wing_body;
  TailOptions horizontal_tail, vertical_tail;
  std::vector<AirframeModeOptions> modes;
};

template <class V>
void visit_position(V& v, std::vector<double>& p, const char* what) {
  v.number_list("position", p, {.unit = "m", .doc = what, .cross = "three values [x, y, z]"});
}

template <class V>
void visit_interference(V& v, std::vector<double>& k) {
  v.number_list("interference", k,
                {.min = 0, .max = 2,
                 .doc = "the seed's K factor of each rotor's induced velocity here, in rotor order",
                 .cross = "one value per rotor or none (0)",
                 .note = "times C = 1 / max(1, 1 + l), l the distance from the wake boundary in "
                         "radii (docs/theory/aircraft.md)"});
}

template <class V>
void visit_fields(WingBodyOptions& o, V& v) {
  visit_position(v, o.position, "aerodynamic reference point [x, y, z] from the c.g. in m");
  v.number_list("alpha_deg", o.alpha_deg,
                {.unit = "deg", .doc = "angles of attack of the lift, drag and pitch tables",
                 .cross = "increasing"});
  v.number_list("lift_over_q", o.lift_over_q,
                {.unit = "m^2", .doc = "lift / q (wind axes)", .cross = "one per `alpha_deg`"});
  v.number_list("drag_over_q", o.drag_over_q,
                {.unit = "m^2", .doc = "drag / q (wind axes)", .cross = "one per `alpha_deg`"});
  v.number_list("pitch_moment_over_q", o.pitch_moment_over_q,
                {.unit = "m^3", .doc = "pitch moment / q about the reference point, nose up",
                 .cross = "one per `alpha_deg`"});
  v.number_list("beta_deg", o.beta_deg,
                {.unit = "deg", .doc = "sideslip angles of the side force, roll and yaw tables",
                 .cross = "increasing"});
  v.number_list("side_force_over_q", o.side_force_over_q,
                {.unit = "m^2", .doc = "side force / q, to the right", .cross = "one per `beta_deg`"});
  v.number_list("roll_moment_over_q", o.roll_moment_over_q,
                {.unit = "m^3", .doc = "roll moment / q, right side down",
                 .cross = "one per `beta_deg`"});
  v.number_list("yaw_moment_over_q", o.yaw_moment_over_q,
                {.unit = "m^3", .doc = "yaw moment / q, nose right", .cross = "one per `beta_deg`"});
  v.number("lift_over_q_per_flaperon_deg", o.lift_over_q_per_flaperon_deg,
           {.unit = "m^2/deg", .doc = "lift / q per degree of flaperon"});
  v.number("drag_over_q_per_flaperon_deg", o.drag_over_q_per_flaperon_deg,
           {.unit = "m^2/deg", .doc = "drag / q per degree of flaperon"});
  v.number("pitch_moment_over_q_per_flaperon_deg", o.pitch_moment_over_q_per_flaperon_deg,
           {.unit = "m^3/deg", .doc = "pitch moment / q per degree of flaperon"});
  v.number("roll_moment_over_q_per_aileron_deg", o.roll_moment_over_q_per_aileron_deg,
           {.unit = "m^3/deg", .doc = "roll moment / q per degree of aileron"});
  visit_interference(v, o.interference);
}

template <class V>
void visit_fields(TailOptions& o, V& v) {
  visit_position(v, o.position, "the surface's aerodynamic centre [x, y, z] from the c.g. in m");
  v.number("incidence_deg", o.incidence_deg,
           {.unit = "deg", .min = -90, .max = 90, .doc = "incidence added to the local angle"});
  v.number_list("angle_deg", o.angle_deg,
                {.unit = "deg",
                 .doc = "the surface's angles of attack",
                 .cross = "increasing",
                 .note = "vertical tail: positive with the air from the left (-beta), so that a "
                         "positive lift slope is stable"});
  v.number_list("lift_over_q", o.lift_over_q,
                {.unit = "m^2",
                 .doc = "lift / q: up for the horizontal tail, to the right for the vertical",
                 .cross = "one per `angle_deg`"});
  v.number_list("drag_over_q", o.drag_over_q,
                {.unit = "m^2", .doc = "drag / q", .cross = "one per `angle_deg`"});
  v.number("lift_over_q_per_control_deg", o.lift_over_q_per_control_deg,
           {.unit = "m^2/deg", .doc = "lift / q per degree of elevator (horizontal) or rudder "
                                      "(vertical)"});
  v.number("downwash_factor", o.downwash_factor,
           {.min = -2, .max = 2,
            .doc = "the wing-body's downwash (sidewash) at the surface per unit of its angle",
            .note = "epsilon = factor x alpha_WB subtracted from the tail's angle (sigma for the "
                    "vertical tail with beta_WB)"});
  visit_interference(v, o.interference);
}

template <class V>
void visit_fields(AirframeOptions& o, V& v) {
  v.section("wing_body", o.wing_body, {.doc = "the wing-body (fuselage) aerodynamics"});
  v.section("horizontal_tail", o.horizontal_tail, {.doc = "the horizontal tail"});
  v.section("vertical_tail", o.vertical_tail, {.doc = "the vertical tail"});
  v.section_list("modes", o.modes,
                 {.doc = "the airframe's elastic modes (N/rev vibration)",
                  .note = "each with its frequency, generalised mass, damping and shapes at the "
                          "hubs and points; the trimmed aircraft's `vibration` gives the "
                          "acceleration at the points by harmonic, and each rotor's "
                          "`installation.vibration_feedback` whether the hub motion is fed back "
                          "into it (docs/theory/airframe-vibration.md)",
                  .unique = "name"});
}

}  // namespace rotorcraft::aircraft
