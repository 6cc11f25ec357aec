#include "core/io/case_stability.hpp"

#include <numbers>
#include <sstream>

#include "base/error.hpp"
#include "core/io/case_models.hpp"
#include "core/stability/drive_system.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/trim.hpp"

namespace rotorcraft::io {
namespace {

// The rotor of a case with blade variation v applied (the hub properties it gives).
Case with_variation(const Case& c, const rotor::BladeVariationOptions& v) {
  Case out = c;
  Hub& h = out.rotor.hub;
  if (is_set(v.flap_spring)) {
    h.flap_spring = v.flap_spring;
    h.flap_frequency_per_rev = unset;
  }
  if (is_set(v.flap_frequency_per_rev)) h.flap_frequency_per_rev = v.flap_frequency_per_rev;
  if (is_set(v.lag_spring)) {
    h.lag_spring = v.lag_spring;
    h.lag_frequency_per_rev = unset;
  }
  if (is_set(v.lag_frequency_per_rev)) h.lag_frequency_per_rev = v.lag_frequency_per_rev;
  if (is_set(v.lag_damper)) h.lag_damper = v.lag_damper;
  if (is_set(v.delta3_deg)) h.delta3_deg = v.delta3_deg;
  if (is_set(v.control_stiffness)) h.control_stiffness = v.control_stiffness;
  if (is_set(v.control_damping)) h.control_damping = v.control_damping;
  if (is_set(v.lock_number)) out.rotor.blade.lock_number = v.lock_number;
  out.rotor.blade_variations.clear();
  return out;
}

// The periodic motion of blade b at its condition (harmonic balance, from rest). Returns the
// status; the harmonics go into b.trim.
SolverStatus solve_blade(stability::StabilityBlade& b,
                         const solvers::HarmonicBalanceOptions& options, const Monitor& monitor) {
  auto comp = stability::blade_component(b);
  comp->set_condition(b.trim.condition);
  solvers::HarmonicBalance hb(*comp, options);
  const auto r = hb.solve(monitor);
  b.trim.harmonics = hb.coefficients().topRows(comp->dof_count());
  return r.status;
}

// The model without air loads (a mechanical-only analysis): a linear section of zero lift slope
// and drag.
std::shared_ptr<const rotor::RotorModel> without_air_loads(const rotor::RotorModel& model) {
  auto m = std::make_shared<rotor::RotorModel>(model);
  m->section_model = rotor::SectionModel::linear;
  m->linear_lift_slope = 0.0;
  m->linear_drag = 0.0;
  return m;
}

std::string trim_report(const solvers::RotorSolution& s) {
  std::ostringstream m;
  m << "the trim did not converge (trim " << to_string(s.trim.status) << " after "
    << s.trim.iterations << " iterations";
  if (s.trim.residuals.size()) {
    m << ", residuals";
    for (Eigen::Index i = 0; i < s.trim.residuals.size(); ++i) m << " " << s.trim.residuals[i];
  }
  m << "; motion " << to_string(s.info.status) << ", residual " << s.info.motion_residual
    << "): no linearisation about it";
  if (!s.trim.message.empty()) m << " (" << s.trim.message << ")";
  return m.str();
}

}  // namespace

CaseStability stability_problem(const Case& c, const Monitor& monitor) {
  const CaseModels models = case_models(c);  // validates
  if (models.rotors.size() > 1)
    throw InputError("rotors", std::to_string(models.rotors.size()) + " rotors",
                     "the stability analysis of several rotors needs the aircraft model, not "
                     "available yet: give one rotor");
  const solvers::RotorProblem& rp = models.rotors.front();
  const Rotor& rotor = case_rotors(c).front().rotor;
  CaseStability out;
  stability::StabilityProblem& p = out.problem;
  p.name = c.name;
  p.options = c.stability;
  const rotor::RotorModel& model = *rp.rotor;
  p.omega = model.omega;
  p.support = stability::support_model(c.support, model.density, model.radius, model.omega);
  if (c.drive_train.enabled) {
    const double rE = is_set(c.drive_train.engine_gear_ratio) ? c.drive_train.engine_gear_ratio
                      : is_set(c.aircraft.engine_gear_ratio) ? c.aircraft.engine_gear_ratio
                                                             : 1.0;
    stability::add_drive_train(p.support, c.drive_train, rE, model.density, model.radius,
                               model.omega);
  }
  const int N = model.blades;

  stability::StabilityBlade nominal;
  if (c.stability.aerodynamics) {
    const solvers::RotorSolution s =
        solvers::solve_rotor(rp, models.trim, models.trim.active(), monitor);
    if (s.trim.status != SolverStatus::converged || s.info.status != SolverStatus::converged) {
      out.status = "trim_failed";
      out.message = trim_report(s);
      return out;
    }
    // Free flight: the steady hub force in the blade linearisation's units (the blades' sum:
    // pi times the rotor coefficients, rotor_solver.cpp).
    p.support.steady_force =
        std::numbers::pi * Eigen::Vector3d(s.hub.CH, s.hub.CY, s.hub.CT);
    nominal.model = s.periodic.model;
    nominal.modes = s.periodic.modes;
    nominal.trim = {s.periodic.condition, s.periodic.harmonics};
    if (c.stability.inflow_dynamics != stability::InflowDynamicsModel::off) {
      stability::InflowDynamicsInput in;
      in.CT = s.hub.CT;
      in.mu_x = s.periodic.condition.flight.mu_x;
      in.mu_y = s.periodic.condition.flight.mu_y;
      in.lambda = s.lambda_mean;
      in.lambda_i = s.lambda_i_mean;
      in.kappa_x = s.kappa_x;
      in.kappa_y = s.kappa_y;
      in.height = is_set(c.operating.height_over_R) ? c.operating.height_over_R : INFINITY;
      p.inflow = stability::inflow_dynamics(c.stability.inflow_dynamics, in);
    }
  } else {
    // Mechanical only: the blade without air loads (a linear section of zero lift slope and
    // drag), its periodic motion at the case's controls, no inflow states.
    nominal.model = without_air_loads(model);
    nominal.modes = rp.elastic;
    rotor::BladeCondition cond;
    cond.controls = rp.initial.controls;
    cond.flight.shaft_angle = rp.initial.shaft_angle;
    nominal.trim.condition = cond;
    if (solve_blade(nominal, rp.harmonic_balance, monitor) != SolverStatus::converged) {
      out.status = "trim_failed";
      out.message = "the blade's periodic motion without air loads did not converge";
      return out;
    }
  }
  p.blades.assign(static_cast<std::size_t>(N), nominal);
  p.identical = rotor.blade_variations.empty();
  for (const auto& v : rotor.blade_variations) {
    // A dissimilar blade: its own model (and modes), its own periodic motion at the trim's
    // condition (controls, flight, inflow field).
    const CaseModels vm = case_models(with_variation(c, v));
    const solvers::RotorProblem& vp = vm.rotors.front();
    stability::StabilityBlade b;
    b.model = c.stability.aerodynamics ? vp.rotor : without_air_loads(*vp.rotor);
    b.modes = vp.elastic && vp.follow_trim && vp.modes_at
                  ? vp.modes_at(nominal.trim.condition.controls.theta0)
                  : vp.elastic;
    b.trim.condition = nominal.trim.condition;
    b.trim.condition.controls.theta0 += v.pitch_offset_deg * std::numbers::pi / 180.0;
    if (solve_blade(b, vp.harmonic_balance, monitor) != SolverStatus::converged) {
      out.status = "trim_failed";
      out.message = "the periodic motion of blade " + std::to_string(v.blade) +
                    " (rotor.blade_variations) at the trim did not converge";
      return out;
    }
    p.blades[static_cast<std::size_t>(v.blade - 1)] = b;
  }
  return out;
}

stability::StabilityResult stability_case(const Case& c, const Monitor& monitor) {
  const CaseStability cs = stability_problem(c, monitor);
  if (cs.status != "converged") {
    stability::StabilityResult r;
    r.status = cs.status;
    r.message = cs.message;
    return r;
  }
  return stability::analyse_stability(cs.problem, monitor);
}

}  // namespace rotorcraft::io
