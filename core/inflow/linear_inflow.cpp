// Linear inflow (inflow.model = linear): momentum theory with the linear variation over the
// disk, lambda_i (1 + kappa_x r cos psi + kappa_y r sin psi), the gradients from the forward
// speed and the aerodynamic hub moments (seed Part I section 2.4: f_x, f_y, f_m).
#include <cmath>

#include "core/inflow/momentum_inflow.hpp"

namespace rotorcraft::inflow {
namespace {

class LinearInflow final : public MomentumInflow {
 public:
  using MomentumInflow::MomentumInflow;
  std::string_view name() const override { return "linear"; }

 protected:
  rotor::InflowField field(const InflowState& state,
                           const rotor::FlightCondition& f) const override {
    const double mu = std::hypot(f.mu_x, f.mu_y);
    const auto m = momentum_inflow(state.CT_used, mu, f.mu_z, settings_.momentum);
    rotor::InflowField in;
    in.mu_z = f.mu_z;
    in.lambda_i = m.lambda_i;
    linear_inflow_gradients(f.mu_x, f.mu_y, m.lambda, state.CT_used, state.CMx_used,
                            state.CMy_used, settings_.linear, in.kappa_x, in.kappa_y);
    return in;
  }
};

}  // namespace

std::shared_ptr<const InflowModel> make_linear_inflow(const InflowSettings& s) {
  return std::make_shared<LinearInflow>(s.momentum);
}

}  // namespace rotorcraft::inflow
