#include "core/rotor/elastic_blade.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace rotorcraft::rotor {

ModalBlade modal_blade(const RotorModel& model, const structure::BendingModes& modes,
                       double rotor_speed) {
  const int P = static_cast<int>(model.points.size());
  require(modes.r.size() == P, "mode shapes", modes.r.size(),
          "evaluated at the model's " + std::to_string(P) + " radial points (shape_radii)");
  require(rotor_speed > 0, "rotor_speed", rotor_speed, "the modes of a rotating blade (> 0)");
  const double R = model.radius;
  const double rho_R3 = model.density * R * R * R;
  ModalBlade b;
  b.nu2 = (modes.omega / rotor_speed).array().square();
  b.mass = modes.generalized_mass / rho_R3;
  b.w = modes.flap;
  b.v = modes.lag;
  b.w_slope = modes.flap_slope * R;  // d / d(r / R)
  b.root_slope = modes.flap_root_slope * R;
  return b;
}

ElasticBladeComponent::ElasticBladeComponent(const RotorModel& model, ModalBlade modes)
    : model_(model), modes_(std::move(modes)) {
  section_options_.tip_mach = model.tip_mach;
  section_options_.yawed_flow = model.yawed_flow;
  section_options_.radial_drag = model.radial_drag;
  section_options_.linear = model.section_model == io::SectionModel::linear;
  section_options_.linear_lift_slope = model.linear_lift_slope;
  section_options_.linear_drag = model.linear_drag;
  const int n = dof_count();
  M_ = Eigen::MatrixXd::Identity(n, n);
  K_ = modes_.nu2.asDiagonal();
  // Damping estimate: the aerodynamic damping of linear lift, (1 / M_k) int 1/2 a c r w_k^2 dr
  // (the rigid blade's gamma / 8 for the rigid flap mode), and profile-drag damping of the lag
  // part with c_d ~ 0.01.
  C_ = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    double c = 0;
    for (std::size_t i = 0; i < model.points.size(); ++i) {
      const auto& p = model.points[i];
      const double w = modes_.w(static_cast<Eigen::Index>(i), k);
      const double v = modes_.v(static_cast<Eigen::Index>(i), k);
      if (p.lifting) c += p.weight * 0.5 * model.lock_lift_slope * p.chord * p.r * w * w;
      c += p.weight * 0.01 * p.chord * p.r * v * v;
    }
    C_(k, k) = c / modes_.mass[k];
  }
}

void ElasticBladeComponent::set_condition(const FlightCondition& flight,
                                          const ControlAngles& controls,
                                          const InflowField& inflow) {
  flight_ = flight;
  controls_ = controls;
  inflow_ = inflow;
}

SectionVelocity ElasticBladeComponent::velocity(int i, double psi, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& q_dot) const {
  const RadialPoint& p = model_.points[static_cast<std::size_t>(i)];
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Index row = i;
  const double w_dot = modes_.w.row(row).dot(q_dot);
  const double slope = modes_.w_slope.row(row).dot(q);
  const double v_dot = modes_.v.row(row).dot(q_dot);
  SectionVelocity v;
  v.lambda_i = inflow_.induced(i, p.r, psi);
  v.lambda = inflow_.mu_z + v.lambda_i;
  const double wind_r = flight_.mu_x * c - flight_.mu_y * s;
  const double wind_t = flight_.mu_x * s + flight_.mu_y * c;
  v.u_T = p.r + wind_t + v_dot;
  v.u_R = wind_r;
  v.u_P = v.lambda + w_dot + wind_r * slope;
  v.theta = controls_.theta0 + p.twist + controls_.theta1c * c + controls_.theta1s * s -
            model_.pitch_flap * modes_.root_slope.dot(q);
  return v;
}

void ElasticBladeComponent::forcing(double psi, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& q_dot, Eigen::VectorXd& g) const {
  g.setZero();
  for (std::size_t i = 0; i < model_.points.size(); ++i) {
    const auto& p = model_.points[i];
    const SectionVelocity v = velocity(static_cast<int>(i), psi, q, q_dot);
    const aero::SectionLoads s = aero::section_loads(p, section_options_, v.theta, v.u_T, v.u_P,
                                                     v.u_R);
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    // Generalised force: lift-direction force on the flap deflection, the drag-direction force
    // (toward lag) against the lead deflection.
    g.noalias() += p.weight * (s.fz * modes_.w.row(row).transpose() -
                               s.fx * modes_.v.row(row).transpose());
  }
  g = g.cwiseQuotient(modes_.mass);
}

}  // namespace rotorcraft::rotor
