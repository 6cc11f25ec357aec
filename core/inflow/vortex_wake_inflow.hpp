#pragma once
// Vortex-wake inflow (seed Part I section 3.1 and Part II section 2): influence coefficients of
// the wake lattice computed once per geometry, the circulation iteration (Gamma_j the maximum
// bound circulation at each azimuth, relaxed by the lag f and converged when the rms change is
// below eps 2 pi sigma / N), and the geometry updated with the thrust and mean inflow until it
// settles. The first solve starts from a uniform-inflow iteration (the seed's first stage).
// prescribed_wake_inflow.cpp and free_wake_inflow.cpp differ in the geometry update.
#include <memory>
#include <vector>

#include <Eigen/LU>

#include "core/inflow/momentum_inflow.hpp"
#include "core/wake/prescribed_geometry.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::inflow {

class VortexWakeInflow : public InflowModel {
 public:
  VortexWakeInflow(const InflowSettings& settings, bool free_geometry);

  SolveInfo solve(RotorCoupling& rotor, InflowState& state,
                  const Monitor& monitor) const override;
  void report_wake(const RotorCoupling& rotor, const InflowState& state,
                   WakeSolution& out) const override;

 protected:
  // After a converged circulation: updates the geometry for this thrust and mean inflow (or
  // decides it has settled). Returns true when the solve is done (info.status says how).
  virtual bool update_geometry(RotorCoupling& rotor, InflowState& state, double CT,
                               double lambda_i, const Monitor& monitor, SolveInfo& info) const = 0;

  // Geometry constants of the tip vortex and the inboard sheet for this thrust and inflow.
  wake::PrescribedConstants tip_constants(const rotor::RotorModel& m, double CT,
                                          double lambda_i) const;
  wake::PrescribedConstants sheet_constants(const wake::PrescribedConstants& tip,
                                            double lambda_i) const;
  double far_helix_turns(const wake::PrescribedConstants& k, const rotor::FlightCondition& f) const;
  // The lattice for these constants (free wake: with its tip-vortex nodes) and its influence
  // coefficients at the blade points.
  std::shared_ptr<const WakeInfluence> build_wake(
      const RotorCoupling& rotor, const wake::PrescribedConstants& k, double CT, double lambda_i,
      std::shared_ptr<const std::vector<wake::Point3>> tip_nodes = nullptr) const;

  InflowSettings settings_;
  MomentumInflow first_stage_;  // uniform momentum inflow
  bool free_geometry_;

 private:
  void solve_wake(RotorCoupling& rotor, InflowState& state, const Monitor& monitor,
                  SolveInfo& info) const;
  // Wake unknowns from the motion: Gamma_j (maximum bound circulation at the J azimuths), then
  // the near-wake Gamma_ij of the lifting points (index J + j M + i) when there is a near wake.
  // argmax (size J): the lifting point of the maximum at each azimuth; gain (J x P): the Newton
  // sensitivity factors (both when wanted).
  Eigen::VectorXd max_circulation(const RotorCoupling& rotor, std::vector<int>* argmax,
                                  Eigen::MatrixXd* gain) const;
  Eigen::PartialPivLU<Eigen::MatrixXd> circulation_jacobian(const RotorCoupling& rotor,
                                                            const InflowState& state,
                                                            const std::vector<int>& argmax,
                                                            const Eigen::MatrixXd& gain) const;
  rotor::InflowField wake_inflow(const RotorCoupling& rotor, const InflowState& state) const;
};

int lifting_points(const rotor::RotorModel& m);

// The loading sheet's ring weights (wake::LatticeOptions::sheet_shape) from the bound
// circulation of the present solution at the lifting points, one row per azimuth.
std::vector<double> loading_sheet_shape(const RotorCoupling& rotor, const wake::LatticeOptions& o);

// Largest change of a ring weight between the loading sheet of the present solution and the one
// the wake `o` was built with (fractions of Gamma_max); 0 without a loading sheet.
double sheet_shape_change(const RotorCoupling& rotor, const wake::LatticeOptions& o);

}  // namespace rotorcraft::inflow
