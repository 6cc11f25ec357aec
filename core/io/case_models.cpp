#include "core/io/case_models.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <utility>

#include "base/error.hpp"
#include "core/inflow/inflow_model.hpp"
#include "core/io/case_modes.hpp"

namespace rotorcraft::io {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

double twist_tip_minus_root_deg(const Blade& b) {
  return b.twist_is_linear ? b.twist_deg(0.0) : b.twist_deg(1.0) - b.twist_deg(0.0);
}

// The elastic blade in its modes at a collective (rad), seed units (core/rotor/elastic_blade.hpp).
rotor::ModalBlade elastic_blade(const Case& c, const rotor::RotorModel& model,
                                const structure::BladeStructure& b, double collective) {
  const auto& mi = c.rotor.blade.modes;
  const auto& hub = c.rotor.hub;
  const auto o = bending_options(c, collective);
  rotor::ModalBlade modes = rotor::modal_blade(model, b, o, mi.bending);
  rotor::TwistOptions twist;
  twist.torsion = torsion_options(c);
  twist.count = mi.torsion;
  twist.control_damping = hub.control_damping;
  twist.pitch_coupling = mi.pitch_coupling;
  twist.polar_inertia_given = !c.rotor.blade.structure.polar_inertia.empty();
  rotor::add_twist(modes, model, b, twist);
  modes.precone = model.precone;
  modes.torque_offset = hub.torque_offset_over_R;
  modes.undersling = hub.undersling_over_R;
  modes.droop = hub.droop_deg * deg;
  modes.sweep = hub.sweep_deg * deg;
  modes.gravity = mi.gravity ? model.gravity / (model.omega * model.omega * model.radius) : 0.0;
  if (is_set(hub.lag_damper_limit))
    modes.lag_damper_limit = hub.lag_damper_limit /
                             (model.density * std::pow(model.omega * model.radius, 2) *
                              std::pow(model.radius, 3));
  return modes;
}

inflow::InflowSettings inflow_settings(const Case& c, const rotor::RotorModel& m) {
  inflow::InflowSettings s;
  auto& mo = s.momentum;
  mo.momentum.kappa_hover = c.inflow.kappa_hover;
  mo.momentum.vortex_ring_curve = c.inflow.vortex_ring == inflow::VortexRing::empirical;
  mo.momentum.kappa_forward = c.inflow.kappa_forward;
  mo.momentum.height_over_R = is_set(c.operating.height_over_R) ? c.operating.height_over_R : NAN;
  mo.linear.f_x = c.inflow.f_x;
  mo.linear.f_y = c.inflow.f_y;
  mo.linear.f_m = c.inflow.f_m;
  mo.thrust_lag = c.inflow.thrust_lag;
  mo.max_iterations = c.inflow.max_iterations;
  mo.tolerance = c.solution.tolerance;

  const Wake& w = c.inflow.wake;
  auto& v = s.wake;
  v.options = w;
  v.geometry_name = to_string(w.geometry);
  v.tip_radius = is_set(w.tip_vortex_radius) ? w.tip_vortex_radius : m.tip_loss;
  v.near_steps =
      static_cast<int>(std::lround(w.near_wake_deg / (360.0 / c.solution.azimuth_steps)));
  v.rollup_age = w.rollup_deg * pi / 180.0;
  v.core_growth_given = is_set(w.core_growth_deg);
  v.core_growth_age = v.core_growth_given ? w.core_growth_deg * pi / 180.0 : 0.0;
  v.core_growth_increment = w.core_growth_increment_deg * pi / 180.0;
  v.twist_deg = twist_tip_minus_root_deg(c.rotor.blade);
  v.tolerance = c.solution.tolerance;
  v.relaxation.max_iterations = w.free_iterations;
  v.relaxation.relaxation = is_set(w.free_relaxation) ? w.free_relaxation : 0.5;
  v.relaxation.tolerance = w.free_tolerance;
  v.relaxation.free_turns = w.free_turns;
  v.relaxation.anderson_depth = w.free_anderson_depth;
  auto& a = v.age_integration;
  a.max_iterations = w.free_iterations;
  a.relaxation = is_set(w.free_relaxation) ? w.free_relaxation : 1.0;
  a.tolerance = w.free_tolerance;
  a.free_turns = w.free_turns;
  a.near_radius = w.near_radius_over_R;
  a.boundary_update_deg = w.boundary_update_deg;
  a.side_update_deg = w.side_update_deg;
  a.general_update_deg = w.general_update_deg;
  return s;
}

solvers::WindTunnelTrim wind_tunnel_trim(const Trim& t) {
  solvers::WindTunnelTrim out;
  if (t.type == TrimType::wind_tunnel) {
    out.targets = t.targets;
    out.variables = t.variables;
  }
  auto& s = out.settings;
  s.relaxation = t.relaxation;
  s.tolerance = t.tolerance;
  s.max_iterations = t.max_iterations;
  s.jacobian_step = t.jacobian_step_deg * deg;
  s.max_step = t.max_step_deg * deg;
  s.jacobian_update_every = t.jacobian_update_every;
  s.variable_limit = t.max_variable_deg * deg;
  return out;
}

// The modes of the elastic blade, computed once per collective and shared by every solver and
// stage that uses them (thread-safe: sweeps may translate and solve concurrently).
class ModesCache {
 public:
  ModesCache(const Case& c, std::shared_ptr<const rotor::RotorModel> model)
      : case_(c), model_(std::move(model)), structure_(blade_structure(case_)) {}
  std::shared_ptr<const rotor::ModalBlade> at(double collective) {
    std::lock_guard lock(mutex_);
    auto& slot = modes_[collective];
    if (!slot)
      slot = std::make_shared<const rotor::ModalBlade>(
          elastic_blade(case_, *model_, structure_, collective));
    return slot;
  }

 private:
  Case case_;
  std::shared_ptr<const rotor::RotorModel> model_;
  structure::BladeStructure structure_;
  std::mutex mutex_;
  std::map<double, std::shared_ptr<const rotor::ModalBlade>> modes_;
};

solvers::RotorProblem rotor_problem(const Case& c) {
  solvers::RotorProblem p;
  p.name = c.name;
  auto model = std::make_shared<const rotor::RotorModel>(rotor_model(c));
  p.rotor = model;
  const auto& m = *model;
  if (c.rotor.blade.structure.given()) {
    // The rotating modes at the case's rotor speed and initial collective (the seed computes
    // them once, for the collective and twist given).
    const auto& mi = c.rotor.blade.modes;
    p.modes_collective =
        (is_set(mi.collective_deg) ? mi.collective_deg : c.controls.collective_deg) * deg;
    auto cache = std::make_shared<ModesCache>(c, model);
    p.elastic = cache->at(p.modes_collective);
    p.modes_at = [cache](double collective) { return cache->at(collective); };
    p.follow_trim = mi.follow_trim;
    p.follow_trim_tolerance = mi.follow_trim_tolerance_deg * deg;
  }
  auto& hb = p.harmonic_balance;
  hb.azimuth_steps = c.solution.azimuth_steps;
  hb.harmonics = c.solution.harmonics;
  hb.tolerance = c.solution.tolerance;
  hb.max_revolutions = c.solution.max_revolutions;
  const auto& o = c.operating;
  p.mu = is_set(o.speed) ? o.speed / m.tip_speed : o.advance_ratio;
  p.climb = is_set(o.climb_speed) ? o.climb_speed / m.tip_speed : o.climb_ratio;
  // Body rates to the rotor's shaft axes (x aft, y toward psi = 90): pitch q about y; roll p
  // about the forward axis, -x. A clockwise rotor works in the mirrored frame (y -> -y), where
  // an angular velocity's x component changes sign.
  const double rate = deg / m.omega;
  const double mirror = m.rotation == Rotation::clockwise ? -1.0 : 1.0;
  p.hub_rate_x = -mirror * o.roll_rate_deg_s * rate;
  p.hub_rate_y = o.pitch_rate_deg_s * rate;
  p.initial.controls.theta0 = c.controls.collective_deg * deg;
  p.initial.controls.theta1c = c.controls.cyclic_cos_deg * deg;
  p.initial.controls.theta1s = c.controls.cyclic_sin_deg * deg;
  p.initial.shaft_angle = o.shaft_angle_deg * deg;
  p.inflow = inflow::make_inflow_model(to_string(c.inflow.model), inflow_settings(c, m));
  return p;
}

// The installation in analysis units: position / the reference length (m), angles in rad.
solvers::RotorInstallation installation(const Installation& in, double reference_length) {
  solvers::RotorInstallation out;
  out.x = in.position[0] / reference_length;
  out.y = in.position[1] / reference_length;
  out.z = in.position[2] / reference_length;
  out.shaft_tilt = in.shaft_tilt_deg * deg;
  out.shaft_cant = in.shaft_cant_deg * deg;
  out.speed_ratio = in.speed_ratio;
  return out;
}

// The problems of the case's rotors, in order: `rotor`, or each element of `rotors` seen as the
// one-rotor case (a copy of the case with `rotor` replaced by that element), so that
// rotor_problem() reads every rotor the same way. The aircraft's reference length is the first
// rotor's radius.
std::vector<solvers::RotorProblem> rotor_problems(const Case& c) {
  std::vector<solvers::RotorProblem> out;
  if (c.rotors.empty()) {
    out.push_back(rotor_problem(c));
    out.back().installation = installation(c.rotor.installation, c.rotor.radius);
    return out;
  }
  const double reference_length = c.rotors.front().radius;
  for (const Rotor& r : c.rotors) {
    Case one = c;
    one.rotors.clear();
    one.rotor = r;
    out.push_back(rotor_problem(one));
    out.back().installation = installation(r.installation, reference_length);
  }
  return out;
}

}  // namespace

CaseModels case_models(const Case& c) {
  validate(c);
  CaseModels out;
  out.rotors = rotor_problems(c);
  out.trim = wind_tunnel_trim(c.trim);
  return out;
}

solvers::RotorSolution solve_case(const Case& c, bool trim, const Monitor& monitor) {
  if (c.trim.type == TrimType::free_flight)
    throw InputError("trim.type", "free_flight",
                     "a free-flight case is an aircraft: solve it with the aircraft analysis "
                     "(rc.trim in Python, solve_aircraft_case in C++)");
  const CaseModels models = case_models(c);
  if (models.rotors.size() > 1)
    throw InputError("rotors", std::to_string(models.rotors.size()) + " rotors",
                     "several rotors are solved together as an aircraft: set trim.type: "
                     "free_flight and give aircraft.mass");
  return solvers::solve_rotor(models.rotors.front(), models.trim, trim, monitor);
}

}  // namespace rotorcraft::io
