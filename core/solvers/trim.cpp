#include "core/solvers/trim.hpp"

#include <string>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace rotorcraft::solvers {
namespace {
constexpr double deg = std::numbers::pi / 180.0;

double& variable_ref(OperatingPoint& op, io::TrimVariable v) {
  switch (v) {
    case io::TrimVariable::collective: return op.controls.theta0;
    case io::TrimVariable::cyclic_cos: return op.controls.theta1c;
    case io::TrimVariable::cyclic_sin: return op.controls.theta1s;
    case io::TrimVariable::shaft_angle: return op.shaft_angle;
  }
  return op.controls.theta0;
}

// Residuals are compared in common units: coefficients over sigma, angles in radians.
double residual_scale(io::TrimTarget t, double sigma) {
  switch (t) {
    case io::TrimTarget::CT:
    case io::TrimTarget::CP:
    case io::TrimTarget::CQ: return 1.0 / sigma;
    case io::TrimTarget::beta0_deg:
    case io::TrimTarget::beta1c_deg:
    case io::TrimTarget::beta1s_deg: return deg;
    default: return 1.0;
  }
}

// Physical bound on the trim variables: beyond it the trim is declared diverged.
constexpr double max_control = 60.0 * deg;
}  // namespace

double trim_measure(io::TrimTarget t, const RotorSolver& solver) {
  const auto& L = solver.mean_loads();
  const double sigma = solver.model().sigma;
  const double a = solver.point().shaft_angle;
  const double ys = solver.model().rotation == io::Rotation::clockwise ? -1.0 : 1.0;
  switch (t) {
    case io::TrimTarget::CT: return L.CT;
    case io::TrimTarget::CT_over_sigma: return L.CT / sigma;
    case io::TrimTarget::CP:
    case io::TrimTarget::CQ: return L.CQ;
    case io::TrimTarget::CP_over_sigma: return L.CQ / sigma;
    case io::TrimTarget::beta0_deg: return L.beta0 / deg;
    case io::TrimTarget::beta1c_deg: return L.beta1c / deg;
    case io::TrimTarget::beta1s_deg: return L.beta1s / deg;
    case io::TrimTarget::CX_over_sigma: return -(L.CT * std::sin(a) + L.CH * std::cos(a)) / sigma;
    case io::TrimTarget::CMx_over_sigma: return ys * L.CMx / sigma;
    case io::TrimTarget::CMy_over_sigma: return L.CMy / sigma;
  }
  return 0.0;
}

RotorSolution trim_rotor(RotorSolver& solver, const Monitor& monitor, const TrimStart* start) {
  const io::Trim& t = solver.input().trim;
  OperatingPoint op = start ? start->point : solver.initial_point();
  if (t.type == io::TrimType::none || t.targets.empty()) {
    solver.solve(op, monitor);
    auto s = solver.solution();
    s.trim.status = s.info.status;
    return s;
  }
  const int n = static_cast<int>(t.targets.size());
  const double sigma = solver.model().sigma;
  TrimInfo info;
  info.target_values.resize(n);
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    info.targets.push_back(io::to_string(t.targets[i].target));
    info.variables.push_back(io::to_string(t.variables[i]));
    info.target_values[i] = t.targets[i].value;
    scale[i] = residual_scale(t.targets[i].target, sigma);
  }
  auto measure = [&](Eigen::VectorXd& M) {
    M.resize(n);
    for (int i = 0; i < n; ++i) M[i] = trim_measure(t.targets[i].target, solver);
  };
  auto solve_at = [&](const OperatingPoint& p, Eigen::VectorXd& M) {
    const auto si = solver.solve(p, monitor);
    measure(M);
    return si;
  };
  auto inner_failed = [](const SolveInfo& si) {
    return si.status == SolverStatus::diverged || si.status == SolverStatus::interrupted ||
           si.wake_geometry_failed;
  };

  Eigen::VectorXd M, Mp;
  SolveInfo si = solve_at(op, M);
  Eigen::MatrixXd D(n, n);
  const double dv = t.jacobian_step_deg * deg;
  auto jacobian = [&]() -> bool {
    const auto base = solver.state();
    // The wake geometry is held during the increments: D is a derivative at fixed geometry
    // (what the increments are for), and each rebuild would cost a full influence computation.
    solver.hold_wake_geometry(true);
    for (int k = 0; k < n; ++k) {
      OperatingPoint p = op;
      variable_ref(p, t.variables[k]) -= dv;
      const auto sp = solve_at(p, Mp);
      solver.set_state(base);
      if (inner_failed(sp)) {
        solver.hold_wake_geometry(false);
        return false;
      }
      D.col(k) = (M - Mp) / dv;
    }
    solver.hold_wake_geometry(false);
    solver.solve(op, monitor);  // restore the base point's loads (warm, converges at once)
    return true;
  };

  info.status = SolverStatus::max_iterations;
  const std::string progress_stage = std::string("trim: ") + io::to_string(solver.input().inflow.model);
  double previous = INFINITY;
  Eigen::VectorXd last_step, M_previous;
  double step_fraction = 1.0;  // of the last Newton step taken (damped: < 1)
  bool have_D = false;
  if (start && start->jacobian.rows() == n && start->jacobian.cols() == n &&
      start->jacobian.allFinite()) {
    D = start->jacobian;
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
    // Damped Newton: at most max_step_deg on any variable, the direction kept. The residual is
    // then expected to fall by the step's fraction only, which the Jacobian test allows for.
    const double longest = step.cwiseAbs().maxCoeff(), limit = t.max_step_deg * deg;
    step_fraction = longest > limit ? limit / longest : 1.0;
    step *= step_fraction;
    last_step = step;
    bool out_of_range = false;
    for (int k = 0; k < n; ++k) {
      double& v = variable_ref(op, t.variables[k]);
      v += step[k];
      if (!(std::abs(v) < max_control)) out_of_range = true;
    }
    if (out_of_range) {
      info.status = SolverStatus::diverged;
      info.message = "a trim variable left the range +-60 deg: the targets cannot be reached";
      break;
    }
    si = solve_at(op, M);
  }
  if (info.status == SolverStatus::max_iterations && info.message.empty()) {
    info.message = "trim did not converge in trim.max_iterations = " +
                   std::to_string(t.max_iterations) + " iterations";
  }
  auto s = solver.solution();
  s.trim = info;
  return s;
}

namespace {

RotorSolution solve_staged(const io::Case& c, bool trim, const Monitor& monitor);

}  // namespace

RotorSolution solve_rotor(const io::Case& c, bool trim, const Monitor& monitor) {
  RotorSolution s = solve_staged(c, trim, monitor);
  const auto& modes = c.rotor.blade.modes;
  if (!trim || !c.rotor.blade.structure.given() || !modes.follow_trim ||
      c.trim.type == io::TrimType::none)
    return s;
  // The modes at the trimmed collective (they turn with the pitch), then the trim again from
  // the last controls; until the collective settles within 0.1 deg, at most 3 times.
  double at = (io::is_set(modes.collective_deg) ? modes.collective_deg
                                                : c.controls.collective_deg) * deg;
  if (s.trim.stages.empty())
    s.trim.stages.push_back("modes at collective " + std::to_string(at / deg) + " deg: " +
                            to_string(s.trim.status) + " in " +
                            std::to_string(s.trim.iterations) + " iterations");
  for (int pass = 0; pass < 3 && s.trim.status == SolverStatus::converged; ++pass) {
    if (std::abs(s.collective - at) < modes.follow_trim_tolerance_deg * deg) break;
    io::Case again = c;
    at = s.collective;
    again.rotor.blade.modes.collective_deg = at / deg;
    again.controls.collective_deg = s.collective / deg;
    again.controls.cyclic_cos_deg = s.cyclic_cos / deg;
    again.controls.cyclic_sin_deg = s.cyclic_sin / deg;
    again.operating.shaft_angle_deg = s.shaft_angle / deg;
    auto stages = s.trim.stages;
    s = solve_staged(again, trim, monitor);
    stages.push_back("modes at collective " + std::to_string(at / deg) + " deg: " +
                     to_string(s.trim.status) + " in " + std::to_string(s.trim.iterations) +
                     " iterations");
    s.trim.stages = stages;
  }
  return s;
}

namespace {

RotorSolution solve_staged(const io::Case& c, bool trim, const Monitor& monitor) {
  io::Case copy = c;
  if (!trim) copy.trim.type = io::TrimType::none;
  RotorSolver solver(copy);
  const bool staged = (copy.inflow.model == io::InflowModel::prescribed_wake ||
                       copy.inflow.model == io::InflowModel::free_wake) &&
                      copy.trim.type != io::TrimType::none && !copy.trim.targets.empty();
  if (!staged) return trim_rotor(solver, monitor);
  // Stage 1: uniform (momentum) inflow.
  io::Case uniform = copy;
  uniform.inflow.model = io::InflowModel::uniform;
  RotorSolver first(uniform);
  RotorSolution s1 = trim_rotor(first, monitor);
  auto stage = [](const char* name, const TrimInfo& t) {
    return std::string(name) + ": " + to_string(t.status) + " in " +
           std::to_string(t.iterations) + " iterations";
  };
  if (s1.trim.status != SolverStatus::converged) {
    // Stopped at the first stage: report it as such (the solution is the uniform-inflow one).
    s1.trim.stages = {stage("uniform", s1.trim)};
    s1.trim.message = "uniform-inflow stage of the trim failed: " + s1.trim.message;
    return s1;
  }
  std::vector<std::string> stages{stage("uniform", s1.trim)};
  TrimStart start{first.point(), s1.trim.jacobian};
  if (copy.inflow.model == io::InflowModel::free_wake) {
    // Stage 2 of the free wake (seed Part II section 3): the prescribed wake, from the uniform
    // trim; the free wake then starts from its controls and Jacobian.
    io::Case prescribed = copy;
    prescribed.inflow.model = io::InflowModel::prescribed_wake;
    RotorSolver second(prescribed);
    RotorSolution s2 = trim_rotor(second, monitor, &start);
    stages.push_back(stage("prescribed_wake", s2.trim));
    if (s2.trim.status != SolverStatus::converged) {
      s2.trim.stages = stages;
      s2.trim.message = "prescribed-wake stage of the trim failed: " + s2.trim.message;
      return s2;
    }
    start = {second.point(), s2.trim.jacobian};
  }
  // Last stage: the vortex wake of the case, from the previous stage's controls and Jacobian.
  RotorSolution s = trim_rotor(solver, monitor, &start);
  stages.push_back(stage(io::to_string(copy.inflow.model), s.trim));
  s.trim.stages = stages;
  return s;
}

}  // namespace

}  // namespace rotorcraft::solvers
