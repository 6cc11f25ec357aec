#pragma once
// The inflow-model interface (ARCHITECTURE.md, "Where new capabilities go"): an inflow model
// converges the rotor's induced velocity together with the periodic blade motion (seed Part II
// section 2: the outer iteration around the harmonic balance). Models are immutable; what
// changes from one solve to the next lives in an explicit InflowState owned by the caller, so
// one model can serve concurrent solves (trim Jacobian columns, sweep points, Floquet columns).
//
// Implementations, one file each: uniform_inflow.cpp (momentum theory), linear_inflow.cpp
// (momentum with the linear variation over the disk), prescribed_wake_inflow.cpp and
// free_wake_inflow.cpp (vortex wake, seed Part I section 3). A new model is one new file plus
// one line in inflow_registry.cpp.
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/common/interrupt.hpp"
#include "core/inflow/inflow_result.hpp"
#include "core/inflow/inflow_settings.hpp"
#include "core/inflow/rotor_coupling.hpp"

namespace rotorcraft::inflow {

// The vortex wake's influence coefficients for the reference blade at each azimuth (J
// matrices, 3P x U, v = C_l Gamma), immutable once built so that states can share them.
struct WakeInfluence {
  std::vector<std::vector<double>> C;  // [l][(3 p + k) U + u], U unknowns
  double K1 = 0, K2 = 0, K3 = 0, K4 = 1;
  double CT = 0, lambda_i = 0;         // what the geometry was built for
  std::shared_ptr<const wake::LatticeOptions> options;
};

// What an inflow model carries from one solve to the next (the warm start).
struct InflowState {
  // Momentum models: the thrust and aerodynamic hub moments the inflow was computed from
  // (relaxed toward the computed loads by the thrust lag, Part II section 2.1).
  double CT_used = 0, CMx_used = 0, CMy_used = 0;
  bool started = false;
  // Vortex wake: the circulation unknowns used for the inflow (Gamma_j, then the near wake)
  // and the wake geometry's influence coefficients.
  Eigen::VectorXd gamma_used;
  std::shared_ptr<const WakeInfluence> wake;
  // Hold the wake geometry (no rebuild with the thrust or inflow) while true: the trim holds
  // it during its Jacobian increments.
  bool hold_geometry = false;
  // Counts of the last solve, reported with the wake.
  int wake_iterations = 0, wake_updates = 0;
  // Free wake with inflow.wake.free_sweeps_per_update: the sweeps the present geometry has had
  // since its relaxation began (carried across the partial updates, bounded by
  // free_iterations; 0 once a relaxation converged), and whether the last update was partial
  // (not counted as a geometry update).
  int free_sweeps_pending = 0;
  bool partial_geometry = false;
  // Free wake: the last geometry whose relaxation converged (J (K + 1) tip-vortex nodes); the
  // geometry has settled when two successive ones agree.
  std::shared_ptr<const std::vector<std::array<double, 3>>> relaxed_nodes;
};

class InflowModel {
 public:
  virtual ~InflowModel() = default;
  // The case-file name of the model (inflow.model).
  virtual std::string_view name() const = 0;
  // Converges the inflow with the blade motion at the rotor's flight condition and controls,
  // starting from `state` and leaving the converged state there. Never throws for
  // non-convergence: the status and residuals are in the returned SolveInfo.
  virtual SolveInfo solve(RotorCoupling& rotor, InflowState& state,
                          const Monitor& monitor) const = 0;
  // The models a trim passes through, in order, before this one (seed Part II section 2: the
  // vortex wake starts from a uniform-inflow trim, the free wake from a prescribed-wake trim);
  // empty for the momentum models.
  virtual std::vector<std::shared_ptr<const InflowModel>> trim_stages() const { return {}; }
  // The wake of the present state as reported to users (vortex-wake models only).
  virtual void report_wake(const RotorCoupling& /*rotor*/, const InflowState& /*state*/,
                           WakeSolution& /*out*/) const {}
};

// The model named `name` (uniform, linear, prescribed_wake, free_wake) with these settings.
// Throws InputError naming inflow.model for an unknown name.
std::shared_ptr<const InflowModel> make_inflow_model(std::string_view name,
                                                     const InflowSettings& settings);
// The names make_inflow_model knows, in registration order.
std::vector<std::string> inflow_model_names();

}  // namespace rotorcraft::inflow
