// RotorSolver::solution(): everything reported after a solve (Part II section 2.2 performance
// and loads, rigid-blade form): section aerodynamics over (r, psi), inflow, hub reactions summed
// over the N blades with their harmonics, power split, tip-path-plane loads.
#include <cmath>
#include <numbers>

#include "core/rotor/elastic_blade.hpp"
#include "core/solvers/rotor_solver.hpp"

namespace rotorcraft::solvers {
namespace {
constexpr double pi = std::numbers::pi;

// Orthonormal tip-path-plane axes in shaft axes: z normal to the plane z = beta1c x + beta1s y
// traced by the blade tips (x aft, y toward psi = 90 deg), x the projection of shaft x.
Eigen::Matrix3d tpp_axes(double beta1c, double beta1s) {
  const Eigen::Vector3d z = Eigen::Vector3d(-std::tan(beta1c), -std::tan(beta1s), 1.0).normalized();
  const Eigen::Vector3d x = (Eigen::Vector3d::UnitX() - z.x() * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;  // rows = TPP axes in shaft components: v_tpp = R v_shaft
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  return R;
}
}  // namespace

HubLoads RotorSolver::hub_loads() const {
  const rotor::RotorModel& m = *problem_.rotor;
  const int J = hb_->azimuth_steps(), N = m.blades, L = hb_->harmonics();
  const bool mirror = m.rotation == rotor::Rotation::clockwise;
  std::vector<aero::SectionLoads> sec(m.points.size());
  HubLoads hub;
  // Hub reactions: sum over the N blades at psi_m = psi + 2 pi m / N, from the motion harmonics.
  hub.history.resize(J, 6);
  for (int j = 0; j < J; ++j) {
    const double psi = hb_->azimuth(j);
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int b = 0; b < N; ++b) {
      const auto r = root_loads_at(psi + 2.0 * pi * b / N, sec);
      F += r.force;
      M += r.moment;
    }
    F /= pi;
    M /= pi;
    const double ys = mirror ? -1.0 : 1.0;  // clockwise: report in the aircraft's shaft axes
    hub.history.row(j) << F.x(), ys * F.y(), F.z(), ys * M.x(), M.y(), -M.z();
  }
  const Eigen::VectorXd mean = hub.history.colwise().mean();
  hub.CH = mean[0]; hub.CY = mean[1]; hub.CT = mean[2];
  hub.CMx = mean[3]; hub.CMy = mean[4]; hub.CQ = mean[5];
  // Harmonics at multiples of N (the hub filters the others), cosine / sine amplitudes.
  std::vector<int> ns;
  for (int k = 0; k * N <= L; ++k) ns.push_back(k * N);
  const int H = static_cast<int>(ns.size());
  hub.harmonic_numbers.resize(H);
  hub.harmonics_cos = Eigen::MatrixXd::Zero(H, 6);
  hub.harmonics_sin = Eigen::MatrixXd::Zero(H, 6);
  for (int h = 0; h < H; ++h) {
    hub.harmonic_numbers[h] = ns[h];
    for (int j = 0; j < J; ++j) {
      const double psi = hb_->azimuth(j);
      const double c = std::cos(ns[h] * psi), sn = std::sin(ns[h] * psi);
      const double scale = ns[h] == 0 ? 1.0 / J : 2.0 / J;
      hub.harmonics_cos.row(h) += scale * c * hub.history.row(j);
      hub.harmonics_sin.row(h) += scale * sn * hub.history.row(j);
    }
  }
  return hub;
}

RotorSolution RotorSolver::wake_only() const {
  RotorSolution s;
  s.blades = problem_.rotor->blades;
  problem_.inflow->report_wake(*this, inflow_state_, s.wake);
  return s;
}

RotorSolution RotorSolver::solution() const {
  const auto& m = *problem_.rotor;
  RotorSolution s;
  const int J = hb_->azimuth_steps();
  const int P = static_cast<int>(m.points.size());
  const int n = blade_->dof_count();
  const int N = m.blades;
  const bool mirror = m.rotation == rotor::Rotation::clockwise;
  s.blades = N;
  s.sigma = m.sigma;
  s.lock_number = m.lock_number;
  s.tip_mach = m.tip_mach;
  const auto f = blade_->flight();
  s.mu = f.mu_x;
  s.mu_z = f.mu_z;
  s.collective = point_.controls.theta0;
  s.cyclic_cos = point_.controls.theta1c;
  s.cyclic_sin = point_.controls.theta1s;
  s.shaft_angle = point_.shaft_angle;
  s.r.resize(P);
  for (int i = 0; i < P; ++i) s.r[i] = m.points[i].r;
  s.psi.resize(J);
  for (int j = 0; j < J; ++j) s.psi[j] = hb_->azimuth(j);

  // Motion.
  const auto* elastic = dynamic_cast<const rotor::ElasticBladeComponent*>(blade_.get());
  if (elastic) {
    const int hub = elastic->modes().hub_dof, torsion = elastic->modes().torsion_first;
    for (int k = 0; k < n; ++k) {
      if (k == hub) {
        s.dof_names.push_back(m.hub_type == rotor::HubType::teetering ? "teeter" : "gimbal");
      } else if (torsion >= 0 && k >= torsion) {
        s.dof_names.push_back("torsion " + std::to_string(k - torsion + 1));
      } else {
        s.dof_names.push_back("mode " + std::to_string(k + 1 - (hub >= 0 ? 1 : 0)));
      }
    }
  } else {
    s.dof_names = {"flap"};
    if (m.has_lag) s.dof_names.push_back("lag");
  }
  s.dof_harmonics = hb_->coefficients();
  s.dof_history.resize(n, J);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int j = 0; j < J; ++j) {
    hb_->evaluate(s.psi[j], q, qd, qdd);
    s.dof_history.col(j) = q;
  }
  s.beta0 = loads_.beta0;
  s.beta1c = loads_.beta1c;
  s.beta1s = loads_.beta1s;
  if (m.has_lag && !problem_.elastic) {  // the rigid lag degree of freedom
    const auto& b = hb_->coefficients();
    s.zeta0 = b(1, 0).real();
    s.zeta1c = 2.0 * b(1, 1).real();
    s.zeta1s = -2.0 * b(1, 1).imag();
  }

  // Sections and inflow over (r, psi) for the reference blade.
  const auto& in = blade_->inflow();
  s.lambda_i_mean = in.lambda_i;
  s.lambda_mean = in.mu_z + in.lambda_i;
  s.kappa_x = in.kappa_x;
  s.kappa_y = in.kappa_y;
  auto mat = [&] { return Eigen::MatrixXd(P, J); };
  s.inflow_induced = mat(); s.inflow_total = mat(); s.alpha = mat(); s.mach = mat();
  s.cl = mat(); s.cd = mat(); s.cm = mat(); s.lift = mat(); s.drag = mat(); s.moment = mat();
  s.fz = mat(); s.fx = mat(); s.fr = mat(); s.u_T = mat(); s.u_P = mat(); s.u_R = mat();
  s.circulation = mat();
  std::vector<aero::SectionLoads> sec(P);
  std::vector<rotor::SectionVelocity> vel(P);
  double P_induced = 0, P_profile = 0;
  for (int j = 0; j < J; ++j) {
    hb_->evaluate(s.psi[j], q, qd, qdd);
    const auto motion = blade_->motion(q, qd, qdd);
    blade_->sections(s.psi[j], motion, sec, &vel);
    for (int i = 0; i < P; ++i) {
      const auto& a = sec[i];
      const auto& v = vel[i];
      s.inflow_induced(i, j) = v.lambda_i;
      s.inflow_total(i, j) = v.lambda;
      s.alpha(i, j) = a.alpha; s.mach(i, j) = a.mach;
      s.cl(i, j) = a.cl; s.cd(i, j) = a.cd; s.cm(i, j) = a.cm;
      s.lift(i, j) = a.lift; s.drag(i, j) = a.drag; s.moment(i, j) = a.moment;
      s.fz(i, j) = a.fz; s.fx(i, j) = a.fx; s.fr(i, j) = a.fr;
      s.u_T(i, j) = v.u_T; s.u_P(i, j) = v.u_P; s.u_R(i, j) = v.u_R;
      // Gamma = 1/2 U c c_l (quasi-steady; the lift L = rho U Gamma per unit span).
      s.circulation(i, j) = 0.5 * std::hypot(v.u_T, v.u_P) * m.points[i].chord * a.cl;
      const double w = m.points[i].weight;
      P_induced += w * v.lambda_i * a.fz;
      // Profile dissipation: drag times the total section speed (in-plane and radial).
      const double U2 = v.u_T * v.u_T + v.u_P * v.u_P;
      if (U2 > 0) P_profile += w * a.drag * (U2 + (m.radial_drag ? v.u_R * v.u_R : 0.0)) /
                               std::sqrt(U2);
    }
  }

  problem_.inflow->report_wake(*this, inflow_state_, s.wake);

  if (elastic) {
    // Blade loads at ten stations from the root offset to 0.9 of the span, SI.
    auto& b = s.blade_loads;
    b.present = true;
    const double e = elastic->modes().grid_r[0];
    const int S = 10;
    b.r.resize(S);
    for (int k = 0; k < S; ++k) b.r[k] = e + (1.0 - e) * 0.1 * k;
    for (auto* x : {&b.shear_radial, &b.shear_inplane, &b.shear_vertical, &b.flap_moment,
                    &b.lag_moment, &b.torsion_moment})
      x->resize(S, J);
    b.pitch_link_moment.resize(J);
    b.beamwise_moment.resize(S, J);
    b.chordwise_moment.resize(S, J);
    const double force_unit = m.density * m.tip_speed * m.tip_speed * m.radius * m.radius;
    const double moment_unit = force_unit * m.radius;
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int j = 0; j < J; ++j) {
      hb_->evaluate(s.psi[j], q, qd, qdd);
      const auto motion = blade_->motion(q, qd, qdd);
      blade_->sections(s.psi[j], motion, sec);
      for (int k = 0; k < S; ++k) {
        const auto l = elastic->station_loads(b.r[k], motion, sec, s.psi[j]);
        b.shear_radial(k, j) = force_unit * l.force.x();
        b.shear_inplane(k, j) = force_unit * l.force.y();
        b.shear_vertical(k, j) = force_unit * l.force.z();
        b.flap_moment(k, j) = moment_unit * l.flap_moment;
        b.lag_moment(k, j) = moment_unit * l.lag_moment;
        b.torsion_moment(k, j) = moment_unit * l.torsion_moment;
        const double theta = elastic->section_pitch(b.r[k], s.psi[j], q);
        const double c = std::cos(theta), sn = std::sin(theta);
        b.beamwise_moment(k, j) = b.flap_moment(k, j) * c - b.lag_moment(k, j) * sn;
        b.chordwise_moment(k, j) = b.flap_moment(k, j) * sn + b.lag_moment(k, j) * c;
      }
      b.pitch_link_moment[j] = moment_unit * elastic->pitch_link_moment(s.psi[j], motion, sec);
    }
  }

  s.hub = hub_loads();

  // Tip-path-plane axes (flapping in the rotor's own frame; mirrored lateral for clockwise).
  {
    const double b1s = mirror ? -s.beta1s : s.beta1s;
    const Eigen::Matrix3d R = tpp_axes(s.beta1c, b1s);
    const Eigen::Vector3d Ft = R * Eigen::Vector3d(s.hub.CH, s.hub.CY, s.hub.CT);
    const Eigen::Vector3d Mt = R * Eigen::Vector3d(s.hub.CMx, s.hub.CMy, -s.hub.CQ);
    s.hub.CH_tpp = Ft.x(); s.hub.CY_tpp = Ft.y(); s.hub.CT_tpp = Ft.z();
    s.hub.CMx_tpp = Mt.x(); s.hub.CMy_tpp = Mt.y();
  }

  // Performance. Propulsive force along the wind (positive forward): X = -(T sin a + H cos a).
  const double a = point_.shaft_angle;
  s.CX = -(s.hub.CT * std::sin(a) + s.hub.CH * std::cos(a));
  s.CP = s.hub.CQ;
  const double k = N / (pi * J);
  s.power.total = s.CP;
  s.power.induced = k * P_induced;
  if (point_.external_inflow) s.inflow_interference = *point_.external_inflow;
  s.power.profile = k * P_profile;
  s.power.climb = problem_.climb * s.hub.CT;
  // Parasite (propulsive) power closes the energy balance; ~ mu C_X in steady flight.
  s.power.parasite = s.CP - s.power.induced - s.power.profile - s.power.climb;
  s.figure_of_merit = s.CP > 0 && s.hub.CT > 0 ? std::pow(s.hub.CT, 1.5) / (std::sqrt(2.0) * s.CP)
                                               : 0.0;
  s.info = last_info_;
  s.trim.status = SolverStatus::converged;
  s.periodic = {blade_->condition(), hb_->coefficients(), problem_.rotor, problem_.elastic};
  return s;
}

}  // namespace rotorcraft::solvers
