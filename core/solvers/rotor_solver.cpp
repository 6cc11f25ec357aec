#include "core/solvers/rotor_solver.hpp"

#include "base/error.hpp"
#include "core/rotor/elastic_blade.hpp"
#include "core/structure/case_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorcraft::solvers {
namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
}  // namespace

RotorSolver::RotorSolver(const io::Case& c) : case_(c) {
  model_ = std::make_unique<rotor::RotorModel>(rotor::build_rotor_model(case_));
  if (c.rotor.blade.structure.given()) {
    // Elastic blade: the rotating modes at the case's rotor speed and initial collective (the
    // seed computes them once, for the collective and twist given).
    const structure::BladeStructure b = structure::blade_structure(case_);
    const auto& mi = case_.rotor.blade.modes;
    const double collective =
        (io::is_set(mi.collective_deg) ? mi.collective_deg : case_.controls.collective_deg) * deg;
    const auto o = structure::bending_options(case_, collective);
    rotor::ModalBlade modes = rotor::modal_blade(*model_, b, o, case_.rotor.blade.modes.bending);
    rotor::TwistOptions twist;
    twist.torsion = structure::torsion_options(case_);
    twist.count = mi.torsion;
    twist.control_damping = case_.rotor.hub.control_damping;
    twist.pitch_coupling = mi.pitch_coupling;
    twist.polar_inertia_given = !case_.rotor.blade.structure.polar_inertia.empty();
    rotor::add_twist(modes, *model_, b, twist);
    modes.precone = model_->precone;
    const auto& hub = case_.rotor.hub;
    modes.torque_offset = hub.torque_offset_over_R;
    modes.undersling = hub.undersling_over_R;
    modes.droop = hub.droop_deg * deg;
    modes.sweep = hub.sweep_deg * deg;
    modes.gravity = mi.gravity ? model_->gravity / (model_->omega * model_->omega * model_->radius)
                               : 0.0;
    if (io::is_set(case_.rotor.hub.lag_damper_limit))
      modes.lag_damper_limit = case_.rotor.hub.lag_damper_limit /
                               (model_->density * std::pow(model_->omega * model_->radius, 2) *
                                std::pow(model_->radius, 3));
    blade_ = std::make_unique<rotor::ElasticBladeComponent>(*model_, std::move(modes));
  } else {
    blade_ = std::make_unique<rotor::RigidBladeComponent>(*model_);
  }
  HarmonicBalanceOptions hbo;
  hbo.azimuth_steps = c.solution.azimuth_steps;
  hbo.harmonics = c.solution.harmonics;
  hbo.tolerance = c.solution.tolerance;
  hbo.max_revolutions = c.solution.max_revolutions;
  hb_ = std::make_unique<HarmonicBalance>(*blade_, hbo);
  momentum_.kappa_hover = c.inflow.kappa_hover;
  momentum_.kappa_forward = c.inflow.kappa_forward;
  momentum_.height_over_R = io::is_set(c.operating.height_over_R) ? c.operating.height_over_R
                                                                  : NAN;
  linear_.f_x = c.inflow.f_x;
  linear_.f_y = c.inflow.f_y;
  linear_.f_m = c.inflow.f_m;
  point_ = initial_point();
}

OperatingPoint RotorSolver::initial_point() const {
  OperatingPoint op;
  op.controls.theta0 = case_.controls.collective_deg * deg;
  op.controls.theta1c = case_.controls.cyclic_cos_deg * deg;
  op.controls.theta1s = case_.controls.cyclic_sin_deg * deg;
  op.shaft_angle = case_.operating.shaft_angle_deg * deg;
  return op;
}

rotor::FlightCondition RotorSolver::flight(double alpha) const {
  const auto& o = case_.operating;
  const double mu = io::is_set(o.speed) ? o.speed / model_->tip_speed : o.advance_ratio;
  const double lc = io::is_set(o.climb_speed) ? o.climb_speed / model_->tip_speed : o.climb_ratio;
  // Air velocity (mu aft, lambda_c down) resolved in shaft axes tilted aft by alpha.
  rotor::FlightCondition f;
  f.mu_x = mu * std::cos(alpha) + lc * std::sin(alpha);
  f.mu_z = -mu * std::sin(alpha) + lc * std::cos(alpha);
  f.shaft_angle = alpha;
  // Body rates to the rotor's shaft axes (x aft, y toward psi = 90): pitch q about y; roll p
  // about the forward axis, -x. A clockwise rotor works in the mirrored frame (y -> -y), where
  // an angular velocity's x component changes sign.
  const double rate = deg / model_->omega;
  const double mirror = model_->rotation == io::Rotation::clockwise ? -1.0 : 1.0;
  f.hub_rate_x = -mirror * o.roll_rate_deg_s * rate;
  f.hub_rate_y = o.pitch_rate_deg_s * rate;
  return f;
}

rotor::InflowField RotorSolver::inflow_from(double CT, double CMx, double CMy,
                                            const rotor::FlightCondition& f) const {
  const double mu = std::hypot(f.mu_x, f.mu_y);
  const auto m = inflow::momentum_inflow(CT, mu, f.mu_z, momentum_);
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  in.lambda_i = m.lambda_i;
  if (case_.inflow.model == io::InflowModel::linear) {
    inflow::linear_inflow_gradients(f.mu_x, f.mu_y, m.lambda, CT, CMx, CMy, linear_, in.kappa_x,
                                    in.kappa_y);
  }
  return in;
}

double RotorSolver::thrust_lag(double CT, const rotor::FlightCondition& f) const {
  if (io::is_set(case_.inflow.thrust_lag)) return case_.inflow.thrust_lag;
  // Lift deficiency C = (1 + sigma a / 4 d lambda / d C_T)^-1 (Part II section 2.1).
  const double mu = std::hypot(f.mu_x, f.mu_y);
  const double slope = inflow::momentum_inflow_slope(std::max(std::abs(CT), 1e-4), mu, f.mu_z,
                                                     momentum_);
  const double C = 1.0 / (1.0 + model_->sigma * model_->lock_lift_slope / 4.0 * std::abs(slope));
  return std::clamp(C, 0.05, 1.0);
}

rotor::RootLoads RotorSolver::root_loads_at(double psi,
                                            std::vector<aero::SectionLoads>& sec) const {
  const int n = blade_->dof_count();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  hb_->evaluate(psi, q, qd, qdd);
  const auto motion = blade_->motion(q, qd, qdd);
  blade_->sections(psi, motion, sec);
  return blade_->root_loads(psi, motion, sec);
}

MeanLoads RotorSolver::compute_mean_loads() const {
  // Mean hub reactions = N x the azimuthal mean of one blade's root loads (exact for periodic
  // motion evaluated on the J points), divided by pi for rotor coefficients.
  MeanLoads L;
  const int J = hb_->azimuth_steps();
  std::vector<aero::SectionLoads> sec(model_->points.size());
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero(),
                  Ma = Eigen::Vector3d::Zero();
  for (int j = 0; j < J; ++j) {
    const auto r = root_loads_at(hb_->azimuth(j), sec);
    F += r.force;
    M += r.moment;
    Ma += r.aero_moment;
  }
  const double k = model_->blades / (pi * J);
  L.CH = k * F.x();
  L.CY = k * F.y();
  L.CT = k * F.z();
  L.CMx = k * M.x();
  L.CMy = k * M.y();
  L.CQ = -k * M.z();
  L.CMx_aero = k * Ma.x();
  L.CMy_aero = k * Ma.y();
  // Flap harmonics of beta = c . q (the rigid blade's flap degree of freedom, or the elastic
  // blade's tip deflection over its arm).
  const Eigen::VectorXcd b = hb_->coefficients().transpose() * blade_->flap_combination();
  const double offset = blade_->flap_offset();
  L.beta0 = b(0).real() + offset;
  L.beta1c = 2.0 * b(1).real();
  L.beta1s = -2.0 * b(1).imag();
  return L;
}

SolveInfo RotorSolver::solve(const OperatingPoint& op, const Monitor& monitor) {
  point_ = op;
  SolveInfo info;
  const auto f = flight(op.shaft_angle);
  const double sigma = model_->sigma;
  if (!started_) {
    // Initial thrust from blade-element / momentum theory for uniform linear lift
    // (C_T = sigma a / 2 (theta_.75 / 3 - lambda / 2), fixed point in lambda).
    const double a = model_->lock_lift_slope;
    double twist75 = 0;
    for (const auto& p : model_->points)
      if (p.lifting && std::abs(p.r - 0.75) < 0.2) twist75 = p.twist;  // near 0.75
    const double th75 = op.controls.theta0 + twist75;
    double CT = 0;
    for (int it = 0; it < 50; ++it) {
      const auto m = inflow::momentum_inflow(CT, std::abs(f.mu_x), f.mu_z, momentum_);
      const double CT_new = sigma * a / 2.0 * (th75 / 3.0 - m.lambda / 2.0);
      CT = 0.5 * CT + 0.5 * CT_new;
    }
    CT_used_ = CT;
    CMx_used_ = CMy_used_ = 0.0;
    started_ = true;
  }
  const double tol = case_.solution.tolerance;
  const int max_it = case_.inflow.max_iterations;
  const bool wake_model = case_.inflow.model == io::InflowModel::prescribed_wake ||
                          case_.inflow.model == io::InflowModel::free_wake;
  info.status = SolverStatus::max_iterations;
  // With a vortex wake, momentum inflow is the first stage (seed Part II section 2: uniform,
  // then prescribed wake); later solves start from the wake solution directly.
  for (int it = 1; it <= (wake_model && wake_ ? 0 : max_it); ++it) {
    blade_->set_condition(f, op.controls, inflow_from(CT_used_, CMx_used_, CMy_used_, f));
    const auto hb = hb_->solve(monitor);
    info.revolutions += hb.revolutions;
    info.motion_residual = hb.residual;
    info.motion_history.insert(info.motion_history.end(), hb.history.begin(), hb.history.end());
    info.inflow_iterations = it;
    if (hb.status == SolverStatus::diverged || hb.status == SolverStatus::interrupted) {
      info.status = hb.status;
      info.message = hb.status == SolverStatus::diverged ? "blade motion diverged"
                                                         : "interrupted";
      break;
    }
    loads_ = compute_mean_loads();
    const double dT = loads_.CT - CT_used_;
    const double dMx = loads_.CMx_aero - CMx_used_;
    const double dMy = loads_.CMy_aero - CMy_used_;
    const double res = std::sqrt(dT * dT + 8.0 * (dMx * dMx + dMy * dMy)) / sigma;
    info.inflow_residual = res;
    info.inflow_history.push_back(res);
    if (!std::isfinite(res)) {
      info.status = SolverStatus::diverged;
      info.message = "inflow iteration produced a non-finite thrust";
      break;
    }
    if (res < tol && hb.status == SolverStatus::converged) {
      info.status = SolverStatus::converged;
      break;
    }
    const double lag = thrust_lag(CT_used_, f);
    CT_used_ += lag * dT;
    CMx_used_ += lag * dMx;
    CMy_used_ += lag * dMy;
    if (monitor.stop_requested()) {
      info.status = SolverStatus::interrupted;
      info.message = "interrupted";
      break;
    }
  }
  if (info.status == SolverStatus::max_iterations && info.message.empty() && !wake_model) {
    info.message = "inflow (thrust) iteration did not converge in inflow.max_iterations = " +
                   std::to_string(max_it) + " iterations";
  }
  if (wake_model && info.status != SolverStatus::diverged &&
      info.status != SolverStatus::interrupted) {
    info.message.clear();
    solve_wake(f, monitor, info);
  }
  last_info_ = info;
  return info;
}

RotorSolver::State RotorSolver::state() const {
  return {hb_->coefficients(), hb_->last_forcing(), blade_->inflow(), CT_used_, CMx_used_,
          CMy_used_, started_, gamma_used_, wake_};
}

void RotorSolver::set_state(const State& s) {
  hb_->set_state(s.beta, s.last_forcing);
  CT_used_ = s.CT_used;
  CMx_used_ = s.CMx_used;
  CMy_used_ = s.CMy_used;
  started_ = s.started;
  gamma_used_ = s.gamma_used;
  wake_ = s.wake;
}

}  // namespace rotorcraft::solvers
