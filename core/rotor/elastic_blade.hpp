#pragma once
// Elastic blade: coupled flap-lag bending in the rotating modes of core/structure/modes.hpp
// (seed Part I sections 2.2 and 2.3; issue 6 groundwork: bending only, no torsion, pitch or
// hub degrees of freedom yet). Degrees of freedom: the modal amplitudes q_k (tip deflection / R
// of mode k). With the rotating modes the structural and centrifugal terms are diagonal:
//     q_k'' + nu_k^2 q_k = (1 / M_k) int (w_k F_z - v_k F_x) dr        (d/dpsi, seed units)
// nu_k = omega_k / Omega, M_k = int m (w_k^2 + v_k^2) dr / (rho R^3) (the generalised mass in
// the rigid blade's inertia unit rho R^5 / R^2), w_k, v_k the mode's flap (up) and lag (lead)
// deflections per unit q_k, F_z the section lift-direction force and F_x the drag-direction one
// of aero::section_loads. Section velocities to lowest order in the motion, as the rigid blade's
// with (r - e) beta -> w(r) and -(r - e) zeta -> v(r):
//     u_T = r + mu_x sin psi + v',   u_P = lambda + w' + mu_x cos psi dw/dr,
//     theta = theta_0 + theta_tw + theta_1c cos psi + theta_1s sin psi - tan(delta3) dw/dr(e).
// Not yet (docs/theory/blade-modes.md): the Coriolis and nonlinear terms of the seed's equations,
// torsion, the pitch and gimbal / teeter degrees of freedom, and the loads.
#include <Eigen/Core>
#include <vector>

#include "core/rotor/rigid_blade.hpp"
#include "core/structure/modes.hpp"

namespace rotorcraft::rotor {

// The modes at the model's radial points, in the seed's units.
struct ModalBlade {
  Eigen::VectorXd nu2;       // (omega_k / Omega)^2
  Eigen::VectorXd mass;      // M_k
  Eigen::MatrixXd w, w_slope, v;  // (points, modes): per unit q_k; slope d w / d(r / R)
  Eigen::VectorXd root_slope;     // d w_k / d(r / R) at the flap root (pitch-flap coupling)
};

// From modes computed at the model's points (BendingModeOptions::shape_radii = r_i R) and the
// rotor speed they were computed at; density rho and radius R of the model.
ModalBlade modal_blade(const RotorModel& model, const structure::BendingModes& modes,
                       double rotor_speed);

class ElasticBladeComponent : public solvers::DynamicComponent {
 public:
  ElasticBladeComponent(const RotorModel& model, ModalBlade modes);

  void set_condition(const FlightCondition& flight, const ControlAngles& controls,
                     const InflowField& inflow);

  int dof_count() const override { return static_cast<int>(modes_.nu2.size()); }
  const Eigen::MatrixXd& mass() const override { return M_; }
  const Eigen::MatrixXd& stiffness() const override { return K_; }
  const Eigen::MatrixXd& damping_estimate() const override { return C_; }
  void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
               Eigen::VectorXd& g) const override;

  // Velocities at radial point i for modal amplitudes q and rates q_dot.
  SectionVelocity velocity(int i, double psi, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_dot) const;
  const ModalBlade& modes() const { return modes_; }

 private:
  const RotorModel& model_;
  ModalBlade modes_;
  aero::SectionOptions section_options_;
  FlightCondition flight_;
  ControlAngles controls_;
  InflowField inflow_;
  Eigen::MatrixXd M_, K_, C_;
};

}  // namespace rotorcraft::rotor
