#pragma once
// Periodic solution of one rotor with fixed controls (seed Part II section 2, "overview"): an
// outer iteration on the induced velocity (thrust and hub moments with the lag f, converged by
// (dC_T)^2 + 8 (dC_Mx^2 + dC_My^2) < (eps sigma)^2) around the harmonic-balance motion solution.
// Warm-started: each solve starts from the motion and inflow of the previous one, which is what
// makes the trim Jacobian and sweeps cheap.
#include <memory>

#include <Eigen/LU>

#include "core/common/interrupt.hpp"
#include "core/inflow/momentum.hpp"
#include "core/io/case_input.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::solvers {

// The quantities the trim and inflow iterations need, from the reference blade at the J points.
struct MeanLoads {
  double CT = 0, CH = 0, CY = 0, CQ = 0, CMx = 0, CMy = 0;       // shaft axes
  double CMx_aero = 0, CMy_aero = 0;                              // aerodynamic hub moments
  double beta0 = 0, beta1c = 0, beta1s = 0;
};

struct OperatingPoint {
  rotor::ControlAngles controls;
  double shaft_angle = 0;  // rad, positive aft
};

class RotorSolver {
 public:
  explicit RotorSolver(const io::Case& c);  // validates; throws InputError

  const rotor::RotorModel& model() const { return *model_; }
  const io::Case& input() const { return case_; }
  OperatingPoint initial_point() const;

  // Solve the periodic motion and inflow at this operating point, warm-started.
  SolveInfo solve(const OperatingPoint& op, const Monitor& monitor = {});
  const MeanLoads& mean_loads() const { return loads_; }
  const OperatingPoint& point() const { return point_; }

  // Full post-processing of the last solve.
  RotorSolution solution() const;

  // Vortex-wake inflow (inflow.model = prescribed_wake): the influence matrices of the wake seen
  // by the reference blade at each azimuth (J matrices, 3P x J, v = C_l Gamma), immutable once
  // built so that states can share them.
  struct WakeInfluence {
    std::vector<std::vector<double>> C;  // [l][(3 p + k) U + u], U unknowns
    double K1 = 0, K2 = 0, K3 = 0, K4 = 1;
    double CT = 0, lambda_i = 0;         // what the geometry was built for
    std::shared_ptr<const wake::LatticeOptions> options;
  };

  // Hold the vortex-wake geometry (no rebuild with thrust / inflow) while true; the trim holds
  // it during its Jacobian increments.
  void hold_wake_geometry(bool hold) { hold_wake_geometry_ = hold; }

  struct State {
    HarmonicBalance::Harmonics beta;
    Eigen::MatrixXd last_forcing;
    rotor::InflowField inflow;
    double CT_used = 0, CMx_used = 0, CMy_used = 0;
    bool started = false;
    Eigen::VectorXd gamma_used;                       // wake: Gamma_j
    std::shared_ptr<const WakeInfluence> wake;
  };
  State state() const;
  void set_state(const State& s);

 private:
  rotor::FlightCondition flight(double shaft_angle) const;
  MeanLoads compute_mean_loads() const;
  // One blade's root loads at any azimuth from the present motion harmonics (sec: workspace).
  rotor::RootLoads root_loads_at(double psi, std::vector<aero::SectionLoads>& sec) const;
  rotor::InflowField inflow_from(double CT, double CMx, double CMy,
                                 const rotor::FlightCondition& f) const;
  double thrust_lag(double CT, const rotor::FlightCondition& f) const;
  // Vortex-wake inflow (rotor_wake_inflow.cpp).
  void solve_wake(const rotor::FlightCondition& f, const Monitor& monitor, SolveInfo& info);
  wake::PrescribedConstants wake_constants(double CT, double lambda_i) const;
  wake::PrescribedConstants sheet_constants(const wake::PrescribedConstants& tip,
                                            double lambda_i) const;
  double far_helix_turns(const wake::PrescribedConstants& k, const rotor::FlightCondition& f) const;
  std::shared_ptr<const WakeInfluence> build_wake(
      const wake::PrescribedConstants& k, double CT, double lambda_i,
      const rotor::FlightCondition& f,
      std::shared_ptr<const std::vector<wake::Point3>> tip_nodes = nullptr) const;
  // Wake unknowns from the motion: Gamma_j (maximum bound circulation at the J azimuths), then
  // the near-wake Gamma_ij of the lifting points (index J + j M + i) when there is a near wake.
  // argmax (size J): the lifting point of the maximum at each azimuth.
  Eigen::VectorXd max_circulation(std::vector<int>* argmax = nullptr) const;
  Eigen::PartialPivLU<Eigen::MatrixXd> circulation_jacobian(const std::vector<int>& argmax) const;
  int lifting_points() const;
  std::vector<double> flap_angles() const;  // flap angle at the J azimuths (rad)
  rotor::InflowField wake_inflow(const rotor::FlightCondition& f) const;
  void fill_wake_solution(WakeSolution& w) const;  // wake_solution.cpp

  io::Case case_;
  std::unique_ptr<rotor::RotorModel> model_;
  std::unique_ptr<rotor::BladeComponent> blade_;  // rigid, or elastic with a structure table
  std::unique_ptr<HarmonicBalance> hb_;
  inflow::MomentumParameters momentum_;
  inflow::LinearInflowParameters linear_;
  OperatingPoint point_;
  MeanLoads loads_;
  SolveInfo last_info_;
  double CT_used_ = 0, CMx_used_ = 0, CMy_used_ = 0;
  bool started_ = false;
  Eigen::VectorXd gamma_used_;
  std::shared_ptr<const WakeInfluence> wake_;
  int wake_iterations_ = 0, wake_updates_ = 0;
  bool hold_wake_geometry_ = false;
  mutable Eigen::MatrixXd gain_;  // J x P Newton sensitivity factors, from max_circulation  // of the last solve (reported in WakeSolution)
};

}  // namespace rotorcraft::solvers
