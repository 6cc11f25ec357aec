#pragma once
// Momentum-theory inflow models (seed Part II section 2.1): the induced velocity from the
// thrust (and, for the linear model, the hub moments), which are relaxed toward the computed
// loads by the thrust lag f until
//     (dC_T)^2 + 8 (dC_Mx^2 + dC_My^2) < (eps sigma)^2.
// The uniform model is this iteration as it stands; the linear model (linear_inflow.cpp) changes
// field(). The vortex-wake models use the uniform iteration as their first stage.
#include "core/inflow/inflow_model.hpp"

namespace rotorcraft::inflow {

class MomentumInflow : public InflowModel {
 public:
  explicit MomentumInflow(const MomentumSettings& settings) : settings_(settings) {}

  // The plain momentum iteration is the uniform model (uniform_inflow.cpp).
  std::string_view name() const override { return "uniform"; }

  SolveInfo solve(RotorCoupling& rotor, InflowState& state,
                  const Monitor& monitor) const override;

  // The thrust iteration, adding to `info` (its status starts at max_iterations and becomes
  // converged, diverged or interrupted); no message for reaching the iteration limit.
  void iterate(RotorCoupling& rotor, InflowState& state, const Monitor& monitor,
               SolveInfo& info) const;
  // The first solve's thrust estimate (blade-element / momentum theory with uniform linear
  // lift), when the state has none yet.
  void start(const RotorCoupling& rotor, InflowState& state) const;

  const MomentumSettings& settings() const { return settings_; }

 protected:
  // The inflow field for the loads the state carries.
  virtual rotor::InflowField field(const InflowState& state,
                                   const rotor::FlightCondition& f) const;
  // Relaxation factor f of the loads: the given thrust_lag, else the lift deficiency.
  double thrust_lag(const RotorCoupling& rotor, double CT) const;

  MomentumSettings settings_;
};

}  // namespace rotorcraft::inflow
