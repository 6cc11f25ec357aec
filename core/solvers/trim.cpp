#include "core/solvers/trim.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace rotorcraft::solvers {
namespace {
constexpr double deg = std::numbers::pi / 180.0;

double& variable_ref(OperatingPoint& op, TrimVariable v) {
  switch (v) {
    case TrimVariable::collective: return op.controls.theta0;
    case TrimVariable::cyclic_cos: return op.controls.theta1c;
    case TrimVariable::cyclic_sin: return op.controls.theta1s;
    case TrimVariable::shaft_angle: return op.shaft_angle;
  }
  return op.controls.theta0;
}

// Residuals are compared in common units: coefficients over sigma, angles in radians.
double residual_scale(TrimTarget t, double sigma) {
  switch (t) {
    case TrimTarget::CT:
    case TrimTarget::CP:
    case TrimTarget::CQ: return 1.0 / sigma;
    case TrimTarget::beta0_deg:
    case TrimTarget::beta1c_deg:
    case TrimTarget::beta1s_deg: return deg;
    default: return 1.0;
  }
}

// The rotor solver as the trim's system: the variables are fields of its operating point.
class RotorTrimSystem final : public TrimSystem {
 public:
  RotorTrimSystem(RotorSolver& solver, const WindTunnelTrim& trim, const OperatingPoint& start)
      : solver_(solver), trim_(trim), base_(start) {}

  Eigen::VectorXd variables() const override {
    Eigen::VectorXd v(static_cast<Eigen::Index>(trim_.variables.size()));
    OperatingPoint op = base_;
    for (std::size_t k = 0; k < trim_.variables.size(); ++k)
      v[static_cast<Eigen::Index>(k)] = variable_ref(op, trim_.variables[k]);
    return v;
  }
  SolveInfo evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& measures,
                     const Monitor& monitor) override {
    OperatingPoint op = base_;
    for (std::size_t k = 0; k < trim_.variables.size(); ++k)
      variable_ref(op, trim_.variables[k]) = v[static_cast<Eigen::Index>(k)];
    const SolveInfo si = solver_.solve(op, monitor);
    measures.resize(static_cast<Eigen::Index>(trim_.targets.size()));
    for (std::size_t i = 0; i < trim_.targets.size(); ++i)
      measures[static_cast<Eigen::Index>(i)] = trim_measure(trim_.targets[i].target, solver_);
    return si;
  }
  // The wake geometry is held during the increments: D is a derivative at fixed geometry
  // (what the increments are for), and each rebuild would cost a full influence computation.
  void begin_increments() override {
    saved_ = solver_.state();
    solver_.hold_wake_geometry(true);
  }
  void restore() override { solver_.set_state(saved_); }
  void end_increments() override { solver_.hold_wake_geometry(false); }
  std::string progress_stage() const override {
    return "trim: " + std::string(solver_.problem().inflow->name());
  }

 private:
  RotorSolver& solver_;
  const WindTunnelTrim& trim_;
  OperatingPoint base_;
  RotorSolver::State saved_;
};

std::string stage_report(std::string_view name, const TrimInfo& t) {
  return std::string(name) + ": " + to_string(t.status) + " in " + std::to_string(t.iterations) +
         " iterations";
}

// "uniform-inflow", "prescribed-wake": the stage's name in messages.
std::string stage_label(std::string_view name) {
  if (name == "uniform") return "uniform-inflow";
  std::string s(name);
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

RotorSolution solve_staged(const RotorProblem& problem, const WindTunnelTrim& trim,
                           const Monitor& monitor) {
  RotorSolver solver(problem);
  const auto stages = problem.inflow->trim_stages();
  if (stages.empty() || !trim.active()) return trim_rotor(solver, trim, monitor);
  std::vector<std::string> reports;
  TrimStart start;
  bool have_start = false;
  for (const auto& model : stages) {
    RotorProblem p = problem;
    p.inflow = model;
    RotorSolver stage(std::move(p));
    RotorSolution s = trim_rotor(stage, trim, monitor, have_start ? &start : nullptr);
    reports.push_back(stage_report(model->name(), s.trim));
    if (s.trim.status != SolverStatus::converged) {
      // Stopped at this stage: reported as such (the solution is the stage's).
      s.trim.stages = reports;
      s.trim.message = stage_label(model->name()) + " stage of the trim failed: " + s.trim.message;
      return s;
    }
    start = {stage.point(), s.trim.jacobian};
    have_start = true;
  }
  // Last stage: the inflow model of the problem, from the previous stage's controls and D.
  RotorSolution s = trim_rotor(solver, trim, monitor, &start);
  reports.push_back(stage_report(problem.inflow->name(), s.trim));
  s.trim.stages = reports;
  return s;
}

}  // namespace

TrimProblem wind_tunnel_problem(const WindTunnelTrim& trim, double sigma) {
  TrimProblem p;
  const auto n = static_cast<Eigen::Index>(trim.targets.size());
  p.target_values.resize(n);
  p.residual_scale.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& t = trim.targets[static_cast<std::size_t>(i)];
    p.targets.push_back(to_string(t.target));
    p.target_values[i] = t.value;
    p.residual_scale[i] = residual_scale(t.target, sigma);
  }
  for (const auto v : trim.variables) p.variables.push_back(to_string(v));
  p.settings = trim.settings;
  return p;
}

double trim_measure(TrimTarget t, const RotorSolver& solver) {
  const auto& L = solver.mean_loads();
  const double sigma = solver.model().sigma;
  const double a = solver.point().shaft_angle;
  const double ys = solver.model().rotation == rotor::Rotation::clockwise ? -1.0 : 1.0;
  switch (t) {
    case TrimTarget::CT: return L.CT;
    case TrimTarget::CT_over_sigma: return L.CT / sigma;
    case TrimTarget::CP:
    case TrimTarget::CQ: return L.CQ;
    case TrimTarget::CP_over_sigma: return L.CQ / sigma;
    case TrimTarget::beta0_deg: return L.beta0 / deg;
    case TrimTarget::beta1c_deg: return L.beta1c / deg;
    case TrimTarget::beta1s_deg: return L.beta1s / deg;
    case TrimTarget::CX_over_sigma: return -(L.CT * std::sin(a) + L.CH * std::cos(a)) / sigma;
    case TrimTarget::CMx_over_sigma: return ys * L.CMx / sigma;
    case TrimTarget::CMy_over_sigma: return L.CMy / sigma;
  }
  return 0.0;
}

RotorSolution trim_rotor(RotorSolver& solver, const WindTunnelTrim& trim, const Monitor& monitor,
                         const TrimStart* start) {
  const OperatingPoint op = start ? start->point : solver.initial_point();
  if (!trim.active()) {
    solver.solve(op, monitor);
    auto s = solver.solution();
    s.trim.status = s.info.status;
    return s;
  }
  RotorTrimSystem system(solver, trim, op);
  const TrimInfo info = newton_trim(wind_tunnel_problem(trim, solver.model().sigma), system,
                                    monitor, start ? &start->jacobian : nullptr);
  auto s = solver.solution();
  s.trim = info;
  return s;
}

RotorSolution solve_rotor(const RotorProblem& problem, const WindTunnelTrim& trim, bool trimmed,
                          const Monitor& monitor) {
  const WindTunnelTrim none{{}, {}, trim.settings};
  RotorSolution s = solve_staged(problem, trimmed ? trim : none, monitor);
  if (!trimmed || !problem.elastic || !problem.follow_trim || !trim.active() ||
      !problem.modes_at)
    return s;
  // The modes at the trimmed collective (they turn with the pitch), then the trim again from
  // the last controls; until the collective settles within the tolerance, at most 3 times.
  double at = problem.modes_collective;
  if (s.trim.stages.empty())
    s.trim.stages.push_back("modes at collective " + std::to_string(at / deg) + " deg: " +
                            to_string(s.trim.status) + " in " +
                            std::to_string(s.trim.iterations) + " iterations");
  for (int pass = 0; pass < 3 && s.trim.status == SolverStatus::converged; ++pass) {
    if (std::abs(s.collective - at) < problem.follow_trim_tolerance) break;
    RotorProblem again = problem;
    at = s.collective;
    again.elastic = problem.modes_at(at);
    again.modes_collective = at;
    again.initial.controls = {s.collective, s.cyclic_cos, s.cyclic_sin};
    again.initial.shaft_angle = s.shaft_angle;
    auto stages = s.trim.stages;
    s = solve_staged(again, trim, monitor);
    stages.push_back("modes at collective " + std::to_string(at / deg) + " deg: " +
                     to_string(s.trim.status) + " in " + std::to_string(s.trim.iterations) +
                     " iterations");
    s.trim.stages = stages;
  }
  return s;
}

}  // namespace rotorcraft::solvers
