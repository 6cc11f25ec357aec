#pragma once
// What the coupled iteration of the blade motion and the inflow reports (SolveInfo), and the
// vortex wake as reported to users (WakeSolution). Non-convergence is a status, never an
// exception (ARCHITECTURE.md).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/status.hpp"

namespace rotorcraft::wake {
struct LatticeOptions;
}

namespace rotorcraft::inflow {
struct SolveInfo {
  SolverStatus status = SolverStatus::converged;
  int inflow_iterations = 0;       // outer (circulation / thrust) iterations
  int revolutions = 0;             // harmonic-balance revolutions, all inflow iterations
  double motion_residual = 0;      // last rms change of the motion over a revolution (rad)
  double inflow_residual = 0;      // last sqrt(dCT^2 + 8(dCMx^2 + dCMy^2)) / sigma
  std::vector<double> motion_history;   // rms motion change per revolution
  std::vector<double> inflow_history;   // inflow residual per inflow iteration
  int free_wake_iterations = 0;         // free wake: relaxation sweeps, all geometry updates
  bool wake_geometry_failed = false;    // free wake: the relaxation did not settle (the trim
                                        // stops: relaxing again at every iteration is futile)
  std::vector<double> geometry_history; // free wake: rms change of the tip vortices per update
  std::vector<double> free_wake_history; // free wake: rms node change / R of every sweep or
                                         // iteration, all geometry updates in turn
  double free_wake_interactions = 0;     // free wake: Biot-Savart segment-point evaluations
  std::string message;
};

// The vortex wake of a prescribed-wake solution (inflow.model = prescribed_wake), in the
// non-rotating hub frame of the solution (x aft, y toward psi = 90 deg for the rotor's own
// rotation direction, z up along the shaft; lengths / R). Each wake element leaves from the
// flapped blade: (r - e) sin(beta) above the shaft plane at its creation azimuth.
struct WakeSolution {
  bool present = false;
  std::string geometry;               // rigid | two_stage | landgrebe | kocurek_tangler
  std::string far_wake;               // helix | cylinder (the model used past inflow.wake.turns)
  double K1 = 0, K2 = 0, K3 = 0, K4 = 1;  // tip-vortex constants of the final geometry
  Eigen::VectorXd age;                // phi_k = k dpsi, k = 0..K (rad), K = turns J
  // Tip vortex behind the reference blade when it is at psi_l: row l (K + 1) + k is the node of
  // age phi_k; columns x, y, z. J (K + 1) x 3.
  Eigen::MatrixXd tip_vortex;
  Eigen::VectorXd gamma_max;          // Gamma_j / (Omega R^2), the far-wake strengths, j = 0..J-1
  Eigen::VectorXd flap;               // blade flap angle the geometry was built with, J (rad)
  // Blade-vortex passages of the reference blade's tip vortex (core/wake/blade_vortex.hpp):
  // the age of its first crossing with a blade, J (rad; NaN: none), and every crossing within
  // 0.2 R, rows (azimuth index l, blade m, age rad, radius / R, miss / R, angle rad).
  Eigen::VectorXd intersection_age;
  Eigen::MatrixXd passages;
  double flap_hinge = 0;              // e / R of that flap angle
  int circulation_iterations = 0;     // all geometries together
  int geometry_updates = 0;
  // What wake_induced_velocity needs: the lattice and all its unknowns (far then near wake).
  std::shared_ptr<const wake::LatticeOptions> lattice;
  Eigen::VectorXd unknowns;
};

}  // namespace rotorcraft::inflow
