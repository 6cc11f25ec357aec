#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/LU>

#include "core/solvers/trim_problem.hpp"

namespace rotorcraft::solvers {
namespace {

bool inner_failed(const SolveInfo& si) {
  return si.status == SolverStatus::diverged || si.status == SolverStatus::interrupted ||
         si.wake_geometry_failed;
}

}  // namespace

TrimInfo newton_trim(const TrimProblem& problem, TrimSystem& system, const Monitor& monitor,
                     const Eigen::MatrixXd* jacobian_start) {
  const TrimSettings& t = problem.settings;
  const int n = static_cast<int>(problem.targets.size());
  TrimInfo info;
  info.targets = problem.targets;
  info.variables = problem.variables;
  info.target_values = problem.target_values;
  const Eigen::VectorXd& scale = problem.residual_scale;

  Eigen::VectorXd v = system.variables();
  Eigen::VectorXd M, Mp, scratch;
  SolveInfo si = system.evaluate(v, M, monitor);
  Eigen::MatrixXd D(n, n);
  const double dv = t.jacobian_step;
  auto jacobian = [&]() -> bool {
    system.begin_increments();
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd p = v;
      p[k] -= dv;
      const auto sp = system.evaluate(p, Mp, monitor);
      system.restore();
      if (inner_failed(sp)) {
        system.end_increments();
        return false;
      }
      D.col(k) = (M - Mp) / dv;
    }
    system.end_increments();
    system.evaluate(v, scratch, monitor);  // the base point's solution again (warm: at once)
    return true;
  };

  info.status = SolverStatus::max_iterations;
  const std::string progress_stage = system.progress_stage();
  double previous = INFINITY;
  Eigen::VectorXd last_step, M_previous;
  double step_fraction = 1.0;  // of the last Newton step taken (damped: < 1)
  bool have_D = false;
  if (jacobian_start && jacobian_start->rows() == n && jacobian_start->cols() == n &&
      jacobian_start->allFinite()) {
    D = *jacobian_start;
    have_D = true;
    info.jacobian = D;
  }
  for (int it = 0; it <= t.max_iterations; ++it) {
    info.iterations = it;
    info.achieved = M;
    info.residuals = (info.target_values - M).cwiseProduct(scale);
    const double res = info.residuals.cwiseAbs().maxCoeff();
    info.residual_history.push_back(res);
    monitor.report(progress_stage.c_str(), it, res);
    if (inner_failed(si) || !std::isfinite(res)) {
      info.status = si.status == SolverStatus::interrupted ? SolverStatus::interrupted
                    : si.wake_geometry_failed                ? si.status
                                                             : SolverStatus::diverged;
      info.message = "the rotor solution failed during trim: " + si.message;
      break;
    }
    if (res < t.tolerance && si.status == SolverStatus::converged) {
      info.status = SolverStatus::converged;
      break;
    }
    if (it == t.max_iterations) break;
    // Recompute D by finite differences when the last step did not halve the residual (the
    // seed's "recalculated occasionally"); otherwise a Broyden rank-one update keeps D
    // consistent with the last step at no cost.
    const double expected = previous * (1.0 - 0.5 * step_fraction);
    if (have_D && res <= expected && last_step.size() == n) {
      const Eigen::VectorXd dM = M - M_previous;
      const double s2 = last_step.squaredNorm();
      if (s2 > 0) D += (dM - D * last_step) * last_step.transpose() / s2;
      info.jacobian = D;
    }
    const bool update = !have_D || res > expected ||
                        (t.jacobian_update_every > 0 && it % t.jacobian_update_every == 0);
    if (update) {
      if (!jacobian()) {
        info.status = SolverStatus::diverged;
        info.message = "the rotor solution failed while computing the trim Jacobian";
        break;
      }
      have_D = true;
      info.jacobian = D;
    }
    previous = res;
    M_previous = M;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(D);
    if (!lu.isInvertible() || lu.rcond() < 1e-12) {
      info.status = SolverStatus::singular;
      info.message = "trim Jacobian is singular: the chosen variables do not control the targets";
      break;
    }
    Eigen::VectorXd step = lu.solve(info.target_values - M) * t.relaxation;
    // Damped Newton: at most max_step on any variable, the direction kept. The residual is
    // then expected to fall by the step's fraction only, which the Jacobian test allows for.
    const double longest = step.cwiseAbs().maxCoeff(), limit = t.max_step;
    step_fraction = longest > limit ? limit / longest : 1.0;
    step *= step_fraction;
    last_step = step;
    bool out_of_range = false;
    for (int k = 0; k < n; ++k) {
      v[k] += step[k];
      if (!(std::abs(v[k]) < t.variable_limit)) out_of_range = true;
    }
    if (out_of_range) {
      info.status = SolverStatus::diverged;
      info.message = "a trim variable left the range +-" +
                     std::to_string(static_cast<int>(std::lround(t.variable_limit * 180.0 /
                                                                 std::numbers::pi))) +
                     " deg: the targets cannot be reached";
      break;
    }
    si = system.evaluate(v, M, monitor);
  }
  if (info.status == SolverStatus::max_iterations && info.message.empty()) {
    info.message = "trim did not converge in trim.max_iterations = " +
                   std::to_string(t.max_iterations) + " iterations";
  }
  return info;
}

}  // namespace rotorcraft::solvers
