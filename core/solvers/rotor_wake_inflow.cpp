// Vortex-wake inflow for the rotor solution (inflow.model = prescribed_wake; seed Part I section
// 3.1 and Part II section 2): influence coefficients of the wake lattice computed once per
// geometry, the circulation iteration (Gamma_j the maximum bound circulation at each azimuth,
// relaxed by the lag f and converged when the rms change is below eps 2 pi sigma / N), and the
// geometry updated with the thrust and mean inflow until it settles.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "core/solvers/rotor_solver.hpp"
#include "core/wake/blade_vortex.hpp"
#include "core/wake/free_wake.hpp"
#include "core/wake/vortex_encounter.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::solvers {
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

double twist_tip_minus_root_deg(const io::Blade& b) {
  return b.twist_is_linear ? b.twist_deg(0.0) : b.twist_deg(1.0) - b.twist_deg(0.0);
}
}  // namespace

wake::PrescribedConstants RotorSolver::wake_constants(double CT, double lambda_i) const {
  const io::Wake& w = case_.inflow.wake;
  const auto& m = *model_;
  wake::PrescribedConstants k;
  switch (w.geometry) {
    case io::WakeGeometry::rigid:
      k = wake::rigid(lambda_i);
      break;
    case io::WakeGeometry::two_stage:
      k.K1 = io::is_set(w.K1) ? w.K1 : w.f1 * lambda_i;
      k.K2 = io::is_set(w.K2) ? w.K2 : w.f2 * lambda_i;
      k.K3 = w.K3;
      k.K4 = w.K4;
      break;
    case io::WakeGeometry::landgrebe:
      k = wake::landgrebe_tip(std::max(CT, 1e-6), m.sigma,
                              twist_tip_minus_root_deg(case_.rotor.blade));
      break;
    case io::WakeGeometry::kocurek_tangler:
      k = wake::kocurek_tangler_tip(std::max(CT, 1e-6), m.blades,
                                    twist_tip_minus_root_deg(case_.rotor.blade));
      // Below the formula's threshold thrust C_T0 (twisted blades at light loading) K2 has no
      // value; the far wake then convects with the mean inflow, as the rigid wake does.
      if (!(k.K2 > 0.0)) k.K2 = std::max(lambda_i, 0.0);
      break;
  }
  return k;
}

wake::PrescribedConstants RotorSolver::sheet_constants(const wake::PrescribedConstants& tip,
                                                      double lambda_i) const {
  const io::Wake& w = case_.inflow.wake;
  wake::PrescribedConstants k = tip;
  if (w.geometry != io::WakeGeometry::two_stage) return k;
  if (io::is_set(w.sheet_K1)) k.K1 = w.sheet_K1;
  if (io::is_set(w.sheet_f1)) k.K1 = w.sheet_f1 * lambda_i;
  if (io::is_set(w.sheet_K2)) k.K2 = w.sheet_K2;
  if (io::is_set(w.sheet_f2)) k.K2 = w.sheet_f2 * lambda_i;
  if (io::is_set(w.sheet_K3)) k.K3 = w.sheet_K3;
  if (io::is_set(w.sheet_K4)) k.K4 = w.sheet_K4;
  return k;
}

double RotorSolver::far_helix_turns(const wake::PrescribedConstants& k,
                                    const rotor::FlightCondition& f) const {
  // Forward flight: the far-wake helices are extended until the wake is about 10 R from the
  // rotor (the extent of the seed's hover far wake), so fewer turns at higher speed, and never
  // more than inflow.wake.far_turns.
  const io::Wake& w = case_.inflow.wake;
  const double per_turn = 2.0 * pi * std::hypot(std::hypot(f.mu_x, f.mu_y), k.K2 + f.mu_z);
  const double needed = std::ceil(10.0 / std::max(per_turn, 1e-6)) - w.turns;
  return std::clamp(needed, 0.0, static_cast<double>(w.far_turns));
}

std::shared_ptr<const RotorSolver::WakeInfluence> RotorSolver::build_wake(
    const wake::PrescribedConstants& k, double CT, double lambda_i,
    const rotor::FlightCondition& f,
    std::shared_ptr<const std::vector<wake::Point3>> tip_nodes) const {
  const io::Wake& w = case_.inflow.wake;
  const auto& m = *model_;
  wake::LatticeOptions o;
  o.blades = m.blades;
  o.azimuth_steps = hb_->azimuth_steps();
  o.turns = w.turns;
  o.far_turns = w.far_turns;
  // The rolled-up tip vortex leaves at B R (seed Part II section 4: "a tip loss factor of
  // B = 0.985 was used, based on the measured position of the rolled up tip vortex at the
  // blade trailing edge"), or where inflow.wake.tip_vortex_radius puts it.
  o.tip_radius = io::is_set(w.tip_vortex_radius) ? w.tip_vortex_radius : m.tip_loss;
  wake::inboard_sheet(o, m.root_cutout, w.inboard_strips);
  // Near wake: strips between the circulation points (the lifting Gauss points), trailed lines
  // midway between them, from the root cut-out to B (seed section 4).
  o.near_steps = static_cast<int>(std::lround(w.near_wake_deg / (360.0 / o.azimuth_steps)));
  o.near_core = w.near_core_over_R;
  o.near_edges = {m.root_cutout};
  const int M = lifting_points();
  for (int i = 0; i + 1 < M; ++i) o.near_edges.push_back(0.5 * (m.points[i].r + m.points[i + 1].r));
  o.near_edges.push_back(m.tip_loss);
  o.near_outer_point = m.points[M - 1].r;
  o.f_nw = w.f_nw;
  o.rollup_age = w.rollup_deg * pi / 180.0;
  o.r_ru = w.r_ru;
  o.f_ru = w.f_ru;
  o.r_root = m.root_cutout;
  const bool axial_flight = std::hypot(f.mu_x, f.mu_y) < 0.01;
  switch (w.far_wake) {
    case io::FarWake::automatic:
      o.far_model = axial_flight ? wake::FarModel::cylinder : wake::FarModel::helix;
      if (!axial_flight) o.far_turns = static_cast<int>(far_helix_turns(k, f));
      break;
    case io::FarWake::helix:
      o.far_model = wake::FarModel::helix;
      break;
    case io::FarWake::cylinder:
      o.far_model = wake::FarModel::cylinder;
      break;
    case io::FarWake::none:
      o.far_model = wake::FarModel::none;
      break;
  }
  o.tip_core = w.core_radius_over_R;
  const bool free = case_.inflow.model == io::InflowModel::free_wake;
  o.core_growth_age = io::is_set(w.core_growth_deg) ? w.core_growth_deg * pi / 180.0 : 0.0;
  o.grown_core = w.grown_core_over_R;
  o.inboard_core = w.inboard_core_over_R;
  o.tip = k;
  o.sheet = sheet_constants(k, lambda_i);
  o.flap = flap_angles();
  o.flap_hinge = m.flap.e;
  o.tip_nodes = std::move(tip_nodes);
  o.convection = {f.mu_x, f.mu_y, f.mu_z};
  if (free && !io::is_set(w.core_growth_deg)) {
    // Free wake: the core growth starts a fixed increment after the first blade-vortex
    // intersection of this geometry and propagates up the vortex at V_b (seed section 3.1).
    const auto bv = wake::blade_vortex_passages(o, m.root_cutout, 0.0);
    o.core_growth_ages = wake::growth_ages_from_intersections(
        bv.intersection_age, w.core_growth_increment_deg * pi / 180.0, w.core_growth_rate,
        o.turns);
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
  if (w.lifting_surface) {
    std::vector<double> chord;
    for (const auto& p : m.points) chord.push_back(p.chord);
    wake::EncounterCorrection e;
    e.cutoff_chords = w.lifting_surface_cutoff_chords;
    wake::correct_vortex_encounters(o, r, chord, e, out->C);
  }
  return out;
}

std::vector<double> RotorSolver::flap_angles() const {
  // The flap angle from the present motion at the J azimuths, measured from the shaft plane
  // (gimballed and teetering hubs carry the precone as an offset, as in compute_mean_loads).
  const int J = hb_->azimuth_steps();
  const int n = blade_->dof_count();
  const double offset = blade_->flap_offset();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  std::vector<double> beta(J);
  const Eigen::VectorXd c = blade_->flap_combination();
  for (int j = 0; j < J; ++j) {
    hb_->evaluate(hb_->azimuth(j), q, qd, qdd);
    beta[j] = c.dot(q) + offset;
  }
  return beta;
}

int RotorSolver::lifting_points() const {
  int M = 0;
  for (const auto& p : model_->points) M += p.lifting ? 1 : 0;
  return M;
}

Eigen::VectorXd RotorSolver::max_circulation(std::vector<int>* argmax) const {
  const int J = hb_->azimuth_steps();
  const int n = blade_->dof_count();
  const int M = lifting_points();
  const bool near = case_.inflow.wake.near_wake_deg > 0.0 &&
                    std::lround(case_.inflow.wake.near_wake_deg / (360.0 / J)) > 0;
  Eigen::VectorXd q(n), qd(n), qdd(n), gamma = Eigen::VectorXd::Zero(J * (near ? 1 + M : 1));
  std::vector<aero::SectionLoads> sec(model_->points.size());
  std::vector<rotor::SectionVelocity> vel(model_->points.size());
  for (int j = 0; j < J; ++j) {
    const double psi = hb_->azimuth(j);
    hb_->evaluate(psi, q, qd, qdd);
    blade_->sections(psi, blade_->motion(q, qd, qdd), sec, &vel);
    // Gamma = 1/2 U c c_l; the far wake carries the radial maximum (largest magnitude).
    double best = 0.0;
    int where = 0;
    if (argmax) gain_.resize(J, static_cast<Eigen::Index>(sec.size()));
    for (std::size_t i = 0; i < sec.size(); ++i) {
      if (!model_->points[i].lifting) continue;
      const double g = 0.5 * std::hypot(vel[i].u_T, vel[i].u_P) * model_->points[i].chord *
                       sec[i].cl;
      if (std::abs(g) > std::abs(best)) {
        best = g;
        where = static_cast<int>(i);
      }
      // Sensitivity factor of the Newton step: u_T / U for forward flow at the section, 0 in
      // reverse flow (where the thin-airfoil linearisation does not hold).
      if (argmax) {
        const double U = std::hypot(vel[i].u_T, vel[i].u_P);
        gain_(j, static_cast<Eigen::Index>(i)) = U > 0 ? std::max(vel[i].u_T, 0.0) / U : 0.0;
      }
      if (near) gamma[J + j * M + static_cast<int>(i)] = g;  // lifting points come first
    }
    gamma[j] = best;
    if (argmax) (*argmax)[j] = where;
  }
  return gamma;
}

Eigen::PartialPivLU<Eigen::MatrixXd> RotorSolver::circulation_jacobian(
    const std::vector<int>& argmax) const {
  // Linearised response of the computed circulation to the circulation used for the inflow,
  // G = dGamma_computed / dGamma_used, from thin-airfoil lift at each circulation point:
  // Gamma = 1/2 U c c_l with dc_l/dlambda = -a / u_T and U ~ u_T gives dGamma/dlambda =
  // -1/2 c a, and lambda = -C_z Gamma, so G = 1/2 c a C_z. The blade-motion response is left
  // out. Returns the factorisation of I - G for the Newton step of solve_wake.
  const int J = hb_->azimuth_steps();
  const int U = static_cast<int>(gamma_used_.size());
  const int M = U > J ? (U - J) / J : 0;
  const double a = model_->lock_lift_slope;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(U, U);
  for (int u = 0; u < U; ++u) {
    const int l = u < J ? u : (u - J) / M;
    const int i = u < J ? argmax[l] : (u - J) % M;
    const double k = 0.5 * model_->points[i].chord * a * gain_(l, i);
    const double* row = &wake_->C[l][(3 * static_cast<std::size_t>(i) + 2) * U];
    for (int v = 0; v < U; ++v) A(u, v) -= k * row[v];
  }
  return Eigen::PartialPivLU<Eigen::MatrixXd>(A);
}

rotor::InflowField RotorSolver::wake_inflow(const rotor::FlightCondition& f) const {
  const int J = hb_->azimuth_steps();
  const int P = static_cast<int>(model_->points.size());
  auto table = std::make_shared<Eigen::MatrixXd>(P, J);
  for (int l = 0; l < J; ++l) {
    const auto& C = wake_->C[l];
    const int U = static_cast<int>(gamma_used_.size());
    for (int p = 0; p < P; ++p) {
      double vz = 0.0;
      const double* row = &C[(3 * static_cast<std::size_t>(p) + 2) * U];
      for (int u = 0; u < U; ++u) vz += row[u] * gamma_used_[u];
      (*table)(p, l) = -vz;  // induced inflow, positive down through the disk
    }
  }
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  // Mean over the disk (area weights r dr over the blade span, and azimuth): the "mean induced
  // velocity at the rotor disk" that convects the rigid wake. With the area mean, a rigid wake
  // whose far wake carries the actual loading reproduces momentum theory exactly
  // (lambda = C_T / (2 K) with K = lambda; docs/theory/prescribed-wake.md).
  double s = 0, w = 0;
  for (int p = 0; p < P; ++p) {
    const double a = model_->points[p].weight * model_->points[p].r;
    s += a * table->row(p).mean();
    w += a;
  }
  in.lambda_i = w > 0 ? s / w : 0.0;
  in.table = table;
  return in;
}

void RotorSolver::solve_wake(const rotor::FlightCondition& f, const Monitor& monitor,
                             SolveInfo& info) {
  const io::Wake& w = case_.inflow.wake;
  const double tol = case_.solution.tolerance;
  wake_iterations_ = wake_updates_ = 0;
  const double scale = 2.0 * pi * model_->sigma / model_->blades;  // seed's circulation scale
  if (!wake_) {
    // First wake solution: geometry from the momentum stage, circulation from its loading.
    gamma_used_ = max_circulation();
    const double CT = loads_.CT, lambda_i = blade_->inflow().lambda_i;
    wake_ = build_wake(wake_constants(CT, lambda_i), CT, lambda_i, f);
  }
  info.status = SolverStatus::max_iterations;
  const int J = hb_->azimuth_steps();
  std::vector<int> argmax(J, 0), argmax_used(J, -1);
  SecantUpdate lambda_update, CT_update;
  for (int g = 1; g <= w.geometry_iterations; ++g) {
    bool converged = false;
    Eigen::PartialPivLU<Eigen::MatrixXd> newton;
    for (int it = 1; it <= w.max_iterations; ++it) {
      blade_->set_condition(f, point_.controls, wake_inflow(f));
      const auto hb = hb_->solve(monitor);
      info.revolutions += hb.revolutions;
      info.motion_residual = hb.residual;
      info.inflow_iterations += 1;
      ++wake_iterations_;
      if (hb.status == SolverStatus::diverged || hb.status == SolverStatus::interrupted) {
        info.status = hb.status;
        info.message = hb.status == SolverStatus::diverged ? "blade motion diverged"
                                                           : "interrupted";
        return;
      }
      loads_ = compute_mean_loads();
      const Eigen::VectorXd gamma = max_circulation(&argmax);
      const double res = std::sqrt((gamma - gamma_used_).squaredNorm() / gamma.size()) / scale;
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
        newton = circulation_jacobian(argmax);
        argmax_used = argmax;
      }
      // Safeguard: the linearisation leaves out stall and the blade motion; a step far larger
      // than the plain fixed-point step is cut back to 4 times its size.
      const Eigen::VectorXd plain = gamma - gamma_used_;
      Eigen::VectorXd step = newton.solve(plain);
      const double growth = step.lpNorm<Eigen::Infinity>() /
                            std::max(plain.lpNorm<Eigen::Infinity>(), 1e-300);
      if (!(growth <= 4.0)) step *= std::isfinite(growth) ? 4.0 / growth : 0.0;
      if (!step.allFinite()) step = plain;
      gamma_used_ += w.circulation_lag * step;
      if (monitor.stop_requested()) {
        info.status = SolverStatus::interrupted;
        info.message = "interrupted";
        return;
      }
    }
    if (!converged) {
      info.message = "circulation iteration did not converge in inflow.wake.max_iterations = " +
                     std::to_string(w.max_iterations) + " iterations";
      return;
    }
    // Update the geometry with the thrust and mean inflow; done when settled. Each solves a
    // scalar fixed point x = g(x) (x = lambda or C_T of the geometry): the seed's relaxed update
    // (g + x) / 2 first, then secant steps (the dependence is weak and smooth, so the relaxed
    // update alone would only halve the error each time).
    const double lambda_i = lambda_update.next(wake_->lambda_i, blade_->inflow().lambda_i);
    const double CT = CT_update.next(wake_->CT, loads_.CT);
    if (!std::isfinite(lambda_i) || !std::isfinite(CT)) {
      info.status = SolverStatus::diverged;
      info.message = "wake geometry update with a non-finite thrust or inflow";
      return;
    }
    if (case_.inflow.model == io::InflowModel::free_wake) {
      // Held during the trim's Jacobian increments; frozen once computed if the case asks.
      if (hold_wake_geometry_ || (w.freeze_geometry && wake_->options->tip_nodes)) {
        info.status = SolverStatus::converged;
        return;
      }
      // Free wake: relax the tip vortices for the present circulation, from the last free
      // geometry (or the prescribed start), then converge the circulation on it; done when
      // successive free geometries differ by less than 5 x free_tolerance (rms, / R).
      wake::LatticeOptions start = *wake_->options;
      start.flap = flap_angles();  // the blade tip where the vortex leaves, this solution's
      const int J = start.azimuth_steps;
      const std::vector<double> far(gamma_used_.data(), gamma_used_.data() + J);
      wake::FreeWakeResult fr;
      if (w.solver == io::FreeWakeSolver::age_integration) {
        wake::AgeIntegrationOptions ao;
        ao.max_iterations = w.free_iterations;
        ao.relaxation = io::is_set(w.free_relaxation) ? w.free_relaxation : 1.0;
        ao.tolerance = w.free_tolerance;
        ao.free_turns = w.free_turns;
        ao.near_radius = w.near_radius_over_R;
        ao.boundary_update_deg = w.boundary_update_deg;
        ao.side_update_deg = w.side_update_deg;
        ao.general_update_deg = w.general_update_deg;
        fr = wake::integrate_tip_vortex_age(start, far, ao, monitor);
      } else {
        wake::FreeWakeOptions fo;
        fo.max_iterations = w.free_iterations;
        fo.relaxation = io::is_set(w.free_relaxation) ? w.free_relaxation : 0.5;
        fo.tolerance = w.free_tolerance;
        fo.free_turns = w.free_turns;
        fr = wake::relax_tip_vortex(start, far, fo, monitor);
      }
      info.free_wake_iterations += fr.iterations;
      info.free_wake_history.insert(info.free_wake_history.end(), fr.history.begin(),
                                    fr.history.end());
      info.free_wake_interactions += fr.interactions;
      if (fr.status != SolverStatus::converged) {
        // Reported at once (a geometry that does not settle would otherwise be relaxed again
        // at every geometry update and trim iteration).
        info.status = fr.status;
        info.wake_geometry_failed = true;
        const double last = fr.history.empty() ? NAN : fr.history.back();
        const bool age = w.solver == io::FreeWakeSolver::age_integration;
        info.message = fr.status == SolverStatus::interrupted
                           ? "interrupted"
                           : fr.status == SolverStatus::diverged
                                 ? "free-wake geometry diverged"
                                 : std::string(age ? "free-wake age integration"
                                                   : "free-wake relaxation") +
                                       " did not converge in inflow.wake.free_iterations = " +
                                       std::to_string(w.free_iterations) +
                                       (age ? " iterations" : " sweeps") +
                                       " (last rms node change " + std::to_string(last) + " R)";
        return;
      }
      double change2 = 0.0;
      const int K = start.turns * J;
      for (int l = 0; l < J; ++l)
        for (int kk = 0; kk <= K; ++kk) {
          const auto a = wake::tip_node(start, l, kk);
          const auto& b = (*fr.nodes)[static_cast<std::size_t>(l) * (K + 1) + kk];
          for (int d = 0; d < 3; ++d) change2 += (a[d] - b[d]) * (a[d] - b[d]);
        }
      const double change = std::sqrt(change2 / (J * (K + 1.0)));
      info.geometry_history.push_back(change);
      if (start.tip_nodes && change < 5.0 * w.free_tolerance) {
        info.status = SolverStatus::converged;
        return;
      }
      wake::PrescribedConstants k{wake_->K1, fr.far_K2, wake_->K3, wake_->K4};
      wake_ = build_wake(k, CT, lambda_i, f, fr.nodes);
      ++wake_updates_;
      continue;
    }
    // The lattice is rebuilt only when the constants or the convection (the trim may move the
    // shaft) changed by more than 1e-3 of the convection rate.
    const auto k = wake_constants(CT, lambda_i);
    const auto& c = wake_->options->convection;
    const double change = std::max({std::abs(k.K1 - wake_->K1), std::abs(k.K2 - wake_->K2),
                                    std::abs(k.K3 - wake_->K3), std::abs(f.mu_x - c.mu_x),
                                    std::abs(f.mu_y - c.mu_y), std::abs(f.mu_z - c.mu_z)}) /
                          std::max(std::abs(wake_->K2) + std::abs(f.mu_z), 1e-6);
    // ... or the flapping moved the blade tip by more than 1e-4 R.
    const std::vector<double> flap = flap_angles();
    double moved = 0.0;
    for (std::size_t j = 0; j < flap.size() && j < wake_->options->flap.size(); ++j)
      moved = std::max(moved, std::abs(flap[j] - wake_->options->flap[j]));
    if ((change < 1e-3 && moved < 1e-4) || hold_wake_geometry_) {
      info.status = SolverStatus::converged;
      return;
    }
    wake_ = build_wake(k, CT, lambda_i, f);
    ++wake_updates_;
  }
  info.message = "wake geometry did not settle in inflow.wake.geometry_iterations = " +
                 std::to_string(w.geometry_iterations) + " updates";
}

}  // namespace rotorcraft::solvers
