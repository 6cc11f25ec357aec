#pragma once
// The coupled linear equations of the rotor, its support and the inflow states at one azimuth
// (seed Part II section 3.3):
//     A2 x'' + A1 x' + A0 x + Az z = 0          x = (rotor coordinates, support dofs)
//     T z' + W2 x'' = Zx x + Zv x' + Zz z       z = (lambda_u, lambda_x, lambda_y, governor)
// assembled from each blade's linearisation (blade_linearisation.hpp) by the coordinate
// transform q_m = T_m x_R (rotor_coordinates.hpp) projected with T_m^T, the hub motion
// alpha = c x_S (support.hpp) and its reactions Q = c^T F, and the inflow model T z' + z = L c
// (dynamic_inflow.hpp) with c = (C~_T, -C_My, C_Mx) the rotor's aerodynamic coefficients, and
// the governor's states after the inflow's (support.hpp GovernorModel: a drive train's
// throttle on the support rows, or its collective on the blades and the inflow).
// The sum over the blades is kept numerically, as the seed does; the constant-coefficient
// approximation averages the result over the azimuth. Then the seed's quasistatic reduction and
// the first-order form y' = A y, y = (x, x', z).
#include <vector>

#include <Eigen/Core>

#include "core/stability/blade_linearisation.hpp"
#include "core/stability/dynamic_inflow.hpp"
#include "core/stability/rotor_coordinates.hpp"
#include "core/stability/support.hpp"

namespace rotorcraft::stability {

struct CoupledEquations {
  Eigen::MatrixXd A2, A1, A0, Az;  // nx x nx, nx x nz
  Eigen::MatrixXd T, W2, Zx, Zv, Zz;  // nz x nz, nz x nx, nz x nx, nz x nx, nz x nz
  int inflow_states = 0;              // the first z: the inflow's (3 or 0), then the governor's
  int dofs() const { return static_cast<int>(A2.rows()); }
  int states() const { return static_cast<int>(T.rows()); }
  void set_zero(int nx, int nz);
  CoupledEquations& operator+=(const CoupledEquations& o);
  CoupledEquations& operator*=(double f);
};

// One blade's contribution: its linearisation at its azimuth psi_m = psi + 2 pi m / N.
struct BladeTerm {
  int blade = 0;                     // m (the coordinate transform's blade)
  const BladeLinearisation* linear = nullptr;
  double weight = 1.0;
};

// What the assembly needs besides the blades.
struct CouplingModel {
  const RotorCoordinateSet* coordinates = nullptr;
  const SupportModel* support = nullptr;
  const InflowDynamics* inflow = nullptr;  // null or off: no inflow states
  // The trim's air velocity relative to the hub (mu_x, mu_y, mu_z as rotor::FlightCondition and
  // the inflow's mu_z), for the hub-velocity correction of the inflow model's thrust.
  double mu_x = 0, mu_y = 0, mu_z = 0;
};

// The equations at rotor azimuth psi from the blades' terms.
CoupledEquations assemble(const CouplingModel& model, double psi,
                          const std::vector<BladeTerm>& blades);

// The seed's quasistatic reduction (section 3.3): the inflow states algebraic (T z' dropped)
// when `inflow` (the governor's states stay); the second-order dofs `dofs` (indices into x) without their acceleration and
// velocity terms, solved from their own equations and substituted. Returns the reduced system;
// `kept` receives the indices of x that remain.
CoupledEquations quasistatic(const CoupledEquations& e, bool inflow, const std::vector<int>& dofs,
                             std::vector<int>& kept);

// y' = A y with y = (x, x', z). Throws InputError when the mass matrix is singular.
Eigen::MatrixXd first_order_matrix(const CoupledEquations& e);

}  // namespace rotorcraft::stability
