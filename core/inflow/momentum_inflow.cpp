#include "core/inflow/momentum_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rotorcraft::inflow {

void MomentumInflow::start(const RotorCoupling& rotor, InflowState& state) const {
  if (state.started) return;
  // Initial thrust from blade-element / momentum theory for uniform linear lift
  // (C_T = sigma a / 2 (theta_.75 / 3 - lambda / 2), fixed point in lambda).
  const auto& m = rotor.model();
  const auto& f = rotor.flight();
  const double a = m.lock_lift_slope;
  double twist75 = 0;
  for (const auto& p : m.points)
    if (p.lifting && std::abs(p.r - 0.75) < 0.2) twist75 = p.twist;  // near 0.75
  const double th75 = rotor.controls().theta0 + twist75;
  double CT = 0;
  for (int it = 0; it < 50; ++it) {
    const auto mi = momentum_inflow(CT, std::abs(f.mu_x), f.mu_z, settings_.momentum);
    const double CT_new = m.sigma * a / 2.0 * (th75 / 3.0 - mi.lambda / 2.0);
    CT = 0.5 * CT + 0.5 * CT_new;
  }
  state.CT_used = CT;
  state.CMx_used = state.CMy_used = 0.0;
  state.started = true;
}

rotor::InflowField MomentumInflow::field(const InflowState& state,
                                         const rotor::FlightCondition& f) const {
  const double mu = std::hypot(f.mu_x, f.mu_y);
  const auto m = momentum_inflow(state.CT_used, mu, f.mu_z, settings_.momentum);
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  in.lambda_i = m.lambda_i;
  return in;
}

double MomentumInflow::thrust_lag(const RotorCoupling& rotor, double CT) const {
  if (!std::isnan(settings_.thrust_lag)) return settings_.thrust_lag;
  // Lift deficiency C = (1 + sigma a / 4 d lambda / d C_T)^-1 (Part II section 2.1).
  const auto& f = rotor.flight();
  const auto& m = rotor.model();
  const double mu = std::hypot(f.mu_x, f.mu_y);
  const double slope = momentum_inflow_slope(std::max(std::abs(CT), 1e-4), mu, f.mu_z,
                                             settings_.momentum);
  const double C = 1.0 / (1.0 + m.sigma * m.lock_lift_slope / 4.0 * std::abs(slope));
  return std::clamp(C, 0.05, 1.0);
}

void MomentumInflow::iterate(RotorCoupling& rotor, InflowState& state, const Monitor& monitor,
                             SolveInfo& info) const {
  const double sigma = rotor.model().sigma;
  const auto& f = rotor.flight();
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    const auto hb = rotor.solve_motion(field(state, f), monitor);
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
    const auto& loads = rotor.loads();
    const double dT = loads.CT - state.CT_used;
    const double dMx = loads.CMx_aero - state.CMx_used;
    const double dMy = loads.CMy_aero - state.CMy_used;
    const double res = std::sqrt(dT * dT + 8.0 * (dMx * dMx + dMy * dMy)) / sigma;
    info.inflow_residual = res;
    info.inflow_history.push_back(res);
    if (!std::isfinite(res)) {
      info.status = SolverStatus::diverged;
      info.message = "inflow iteration produced a non-finite thrust";
      break;
    }
    if (res < settings_.tolerance && hb.status == SolverStatus::converged) {
      info.status = SolverStatus::converged;
      break;
    }
    const double lag = thrust_lag(rotor, state.CT_used);
    state.CT_used += lag * dT;
    state.CMx_used += lag * dMx;
    state.CMy_used += lag * dMy;
    if (monitor.stop_requested()) {
      info.status = SolverStatus::interrupted;
      info.message = "interrupted";
      break;
    }
  }
}

SolveInfo MomentumInflow::solve(RotorCoupling& rotor, InflowState& state,
                                const Monitor& monitor) const {
  start(rotor, state);
  SolveInfo info;
  info.status = SolverStatus::max_iterations;
  iterate(rotor, state, monitor, info);
  if (info.status == SolverStatus::max_iterations && info.message.empty()) {
    info.message = "inflow (thrust) iteration did not converge in inflow.max_iterations = " +
                   std::to_string(settings_.max_iterations) + " iterations";
  }
  return info;
}

}  // namespace rotorcraft::inflow
