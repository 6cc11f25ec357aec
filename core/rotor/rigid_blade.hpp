#pragma once
// Rigid blade flapping (and optionally lagging) about hinges with offset, springs and a lag
// damper; pitch-flap coupling delta-3 and precone (seed Part I sections 2.2 and 2.4 for the
// rigid-blade limit). Degrees of freedom: q = (beta [, zeta]), zeta positive lagging (opposite
// to the rotation). Equations (nondimensional, seed normalisation, d/dpsi):
//   beta'' + nu_b^2 beta = (1/I_b*) int (r - e_b) F_z dr + (K_b / I_b Omega^2) beta_p
//   zeta'' + nu_z^2 zeta = (1/I_z*) int (r - e_z) F_x dr - 2 beta beta' - (C_z / I_z Omega) zeta'
// with nu_b^2 = 1 + e_b S_b / I_b + K_b / (I_b Omega^2), nu_z^2 = e_z S_z / I_z + K_z/(I_z Omega^2).
// Section velocities to lowest order in the motion (seed section 2.4):
//   u_T = r + mu_x sin psi - (r - e_z) zeta',  u_R = mu_x cos psi,
//   u_P = lambda(r, psi) + (r - e_b) beta' + mu_x beta cos psi,
//   theta = theta_0 + theta_tw(r) + theta_1c cos psi + theta_1s sin psi - tan(delta3) beta.
// Gimballed and teetering hubs (rigid blades): beta = beta_p + beta_G where beta_G carries only
// the harmonics pN +- 1 (gimbal) or odd harmonics (teeter), seed Part II section 2.1.
// Root loads use the exact rigid-body kinematics of the blade (flap then lag about the flap
// hinge position), so the hub reactions contain all inertial terms.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/aero/section_aero.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/rotor/blade_component.hpp"

namespace rotorcraft::rotor {

class RigidBladeComponent : public BladeComponent {
 public:
  explicit RigidBladeComponent(const RotorModel& model);
  using BladeComponent::forcing;
  using BladeComponent::root_loads;
  using BladeComponent::sections;

  const RotorModel& model() const { return model_; }
  Eigen::VectorXd flap_combination() const override;
  double flap_offset() const override { return beta_offset_; }

  int dof_count() const override { return model_.has_lag ? 2 : 1; }
  const Eigen::MatrixXd& mass() const override { return M_; }
  const Eigen::MatrixXd& stiffness() const override { return K_; }
  const Eigen::MatrixXd& damping_estimate() const override { return C_; }
  // Pure in (model, c, psi, q, q'); needs no buffers (w: any workspace, unused).
  void forcing(const BladeCondition& c, double psi, const Eigen::VectorXd& q,
               const Eigen::VectorXd& q_dot, dynamics::Workspace& w,
               Eigen::VectorXd& g) const override;
  bool harmonic_allowed(int dof, int n) const override;

  // Motion from the degrees of freedom (adds the precone of a gimballed / teetering rotor).
  BladeMotion motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                     const Eigen::VectorXd& q_ddot) const override;
  // Velocities at radial point `i` of the model at condition c (or the stored one).
  SectionVelocity velocity(const BladeCondition& c, int i, double psi, const BladeMotion& m) const;
  SectionVelocity velocity(int i, double psi, const BladeMotion& m) const {
    return velocity(condition(), i, psi, m);
  }
  // Section loads at every radial point; `loads` and `vel` must have model().points.size().
  void sections(const BladeCondition& c, double psi, const BladeMotion& m,
                std::vector<aero::SectionLoads>& loads,
                std::vector<SectionVelocity>* vel = nullptr) const override;
  RootLoads root_loads(const BladeCondition& c, double psi, const BladeMotion& m,
                       const std::vector<aero::SectionLoads>& loads) const override;

 private:
  const RotorModel& model_;
  aero::SectionOptions section_options_;
  Eigen::MatrixXd M_, K_, C_;
  double flap_preload_ = 0;  // (K / I Omega^2) beta_p for hinged hubs
  double beta_offset_ = 0;   // precone carried by a gimbal / teeter hub
  double gyroscopic_arm_ = 1;  // int m r (r - e) dr / I: the shaft rates' gyroscopic moment
};

}  // namespace rotorcraft::rotor
