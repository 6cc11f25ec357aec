#include "core/dynamics/dynamic_component.hpp"

#include "base/error.hpp"

namespace rotorcraft::dynamics {

const Eigen::MatrixXd& DynamicComponent::state_decay_estimate() const {
  // Only components without states may rely on the default.
  static const Eigen::MatrixXd none(0, 0);
  require(state_count() == 0, "state_decay_estimate", state_count(),
          "a component with first-order states must give its decay estimate A");
  return none;
}

void DynamicComponent::forcing(double psi, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& q_dot, Eigen::VectorXd& g) const {
  require(state_count() == 0, "forcing(psi, q, q')", state_count(),
          "a component without first-order states (pass x and a workspace)");
  const std::unique_ptr<Workspace> w = make_workspace();
  forcing(psi, q, q_dot, Eigen::VectorXd(), *w, g);
}

}  // namespace rotorcraft::dynamics
