#pragma once
// Settings of the inflow models in the analysis' own units (nondimensional, radians), built
// from the case at the translation boundary (core/io/case_models.cpp) and nowhere else.
#include <cmath>
#include <string>

#include "core/inflow/momentum.hpp"
#include "core/wake/free_wake.hpp"
#include "core/wake/wake_options.hpp"

namespace rotorcraft::inflow {

// Momentum theory (seed Part II section 2.1): uniform or linear inflow from the thrust and hub
// moments, relaxed by the thrust lag f until the loads settle.
struct MomentumSettings {
  MomentumParameters momentum;
  LinearInflowParameters linear;
  double thrust_lag = NAN;   // f; NaN: the lift-deficiency estimate
  int max_iterations = 100;  // inflow iterations per solution
  double tolerance = 1e-6;   // epsilon of the convergence test (on coefficients / sigma)
};

// Vortex wake (seed Part I section 3): the wake options as the case gives them (the wake
// module's own struct; lengths are already / R) and what the translation derives from them in
// the analysis' units: angles in radians, the near wake in azimuth steps, the defaults that
// depend on the rotor, and the free-wake solvers' options.
struct VortexWakeSettings {
  wake::WakeOptions options;
  std::string geometry_name = "rigid";  // for the report
  double tip_radius = 1.0;          // release radius of the tip vortex (/ R)
  int near_steps = 0;               // azimuth steps of the reference blade's near wake
  double rollup_age = 0.0;          // rad
  bool core_growth_given = false;   // else: none (prescribed) or from the intersections (free)
  double core_growth_age = 0.0;     // rad
  double core_growth_increment = 0.0;  // rad, after the first intersection (free wake)
  double twist_deg = 0.0;           // blade twist tip minus root (Landgrebe, Kocurek-Tangler)
  double tolerance = 1e-6;          // epsilon of the circulation convergence test
  wake::FreeWakeOptions relaxation;
  wake::AgeIntegrationOptions age_integration;
};

struct InflowSettings {
  MomentumSettings momentum;
  VortexWakeSettings wake;
};

}  // namespace rotorcraft::inflow
