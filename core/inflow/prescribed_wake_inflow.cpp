// Prescribed vortex wake (inflow.model = prescribed_wake; seed Part I section 3.1): the
// geometry from the rigid, two-stage, Landgrebe or Kocurek-Tangler formulas for the present
// thrust and mean inflow, rebuilt until it settles.
#include <algorithm>
#include <cmath>

#include "core/inflow/vortex_wake_inflow.hpp"

namespace rotorcraft::inflow {
namespace {

class PrescribedWakeInflow final : public VortexWakeInflow {
 public:
  explicit PrescribedWakeInflow(const InflowSettings& s) : VortexWakeInflow(s, false) {}
  std::string_view name() const override { return "prescribed_wake"; }
  std::vector<std::shared_ptr<const InflowModel>> trim_stages() const override {
    return {make_inflow_model("uniform", settings_)};
  }

 protected:
  bool update_geometry(RotorCoupling& rotor, InflowState& state, double CT, double lambda_i,
                       const Monitor& /*monitor*/, SolveInfo& info) const override {
    const auto& f = rotor.flight();
    // The lattice is rebuilt only when the constants or the convection (the trim may move the
    // shaft) changed by more than 1e-3 of the convection rate.
    const auto k = tip_constants(rotor.model(), CT, lambda_i);
    const auto& wake = *state.wake;
    const auto& c = wake.options->convection;
    const double change = std::max({std::abs(k.K1 - wake.K1), std::abs(k.K2 - wake.K2),
                                    std::abs(k.K3 - wake.K3), std::abs(f.mu_x - c.mu_x),
                                    std::abs(f.mu_y - c.mu_y), std::abs(f.mu_z - c.mu_z)}) /
                          std::max(std::abs(wake.K2) + std::abs(f.mu_z), 1e-6);
    // ... or the flapping moved the blade tip by more than 1e-4 R.
    const std::vector<double> flap = rotor.flap_angles();
    double moved = 0.0;
    for (std::size_t j = 0; j < flap.size() && j < wake.options->flap.size(); ++j)
      moved = std::max(moved, std::abs(flap[j] - wake.options->flap[j]));
    // ... or the loading sheet's shape moved by more than 1e-3 of Gamma_max.
    if (state.hold_geometry ||
        (change < 1e-3 && moved < 1e-4 && sheet_shape_change(rotor, *wake.options) < 1e-3)) {
      info.status = SolverStatus::converged;
      return true;
    }
    state.wake = build_wake(rotor, k, CT, lambda_i);
    ++state.wake_updates;
    return false;
  }
};

}  // namespace

std::shared_ptr<const InflowModel> make_prescribed_wake_inflow(const InflowSettings& s) {
  return std::make_shared<PrescribedWakeInflow>(s);
}

}  // namespace rotorcraft::inflow
