#pragma once
// Discretisation and convergence options of the periodic solution (case key solution).
// Declared once in visit_fields (core/common/options.hpp); harmonics and tip_points depend on
// other keys and are checked in core/io/case_validate.cpp.
#include "core/common/options.hpp"

namespace rotorcraft::solvers {

struct SolutionOptions {
  int azimuth_steps = 24;           // J
  int harmonics = -1;               // L; -1 = J / 3
  double tolerance = 1.0e-6;        // epsilon of the motion and inflow convergence tests
  int max_revolutions = 200;        // harmonic-balance revolutions per inflow iteration
  int radial_points = 16;           // Gauss points on the lifting span (root cut-out to B)
  int tip_points = 2;               // Gauss points from B to the tip (drag only)
};

template <class V>
void visit_fields(SolutionOptions& o, V& v) {
  v.integer("azimuth_steps", o.azimuth_steps,
            {.min = 4, .max = 3600, .contract = true, .doc = "azimuth steps J per revolution",
             .note = "a multiple of `rotor.blades` with a vortex wake"});
  v.integer("harmonics", o.harmonics,
            {.nullable = true, .contract = true, .doc = "motion harmonics L (null or -1: J / 3)",
             .cross = "-1, or 1 <= L <= (J - 1) / 2"});
  v.number("tolerance", o.tolerance,
           {.min = 0, .min_open = true, .contract = true,
            .doc = "convergence tolerance of the motion and inflow"});
  v.integer("max_revolutions", o.max_revolutions,
            {.min = 1, .doc = "harmonic-balance revolutions per inflow iteration"});
  v.integer("radial_points", o.radial_points,
            {.min = 2, .max = 1000,
             .doc = "Gauss points from the root cut-out to the tip-loss radius B"});
  v.integer("tip_points", o.tip_points,
            {.doc = "Gauss points from B to the tip",
             .cross = "0 to 1000 (>= 1 when `rotor.blade.tip_loss` < 1)"});
}

}  // namespace rotorcraft::solvers
