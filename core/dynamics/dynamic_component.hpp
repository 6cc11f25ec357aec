#pragma once
// The one interface the periodic and transient solvers are written against (ARCHITECTURE.md,
// "Shape of a physical module"). A component has n second-order degrees of freedom q and m
// first-order states x (m = 0 by default):
//     M q'' + K q = g(psi, q, q', x)                   (seed Part II section 2.1)
//     x'          = f(psi, q, q', x)                   (inflow, unsteady aerodynamics, drive
//                                                       train, governor: Part II section 2.1
//                                                       treats them by iteration)
// with constant M and K, a constant damping estimate C (added to both sides by the harmonic
// balance) and, for the states, a constant decay estimate A ~ -df/dx (added to both sides of the
// state equation, x' + A x = f + A x, in the same way). g and f are evaluated in the time
// domain. Derivatives are with respect to the dimensionless time psi = Omega t. Rigid blades,
// elastic blades, gimbals and airframe motion implement this; the harmonic balance, time
// marching, linearisation and Floquet analyses are written once against it.
//
// Models are separate from their state: a component is immutable while it is evaluated, and
// every buffer an evaluation needs lives in a Workspace the caller owns (make_workspace(), one
// per thread). So forcing() and state_rate() may run concurrently on ONE component, each thread
// with its own workspace, and give the same bits as a serial evaluation.
#include <memory>

#include <Eigen/Core>

namespace rotorcraft::dynamics {

// Scratch buffers of one evaluation (component-specific subclasses). The base is empty: the
// workspace of a component that needs none.
class Workspace {
 public:
  virtual ~Workspace() = default;
};

class DynamicComponent {
 public:
  virtual ~DynamicComponent() = default;

  virtual int dof_count() const = 0;            // n, second-order degrees of freedom q
  virtual int state_count() const { return 0; }  // m, first-order states x

  virtual const Eigen::MatrixXd& mass() const = 0;       // M, n x n
  virtual const Eigen::MatrixXd& stiffness() const = 0;  // K, n x n
  virtual const Eigen::MatrixXd& damping_estimate() const = 0;  // C, n x n
  // Optional constant estimate S of the aerodynamic spring forces (seed Part II section 2.1:
  // H_n includes "an estimate of the aerodynamic damping and spring forces"), added to both
  // sides like C; nullptr: none. It changes the iteration, not the converged solution.
  virtual const Eigen::MatrixXd* stiffness_estimate() const { return nullptr; }
  // A, m x m: a constant estimate of -df/dx (for a lag x' = (u - x) / tau: 1 / tau). The
  // harmonic balance needs A invertible (its 0/rev equation is A x_0 = K_0 (f + A x)_0); it
  // changes the iteration, not the converged solution. Components with m > 0 must override it.
  virtual const Eigen::MatrixXd& state_decay_estimate() const;

  // Harmonic n (>= 0) of degree of freedom `dof` may be nonzero (gimbal: pN +- 1; teeter: odd).
  // States are indexed after the dofs (dof = n + k for state k).
  virtual bool harmonic_allowed(int /*dof*/, int /*n*/) const { return true; }

  // Buffers for forcing() / state_rate(); one per concurrent caller, reused across calls.
  virtual std::unique_ptr<Workspace> make_workspace() const {
    return std::make_unique<Workspace>();
  }

  // g(psi, q, q', x) into g (size n). x has m entries (empty when m = 0). w: from this
  // component's make_workspace(). Must not allocate (called J times per revolution).
  virtual void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                       const Eigen::VectorXd& x, Workspace& w, Eigen::VectorXd& g) const = 0;
  // f(psi, q, q', x) into x_dot (size m). Must not allocate. Default (m = 0): nothing.
  virtual void state_rate(double /*psi*/, const Eigen::VectorXd& /*q*/,
                          const Eigen::VectorXd& /*q_dot*/, const Eigen::VectorXd& /*x*/,
                          Workspace& /*w*/, Eigen::VectorXd& /*x_dot*/) const {}

  // Convenience for one-off evaluations of a component without states (tests, diagnostics):
  // g(psi, q, q') with a workspace of its own. Allocates: loops use the form above.
  void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
               Eigen::VectorXd& g) const;
};

}  // namespace rotorcraft::dynamics
