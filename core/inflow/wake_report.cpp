// The vortex wake of a solution as reported to users (WakeSolution): the tip-vortex geometry
// behind the reference blade at every azimuth, the far-wake strengths and the blade-vortex
// passages.
#include <numbers>

#include "core/inflow/vortex_wake_inflow.hpp"
#include "core/wake/blade_vortex.hpp"

namespace rotorcraft::inflow {

void VortexWakeInflow::report_wake(const RotorCoupling& rotor, const InflowState& state,
                                   WakeSolution& w) const {
  if (!state.wake) return;
  const auto& o = *state.wake->options;
  const int J = o.azimuth_steps, K = o.turns * J;
  w.present = true;
  w.geometry = settings_.wake.geometry_name;
  w.far_wake = wake::to_string(o.far_model);
  w.K1 = state.wake->K1;
  w.K2 = state.wake->K2;
  w.K3 = state.wake->K3;
  w.K4 = state.wake->K4;
  w.age.resize(K + 1);
  for (int k = 0; k <= K; ++k) w.age[k] = k * 2.0 * std::numbers::pi / J;
  w.tip_vortex.resize(static_cast<Eigen::Index>(J) * (K + 1), 3);
  for (int l = 0; l < J; ++l) {
    const auto nodes = wake::tip_vortex_nodes(o, l);
    for (int k = 0; k <= K; ++k)
      for (int c = 0; c < 3; ++c) w.tip_vortex(l * (K + 1) + k, c) = nodes[k][c];
  }
  w.gamma_max = state.gamma_used.head(J);
  w.flap = Eigen::Map<const Eigen::VectorXd>(o.flap.data(), static_cast<Eigen::Index>(o.flap.size()));
  w.flap_hinge = o.flap_hinge;
  const auto bv = wake::blade_vortex_passages(o, rotor.model().root_cutout, 0.2);
  w.intersection_age = Eigen::Map<const Eigen::VectorXd>(bv.intersection_age.data(), J);
  w.passages.resize(static_cast<Eigen::Index>(bv.passages.size()), 6);
  for (std::size_t i = 0; i < bv.passages.size(); ++i) {
    const auto& p = bv.passages[i];
    w.passages.row(static_cast<Eigen::Index>(i)) << p.azimuth_index, p.blade, p.age, p.radius,
        p.miss, p.angle;
  }
  w.circulation_iterations = state.wake_iterations;
  w.geometry_updates = state.wake_updates;
  w.lattice = state.wake->options;
  w.unknowns = state.gamma_used;
}

}  // namespace rotorcraft::inflow
