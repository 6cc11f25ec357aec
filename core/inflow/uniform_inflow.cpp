// Uniform inflow (inflow.model = uniform): momentum theory's mean induced velocity over the
// disk, lambda = mu_z + lambda_i (seed Part I section 2.4, Part II section 2.1): the momentum
// iteration of momentum_inflow.hpp as it stands.
#include "core/inflow/momentum_inflow.hpp"

namespace rotorcraft::inflow {

std::shared_ptr<const InflowModel> make_uniform_inflow(const InflowSettings& s) {
  return std::make_shared<MomentumInflow>(s.momentum);
}

}  // namespace rotorcraft::inflow
