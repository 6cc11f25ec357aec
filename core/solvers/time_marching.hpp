#pragma once
// Direct time integration of a DynamicComponent (M q'' + K q = g(psi, q, q', x) and the
// first-order states x' = f(psi, q, q', x)) with the classical fourth-order Runge-Kutta method,
// revolution after revolution until the motion is periodic. An independent check of the
// harmonic-balance solution (same component, different method), and the basis of transient
// analyses later.
#include <vector>

#include <Eigen/Core>

#include "core/common/status.hpp"
#include "core/solvers/dynamic_component.hpp"

namespace rotorcraft::solvers {

struct TimeMarchingOptions {
  int steps_per_revolution = 720;
  int max_revolutions = 400;
  double tolerance = 1e-9;   // max change of q, q' and x at the revolution start (their units)
};

struct TimeMarchingResult {
  SolverStatus status = SolverStatus::max_iterations;
  int revolutions = 0;
  // (dofs + states) x steps_per_revolution, last revolution, psi_k = k dpsi: q, then x.
  Eigen::MatrixXd history;
  // (dofs + states) x (max_harmonic + 1), the same stacked complex form as HarmonicBalance.
  Eigen::MatrixXcd harmonics;
};

// x0: the states' initial values (size state_count(); empty for a component without states).
TimeMarchingResult march_to_periodic(const DynamicComponent& component,
                                     const Eigen::VectorXd& q0, const Eigen::VectorXd& q_dot0,
                                     const Eigen::VectorXd& x0, int max_harmonic,
                                     const TimeMarchingOptions& options = {});
// A component without first-order states.
TimeMarchingResult march_to_periodic(const DynamicComponent& component,
                                     const Eigen::VectorXd& q0, const Eigen::VectorXd& q_dot0,
                                     int max_harmonic, const TimeMarchingOptions& options = {});

}  // namespace rotorcraft::solvers
