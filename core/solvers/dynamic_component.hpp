#pragma once
// The one interface the periodic solvers are written against (ARCHITECTURE.md, "Shape of a
// physical module"): a component with n degrees of freedom obeying
//     M q'' + K q = g(q', q, psi)                      (seed Part II section 2.1)
// with constant M and K, a constant damping estimate C (added to both sides by the harmonic
// balance), and a forcing g evaluated in the time domain. Derivatives are with respect to the
// dimensionless time psi = Omega t. Rigid blades, elastic blades, gimbals and airframe motion
// all implement this; the harmonic balance, time marching and linearisation are written once.
#include <Eigen/Core>

namespace rotorcraft::solvers {

class DynamicComponent {
 public:
  virtual ~DynamicComponent() = default;
  virtual int dof_count() const = 0;
  virtual const Eigen::MatrixXd& mass() const = 0;
  virtual const Eigen::MatrixXd& stiffness() const = 0;
  virtual const Eigen::MatrixXd& damping_estimate() const = 0;
  // Optional constant estimate S of the aerodynamic spring forces (seed Part II section 2.1:
  // H_n includes "an estimate of the aerodynamic damping and spring forces"), added to both
  // sides like C; nullptr: none. It changes the iteration, not the converged solution.
  virtual const Eigen::MatrixXd* stiffness_estimate() const { return nullptr; }
  // g(q', q, psi). Must not allocate (called J times per revolution).
  virtual void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                       Eigen::VectorXd& g) const = 0;
  // Harmonic n (>= 0) of degree of freedom `dof` may be nonzero (gimbal: pN +- 1; teeter: odd).
  virtual bool harmonic_allowed(int /*dof*/, int /*n*/) const { return true; }
};

}  // namespace rotorcraft::solvers
