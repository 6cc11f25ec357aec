#include "core/rotor/elastic_blade.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"

namespace rotorcraft::rotor {

namespace {

Eigen::MatrixXd columns(const Eigen::MatrixXd& x, const std::vector<int>& keep) {
  Eigen::MatrixXd out(x.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = x.col(keep[j]);
  return out;
}

Eigen::VectorXd entries(const Eigen::VectorXd& x, const std::vector<int>& keep) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) out[static_cast<Eigen::Index>(j)] = x[keep[j]];
  return out;
}

[[noreturn]] void foreign_workspace() {
  throw InputError("elastic blade forcing workspace", "another component's",
                   "a workspace from this component's make_workspace()");
}

}  // namespace

ModalBlade modal_blade(const RotorModel& model, const structure::BladeStructure& blade,
                       structure::BendingModeOptions o, int count, const std::vector<int>& keep) {
  const double R = model.radius, Omega = model.omega;
  require(std::abs(blade.radius - R) <= 1e-9 * R, "blade structure radius", blade.radius,
          "the rotor radius " + std::to_string(R) + " m");
  o.shape_radii.clear();
  for (const auto& p : model.points) o.shape_radii.push_back(p.r * R);
  const structure::BendingModes at_points = structure::bending_modes(blade, Omega, o);
  const double lo = std::min(o.flap_offset, o.lag_offset);
  const int G = 101;
  o.shape_radii.clear();
  for (int i = 0; i < G; ++i) o.shape_radii.push_back(lo + (R - lo) * i / (G - 1));
  const structure::BendingModes on_grid = structure::bending_modes(blade, Omega, o);
  std::vector<int> k = keep;
  if (k.empty()) {
    require(count >= 1 && count <= at_points.omega.size(), "rotor.blade.modes.bending", count,
            "between 1 and " + std::to_string(at_points.omega.size()) + " modes");
    for (int j = 0; j < count; ++j) k.push_back(j);
  }
  for (int j : k)
    require(j >= 0 && j < at_points.omega.size(), "mode index", j, "an existing mode");
  const double rho_R2 = model.density * R * R, rho_R3 = rho_R2 * R;
  ModalBlade b;
  b.nu2 = (entries(at_points.omega, k) / Omega).array().square();
  b.mass = entries(at_points.generalized_mass, k) / rho_R3;
  b.w = columns(at_points.flap, k);
  b.v = columns(at_points.lag, k);
  b.w_slope = columns(at_points.flap_slope, k) * R;  // d / d(r / R)
  b.v_slope = columns(at_points.lag_slope, k) * R;
  b.root_slope = entries(at_points.flap_root_slope, k) * R;
  b.lag_root_slope = entries(at_points.lag_root_slope, k) * R;
  // The lag damper acts at a lag hinge (articulated hub with the lag degree of freedom).
  if (o.lag_root && *o.lag_root == structure::RootRestraint::cantilever) {
    b.lag_damper = 0.0;
  } else if (o.root == structure::RootRestraint::hinged) {
    b.lag_damper = model.lag.damper * model.lag.inertia;
  }
  b.flap_tip = columns(on_grid.flap, k).row(G - 1).transpose();
  b.flap_root = o.flap_offset / R;
  b.grid_r = on_grid.r / R;
  b.grid_w = columns(on_grid.flap, k);
  b.grid_v = columns(on_grid.lag, k);
  b.grid_w_slope = columns(on_grid.flap_slope, k) * R;
  b.grid_v_slope = columns(on_grid.lag_slope, k) * R;
  // Simpson weights on the odd-sized grid (O(h^4) for the smooth parts of the integrands).
  const double h = (R - lo) / R / (G - 1);
  b.grid_weight.resize(G);
  for (int i = 0; i < G; ++i)
    b.grid_weight[i] = h / 3.0 * (i == 0 || i == G - 1 ? 1.0 : (i % 2 ? 4.0 : 2.0));
  b.grid_mass.resize(G);
  b.grid_cg.resize(G);
  b.grid_twist.resize(G);
  for (int i = 0; i < G; ++i) {
    const auto sec = structure::section_at(blade.sections, on_grid.r[i]);
    b.grid_mass[i] = sec.mass / rho_R2;
    b.grid_cg[i] = sec.cg / R;
    b.grid_twist[i] = sec.twist;
  }
  b.modes_collective = o.collective;
  // Inboard of the offset the blade does not deflect: its centrifugal force only.
  const int n_in = 32;
  for (int i = 0; i < n_in; ++i) {
    const double r = (lo / R) * (i + 0.5) / n_in;
    b.inboard_centrifugal +=
        (lo / R) / n_in * r * structure::section_at(blade.sections, r * R).mass / rho_R2;
  }
  b.structural_damping = Eigen::VectorXd::Zero(b.nu2.size());
  for (Eigen::Index j = 0; j < b.nu2.size(); ++j) {
    // A rigid rotation (no curvature: its frequency is the centrifugal 1 / rev or the lag
    // hinge's) has no strain to dissipate: only the elastic modes are damped.
    const double curvature = at_points.flap_curvature.col(k[j]).cwiseAbs().maxCoeff() +
                             at_points.lag_curvature.col(k[j]).cwiseAbs().maxCoeff();
    if (curvature > 1e-9)
      b.structural_damping[j] = blade.structural_damping * std::sqrt(b.nu2[j]) * b.mass[j];
  }
  if (model.hub_type == rotor::HubType::gimballed || model.hub_type == rotor::HubType::teetering)
    add_hub_rotation(b, model);
  return b;
}

ElasticBladeComponent::ElasticBladeComponent(const RotorModel& model, ModalBlade modes)
    : model_(model), modes_(std::move(modes)), section_options_(section_options(model)) {
  const int n = dof_count();
  assemble_couplings(modes_, model, M_, K_);
  // Damping estimate: the aerodynamic damping of linear lift, (1 / M_k) int 1/2 a c r w_k^2 dr
  // (the rigid blade's gamma / 8 for the rigid flap mode), and profile-drag damping of the lag
  // part with c_d ~ 0.01.
  has_lag_motion_ = modes_.grid_v.size() > 0 && modes_.grid_v.cwiseAbs().maxCoeff() > 0.0;
  // The full matrix: with a hub rotation the degrees of freedom are coupled through the
  // aerodynamic damping too (a diagonal estimate lets soft blades on a gimbal diverge).
  C_ = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < model.points.size(); ++i) {
    const auto& p = model.points[i];
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    const Eigen::VectorXd w = modes_.w.row(row).transpose(), v = modes_.v.row(row).transpose();
    if (p.lifting) C_.noalias() += (p.weight * 0.5 * model.lock_lift_slope * p.chord * p.r) * w * w.transpose();
    C_.noalias() += (p.weight * 0.01 * p.chord * p.r) * v * v.transpose();
  }
  if (modes_.lag_damper > 0)
    C_ += modes_.lag_damper * modes_.lag_root_slope * modes_.lag_root_slope.transpose();
  if (modes_.structural_damping.size() == n) C_ += modes_.structural_damping.asDiagonal();
  if (modes_.pitch_dof >= 0) C_(modes_.pitch_dof, modes_.pitch_dof) += modes_.control_damping;
  // Aerodynamic spring estimate: the linear lift of a twist, 1/2 a c r^2 theta_t, on the flap
  // shapes (S_kt = -int 1/2 a c r^2 w_k theta_t dr); without it the iteration between a soft
  // torsion and the flap it drives through a cg offset can diverge where the solution exists.
  if (modes_.pitch_dof >= 0 || modes_.torsion_first >= 0) {
    S_ = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < model.points.size(); ++i) {
      const auto& p = model.points[i];
      if (!p.lifting) continue;
      const Eigen::Index row = static_cast<Eigen::Index>(i);
      S_.noalias() -= (p.weight * 0.5 * model.lock_lift_slope * p.chord * p.r * p.r) *
                      modes_.w.row(row).transpose() * modes_.theta.row(row);
    }
  }
}

ElasticBladeComponent::Workspace::Workspace(Eigen::Index G)
    : shortening(G), shortening_rate(G) {
  for (auto* x : {&force_w, &force_v, &force_ws, &force_vs, &force_t, &grid_w_q, &grid_v_q,
                  &grid_phi_q})
    x->setZero(G);
}

std::unique_ptr<dynamics::Workspace> ElasticBladeComponent::make_workspace() const {
  return std::make_unique<Workspace>(modes_.grid_r.size());
}

bool ElasticBladeComponent::harmonic_allowed(int dof, int n) const {
  return dof == modes_.hub_dof ? model_.flap_harmonic_allowed(n) : true;
}

void add_hub_rotation(ModalBlade& b, const RotorModel& model) {
  const Eigen::Index P = b.w.rows(), G = b.grid_r.size(), n = b.nu2.size();
  auto prepend = [](Eigen::MatrixXd& x, const Eigen::VectorXd& column) {
    Eigen::MatrixXd y(x.rows(), x.cols() + 1);
    y.col(0) = column;
    y.rightCols(x.cols()) = x;
    x = y;
  };
  auto prepend_value = [](Eigen::VectorXd& x, double v) {
    Eigen::VectorXd y(x.size() + 1);
    y[0] = v;
    y.tail(x.size()) = x;
    x = y;
  };
  Eigen::VectorXd r_points(P);
  for (Eigen::Index i = 0; i < P; ++i) r_points[i] = model.points[static_cast<std::size_t>(i)].r;
  // Mass and stiffness of the cantilevered modes, then the hub rotation's rows and columns.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1), K = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.bottomRightCorner(n, n) = b.mass.asDiagonal();
  K.bottomRightCorner(n, n) = b.nu2.cwiseProduct(b.mass).asDiagonal();
  double I = 0;
  for (Eigen::Index i = 0; i < G; ++i) {
    const double dm = b.grid_weight[i] * b.grid_mass[i];
    I += dm * b.grid_r[i] * b.grid_r[i];
    for (Eigen::Index k = 0; k < n; ++k) M(0, k + 1) += dm * b.grid_r[i] * b.grid_w(i, k);
  }
  M(0, 0) = I;
  M.col(0).tail(n) = M.row(0).tail(n).transpose();
  K.row(0) = M.row(0);  // centrifugal: K_hh = int m r^2, K_hk = int m r w_k
  K.col(0) = M.col(0);
  // The gimbal or teeter spring, per blade as the rigid blade's (rotor_model: 2 K / N about
  // each gimbal axis, K / 2 for a teeter), in the rigid blade's inertia unit.
  K(0, 0) += model.flap.spring * model.flap.inertia;
  prepend(b.w, r_points);
  prepend(b.w_slope, Eigen::VectorXd::Ones(P));
  prepend(b.v, Eigen::VectorXd::Zero(P));
  prepend(b.v_slope, Eigen::VectorXd::Zero(P));
  prepend(b.grid_w, b.grid_r);
  prepend(b.grid_w_slope, Eigen::VectorXd::Ones(G));
  prepend(b.grid_v, Eigen::VectorXd::Zero(G));
  prepend(b.grid_v_slope, Eigen::VectorXd::Zero(G));
  prepend_value(b.nu2, 1.0);
  prepend_value(b.mass, I);
  prepend_value(b.root_slope, 1.0);
  prepend_value(b.lag_root_slope, 0.0);
  prepend_value(b.structural_damping, 0.0);
  prepend_value(b.flap_tip, 1.0);
  b.hub_dof = 0;
  b.mass_matrix = M;
  b.stiffness_matrix = K;
}

SectionVelocity ElasticBladeComponent::velocity(const BladeCondition& cond, int i, double psi,
                                                const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& q_dot) const {
  const RadialPoint& p = model_.points[static_cast<std::size_t>(i)];
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Index row = i;
  const double w_dot = modes_.w.row(row).dot(q_dot);
  const double slope = modes_.w_slope.row(row).dot(q);
  const double v_dot = modes_.v.row(row).dot(q_dot);
  SectionVelocity v;
  v.lambda_i = cond.inflow.induced(i, p.r, psi);
  v.lambda = cond.inflow.mu_z + v.lambda_i;
  // The airframe's vibratory hub motion changes the air's velocity at the hub (zero without).
  const Eigen::Vector3d vib = cond.flight.vibratory_air(psi, cond.inflow.mu_z);
  v.lambda += vib.z();
  const double mu_x = cond.flight.mu_x + vib.x(), mu_y = cond.flight.mu_y + vib.y();
  const double wind_r = mu_x * c - mu_y * s;
  const double wind_t = mu_x * s + mu_y * c;
  // A rotor-speed change moves the section through the air faster (its centrifugal and Coriolis
  // changes are not modelled in the elastic blade: docs/theory/stability.md).
  v.u_T = p.r * (1.0 + cond.flight.spin_rate(psi)) + wind_t + v_dot;
  v.u_R = wind_r;
  v.u_P = v.lambda + w_dot + wind_r * (slope + axis(p.r).z_slope) +
          p.r * cond.flight.hub_velocity(psi);
  const double elastic_twist = modes_.theta.size() ? modes_.theta.row(row).dot(q) : 0.0;
  v.theta = elastic_twist + cond.controls.theta0 + p.twist + cyclic_pitch(cond, psi) -
            modes_.pitch_coupling.dot(q);
  return v;
}

Eigen::VectorXd ElasticBladeComponent::flap_combination() const {
  return modes_.flap_tip / (1.0 - modes_.flap_root);
}

BladeMotion ElasticBladeComponent::motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                          const Eigen::VectorXd& q_ddot) const {
  BladeMotion m;
  m.q = q;
  m.q_dot = q_dot;
  m.q_ddot = q_ddot.size() == q.size() ? q_ddot : Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd c = flap_combination();
  m.beta = c.dot(q) + flap_offset();
  m.beta_dot = c.dot(q_dot);
  m.beta_ddot = c.dot(m.q_ddot);
  return m;
}

void ElasticBladeComponent::sections(const BladeCondition& cond, double psi, const BladeMotion& m,
                                     std::vector<aero::SectionLoads>& loads,
                                     std::vector<SectionVelocity>* vel) const {
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const SectionVelocity v = velocity(cond, static_cast<int>(i), psi, m.q, m.q_dot);
    loads[i] = aero::section_loads(p, section_options_, v.theta, v.u_T, v.u_P, v.u_R);
    if (vel) (*vel)[i] = v;
  }
}

void ElasticBladeComponent::foreshortening(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                           Eigen::VectorXd& s, Eigen::VectorXd& s_dot,
                                           const Eigen::VectorXd* q_ddot,
                                           Eigen::VectorXd* s_ddot) const {
  // s(r) = 1/2 int_e^r (w_p'^2 + v_p'^2) dr with the total slopes w_p' = z0' + w' and
  // v_p' = y0' + v' of the preconed, drooped and swept blade, its rate
  // int (w_p' w_dot' + v_p' v_dot') dr and (when q_ddot is given) its acceleration
  // int (w_p' w_ddot' + w_dot'^2 + v_p' v_ddot' + v_dot'^2) dr, on the grid by the trapezoidal
  // rule; less the radial displacement z_FA beta_G of an underslung blade on a tilting hub.
  const Eigen::Index G = modes_.grid_r.size();
  double a_prev = 0.0, b_prev = 0.0, c_prev = 0.0;
  for (Eigen::Index i = 0; i < G; ++i) {
    const Axis ax = axis(modes_.grid_r[i]);
    const double ws = modes_.grid_w_slope.row(i).dot(q) + ax.z_slope;
    const double vs = modes_.grid_v_slope.row(i).dot(q) + ax.y_slope;
    const double wr = modes_.grid_w_slope.row(i).dot(q_dot);
    const double vr = modes_.grid_v_slope.row(i).dot(q_dot);
    const double a = 0.5 * (ws * ws + vs * vs), b = ws * wr + vs * vr;
    double c = 0.0;
    if (q_ddot)
      c = ws * modes_.grid_w_slope.row(i).dot(*q_ddot) + wr * wr +
          vs * modes_.grid_v_slope.row(i).dot(*q_ddot) + vr * vr;
    if (i == 0) {
      s[0] = s_dot[0] = 0.0;
      if (s_ddot) (*s_ddot)[0] = 0.0;
    } else {
      const double dr = modes_.grid_r[i] - modes_.grid_r[i - 1];
      s[i] = s[i - 1] + 0.5 * (a_prev + a) * dr;
      s_dot[i] = s_dot[i - 1] + 0.5 * (b_prev + b) * dr;
      if (s_ddot) (*s_ddot)[i] = (*s_ddot)[i - 1] + 0.5 * (c_prev + c) * dr;
    }
    a_prev = a;
    b_prev = b;
    c_prev = c;
  }
  if (modes_.hub_dof >= 0 && modes_.undersling != 0.0) {
    const int h = modes_.hub_dof;
    s.array() -= modes_.undersling * q[h];
    s_dot.array() -= modes_.undersling * q_dot[h];
    if (s_ddot && q_ddot) s_ddot->array() -= modes_.undersling * (*q_ddot)[h];
  }
}

double ElasticBladeComponent::flap_offset() const {
  return (axis(1.0).z - axis(modes_.flap_root).z) / (1.0 - modes_.flap_root);
}

ElasticBladeComponent::Axis ElasticBladeComponent::axis(double r) const {
  Axis a;
  const double outboard = r > modes_.pitch_bearing ? r - modes_.pitch_bearing : 0.0;
  const double step = r > modes_.pitch_bearing ? 1.0 : 0.0;
  a.y = modes_.torque_offset - modes_.sweep * outboard;
  a.z = modes_.precone * r - modes_.undersling - modes_.droop * outboard;
  a.y_slope = -modes_.sweep * step;
  a.z_slope = modes_.precone - modes_.droop * step;
  return a;
}

double ElasticBladeComponent::cyclic_pitch(const BladeCondition& cond, double psi) {
  // With the mast-bending pitch feedback of a vibrating airframe (zero without).
  return cond.controls.theta1c * std::cos(psi) + cond.controls.theta1s * std::sin(psi) +
         cond.flight.mast_pitch(psi);
}

Eigen::Vector3d ElasticBladeComponent::gravity(const BladeCondition& cond, double psi) const {
  // Gravity -g k_E is (g sin alpha, 0, -g cos alpha) in shaft axes tilted aft by alpha; in the
  // rotating frame (e_r, e_t, e_z) at psi (psi = 0 aft).
  const double G = modes_.gravity, a = cond.flight.shaft_angle;
  return G * Eigen::Vector3d(std::sin(a) * std::cos(psi), -std::sin(a) * std::sin(psi),
                             -std::cos(a));
}

template <class Visit>
void ElasticBladeComponent::for_each_force(const BladeCondition& cond, double psi,
                                           const BladeMotion& m,
                                           const std::vector<aero::SectionLoads>& loads,
                                           Visit&& visit, bool weight) const {
  const Eigen::Index G = modes_.grid_r.size();
  Eigen::VectorXd shortening(G), rate(G), acceleration(G);
  foreshortening(m.q, m.q_dot, shortening, rate, &m.q_ddot, &acceleration);
  auto shortened = [&](double r) {  // linear interpolation on the grid (0 inboard of it)
    if (r <= modes_.grid_r[0]) return 0.0;
    const double x = (r - modes_.grid_r[0]) / (modes_.grid_r[G - 1] - modes_.grid_r[0]) * (G - 1);
    const Eigen::Index j = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), G - 2);
    const double f = x - static_cast<double>(j);
    return (1 - f) * shortening[j] + f * shortening[j + 1];
  };
  // The hub's acceleration is a body force like gravity, but on the hub loads too (weight =
  // false drops only the gravity); the shaft's angular acceleration adds to the gyroscopic term
  // (out of plane) and, about the shaft, the in-plane -r alpha_z''.
  const Eigen::Vector3d g = (weight ? gravity(cond, psi) : Eigen::Vector3d::Zero()) -
                            cond.flight.hub_acceleration(psi);
  const double cyclic = cyclic_pitch(cond, psi);
  const double gyro = cond.flight.out_of_plane_acceleration(psi);
  const double yaw = cond.flight.yaw_acceleration(psi);
  for (Eigen::Index i = 0; i < G; ++i) {
    const double w = modes_.grid_w.row(i).dot(m.q), v = modes_.grid_v.row(i).dot(m.q);
    const double v_dot = modes_.grid_v.row(i).dot(m.q_dot);
    const double w_ddot = modes_.grid_w.row(i).dot(m.q_ddot);
    const double v_ddot = modes_.grid_v.row(i).dot(m.q_ddot);
    const double r = modes_.grid_r[i], x = r - shortening[i];
    const Axis ax = axis(r);
    const double z = ax.z + w;
    const double mass = modes_.grid_weight[i] * modes_.grid_mass[i];
    // The section's pitch and pitch acceleration (commanded, kinematic coupling, twist dofs).
    const double theta_mean = modes_.modes_collective + modes_.grid_twist[i];
    const double phi = modes_.grid_phi.row(i).dot(m.q);
    const double theta = cond.controls.theta0 + modes_.grid_twist[i] + cyclic + phi;
    const double phi_ddot = -cyclic + modes_.grid_phi.row(i).dot(m.q_ddot);
    // The cg, x_I aft of the elastic axis: (y, z) offset -x_I (cos theta, sin theta), its
    // acceleration from the pitch acceleration (linearised about the modes' pitch).
    const double xI = modes_.grid_cg[i];
    const double y_cg = ax.y + v - xI * std::cos(theta), z_cg = z - xI * std::sin(theta);
    const double y_ddot = v_ddot + xI * std::sin(theta_mean) * phi_ddot;
    const double z_ddot = w_ddot - xI * std::cos(theta_mean) * phi_ddot;
    // With the radial motion -s of the shortening: its acceleration -s'' and its Coriolis force
    // 2 s' (the rigid blade's 2 beta beta').
    const Eigen::Vector3d f = mass * Eigen::Vector3d(x + 2.0 * v_dot + acceleration[i] + g.x(),
                                                     y_cg - y_ddot + 2.0 * rate[i] + g.y() -
                                                         yaw * r,
                                                     -z_ddot + g.z() - gyro * r);
    // Rotational inertia about the cg (the polar inertia less the cg's transfer term): its
    // angular acceleration and propeller moment, nose-up about the span.
    const double I_cg = modes_.grid_weight[i] *
                        (modes_.grid_I_theta[i] - modes_.grid_mass[i] * xI * xI);
    const double couple = -I_cg * (phi_ddot + 0.5 * std::sin(2.0 * theta));
    visit(r, Eigen::Vector3d(x, y_cg, z_cg), f, false, couple);
  }
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const auto& s = loads[i];
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    const Axis ax = axis(p.r);
    const double ws = modes_.w_slope.row(row).dot(m.q) + ax.z_slope;
    const double vs = modes_.v_slope.row(row).dot(m.q) + ax.y_slope;
    const Eigen::Vector3d u = Eigen::Vector3d(1.0, vs, ws).normalized();
    const Eigen::Vector3d n = Eigen::Vector3d(-ws, 0.0, 1.0).normalized();
    const Eigen::Vector3d t = Eigen::Vector3d(-vs, 1.0, 0.0).normalized();
    const Eigen::Vector3d fa = p.weight * (s.fz * n - s.fx * t + s.fr * u);
    visit(p.r,
          Eigen::Vector3d(p.r - shortened(p.r), ax.y + modes_.v.row(row).dot(m.q),
                          ax.z + modes_.w.row(row).dot(m.q)),
          fa, true, p.weight * s.moment);
  }
}

RootLoads ElasticBladeComponent::root_loads(const BladeCondition& cond, double psi,
                                            const BladeMotion& m,
                                            const std::vector<aero::SectionLoads>& loads) const {
  // The rigid root inboard of the offset adds its centrifugal force. The hub loads are the
  // rotor's: without the blades' weight (a static load of the aircraft's mass; the blade loads
  // include it). The sections' couples (pitching moments, rotational inertia) are not in the
  // hub moments, as for the rigid blade.
  Eigen::Vector3d force = Eigen::Vector3d(modes_.inboard_centrifugal, 0.0, 0.0);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), aero_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero();
  for_each_force(cond, psi, m, loads, [&](double, const Eigen::Vector3d& pos,
                                          const Eigen::Vector3d& f,
                                    bool aero, double) {
    force += f;
    if (aero) aero_force += f;
    (aero ? aero_moment : moment) += pos.cross(f);
  }, false);
  moment += aero_moment;
  return to_shaft_axes(psi, force, moment, aero_moment, aero_force);
}

ElasticBladeComponent::StationLoads ElasticBladeComponent::station_loads(
    double r, const BladeMotion& m, const std::vector<aero::SectionLoads>& loads,
    double psi) const {
  require(r >= modes_.grid_r[0] - 1e-12 && r <= 1.0, "station r/R", r,
          "between the root offset and the tip");
  // The deflected station (the elastic axis): the nearest grid point.
  const Eigen::Index nearest = nearest_grid_point(r);
  Eigen::VectorXd s(modes_.grid_r.size()), s_dot(modes_.grid_r.size());
  foreshortening(m.q, m.q_dot, s, s_dot);
  const Axis ax = axis(modes_.grid_r[nearest]);
  const Eigen::Vector3d station(modes_.grid_r[nearest] - s[nearest],
                                ax.y + modes_.grid_v.row(nearest).dot(m.q),
                                ax.z + modes_.grid_w.row(nearest).dot(m.q));
  StationLoads out;
  for_each_force(condition(), psi, m, loads, [&](double ri, const Eigen::Vector3d& pos,
                                    const Eigen::Vector3d& f, bool aero, double couple) {
    if (ri < r) return;
    // An interior grid point at the station itself carries half its trapezoidal weight
    // outboard (the root point's half weight lies all outboard).
    const double share =
        !aero && std::abs(ri - r) < 1e-12 && ri > modes_.grid_r[0] + 1e-12 ? 0.5 : 1.0;
    const Eigen::Vector3d arm = pos - station, g = share * f;
    out.force += g;
    out.flap_moment += arm.x() * g.z() - arm.z() * g.x();
    out.lag_moment += arm.x() * g.y() - arm.y() * g.x();
    out.torsion_moment += arm.y() * g.z() - arm.z() * g.y() + share * couple;
  });
  return out;
}

Eigen::Index ElasticBladeComponent::nearest_grid_point(double r) const {
  Eigen::Index nearest = 0;
  for (Eigen::Index i = 0; i < modes_.grid_r.size(); ++i)
    if (std::abs(modes_.grid_r[i] - r) < std::abs(modes_.grid_r[nearest] - r)) nearest = i;
  return nearest;
}

double ElasticBladeComponent::section_pitch(double r, double psi, const Eigen::VectorXd& q) const {
  const Eigen::Index nearest = nearest_grid_point(r);
  const BladeCondition& c = condition();
  return c.controls.theta0 + modes_.grid_twist[nearest] + cyclic_pitch(c, psi) +
         modes_.grid_phi.row(nearest).dot(q);
}

double ElasticBladeComponent::pitch_link_moment(double psi, const BladeMotion& m,
                                                const std::vector<aero::SectionLoads>& loads) const {
  if (modes_.pitch_dof >= 0) {
    const int p = modes_.pitch_dof;
    return modes_.control_stiffness * m.q[p] + modes_.control_damping * m.q_dot[p];
  }
  return station_loads(std::max(modes_.pitch_bearing, modes_.grid_r[0]), m, loads, psi)
      .torsion_moment;
}

void ElasticBladeComponent::forcing(const BladeCondition& cond, double psi,
                                    const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                    dynamics::Workspace& work, Eigen::VectorXd& g) const {
  // The caller's buffers (one workspace per thread): the component itself is not written.
  auto* ws = dynamic_cast<Workspace*>(&work);
  if (ws == nullptr || ws->shortening.size() != modes_.grid_r.size())
    foreign_workspace();  // no strings built on the good path (no allocation)
  g.setZero();
  const int pitch = modes_.pitch_dof;
  double bent_blade = 0.0;  // the rigid pitch's moment of the forces on the bent blade
  const Axis at_bearing = axis(modes_.pitch_bearing);
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const SectionVelocity v = velocity(cond, static_cast<int>(i), psi, q, q_dot);
    const aero::SectionLoads s = aero::section_loads(p, section_options_, v.theta, v.u_T, v.u_P,
                                                     v.u_R);
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    // Generalised force: lift-direction force on the flap deflection, the drag-direction force
    // (toward lag) against the lead deflection.
    g.noalias() += p.weight * (s.fz * modes_.w.row(row).transpose() -
                               s.fx * modes_.v.row(row).transpose());
    // Twist dofs: the section pitching moment about the elastic axis on the twist shapes.
    if (modes_.theta.size()) g.noalias() += (p.weight * s.moment) * modes_.theta.row(row).transpose();
    // The rigid pitch turns the blade about the (straight) feathering axis: the lift on the
    // lead-deflected blade and the in-plane force on the flapped one add their moments.
    if (pitch >= 0 && p.r >= modes_.pitch_bearing) {
      const Axis ax = axis(p.r);
      bent_blade += p.weight * ((ax.y - at_bearing.y + modes_.v.row(row).dot(q)) * s.fz -
                                (ax.z - at_bearing.z + modes_.w.row(row).dot(q)) * (-s.fx));
    }
  }
  if (modes_.structural_damping.size() == q_dot.size())
    g.noalias() -= modes_.structural_damping.cwiseProduct(q_dot);
  if (pitch >= 0) g[pitch] -= modes_.control_damping * q_dot[pitch];
  // Lag damper: the moment C zeta' at the lag hinge, zeta = -v'(e), on each mode's hinge slope;
  // limited to +-M_max (relief valve) when a limit is given.
  if (modes_.lag_damper > 0) {
    double moment = modes_.lag_damper * modes_.lag_root_slope.dot(q_dot);
    moment = std::clamp(moment, -modes_.lag_damper_limit, modes_.lag_damper_limit);
    g.noalias() -= moment * modes_.lag_root_slope;
  }
  // Coriolis force of the radial shortening rate on the lag deflection (the rigid blade's
  // -2 beta beta' in the lag equation), integrated on the structural grid.
  if (has_lag_motion_) {
    foreshortening(q, q_dot, ws->shortening, ws->shortening_rate);
    for (Eigen::Index i = 0; i < modes_.grid_r.size(); ++i)
      g.noalias() += (2.0 * modes_.grid_weight[i] * modes_.grid_mass[i] * ws->shortening_rate[i]) *
                     modes_.grid_v.row(i).transpose();
  }
  // Section inertia on the grid (docs/theory/elastic-blade-pitch.md): root geometry, gravity, the cg
  // offset's steady and cyclic terms, and the twist dofs' propeller moment of the commanded
  // pitch (their parts linear in q are in M and K).
  // The hub's acceleration and the shaft's angular acceleration as in for_each_force.
  const Eigen::Vector3d grav = gravity(cond, psi) - cond.flight.hub_acceleration(psi);
  const double cyclic = cyclic_pitch(cond, psi);
  const double gyro = cond.flight.out_of_plane_acceleration(psi);
  const double yaw = cond.flight.yaw_acceleration(psi);
  const double chi = cond.controls.theta0 - modes_.modes_collective + cyclic;
  const bool twist = modes_.grid_theta.size() > 0 && (pitch >= 0 || modes_.torsion_first >= 0);
  // Per grid point the scalar forces on the flap and lag shapes and slopes and on the twist
  // shapes, then one matrix-transpose product each (no per-point row access of the shapes).
  const Eigen::Index G = modes_.grid_r.size();
  Eigen::VectorXd &fw = ws->force_w, &fv = ws->force_v, &fws = ws->force_ws,
                  &fvs = ws->force_vs, &ft = ws->force_t;
  if (pitch >= 0) {
    ws->grid_w_q.noalias() = modes_.grid_w * q;
    ws->grid_v_q.noalias() = modes_.grid_v * q;
  }
  if (twist) ws->grid_phi_q.noalias() = modes_.grid_phi * q;
  for (Eigen::Index i = 0; i < G; ++i) {
    const double wgt = modes_.grid_weight[i], r = modes_.grid_r[i];
    const double mass = wgt * modes_.grid_mass[i], xI = modes_.grid_cg[i];
    const double theta_mean = modes_.modes_collective + modes_.grid_twist[i];
    const double c = std::cos(theta_mean), s = std::sin(theta_mean);
    // Bending: the centrifugal force m (r, y0) normal to the undeformed axis (precone, droop,
    // sweep, torque offset: -r z0' on the flap, y0 - r y0' on the lag shapes), gravity, and the
    // cg's centrifugal force and commanded-pitch acceleration.
    const Axis ax = axis(r);
    // The shaft's angular velocity: the gyroscopic force -2 m r (w . ) up, with the weight.
    const double up = grav.z() - gyro * r;
    fw[i] = mass * (up - r * ax.z_slope);
    const double lead = grav.y() - yaw * r;
    fv[i] = mass * (lead + ax.y - r * ax.y_slope);
    fws[i] = fvs[i] = 0.0;
    if (xI != 0.0) {
      fws[i] = mass * xI * r * std::sin(theta_mean + chi);
      fw[i] -= mass * xI * c * cyclic;
      fvs[i] = mass * xI * r * std::cos(theta_mean + chi);
      fv[i] += mass * xI * (s * cyclic - std::cos(theta_mean + chi));
    }
    if (pitch >= 0 && r >= modes_.pitch_bearing) {
      const double y = ax.y + ws->grid_v_q[i], z = ax.z + ws->grid_w_q[i];
      bent_blade += mass * ((y - at_bearing.y) * up - (z - at_bearing.z) * (y + lead));
    }
    if (!twist) continue;
    const double I = wgt * modes_.grid_I_theta[i], phi = ws->grid_phi_q[i];
    const double theta = cond.controls.theta0 + modes_.grid_twist[i] + cyclic + phi;
    ft[i] = I * (phi + cyclic - 0.5 * std::sin(2.0 * theta));
    if (xI != 0.0)
      ft[i] += mass * xI * (s * lead - c * up + r * (c * ax.z_slope - s * ax.y_slope));
  }
  g.noalias() += modes_.grid_w.transpose() * fw;
  g.noalias() += modes_.grid_v.transpose() * fv;
  g.noalias() += modes_.grid_w_slope.transpose() * fws;
  g.noalias() += modes_.grid_v_slope.transpose() * fvs;
  if (twist) g.noalias() += modes_.grid_theta.transpose() * ft;
  if (pitch >= 0) g[pitch] += bent_blade;
}

}  // namespace rotorcraft::rotor
