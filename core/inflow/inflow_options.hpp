#pragma once
// Options of the inflow model (case key inflow): momentum (uniform, linear) or the vortex wake
// (prescribed_wake, free_wake, whose options are the wake module's). Declared once in
// visit_fields (core/common/options.hpp).
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"
#include "core/wake/wake_options.hpp"

namespace rotorcraft::inflow {

enum class InflowModelKind { uniform, linear, prescribed_wake, free_wake };

constexpr auto enum_names(InflowModelKind) {
  using enum InflowModelKind;
  return options::EnumNames<InflowModelKind, 4>{"InflowModel",
                                            {{{"uniform", uniform},
                                              {"linear", linear},
                                              {"prescribed_wake", prescribed_wake},
                                              {"free_wake", free_wake}}}};
}
inline const char* to_string(InflowModelKind m) { return options::name_of(m); }

// Near-axial descent with momentum inflow (-2 < mu_z / lambda_h < 0): Johnson's empirical
// vortex-ring curve, or the momentum equation's own root (which has no physical basis there but
// is smooth through hover: the ideal flight-dynamics derivatives' assumption).
enum class VortexRing { empirical, momentum };
constexpr auto enum_names(VortexRing) {
  using enum VortexRing;
  return options::EnumNames<VortexRing, 2>{"VortexRing",
                                           {{{"empirical", empirical}, {"momentum", momentum}}}};
}
inline const char* to_string(VortexRing m) { return options::name_of(m); }

struct InflowOptions {
  InflowModelKind model = InflowModelKind::uniform;
  double kappa_hover = 1.15;
  double kappa_forward = 1.0;
  VortexRing vortex_ring = VortexRing::empirical;
  double f_x = 1.5;                 // linear inflow (section 2.4), case keys inflow.linear.f_*
  double f_y = 1.0;
  double f_m = 1.0;
  double thrust_lag = unset;        // f in C_T = f C_T,new + (1 - f) C_T,old; default: lift
                                    // deficiency estimate (Part II section 2.1)
  int max_iterations = 100;         // circulation (inflow) iterations per solution
  wake::WakeOptions wake;
};

template <class V>
void visit_fields(InflowOptions& o, V& v) {
  v.choice("model", o.model,
           {.contract = true, .doc = "inflow model",
            .note = "`prescribed_wake`: the vortex wake of `inflow.wake`; `free_wake`: the same "
                    "wake with free tip-vortex geometry, early (`docs/theory/free-wake.md`)"});
  v.number("kappa_hover", o.kappa_hover,
           {.min = 0, .min_open = true, .contract = true, .doc = "induced power factor in hover"});
  v.number("kappa_forward", o.kappa_forward,
           {.min = 0, .min_open = true, .contract = true,
            .doc = "induced power factor in forward flight"});
  v.choice("vortex_ring", o.vortex_ring,
           {.doc = "momentum inflow in near-axial descent: the empirical curve or momentum theory",
            .note = "`empirical`: Johnson's vortex-ring curve for -2 < mu_z / lambda_h < 0 "
                    "(its slope at hover, 1.125 lambda_h, is not momentum theory's 0.5: the "
                    "induced velocity has a kink at hover, and a hover heave derivative "
                    "averages the two sides); `momentum`: the momentum root throughout (smooth "
                    "through hover; the classical hover derivatives assume it)"});
  // The case file groups the linear-inflow factors; the struct keeps them flat (inflow.f_x).
  v.subsection("linear", {.doc = "linear inflow factors (seed Part I section 2.4)"}, [&](V& s) {
    s.number("f_x", o.f_x, {.contract = true, .doc = "linear inflow longitudinal factor"});
    s.number("f_y", o.f_y, {.contract = true, .doc = "linear inflow lateral factor"});
    s.number("f_m", o.f_m, {.contract = true, .doc = "linear inflow moment factor"});
  });
  v.number("thrust_lag", o.thrust_lag,
           {.min = 0, .max = 1, .min_open = true, .nullable = true,
            .doc = "thrust relaxation factor f (omit for the lift-deficiency estimate)",
            .note = "C_T = f C_T,new + (1 - f) C_T,old; not given: the lift-deficiency estimate "
                    "(seed Part II section 2.1)"});
  v.integer("max_iterations", o.max_iterations,
            {.min = 1, .doc = "inflow iterations per solution"});
  v.section("wake", o.wake,
            {.contract = true, .doc = "vortex wake options of prescribed_wake and free_wake"});
}

}  // namespace rotorcraft::inflow
