#include "core/inflow/vortex_wake_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/wake/blade_vortex.hpp"
#include "core/wake/vortex_encounter.hpp"

namespace rotorcraft::inflow {
namespace {
constexpr double pi = std::numbers::pi;

// Scalar fixed point x = g(x) for the wake geometry's inflow and thrust.
struct SecantUpdate {
  double x_prev = NAN, r_prev = NAN;
  double next(double x, double g) {
    const double r = g - x;
    double out = x + 0.5 * r;  // the seed's relaxed update
    if (std::isfinite(x_prev) && std::abs(x - x_prev) > 1e-12 * (1.0 + std::abs(x))) {
      const double slope = (r - r_prev) / (x - x_prev);  // d(residual) / dx, -1 for a constant g
      if (slope < -0.2 && slope > -5.0) out = x - r / slope;
    }
    x_prev = x;
    r_prev = r;
    return out;
  }
};

}  // namespace

// The loading sheet's ring weights (LatticeOptions::sheet_shape) from the bound circulation of
// the present solution at the lifting points, one row per azimuth.
std::vector<double> loading_sheet_shape(const RotorCoupling& rotor, const wake::LatticeOptions& o) {
  const auto& m = rotor.model();
  std::vector<aero::SectionLoads> sec(m.points.size());
  std::vector<rotor::SectionVelocity> vel(m.points.size());
  std::vector<double> r, gamma, shape;
  for (int j = 0; j < rotor.azimuth_steps(); ++j) {
    rotor.sections(j, sec, &vel);
    r.clear();
    gamma.clear();
    for (std::size_t i = 0; i < sec.size(); ++i) {
      if (!m.points[i].lifting) continue;
      r.push_back(m.points[i].r);
      gamma.push_back(0.5 * std::hypot(vel[i].u_T, vel[i].u_P) * m.points[i].chord * sec[i].cl);
    }
    wake::append_loading_sheet_shape(o, r, gamma, shape);
  }
  return shape;
}

double sheet_shape_change(const RotorCoupling& rotor, const wake::LatticeOptions& o) {
  if (o.sheet_shape.empty()) return 0.0;
  const auto shape = loading_sheet_shape(rotor, o);
  double change = 0.0;
  for (std::size_t i = 0; i < shape.size(); ++i)
    change = std::max(change, std::abs(shape[i] - o.sheet_shape[i]));
  return change;
}

int lifting_points(const rotor::RotorModel& m) {
  int M = 0;
  for (const auto& p : m.points) M += p.lifting ? 1 : 0;
  return M;
}

VortexWakeInflow::VortexWakeInflow(const InflowSettings& settings, bool free_geometry)
    : settings_(settings), first_stage_(settings.momentum),
      free_geometry_(free_geometry) {}

wake::PrescribedConstants VortexWakeInflow::tip_constants(const rotor::RotorModel& m, double CT,
                                                          double lambda_i) const {
  const auto& w = settings_.wake;
  wake::PrescribedConstants k;
  switch (w.options.geometry) {
    case wake::WakeGeometry::rigid:
      k = wake::rigid(lambda_i);
      break;
    case wake::WakeGeometry::two_stage:
      k.K1 = !std::isnan(w.options.K1) ? w.options.K1 : w.options.f1 * lambda_i;
      k.K2 = !std::isnan(w.options.K2) ? w.options.K2 : w.options.f2 * lambda_i;
      k.K3 = w.options.K3;
      k.K4 = w.options.K4;
      break;
    case wake::WakeGeometry::landgrebe:
      k = wake::landgrebe_tip(std::max(CT, 1e-6), m.sigma, w.twist_deg);
      break;
    case wake::WakeGeometry::kocurek_tangler:
      k = wake::kocurek_tangler_tip(std::max(CT, 1e-6), m.blades, w.twist_deg);
      // Below the formula's threshold thrust C_T0 (twisted blades at light loading) K2 has no
      // value; the far wake then convects with the mean inflow, as the rigid wake does.
      if (!(k.K2 > 0.0)) k.K2 = std::max(lambda_i, 0.0);
      break;
  }
  return k;
}

wake::PrescribedConstants VortexWakeInflow::sheet_constants(const wake::PrescribedConstants& tip,
                                                            double lambda_i) const {
  const auto& w = settings_.wake;
  wake::PrescribedConstants k = tip;
  if (w.options.geometry != wake::WakeGeometry::two_stage) return k;
  if (!std::isnan(w.options.sheet_K1)) k.K1 = w.options.sheet_K1;
  if (!std::isnan(w.options.sheet_f1)) k.K1 = w.options.sheet_f1 * lambda_i;
  if (!std::isnan(w.options.sheet_K2)) k.K2 = w.options.sheet_K2;
  if (!std::isnan(w.options.sheet_f2)) k.K2 = w.options.sheet_f2 * lambda_i;
  if (!std::isnan(w.options.sheet_K3)) k.K3 = w.options.sheet_K3;
  if (!std::isnan(w.options.sheet_K4)) k.K4 = w.options.sheet_K4;
  return k;
}

double VortexWakeInflow::far_helix_turns(const wake::PrescribedConstants& k,
                                         const rotor::FlightCondition& f) const {
  // Forward flight: the far-wake helices are extended until the wake is about 10 R from the
  // rotor (the extent of the seed's hover far wake), so fewer turns at higher speed, and never
  // more than inflow.wake.far_turns.
  const auto& w = settings_.wake;
  const double per_turn = 2.0 * pi * std::hypot(std::hypot(f.mu_x, f.mu_y), k.K2 + f.mu_z);
  const double needed = std::ceil(10.0 / std::max(per_turn, 1e-6)) - w.options.turns;
  return std::clamp(needed, 0.0, static_cast<double>(w.options.far_turns));
}

std::shared_ptr<const WakeInfluence> VortexWakeInflow::build_wake(
    const RotorCoupling& rotor, const wake::PrescribedConstants& k, double CT, double lambda_i,
    std::shared_ptr<const std::vector<wake::Point3>> tip_nodes) const {
  const auto& w = settings_.wake;
  const auto& m = rotor.model();
  const auto& f = rotor.flight();
  wake::LatticeOptions o;
  o.blades = m.blades;
  o.azimuth_steps = rotor.azimuth_steps();
  o.turns = w.options.turns;
  o.far_turns = w.options.far_turns;
  // The rolled-up tip vortex leaves at B R (seed Part II section 4: "a tip loss factor of
  // B = 0.985 was used, based on the measured position of the rolled up tip vortex at the
  // blade trailing edge"), or where inflow.wake.tip_vortex_radius puts it.
  o.tip_radius = w.tip_radius;
  wake::inboard_sheet(o, m.root_cutout, w.options.inboard_strips);
  // Near wake: strips between the circulation points (the lifting Gauss points), trailed lines
  // midway between them, from the root cut-out to B (seed section 4).
  o.near_steps = w.near_steps;
  o.near_core = w.options.near_core_over_R;
  o.near_edges = {m.root_cutout};
  const int M = lifting_points(m);
  for (int i = 0; i + 1 < M; ++i) o.near_edges.push_back(0.5 * (m.points[i].r + m.points[i + 1].r));
  o.near_edges.push_back(m.tip_loss);
  o.near_outer_point = m.points[M - 1].r;
  o.f_nw = w.options.f_nw;
  o.rollup_age = w.rollup_age;
  o.r_ru = w.options.r_ru;
  o.f_ru = w.options.f_ru;
  o.r_root = m.root_cutout;
  const bool axial_flight = std::hypot(f.mu_x, f.mu_y) < 0.01;
  // The inboard sheet's circulation (wake_options.hpp InboardSheet): in edgewise flight the
  // linear sheet's nested skewed cylinders of opposite sign cancel the longitudinal inflow
  // gradient inboard, which the loading sheet keeps (docs/theory/wake-fidelity.md).
  const auto sheet = w.options.inboard_sheet;
  if (sheet == wake::InboardSheet::loading ||
      (sheet == wake::InboardSheet::automatic && !axial_flight))
    o.sheet_shape = loading_sheet_shape(rotor, o);
  switch (w.options.far_wake) {
    case wake::FarWake::automatic:
      o.far_model = axial_flight ? wake::FarModel::cylinder : wake::FarModel::helix;
      if (!axial_flight) o.far_turns = static_cast<int>(far_helix_turns(k, f));
      break;
    case wake::FarWake::helix:
      o.far_model = wake::FarModel::helix;
      break;
    case wake::FarWake::cylinder:
      o.far_model = wake::FarModel::cylinder;
      break;
    case wake::FarWake::none:
      o.far_model = wake::FarModel::none;
      break;
  }
  o.tip_core = w.options.core_radius_over_R;
  o.core_growth_age = w.core_growth_given ? w.core_growth_age : 0.0;
  o.grown_core = w.options.grown_core_over_R;
  o.inboard_core = w.options.inboard_core_over_R;
  o.tip = k;
  o.sheet = sheet_constants(k, lambda_i);
  o.flap = rotor.flap_angles();
  o.flap_hinge = m.flap.e;
  o.tip_nodes = std::move(tip_nodes);
  o.convection = {f.mu_x, f.mu_y, f.mu_z};
  if (free_geometry_ && !w.core_growth_given) {
    // Free wake: the core growth starts a fixed increment after the first blade-vortex
    // intersection of this geometry and propagates up the vortex at V_b (seed section 3.1).
    const auto bv = wake::blade_vortex_passages(o, m.root_cutout, 0.0);
    o.core_growth_ages = wake::growth_ages_from_intersections(
        bv.intersection_age, w.core_growth_increment, w.options.core_growth_rate, o.turns);
  }
  auto out = std::make_shared<WakeInfluence>();
  out->K1 = k.K1;
  out->K2 = k.K2;
  out->K3 = k.K3;
  out->K4 = k.K4;
  out->CT = CT;
  out->lambda_i = lambda_i;
  out->options = std::make_shared<const wake::LatticeOptions>(o);
  // Influence coefficients once per geometry (with the seed's hover shortcut).
  std::vector<double> r;
  for (const auto& p : m.points) r.push_back(p.r);
  out->C = wake::blade_influence(o, r);
  if (w.options.lifting_surface) {
    std::vector<double> chord;
    for (const auto& p : m.points) chord.push_back(p.chord);
    wake::EncounterCorrection e;
    e.cutoff_chords = w.options.lifting_surface_cutoff_chords;
    wake::correct_vortex_encounters(o, r, chord, e, out->C);
  }
  return out;
}

Eigen::VectorXd VortexWakeInflow::max_circulation(const RotorCoupling& rotor,
                                                  std::vector<int>* argmax,
                                                  Eigen::MatrixXd* gain) const {
  const auto& m = rotor.model();
  const int J = rotor.azimuth_steps();
  const int M = lifting_points(m);
  const bool near = settings_.wake.near_steps > 0;
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(J * (near ? 1 + M : 1));
  std::vector<aero::SectionLoads> sec(m.points.size());
  std::vector<rotor::SectionVelocity> vel(m.points.size());
  if (gain) gain->resize(J, static_cast<Eigen::Index>(sec.size()));
  for (int j = 0; j < J; ++j) {
    rotor.sections(j, sec, &vel);
    // Gamma = 1/2 U c c_l; the far wake carries the radial maximum (largest magnitude).
    double best = 0.0;
    int where = 0;
    for (std::size_t i = 0; i < sec.size(); ++i) {
      if (!m.points[i].lifting) continue;
      const double g = 0.5 * std::hypot(vel[i].u_T, vel[i].u_P) * m.points[i].chord * sec[i].cl;
      if (std::abs(g) > std::abs(best)) {
        best = g;
        where = static_cast<int>(i);
      }
      // Sensitivity factor of the Newton step: u_T / U for forward flow at the section, 0 in
      // reverse flow (where the thin-airfoil linearisation does not hold).
      if (gain) {
        const double U = std::hypot(vel[i].u_T, vel[i].u_P);
        (*gain)(j, static_cast<Eigen::Index>(i)) = U > 0 ? std::max(vel[i].u_T, 0.0) / U : 0.0;
      }
      if (near) gamma[J + j * M + static_cast<int>(i)] = g;  // lifting points come first
    }
    gamma[j] = best;
    if (argmax) (*argmax)[j] = where;
  }
  return gamma;
}

Eigen::PartialPivLU<Eigen::MatrixXd> VortexWakeInflow::circulation_jacobian(
    const RotorCoupling& rotor, const InflowState& state, const std::vector<int>& argmax,
    const Eigen::MatrixXd& gain) const {
  // Linearised response of the computed circulation to the circulation used for the inflow,
  // G = dGamma_computed / dGamma_used, from thin-airfoil lift at each circulation point:
  // Gamma = 1/2 U c c_l with dc_l/dlambda = -a / u_T and U ~ u_T gives dGamma/dlambda =
  // -1/2 c a, and lambda = -C_z Gamma, so G = 1/2 c a C_z. The blade-motion response is left
  // out. Returns the factorisation of I - G for the Newton step of solve_wake.
  const auto& m = rotor.model();
  const int J = rotor.azimuth_steps();
  const int U = static_cast<int>(state.gamma_used.size());
  const int M = U > J ? (U - J) / J : 0;
  const double a = m.lock_lift_slope;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(U, U);
  for (int u = 0; u < U; ++u) {
    const int l = u < J ? u : (u - J) / M;
    const int i = u < J ? argmax[l] : (u - J) % M;
    const double k = 0.5 * m.points[i].chord * a * gain(l, i);
    const double* row = &state.wake->C[l][(3 * static_cast<std::size_t>(i) + 2) * U];
    for (int v = 0; v < U; ++v) A(u, v) -= k * row[v];
  }
  return Eigen::PartialPivLU<Eigen::MatrixXd>(A);
}

rotor::InflowField VortexWakeInflow::wake_inflow(const RotorCoupling& rotor,
                                                 const InflowState& state) const {
  const auto& m = rotor.model();
  const int J = rotor.azimuth_steps();
  const int P = static_cast<int>(m.points.size());
  auto table = std::make_shared<Eigen::MatrixXd>(P, J);
  for (int l = 0; l < J; ++l) {
    const auto& C = state.wake->C[l];
    const int U = static_cast<int>(state.gamma_used.size());
    for (int p = 0; p < P; ++p) {
      double vz = 0.0;
      const double* row = &C[(3 * static_cast<std::size_t>(p) + 2) * U];
      for (int u = 0; u < U; ++u) vz += row[u] * state.gamma_used[u];
      (*table)(p, l) = -vz;  // induced inflow, positive down through the disk
    }
  }
  rotor::InflowField in;
  in.mu_z = rotor.flight().mu_z;
  // Mean over the disk (area weights r dr over the blade span, and azimuth): the "mean induced
  // velocity at the rotor disk" that convects the rigid wake. With the area mean, a rigid wake
  // whose far wake carries the actual loading reproduces momentum theory exactly
  // (lambda = C_T / (2 K) with K = lambda; docs/theory/prescribed-wake.md).
  double s = 0, w = 0;
  for (int p = 0; p < P; ++p) {
    const double a = m.points[p].weight * m.points[p].r;
    s += a * table->row(p).mean();
    w += a;
  }
  in.lambda_i = w > 0 ? s / w : 0.0;
  in.table = table;
  return in;
}

SolveInfo VortexWakeInflow::solve(RotorCoupling& rotor, InflowState& state,
                                  const Monitor& monitor) const {
  first_stage_.start(rotor, state);
  SolveInfo info;
  info.status = SolverStatus::max_iterations;
  // The first solve starts with momentum inflow (seed Part II section 2: uniform, then the
  // wake); later solves start from the wake solution directly.
  if (!state.wake) first_stage_.iterate(rotor, state, monitor, info);
  if (info.status != SolverStatus::diverged && info.status != SolverStatus::interrupted) {
    info.message.clear();
    solve_wake(rotor, state, monitor, info);
  }
  return info;
}

void VortexWakeInflow::solve_wake(RotorCoupling& rotor, InflowState& state,
                                  const Monitor& monitor, SolveInfo& info) const {
  const auto& w = settings_.wake;
  const auto& m = rotor.model();
  const double tol = w.tolerance;
  state.wake_iterations = state.wake_updates = 0;
  const double scale = 2.0 * pi * m.sigma / m.blades;  // seed's circulation scale
  if (!state.wake) {
    // First wake solution: geometry from the momentum stage, circulation from its loading.
    state.gamma_used = max_circulation(rotor, nullptr, nullptr);
    const double CT = rotor.loads().CT, lambda_i = rotor.inflow().lambda_i;
    state.wake = build_wake(rotor, tip_constants(m, CT, lambda_i), CT, lambda_i);
  }
  info.status = SolverStatus::max_iterations;
  const int J = rotor.azimuth_steps();
  std::vector<int> argmax(J, 0), argmax_used(J, -1);
  Eigen::MatrixXd gain;  // J x P Newton sensitivity factors, from max_circulation
  SecantUpdate lambda_update, CT_update;
  // A partial free-wake update (sweeps cut at free_sweeps_per_update) is not a geometry update:
  // its sweeps count toward free_iterations instead, which bounds them.
  for (int g = 1; g <= w.options.geometry_iterations; g += state.partial_geometry ? 0 : 1) {
    state.partial_geometry = false;
    bool converged = false;
    Eigen::PartialPivLU<Eigen::MatrixXd> newton;
    for (int it = 1; it <= w.options.max_iterations; ++it) {
      const auto hb = rotor.solve_motion(wake_inflow(rotor, state), monitor);
      info.revolutions += hb.revolutions;
      info.motion_residual = hb.residual;
      info.inflow_iterations += 1;
      ++state.wake_iterations;
      if (hb.status == SolverStatus::diverged || hb.status == SolverStatus::interrupted) {
        info.status = hb.status;
        info.message = hb.status == SolverStatus::diverged ? "blade motion diverged"
                                                           : "interrupted";
        return;
      }
      const Eigen::VectorXd gamma = max_circulation(rotor, &argmax, &gain);
      const double res =
          std::sqrt((gamma - state.gamma_used).squaredNorm() / gamma.size()) / scale;
      info.inflow_residual = res;
      info.inflow_history.push_back(res);
      monitor.report("wake circulation", static_cast<int>(info.inflow_history.size()), res);
      if (!std::isfinite(res)) {
        info.status = SolverStatus::diverged;
        info.message = "circulation iteration produced a non-finite circulation";
        return;
      }
      if (res < tol && hb.status == SolverStatus::converged) {
        converged = true;
        break;
      }
      // Newton step on Gamma = F(Gamma) with the linearised G (the plain lag iteration of the
      // seed diverges once the near-wake trailers sit close to the circulation points);
      // refactorised when the station of the maximum circulation moves.
      if (argmax != argmax_used || it == 1 || it % 5 == 0) {
        newton = circulation_jacobian(rotor, state, argmax, gain);
        argmax_used = argmax;
      }
      // Safeguard: the linearisation leaves out stall and the blade motion; a step far larger
      // than the plain fixed-point step is cut back to 4 times its size.
      const Eigen::VectorXd plain = gamma - state.gamma_used;
      Eigen::VectorXd step = newton.solve(plain);
      const double growth = step.lpNorm<Eigen::Infinity>() /
                            std::max(plain.lpNorm<Eigen::Infinity>(), 1e-300);
      if (!(growth <= 4.0)) step *= std::isfinite(growth) ? 4.0 / growth : 0.0;
      if (!step.allFinite()) step = plain;
      state.gamma_used += w.options.circulation_lag * step;
      if (monitor.stop_requested()) {
        info.status = SolverStatus::interrupted;
        info.message = "interrupted";
        return;
      }
    }
    if (!converged) {
      info.message = "circulation iteration did not converge in inflow.wake.max_iterations = " +
                     std::to_string(w.options.max_iterations) + " iterations";
      return;
    }
    // Update the geometry with the thrust and mean inflow; done when settled. Each solves a
    // scalar fixed point x = g(x) (x = lambda or C_T of the geometry): the seed's relaxed update
    // (g + x) / 2 first, then secant steps (the dependence is weak and smooth, so the relaxed
    // update alone would only halve the error each time).
    const double lambda_i = lambda_update.next(state.wake->lambda_i, rotor.inflow().lambda_i);
    const double CT = CT_update.next(state.wake->CT, rotor.loads().CT);
    if (!std::isfinite(lambda_i) || !std::isfinite(CT)) {
      info.status = SolverStatus::diverged;
      info.message = "wake geometry update with a non-finite thrust or inflow";
      return;
    }
    if (update_geometry(rotor, state, CT, lambda_i, monitor, info)) return;
  }
  info.message = "wake geometry did not settle in inflow.wake.geometry_iterations = " +
                 std::to_string(w.options.geometry_iterations) + " updates";
}

}  // namespace rotorcraft::inflow
