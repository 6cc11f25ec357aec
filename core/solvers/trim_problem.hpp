#pragma once
// The trim as a generic problem (seed Part II section 2.3): variables v, targets M_target and an
// evaluation M(v) given as data and an interface, solved by modified Newton-Raphson
//     v_{n+1} = v_n + f D^-1 (M_target - M_n),
// with D = dM/dv from finite increments (M(v) - M(v - dv)) / dv, recomputed every
// `jacobian_update_every` iterations and whenever a step fails to halve the residual, and
// Broyden rank-one updates in between; steps longer than max_step are scaled down as a whole
// (damped Newton). The wind-tunnel trim of one rotor (wind_tunnel_trim.hpp) is one instance;
// the free-flight trim of an aircraft with several rotors is another. Non-convergence is a
// status with the residuals (TrimInfo), never an exception.
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/interrupt.hpp"
#include "core/solvers/rotor_solution.hpp"

namespace rotorcraft::solvers {

struct TrimSettings {
  double relaxation = 1.0;           // f of the Newton step
  double tolerance = 1e-5;           // on the scaled residuals
  int max_iterations = 40;
  double jacobian_step = 0.1 * (std::numbers::pi / 180.0);  // dv (variable units, rad)
  double max_step = 3.0 * (std::numbers::pi / 180.0);       // largest change of any variable
  int jacobian_update_every = 0;     // recompute D every n iterations (0 = only when needed)
  double variable_limit = 60.0 * (std::numbers::pi / 180.0);  // |v| beyond this: diverged
};

struct TrimProblem {
  std::vector<std::string> variables;  // names, for the report
  std::vector<std::string> targets;
  Eigen::VectorXd target_values;       // in target units
  Eigen::VectorXd residual_scale;      // residuals are scale * (target - achieved)
  TrimSettings settings;
  bool active() const { return !targets.empty(); }
};

// What the trim iterates on.
class TrimSystem {
 public:
  virtual ~TrimSystem() = default;
  // The variables at the start.
  virtual Eigen::VectorXd variables() const = 0;
  // Solves at v (warm-started from the last solution) and returns the measured targets.
  virtual SolveInfo evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& measures,
                             const Monitor& monitor) = 0;
  // The Jacobian's increments start from a saved state and each is followed by restore();
  // between begin and end the system may hold slow parts fixed (the vortex-wake geometry: D is
  // a derivative at fixed geometry).
  virtual void begin_increments() = 0;
  virtual void restore() = 0;
  virtual void end_increments() = 0;
  // The stage name of the progress reports ("trim: uniform").
  virtual std::string progress_stage() const = 0;
};

// Solves `problem` on `system`, starting from `jacobian` when it is given (n x n, finite).
TrimInfo newton_trim(const TrimProblem& problem, TrimSystem& system, const Monitor& monitor,
                     const Eigen::MatrixXd* jacobian = nullptr);

}  // namespace rotorcraft::solvers
