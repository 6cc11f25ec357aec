#pragma once
// Options of the atmosphere (case key environment). Declared once in visit_fields
// (core/common/options.hpp).
#include "core/common/options.hpp"

namespace rotorcraft::aero {

struct EnvironmentOptions {
  double density = 1.225;          // kg/m^3
  double speed_of_sound = 340.3;   // m/s
  double gravity = 9.80665;        // m/s^2
};

template <class V>
void visit_fields(EnvironmentOptions& o, V& v) {
  v.number("density", o.density,
           {.unit = "kg/m^3", .min = 0, .min_open = true, .contract = true,
            .doc = "air density in kg/m^3"});
  v.number("speed_of_sound", o.speed_of_sound,
           {.unit = "m/s", .min = 0, .min_open = true, .contract = true,
            .doc = "speed of sound in m/s"});
  v.number("gravity", o.gravity,
           {.unit = "m/s^2", .min = 0, .min_open = true, .contract = true,
            .doc = "gravitational acceleration in m/s^2"});
}

}  // namespace rotorcraft::aero
