#pragma once
// Case keys of the drive train (section `drive_train`; seed Part II section 1.3, the equations in
// docs/theory/drive-train.md): the inertias, the engine shaft, the engine's torque law and the
// rotor-speed governor. Declared once here (core/common/options.hpp). With `enabled` the
// stability analysis of a rotor gets the drive train's degrees of freedom (the rotor azimuth, the
// engine shaft's twist) and the governor's states (core/stability/drive_system.hpp); rc.drive_train
// takes its defaults from these keys.
#include "core/aircraft/drive_train.hpp"
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"  // unset

namespace rotorcraft::aircraft {

constexpr auto enum_names(GovernorInput) {
  using enum GovernorInput;
  return options::EnumNames<GovernorInput, 3>{
      "GovernorInput", {{{"none", none}, {"throttle", throttle}, {"collective", collective}}}};
}
inline const char* to_string(GovernorInput g) { return options::name_of(g); }

struct GovernorOptions {
  GovernorInput input = GovernorInput::none;
  double Kp = 0.0;    // per rad/s of rotor speed (throttle units, or rad of collective)
  double KI = 0.0;    // per rad of rotor azimuth
  double tau1 = 0.0;  // s
  double tau2 = 0.0;  // s^2
};

template <class V>
void visit_fields(GovernorOptions& o, V& v) {
  v.choice("input", o.input,
           {.doc = "what the governor moves: none, the throttle, or the collective",
            .note = "tau2 dtheta'' + tau1 dtheta' + dtheta = -(Kp psi' + KI psi) on the throttle, "
                    "+(Kp psi' + KI psi) on the collective (psi the rotor azimuth perturbation): "
                    "positive gains oppose an overspeed"});
  v.number("Kp", o.Kp,
           {.unit = "1/(rad/s)",
            .doc = "proportional gain per rad/s of rotor speed (throttle units or collective rad)"});
  v.number("KI", o.KI,
           {.unit = "1/rad",
            .doc = "integral gain per rad of rotor azimuth (throttle units or collective rad)",
            .note = "integral action holds the steady rotor speed at its reference"});
  v.number("tau1", o.tau1, {.unit = "s", .min = 0, .doc = "the governor's first-order lag in s"});
  v.number("tau2", o.tau2,
           {.unit = "s^2", .min = 0, .doc = "the governor's second-order lag in s^2",
            .note = "tau1 = tau2 = 0: an algebraic governor"});
}

struct DriveTrainOptions {
  bool enabled = false;                  // the stability analysis has the drive train's states
  double rotor_inertia = 0.0;            // kg m^2: hub, shaft and gears at rotor speed, no blades
  double engine_inertia = 0.0;           // kg m^2, at engine speed
  double engine_gear_ratio = unset;      // r_E; unset: aircraft.engine_gear_ratio, else 1
  double engine_shaft_stiffness = unset;  // N m/rad referred to the rotor; unset: rigid
  double engine_damping = 0.0;           // Q_Omega, N m s/rad at engine speed
  double throttle_torque = 0.0;          // Q_t, N m per unit throttle at engine speed
  GovernorOptions governor;
};

template <class V>
void visit_fields(DriveTrainOptions& o, V& v) {
  v.boolean("enabled", o.enabled,
            {.doc = "true: the stability analysis has the drive train's degrees of freedom",
             .note = "the rotor azimuth (the rotor-speed perturbation, which the blades feel as "
                     "a shaft rotation), the engine shaft's twist when it is elastic, and the "
                     "governor's states; a rotor case only (not with support.degrees_of_freedom "
                     "yaw, which is the same motion)"});
  v.number("rotor_inertia", o.rotor_inertia,
           {.unit = "kg m^2", .min = 0,
            .doc = "polar inertia turning with the rotor besides the blades (hub, shaft, gears)",
            .note = "the blades' own inertia comes from the blade model"});
  v.number("engine_inertia", o.engine_inertia,
           {.unit = "kg m^2", .min = 0, .doc = "the engine's rotary inertia at engine speed"});
  v.number("engine_gear_ratio", o.engine_gear_ratio,
           {.min = 0, .min_open = true, .nullable = true,
            .doc = "r_E: the engine's speed over the rotor's",
            .note = "not given: aircraft.engine_gear_ratio, else 1"});
  v.number("engine_shaft_stiffness", o.engine_shaft_stiffness,
           {.unit = "N m/rad", .min = 0, .min_open = true, .nullable = true,
            .doc = "torsional stiffness of the engine shaft referred to the rotor in N m/rad",
            .note = "not given: a rigid shaft (the engine turns with the rotor)"});
  v.number("engine_damping", o.engine_damping,
           {.unit = "N m s/rad", .min = 0,
            .doc = "Q_Omega: the engine's torque drop per rad/s of engine speed",
            .note = "the seed's I_E Omega_E' = Q_E - Q_Omega Omega_E + Q_t theta_t"});
  v.number("throttle_torque", o.throttle_torque,
           {.unit = "N m",
            .doc = "Q_t: the engine's torque per unit throttle at engine speed",
            .cross = "non-zero for a throttle governor"});
  v.section("governor", o.governor,
            {.doc = "the rotor-speed governor (seed Part II section 1.3)"});
}

}  // namespace rotorcraft::aircraft
