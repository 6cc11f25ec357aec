#include "core/rotor/rigid_blade.hpp"

#include <cmath>

namespace rotorcraft::rotor {

RigidBladeComponent::RigidBladeComponent(const RotorModel& model)
    : model_(model), section_options_(section_options(model)) {
  const int n = dof_count();
  M_ = Eigen::MatrixXd::Identity(n, n);
  K_ = Eigen::MatrixXd::Zero(n, n);
  C_ = Eigen::MatrixXd::Zero(n, n);
  K_(0, 0) = model.flap.nu2;
  // Damping estimates (seed: close to the actual damping, need not be exact). Flap: the
  // aerodynamic damping of linear lift with slope a, (1/I*) int 1/2 a c r (r - e)^2 dr
  // (= gamma / 8 for a uniform blade, no offset, full span). Lag: the damper plus the profile
  // drag damping with c_d ~ 0.01, (1/I*) int c_d c r (r - e)^2 dr.
  double cf = 0, cl = 0;
  for (const auto& p : model.points) {
    const double rf = p.r - model.flap.e, rl = p.r - model.lag.e;
    if (p.lifting) cf += p.weight * 0.5 * model.lock_lift_slope * p.chord * p.r * rf * rf;
    cl += p.weight * 0.01 * p.chord * p.r * rl * rl;
  }
  C_(0, 0) = cf / model.flap.inertia;
  if (model.has_lag) {
    K_(1, 1) = model.lag.nu2;
    C_(1, 1) = model.lag.damper + cl / model.lag.inertia;
  }
  const bool hinged =
      model.hub_type == rotor::HubType::articulated || model.hub_type == rotor::HubType::hingeless;
  flap_preload_ = hinged ? model.flap.spring * model.precone : 0.0;
  gyroscopic_arm_ = 1.0 + model.flap.e * model.flap.first_moment / model.flap.inertia;
  beta_offset_ = hinged ? 0.0 : model.precone;
}

Eigen::VectorXd RigidBladeComponent::flap_combination() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(dof_count());
  c[0] = 1.0;
  return c;
}

bool RigidBladeComponent::harmonic_allowed(int dof, int n) const {
  return dof == 0 ? model_.flap_harmonic_allowed(n) : true;
}

BladeMotion RigidBladeComponent::motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                        const Eigen::VectorXd& q_ddot) const {
  BladeMotion m;
  m.beta = q[0] + beta_offset_;
  m.beta_dot = q_dot[0];
  m.beta_ddot = q_ddot.size() > 0 ? q_ddot[0] : 0.0;
  if (model_.has_lag) {
    m.zeta = q[1];
    m.zeta_dot = q_dot[1];
    m.zeta_ddot = q_ddot.size() > 1 ? q_ddot[1] : 0.0;
  }
  return m;
}

SectionVelocity RigidBladeComponent::velocity(const BladeCondition& cond, int i, double psi,
                                              const BladeMotion& m) const {
  const RadialPoint& p = model_.points[static_cast<std::size_t>(i)];
  const double c = std::cos(psi), s = std::sin(psi);
  SectionVelocity v;
  v.lambda_i = cond.inflow.induced(i, p.r, psi);
  v.lambda = cond.inflow.mu_z + v.lambda_i;
  // mu_y (air velocity toward -y_S) enters as the rotated in-plane wind.
  // The airframe's vibratory hub motion changes the air's velocity at the hub (zero without).
  const Eigen::Vector3d vib = cond.flight.vibratory_air(psi, cond.inflow.mu_z);
  v.lambda += vib.z();
  const double mu_x = cond.flight.mu_x + vib.x(), mu_y = cond.flight.mu_y + vib.y();
  const double wind_r = mu_x * c - mu_y * s;
  const double wind_t = mu_x * s + mu_y * c;
  v.u_T = p.r * (1.0 + cond.flight.spin_rate(psi)) + wind_t - (p.r - model_.lag.e) * m.zeta_dot;
  v.u_R = wind_r;
  v.u_P = v.lambda + (p.r - model_.flap.e) * m.beta_dot + wind_r * m.beta +
          p.r * cond.flight.hub_velocity(psi);
  const ControlAngles& u = cond.controls;
  v.theta = u.theta0 + p.twist + u.theta1c * c + u.theta1s * s + cond.flight.mast_pitch(psi) -
            model_.pitch_flap * m.beta;
  return v;
}

void RigidBladeComponent::forcing(const BladeCondition& cond, double psi,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                  dynamics::Workspace& /*w*/, Eigen::VectorXd& g) const {
  // The motion's empty modal vectors do not allocate: nothing here touches the heap.
  const BladeMotion m = motion(q, q_dot, Eigen::VectorXd());
  double flap_moment = 0, lag_moment = 0;
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const SectionVelocity v = velocity(cond, static_cast<int>(i), psi, m);
    const aero::SectionLoads s = aero::section_loads(p, section_options_, v.theta, v.u_T, v.u_P,
                                                     v.u_R);
    flap_moment += p.weight * (p.r - model_.flap.e) * s.fz;
    lag_moment += p.weight * (p.r - model_.lag.e) * s.fx;
  }
  // Gyroscopic moment of the shaft's angular velocity and the moment of its angular
  // acceleration: -int m r (r - e) dr (2 (w . ) + alpha'' x r) / I. The hub's linear acceleration
  // a is a body force -m a: on the flap -(S / I) a . d(u)/d(beta), on the lag -(S / I) a .
  // d(u)/d(zeta) (u the span direction, as in root_loads); the yaw acceleration alpha_z'' k x p
  // gives the lag alpha_z'' cos(beta) (cos(beta) + (e S / I) cos(zeta)).
  const Eigen::Vector3d a = cond.flight.hub_acceleration(psi);
  const double cb = std::cos(m.beta), sb = std::sin(m.beta);
  const double cz = std::cos(m.zeta), sz = std::sin(m.zeta);
  // A rotor-speed change s: the centrifugal stiffness (nu^2 less the spring) grows by 2 s, the
  // Coriolis coupling by s (the stiffness nu^2 q itself is on the left-hand side).
  const double spin = cond.flight.spin_rate(psi);
  g[0] = flap_moment / model_.flap.inertia + flap_preload_ -
         gyroscopic_arm_ * cond.flight.out_of_plane_acceleration(psi) -
         model_.flap.first_moment / model_.flap.inertia *
             (-sb * cz * a.x() + sb * sz * a.y() + cb * a.z()) -
         2.0 * spin * (model_.flap.nu2 - model_.flap.spring) * q[0];
  if (model_.has_lag) {
    const HingeDof& l = model_.lag;
    g[1] = lag_moment / l.inertia - 2.0 * (1.0 + spin) * m.beta * m.beta_dot -
           2.0 * spin * (l.nu2 - l.spring) * m.zeta - l.damper * m.zeta_dot +
           l.first_moment / l.inertia * cb * (sz * a.x() + cz * a.y()) +
           cb * (cb + l.e * l.first_moment / l.inertia * cz) * cond.flight.yaw_acceleration(psi);
  }
}

void RigidBladeComponent::sections(const BladeCondition& cond, double psi, const BladeMotion& m,
                                   std::vector<aero::SectionLoads>& loads,
                                   std::vector<SectionVelocity>* vel) const {
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const SectionVelocity v = velocity(cond, static_cast<int>(i), psi, m);
    loads[i] = aero::section_loads(p, section_options_, v.theta, v.u_T, v.u_P, v.u_R);
    if (vel) (*vel)[i] = v;
  }
}

RootLoads RigidBladeComponent::root_loads(const BladeCondition& cond, double psi,
                                          const BladeMotion& m,
                                          const std::vector<aero::SectionLoads>& loads) const {
  // Rotating hub frame (e_r outward, e_t in the direction of rotation, e_z up), blade axes by
  // lag (zeta, opposite to rotation) then flap (beta) about the flap hinge at e.
  const double cb = std::cos(m.beta), sb = std::sin(m.beta);
  const double cz = std::cos(m.zeta), sz = std::sin(m.zeta);
  const Eigen::Vector3d u(cb * cz, -cb * sz, sb);          // span direction
  const Eigen::Vector3d u_b(-sb * cz, sb * sz, cb);        // d u / d beta (blade normal)
  const Eigen::Vector3d u_z(-cb * sz, -cb * cz, 0.0);      // d u / d zeta
  const Eigen::Vector3d u_bz(sb * sz, sb * cz, 0.0);
  const Eigen::Vector3d u_zz(-cb * cz, cb * sz, 0.0);
  const Eigen::Vector3d lead(sz, cz, 0.0);                 // chordwise, toward the leading edge
  const double bd = m.beta_dot, zd = m.zeta_dot;
  // Acceleration per unit distance rho from the hinge (inertial frame, rotating components):
  // a = rho w + (-e, 0, 0), w = a_rel + 2 Omega x v_rel - (u_r, u_t, 0).
  const Eigen::Vector3d v_rel = u_b * bd + u_z * zd;
  const Eigen::Vector3d a_rel = -u * bd * bd + 2.0 * u_bz * bd * zd + u_zz * zd * zd +
                                u_b * m.beta_ddot + u_z * m.zeta_ddot;
  // With the shaft's angular velocity: the gyroscopic acceleration 2 (w . ) r up, r = e + rho
  // u_x (its constant part e with the hinge's, below).
  // The shaft's angular acceleration adds alpha'' x r (its z part with the gyroscopic term, the
  // yaw part alpha_z'' k x r in the plane); the hub's linear acceleration moves the hinge.
  const double gyro = cond.flight.out_of_plane_acceleration(psi);
  const double yaw = cond.flight.yaw_acceleration(psi);
  // A rotor-speed change s: centrifugal (1 + 2 s), Coriolis (1 + s), to first order.
  const double spin = cond.flight.spin_rate(psi);
  const double coriolis = 2.0 * (1.0 + spin), centrifugal = 1.0 + 2.0 * spin;
  const Eigen::Vector3d w = a_rel + Eigen::Vector3d(-coriolis * v_rel.y(), coriolis * v_rel.x(), 0.0) -
                            centrifugal * Eigen::Vector3d(u.x(), u.y(), 0.0) +
                            Eigen::Vector3d(-yaw * u.y(), yaw * u.x(), gyro * u.x());
  const double e = model_.flap.e;
  const HingeDof& f = model_.flap;
  const Eigen::Vector3d er(1.0, 0.0, 0.0);
  const Eigen::Vector3d a0 = Eigen::Vector3d(-centrifugal * e, yaw * e, gyro * e) +
                             cond.flight.hub_acceleration(psi);  // the hinge's acceleration
  Eigen::Vector3d force = -(f.first_moment * w + f.mass * a0);
  Eigen::Vector3d moment = -(e * f.first_moment * er.cross(w) + f.inertia * u.cross(w) +
                             f.first_moment * u.cross(a0) + e * f.mass * er.cross(a0));
  Eigen::Vector3d aero_moment = Eigen::Vector3d::Zero(), aero_force = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const auto& s = loads[i];
    const Eigen::Vector3d fa = p.weight * (s.fz * u_b - s.fx * lead + s.fr * u);
    const Eigen::Vector3d pos = e * er + (p.r - e) * u;
    aero_force += fa;
    aero_moment += pos.cross(fa);
  }
  force += aero_force;
  moment += aero_moment;
  return to_shaft_axes(psi, force, moment, aero_moment, aero_force);
}

}  // namespace rotorcraft::rotor
