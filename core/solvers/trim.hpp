#pragma once
// The wind-tunnel trim of one rotor (seed Part II section 2.3), an instance of the generic trim
// problem (trim_problem.hpp): thrust (C_T or C_T/sigma) with collective, 1/rev flapping with
// cyclic, power with collective, propulsive force with shaft angle, hub moments; or no trim
// (fixed controls). And the rotor analysis of a case: the staged trim (uniform inflow, then the
// vortex wake) and the modes that follow the trimmed collective.
#include <vector>

#include "core/common/interrupt.hpp"
#include "core/solvers/trim_options.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "core/solvers/trim_problem.hpp"

namespace rotorcraft::solvers {

// The trim of a case as data: targets with their values, the variables, the settings. No
// targets: fixed controls.
struct WindTunnelTrim {
  std::vector<TrimTargetValue> targets;
  std::vector<TrimVariable> variables;
  TrimSettings settings;
  bool active() const { return !targets.empty(); }
};

// The generic problem of a wind-tunnel trim: names, target values and the residual scales
// (coefficients over sigma, angles in radians).
TrimProblem wind_tunnel_problem(const WindTunnelTrim& trim, double sigma);

// Where a trim starts: the operating point and, when known (n x n), the Jacobian D.
struct TrimStart {
  OperatingPoint point;
  Eigen::MatrixXd jacobian;
};

// Trims `solver` (a fixed-control solve when `trim` has no targets) and returns the solution.
RotorSolution trim_rotor(RotorSolver& solver, const WindTunnelTrim& trim,
                         const Monitor& monitor = {}, const TrimStart* start = nullptr);

// The rotor analysis: solve with fixed controls (trim = false) or trim. With a vortex-wake
// inflow the trim runs in the stages its inflow model names (seed Part II section 2): uniform
// inflow first, then the prescribed wake (for the free wake), then the model itself, each from
// the previous stage's controls and Jacobian; TrimInfo.stages reports each stage. A failed stage
// stops there with its status. With problem.follow_trim the modes are recomputed at the
// trimmed collective and the trim repeated until the collective moves by less than
// problem.follow_trim_tolerance (at most 3 times).
RotorSolution solve_rotor(const RotorProblem& problem, const WindTunnelTrim& trim, bool trimmed,
                          const Monitor& monitor = {});

// Value of a trim target for the present solution (target units: coefficients, degrees).
double trim_measure(TrimTarget t, const RotorSolver& solver);

}  // namespace rotorcraft::solvers
