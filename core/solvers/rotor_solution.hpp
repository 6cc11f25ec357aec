#pragma once
// Everything a rotor solution reports. Angles in radians, loads as rotor coefficients (seed
// normalisation: rho, Omega R, R), in shaft axes S (x aft, y toward psi = 90 deg, z up along the
// shaft) unless the name says TPP. Arrays over (radial point, azimuth) are Eigen matrices with
// rows = radial points r/R and columns = azimuth psi_j = j 2 pi / J, j = 0..J-1.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/status.hpp"
#include "core/inflow/inflow_result.hpp"
#include "core/rotor/blade_component.hpp"
#include "core/rotor/elastic_blade.hpp"

namespace rotorcraft::solvers {

using inflow::SolveInfo;
using inflow::WakeSolution;

struct HubLoads {
  // Mean values (coefficients). CMx: moment about shaft x (aft); CMy: about shaft y.
  double CT = 0, CH = 0, CY = 0, CQ = 0, CMx = 0, CMy = 0;
  // Same in tip-path-plane axes (rotated by the 1/rev flapping).
  double CT_tpp = 0, CH_tpp = 0, CY_tpp = 0, CMx_tpp = 0, CMy_tpp = 0;
  // Time histories of the six hub reactions summed over all blades, one row per azimuth step,
  // columns (CH, CY, CT, CMx, CMy, CQ); and their complex harmonics 0..L at multiples of N only
  // (rows = harmonic number pN, p = 0..), cos/sin form: columns (name)_c, (name)_s interleaved.
  Eigen::MatrixXd history;         // J x 6
  Eigen::VectorXi harmonic_numbers;
  Eigen::MatrixXd harmonics_cos;   // n_harm x 6
  Eigen::MatrixXd harmonics_sin;   // n_harm x 6
};

// Loads of the elastic blade (reference blade, rotating frame) by force integration at radial
// stations, SI units: shears (N) radial, in plane toward the rotation, vertical; moments (N m)
// flap (tip-up bending positive), lag (lead bending positive), torsion (nose-up positive).
// Rows: stations r (r / R), columns: the J azimuths. Empty (present = false) for a rigid blade.
struct BladeLoads {
  bool present = false;
  Eigen::VectorXd r;
  Eigen::MatrixXd shear_radial, shear_inplane, shear_vertical;
  Eigen::MatrixXd flap_moment, lag_moment, torsion_moment;
  // N m over azimuth: the moment about the feathering axis the control system reacts (nose-up
  // positive): K_theta p_d + C_theta p_d' with a flexible control system, else by force
  // integration at the pitch bearing.
  Eigen::VectorXd pitch_link_moment;
  // The bending moments in the section's principal axes (turned by the section pitch theta):
  // beamwise (about the chordwise axis) M_f cos theta - M_l sin theta, chordwise (about the
  // normal axis) M_f sin theta + M_l cos theta; N m, stations x azimuths.
  Eigen::MatrixXd beamwise_moment, chordwise_moment;
};

struct Power {
  double total = 0, induced = 0, profile = 0, parasite = 0, climb = 0;  // C_P parts
};

struct TrimInfo {
  SolverStatus status = SolverStatus::converged;
  int iterations = 0;
  std::vector<std::string> targets;       // target names
  std::vector<std::string> variables;     // variable names
  Eigen::VectorXd target_values;
  Eigen::VectorXd achieved;               // last achieved values (same units as targets)
  Eigen::VectorXd residuals;              // scaled residuals (see Trim.tolerance)
  Eigen::MatrixXd jacobian;               // D, d(target)/d(variable), variables in radians
  std::vector<double> residual_history;   // max |scaled residual| per iteration
  std::vector<std::string> stages;        // staged trim (vortex wake): "name: status in n ..."
  std::string message;
};

struct RotorSolution {
  // Geometry of the discretisation
  Eigen::VectorXd r;               // radial points r/R (Gauss points), lifting and tip region
  Eigen::VectorXd psi;             // azimuth, rad
  int blades = 0;
  double sigma = 0;                // solidity
  double lock_number = 0;
  double tip_mach = 0;
  double mu = 0, mu_z = 0;         // advance ratio components in shaft axes
  // Controls (radians) and shaft angle
  double collective = 0, cyclic_cos = 0, cyclic_sin = 0, shaft_angle = 0;
  // Blade motion: harmonics of each degree of freedom, dof x (L+1), complex form beta_n
  // (beta_n = (beta_nc - i beta_ns)/2 for n >= 1), plus the time history over azimuth.
  std::vector<std::string> dof_names;      // "flap", "lag"
  Eigen::MatrixXcd dof_harmonics;          // dof x (L+1)
  Eigen::MatrixXd dof_history;             // dof x J (rad)
  double beta0 = 0, beta1c = 0, beta1s = 0; // flap harmonics (rad)
  double zeta0 = 0, zeta1c = 0, zeta1s = 0; // lag harmonics (rad), zero without lag
  // Inflow
  double lambda_i_mean = 0;        // mean induced inflow ratio (positive down)
  double lambda_mean = 0;          // total inflow ratio mu_z + lambda_i
  double kappa_x = 0, kappa_y = 0; // linear inflow gradients (zero for uniform)
  Eigen::MatrixXd inflow_induced;  // lambda_i(r, psi)
  Eigen::MatrixXd inflow_total;    // lambda(r, psi) = mu_z + lambda_i
  // The part of lambda_i induced by other rotors' vortex wakes (empty without: rotor-rotor
  // interference of an aircraft, OperatingPoint::external_inflow).
  Eigen::MatrixXd inflow_interference;
  // Section aerodynamics over (r, psi)
  Eigen::MatrixXd alpha;           // angle of attack, rad
  Eigen::MatrixXd mach;
  Eigen::MatrixXd cl, cd, cm;
  Eigen::MatrixXd lift;            // section lift / (rho (Omega R)^2 R), nondimensional
  Eigen::MatrixXd drag;
  Eigen::MatrixXd moment;          // section moment / (rho (Omega R)^2 R^2)
  Eigen::MatrixXd fz, fx, fr;      // hub-plane components, as lift
  Eigen::MatrixXd u_T, u_P, u_R;
  Eigen::MatrixXd circulation;     // bound circulation 1/2 U c c_l / (Omega R^2) (section 2.4)
  // Performance
  HubLoads hub;
  BladeLoads blade_loads;
  Power power;                     // C_P split
  double CP = 0;                   // = CQ
  double figure_of_merit = 0;      // CT^1.5 / (sqrt 2 CP)
  double CX = 0;                   // propulsive force along the wind (positive forward)
  WakeSolution wake;               // present only with a vortex-wake inflow model
  SolveInfo info;
  TrimInfo trim;                   // status converged with 0 iterations when not trimmed
  // The periodic solution as data, for the linearisation about it (core/stability): the blade's
  // condition (flight, controls, inflow field), its motion harmonics (dofs x (L + 1)), and the
  // models it was solved with (the modes at the trimmed collective with follow_trim).
  struct Periodic {
    rotor::BladeCondition condition;
    Eigen::MatrixXcd harmonics;
    std::shared_ptr<const rotor::RotorModel> model;
    std::shared_ptr<const rotor::ModalBlade> modes;
  } periodic;
};

// Velocity induced by the wake of a prescribed-wake solution at field points off the blade
// (rows x, y, z in the frame of WakeSolution, / R), with the reference blade at psi_l; / (Omega R),
// P x 3. As in the seed, the reference blade's near wake is not used off the disk (its far-wake
// model stands in for it). Throws InputError if the solution has no wake or l is out of range.
Eigen::MatrixXd wake_induced_velocity(const RotorSolution& s, const Eigen::MatrixXd& points,
                                      int azimuth_index);

}  // namespace rotorcraft::solvers
