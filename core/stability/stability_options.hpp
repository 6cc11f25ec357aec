#pragma once
// Options of the aeroelastic stability analysis (case key `stability`) and of the rotor's
// flexible support (case key `support`), seed Part II sections 1.2 and 3. Declared once in
// visit_fields (core/common/options.hpp); the support's mass-with-spring rule and the
// quasistatic sets are checked with other keys in core/io/case_validate.cpp.
#include <array>
#include <string>
#include <vector>

#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"

namespace rotorcraft::stability {

// How the linear equations are analysed (seed section 3): constant coefficients (exact in axial
// flow with N >= 3 identical blades; the seed's azimuth-mean approximation otherwise), Floquet
// theory of the periodic equations, or auto (constant where exact, else Floquet).
enum class StabilityMethod { automatic, constant, floquet };
// The rotor's degrees of freedom: multiblade (Fourier) coordinates, individual blades, or auto
// (individual for dissimilar blades, multiblade otherwise).
enum class RotorCoordinates { automatic, multiblade, individual };
// The dynamic-inflow model of the perturbation inflow lambda_u + lambda_x r cos + lambda_y r sin
// (seed section 3.1; docs/theory/dynamic-inflow.md).
enum class InflowDynamicsModel { off, quasistatic, momentum, pitt_peters, peters_haquang, uniform };
// Sets of degrees of freedom that may be made quasistatic (seed section 3.3).
enum class QuasistaticSet { inflow, pitch, torsion, rotor };
// The support's degrees of freedom, in the rotor's shaft axes (x aft, y toward psi = 90 deg,
// z up): translations, and rotations about x (roll), y (pitch) and z (yaw).
enum class SupportDof { x, y, z, roll, pitch, yaw };

constexpr auto enum_names(StabilityMethod) {
  using enum StabilityMethod;
  return options::EnumNames<StabilityMethod, 3>{
      "StabilityMethod", {{{"auto", automatic}, {"constant", constant}, {"floquet", floquet}}}};
}
constexpr auto enum_names(RotorCoordinates) {
  using enum RotorCoordinates;
  return options::EnumNames<RotorCoordinates, 3>{
      "RotorCoordinates",
      {{{"auto", automatic}, {"multiblade", multiblade}, {"individual", individual}}}};
}
constexpr auto enum_names(InflowDynamicsModel) {
  using enum InflowDynamicsModel;
  return options::EnumNames<InflowDynamicsModel, 6>{"InflowDynamicsModel",
                                                   {{{"off", off},
                                                     {"quasistatic", quasistatic},
                                                     {"momentum", momentum},
                                                     {"pitt_peters", pitt_peters},
                                                     {"peters_haquang", peters_haquang},
                                                     {"uniform", uniform}}}};
}
constexpr auto enum_names(QuasistaticSet) {
  using enum QuasistaticSet;
  return options::EnumNames<QuasistaticSet, 4>{
      "QuasistaticSet",
      {{{"inflow", inflow}, {"pitch", pitch}, {"torsion", torsion}, {"rotor", rotor}}}};
}
constexpr auto enum_names(SupportDof) {
  using enum SupportDof;
  return options::EnumNames<SupportDof, 6>{
      "SupportDof",
      {{{"x", x}, {"y", y}, {"z", z}, {"roll", roll}, {"pitch", pitch}, {"yaw", yaw}}}};
}
inline const char* to_string(StabilityMethod m) { return options::name_of(m); }
inline const char* to_string(RotorCoordinates c) { return options::name_of(c); }
inline const char* to_string(InflowDynamicsModel k) { return options::name_of(k); }
inline const char* to_string(QuasistaticSet s) { return options::name_of(s); }
inline const char* to_string(SupportDof d) { return options::name_of(d); }

struct StabilityOptions {
  StabilityMethod method = StabilityMethod::automatic;
  RotorCoordinates coordinates = RotorCoordinates::automatic;
  InflowDynamicsModel inflow_dynamics = InflowDynamicsModel::momentum;
  std::vector<QuasistaticSet> quasistatic;
  int azimuth_steps = 36;        // Floquet steps per revolution; the constant approximation's J
  double increment = 1.0e-4;     // finite-difference increment (rad, / R, per rev units)
  bool aerodynamics = true;      // false: a mechanical-only analysis (no air loads, no trim)
};

template <class V>
void visit_fields(StabilityOptions& o, V& v) {
  v.choice("method", o.method,
           {.doc = "constant coefficients, Floquet, or auto",
            .note = "`auto`: constant coefficients where they are exact (axial flow, three or "
                    "more identical blades), else Floquet; `constant` in edgewise flight is the "
                    "seed's azimuth-mean approximation (Part II section 3.1)"});
  v.choice("coordinates", o.coordinates,
           {.doc = "rotor degrees of freedom: multiblade, individual blades, or auto",
            .note = "`auto`: individual-blade coordinates for dissimilar blades "
                    "(`rotor.blade_variations`), else multiblade"});
  v.choice("inflow_dynamics", o.inflow_dynamics,
           {.doc = "dynamic-inflow model of the perturbation inflow",
            .note = "`momentum`: the seed's model (time constants tau_L, tau_M, momentum gains; "
                    "in ground effect, `operating.height_over_R`, the height term d lambda / d z); "
                    "`pitt_peters`, `peters_haquang`: their apparent-mass and gain matrices; "
                    "`quasistatic`: the momentum gains without lag; `uniform`: the thrust's gain "
                    "alone, without lag (what a uniform-inflow rotor solution does when "
                    "re-solved); `off`: no perturbation inflow (docs/theory/dynamic-inflow.md)"});
  v.special("quasistatic", o.quasistatic,
            {.doc = "degrees of freedom treated as quasistatic, a list",
             .cross = "names from inflow, pitch, torsion, rotor, each once",
             .kind = "enum_list:QuasistaticSet"});
  v.integer("azimuth_steps", o.azimuth_steps,
            {.min = 4, .max = 3600,
             .doc = "Floquet integration steps per revolution (and the constant "
                    "approximation's azimuth points)",
             .note = "over a period of 2 pi / N for identical blades in multiblade coordinates: "
                     "azimuth_steps / N steps, rounded"});
  v.number("increment", o.increment,
           {.min = 1e-9, .max = 1e-1,
            .doc = "finite-difference increment of the aerodynamic linearisation",
            .note = "in the analysis' units (rad, r / R, per rev); central differences"});
  v.boolean("aerodynamics", o.aerodynamics,
            {.doc = "false: a mechanical-only analysis (no air loads, no trim)"});
}

// The rotor's flexible support (a wind-tunnel stand, or a body on its landing gear or gimbal):
// masses and inertias (excluding the rotor, whose mass enters through the hub), springs and
// dampers per degree of freedom, and the pivot of the rotations below the hub.
struct SupportOptions {
  std::vector<SupportDof> degrees_of_freedom;
  std::array<double, 6> mass = {unset, unset, unset, unset, unset, unset};
  std::array<double, 6> stiffness = {unset, unset, unset, unset, unset, unset};
  std::array<double, 6> damping = {unset, unset, unset, unset, unset, unset};
  double pivot_below_hub = 0.0;  // m
  // The support is the aircraft in free flight (seed Part II section 3.3, the coupled rotor-body
  // model): translations of its c.g. in inertial axes, rotations about the c.g.
  bool free_flight = false;
};

template <class V>
void visit_fields(SupportOptions& o, V& v) {
  v.special("degrees_of_freedom", o.degrees_of_freedom,
            {.doc = "support degrees of freedom, a list from x, y, z, roll, pitch, yaw",
             .cross = "each once; each needs a positive `mass`",
             .note = "shaft axes of the rotor: x aft, y toward azimuth 90 deg, z up; roll, pitch "
                     "and yaw rotate about x, y and z (about the pivot `pivot_below_hub` for "
                     "roll and pitch)",
             .kind = "enum_list:SupportDof"});
  constexpr const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  auto per_dof = [&](const char* key, std::array<double, 6>& values, const char* linear,
                     const char* angular, const char* doc) {
    v.subsection(key, {.doc = doc}, [&](V& s) {
      for (int i = 0; i < 6; ++i)
        s.number(names[i], values[static_cast<std::size_t>(i)],
                 {.unit = i < 3 ? linear : angular, .min = 0, .nullable = true, .doc = doc});
    });
  };
  per_dof("mass", o.mass, "kg", "kg m^2",
          "support mass (kg) or inertia about the pivot (kg m^2), without the rotor");
  per_dof("stiffness", o.stiffness, "N/m", "N m/rad", "support spring (N/m or N m/rad)");
  per_dof("damping", o.damping, "N s/m", "N m s/rad", "support damper (N s/m or N m s/rad)");
  v.number("pivot_below_hub", o.pivot_below_hub,
           {.unit = "m", .doc = "distance of the roll and pitch pivot below the hub in m"});
  v.boolean("free_flight", o.free_flight,
            {.doc = "true: the support is the aircraft's body in free flight",
             .note = "translations of the c.g. in inertial axes and rotations about it "
                     "(pivot_below_hub: the hub's height above the c.g.), masses the airframe's "
                     "without the blades, no springs needed: the steady rotor force turns with "
                     "the body (the thrust tilt of a rolling or pitching body), the weight does "
                     "not, and the body is in moment equilibrium at trim "
                     "(docs/theory/flight-dynamics.md, coupled rotor-body model)"});
}

}  // namespace rotorcraft::stability
