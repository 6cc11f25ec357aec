// Free vortex wake (inflow.model = free_wake; seed Part I section 3.2): the tip-vortex geometry
// relaxed along the characteristics or integrated along the wake age for the present
// circulation (core/wake/free_wake.hpp), from the last free geometry or the prescribed start;
// done when successive free geometries differ by less than 5 x the free-wake tolerance.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/inflow/vortex_wake_inflow.hpp"
#include "core/wake/free_wake.hpp"

namespace rotorcraft::inflow {
namespace {

class FreeWakeInflow final : public VortexWakeInflow {
 public:
  explicit FreeWakeInflow(const InflowSettings& s) : VortexWakeInflow(s, true) {}
  std::string_view name() const override { return "free_wake"; }
  std::vector<std::shared_ptr<const InflowModel>> trim_stages() const override {
    return {make_inflow_model("uniform", settings_),
            make_inflow_model("prescribed_wake", settings_)};
  }

 protected:
  bool update_geometry(RotorCoupling& rotor, InflowState& state, double CT, double lambda_i,
                       const Monitor& monitor, SolveInfo& info) const override {
    const auto& w = settings_.wake;
    // Held during the trim's Jacobian increments; frozen once computed if the case asks.
    if (state.hold_geometry) {
      info.status = SolverStatus::converged;
      return true;
    }
    // (A partly relaxed geometry is not frozen: its relaxation goes on.)
    if (w.options.freeze_geometry && state.wake->options->tip_nodes &&
        state.free_sweeps_pending == 0) {
      // The frozen geometry keeps the present loading: the loading sheet's ring weights are
      // circulation, not geometry, so the lattice is rebuilt on the held nodes when the weights
      // moved by more than 1e-3 (as the prescribed wake does; no free-wake iterations).
      const auto& held = *state.wake;
      if (sheet_shape_change(rotor, *held.options) > 1e-3) {
        const wake::PrescribedConstants k{held.K1, held.K2, held.K3, held.K4};
        state.wake = build_wake(rotor, k, CT, lambda_i, held.options->tip_nodes);
        ++state.wake_updates;
        return false;
      }
      info.status = SolverStatus::converged;
      return true;
    }
    wake::LatticeOptions start = *state.wake->options;
    start.flap = rotor.flap_angles();  // the blade tip where the vortex leaves, this solution's
    const int J = start.azimuth_steps;
    const std::vector<double> far(state.gamma_used.data(), state.gamma_used.data() + J);
    const bool age = w.options.solver == wake::FreeWakeSolver::age_integration;
    // Relaxation: the geometry of a circulation that is itself still moving need not be
    // converged; after free_sweeps_per_update sweeps the circulation is re-solved on the partly
    // relaxed geometry and the relaxation goes on from there (an inexact inner solve: the
    // geometry and the circulation converge together). Its sweeps stay bounded by
    // free_iterations, as one relaxation's are.
    wake::FreeWakeOptions sweeps = w.relaxation;
    const int budget = w.relaxation.max_iterations - state.free_sweeps_pending;
    const int cap = w.options.free_sweeps_per_update;
    const bool capped = !age && cap > 0 && cap < budget;
    if (!age) sweeps.max_iterations = capped ? cap : std::max(budget, 1);
    wake::FreeWakeResult fr =
        age ? wake::integrate_tip_vortex_age(start, far, w.age_integration, monitor)
            : wake::relax_tip_vortex(start, far, sweeps, monitor);
    const bool partial = capped && fr.status == SolverStatus::max_iterations;
    state.free_sweeps_pending = partial ? state.free_sweeps_pending + fr.iterations : 0;
    info.free_wake_iterations += fr.iterations;
    info.free_wake_history.insert(info.free_wake_history.end(), fr.history.begin(),
                                  fr.history.end());
    info.free_wake_interactions += fr.interactions;
    if (fr.status != SolverStatus::converged && !partial) {
      // Reported at once (a geometry that does not settle would otherwise be relaxed again
      // at every geometry update and trim iteration).
      info.status = fr.status;
      info.wake_geometry_failed = true;
      const double last = fr.history.empty() ? NAN : fr.history.back();
      const int iterations = age ? w.age_integration.max_iterations : w.relaxation.max_iterations;
      info.message = fr.status == SolverStatus::interrupted ? "interrupted"
                     : fr.status == SolverStatus::diverged
                         ? "free-wake geometry diverged"
                         : std::string(age ? "free-wake age integration" : "free-wake relaxation") +
                               " did not converge in inflow.wake.free_iterations = " +
                               std::to_string(iterations) + (age ? " iterations" : " sweeps") +
                               " (last rms node change " + std::to_string(last) + " R)";
      return true;
    }
    // Settled when this relaxed geometry agrees with the last one that converged (a partly
    // relaxed start would make the change small by construction); the first one never is.
    const auto reference =
        partial || !start.tip_nodes ? start.tip_nodes : state.relaxed_nodes;
    double change2 = 0.0;
    const int K = start.turns * J;
    for (int l = 0; l < J; ++l)
      for (int kk = 0; kk <= K; ++kk) {
        const std::size_t i = static_cast<std::size_t>(l) * (K + 1) + kk;
        const auto a = reference ? (*reference)[i] : wake::tip_node(start, l, kk);
        const auto& b = (*fr.nodes)[i];
        for (int d = 0; d < 3; ++d) change2 += (a[d] - b[d]) * (a[d] - b[d]);
      }
    const double change = std::sqrt(change2 / (J * (K + 1.0)));
    info.geometry_history.push_back(change);
    const double tolerance = age ? w.age_integration.tolerance : w.relaxation.tolerance;
    if (!partial) {
      const bool settled = reference != nullptr && change < 5.0 * tolerance;
      state.relaxed_nodes = fr.nodes;
      if (settled) {
        info.status = SolverStatus::converged;
        return true;
      }
    }
    const auto& old = *state.wake;
    wake::PrescribedConstants k{old.K1, fr.far_K2, old.K3, old.K4};
    state.wake = build_wake(rotor, k, CT, lambda_i, fr.nodes);
    ++state.wake_updates;
    state.partial_geometry = partial;
    return false;
  }
};

}  // namespace

std::shared_ptr<const InflowModel> make_free_wake_inflow(const InflowSettings& s) {
  return std::make_shared<FreeWakeInflow>(s);
}

}  // namespace rotorcraft::inflow
