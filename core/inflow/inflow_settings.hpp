#pragma once
// Settings of the inflow models in the analysis' own units (nondimensional, radians), built
// from the case at the translation boundary (core/io/case_models.cpp) and nowhere else.
#include <cmath>
#include <string>

#include "core/inflow/momentum.hpp"
#include "core/io/case_input.hpp"  // enums of the wake options (moving to core/wake)
#include "core/wake/free_wake.hpp"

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

// Vortex wake (seed Part I section 3): the geometry model, the lattice's discretisation and
// cores, the circulation iteration and, for the free wake, the geometry solver.
struct VortexWakeSettings {
  io::WakeGeometry geometry = io::WakeGeometry::rigid;
  io::FarWake far_wake = io::FarWake::automatic;
  int turns = 4, far_turns = 30;
  double tip_radius = 1.0;          // release radius of the tip vortex (/ R)
  int inboard_strips = 4;
  int near_steps = 0;               // azimuth steps of the reference blade's near wake
  double near_core = 0.005, f_nw = 1.0;
  double rollup_age = 0.0;          // rad
  double r_ru = 0.8, f_ru = 0.5;
  double tip_core = 0.05, inboard_core = 0.2, grown_core = 0.25;
  bool core_growth_given = false;   // else: none (prescribed) or from the intersections (free)
  double core_growth_age = 0.0;     // rad
  double core_growth_increment = 0.0;  // rad, after the first intersection (free wake)
  double core_growth_rate = 0.0;    // V_b
  // Two-stage constants (NaN: not given), the f's multiplying the mean inflow; the twist of the
  // blade (tip minus root, deg) for the Landgrebe and Kocurek-Tangler formulas.
  double K1 = NAN, K2 = NAN, f1 = NAN, f2 = NAN, K3 = 0.0, K4 = 1.0;
  double sheet_K1 = NAN, sheet_K2 = NAN, sheet_f1 = NAN, sheet_f2 = NAN;
  double sheet_K3 = NAN, sheet_K4 = NAN;
  double twist_deg = 0.0;
  // Circulation iteration.
  double circulation_lag = 1.0;
  int max_iterations = 100;
  int geometry_iterations = 10;
  double tolerance = 1e-6;
  // Lifting-surface correction of close encounters.
  bool lifting_surface = false;
  double lifting_surface_cutoff_chords = 3.0;
  // Free wake.
  io::FreeWakeSolver solver = io::FreeWakeSolver::relaxation;
  wake::FreeWakeOptions relaxation;
  wake::AgeIntegrationOptions age_integration;
  bool freeze_geometry = false;
  std::string geometry_name = "rigid";  // for the report
};

struct InflowSettings {
  MomentumSettings momentum;
  VortexWakeSettings wake;
};

}  // namespace rotorcraft::inflow
