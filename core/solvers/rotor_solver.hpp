#pragma once
// Periodic solution of one rotor with fixed controls (seed Part II section 2, "overview"): the
// inflow model's outer iteration (core/inflow/inflow_model.hpp) around the harmonic-balance
// motion solution. Warm-started: each solve starts from the motion and inflow state of the
// previous one, which is what makes the trim Jacobian and sweeps cheap. The solver is the
// inflow models' RotorCoupling: it owns the blade component, the harmonic balance and the
// explicit inflow state; the problem (models, options) is immutable and shared.
#include <memory>

#include "core/common/interrupt.hpp"
#include "core/inflow/rotor_coupling.hpp"
#include "core/rotor/mean_loads.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/rotor_problem.hpp"
#include "core/solvers/rotor_solution.hpp"

namespace rotorcraft::solvers {

using rotor::MeanLoads;

class RotorSolver final : public inflow::RotorCoupling {
 public:
  explicit RotorSolver(RotorProblem problem);

  const RotorProblem& problem() const { return problem_; }
  OperatingPoint initial_point() const { return problem_.initial; }

  // Solve the periodic motion and inflow at this operating point, warm-started.
  SolveInfo solve(const OperatingPoint& op, const Monitor& monitor = {});
  const MeanLoads& mean_loads() const { return loads_; }
  const OperatingPoint& point() const { return point_; }

  // Full post-processing of the last solve.
  RotorSolution solution() const;
  // The hub reactions of the last solve over the azimuth and their harmonics at multiples of
  // the blade number (coefficients; the airframe vibration's excitation).
  HubLoads hub_loads() const;
  // Only the wake of the last solve (what wake_induced_velocity needs), without the rest of
  // the post-processing; empty (present = false) for the momentum models.
  RotorSolution wake_only() const;
  // The power coefficient of the other rotors' inflow (OperatingPoint::external_inflow) at the
  // last solve: N / (pi J) sum lambda_ext f_z over the points and azimuths (0 without one).
  double external_inflow_power() const;

  // Hold the vortex-wake geometry (no rebuild with thrust / inflow) while true; the trim holds
  // it during its Jacobian increments.
  void hold_wake_geometry(bool hold) { inflow_state_.hold_geometry = hold; }

  // The warm start: motion harmonics with their last forcing, the inflow field of the last
  // motion solution and the inflow model's state.
  struct State {
    HarmonicBalance::Harmonics beta;
    Eigen::MatrixXd last_forcing;
    rotor::InflowField inflow;
    inflow::InflowState inflow_state;
  };
  State state() const;
  void set_state(const State& s);  // keeps the present hold_wake_geometry setting

  // inflow::RotorCoupling
  const rotor::RotorModel& model() const override { return *problem_.rotor; }
  const rotor::FlightCondition& flight() const override { return flight_; }
  const rotor::ControlAngles& controls() const override { return point_.controls; }
  int azimuth_steps() const override { return hb_->azimuth_steps(); }
  double azimuth(int j) const override { return hb_->azimuth(j); }
  inflow::MotionOutcome solve_motion(const rotor::InflowField& inflow,
                                     const Monitor& monitor) override;
  const MeanLoads& loads() const override { return loads_; }
  const rotor::InflowField& inflow() const override { return blade_->inflow(); }
  void sections(int j, std::vector<aero::SectionLoads>& loads,
                std::vector<rotor::SectionVelocity>* velocities) const override;
  std::vector<double> flap_angles() const override;

 private:
  rotor::FlightCondition flight_at(const OperatingPoint& op) const;
  // The inflow model's field with the other rotors' inflow added (the field itself without).
  rotor::InflowField with_external_inflow(const rotor::InflowField& own) const;
  MeanLoads compute_mean_loads() const;
  // One blade's root loads at any azimuth from the present motion harmonics (sec: workspace).
  rotor::RootLoads root_loads_at(double psi, std::vector<aero::SectionLoads>& sec) const;

  RotorProblem problem_;
  std::unique_ptr<rotor::BladeComponent> blade_;  // rigid, or elastic with modes
  std::unique_ptr<HarmonicBalance> hb_;
  OperatingPoint point_;
  rotor::FlightCondition flight_;
  MeanLoads loads_;
  SolveInfo last_info_;
  inflow::InflowState inflow_state_;
};

}  // namespace rotorcraft::solvers
