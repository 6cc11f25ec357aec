#include "core/aircraft/drive_train.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "base/error.hpp"

namespace rotorcraft::aircraft {

namespace {

void check(const DriveTrain& d) {
  require(d.rotors == 1 || d.rotors == 2, "rotors", d.rotors, "1 or 2");
  auto non_negative = [](double v, const char* key, const char* what) {
    require(std::isfinite(v) && v >= 0.0, key, v, std::string(">= 0: ") + what);
  };
  non_negative(d.I1, "rotor_inertia", "rotor 1 polar inertia in kg m^2");
  non_negative(d.I2, "rotor_inertia", "rotor 2 polar inertia in kg m^2");
  non_negative(d.IE, "engine_inertia", "engine rotary inertia in kg m^2");
  non_negative(d.KL, "interconnect_stiffness", "N m/rad (0: rigid)");
  non_negative(d.KE, "engine_shaft_stiffness", "N m/rad (0: rigid)");
  non_negative(d.Q_Omega, "engine_damping", "engine torque per speed in N m s/rad");
  require(std::isfinite(d.Q_t), "throttle_torque", d.Q_t, "a finite torque per throttle in N m");
  require(std::isfinite(d.rE) && d.rE > 0, "engine_gear_ratio", d.rE, "> 0");
  require(std::isfinite(d.g) && d.g > 0, "speed_ratio", d.g, "> 0: rotor 2 / rotor 1 speed");
  const auto& G = d.governor;
  non_negative(G.tau1, "governor.tau1", "s");
  non_negative(G.tau2, "governor.tau2", "s^2");
  require(std::isfinite(G.Kp) && std::isfinite(G.KI), "governor.Kp", G.Kp, "finite gains");
  require(d.I1 + d.rE * d.rE * d.IE + d.g * d.g * d.I2 > 0, "rotor_inertia", d.I1,
          "the drive train needs inertia (rotors or engine)");
  if (d.KE > 0)
    require(d.IE > 0, "engine_inertia", d.IE, "> 0 with an elastic engine shaft");
  if (d.rotors == 2 && d.KL > 0)
    require(d.I2 > 0, "rotor_inertia", d.I2, "> 0 for rotor 2 with an elastic interconnect");
}

}  // namespace

StateSpace drive_train_state_space(const DriveTrain& d) {
  check(d);
  const auto& G = d.governor;
  const bool gov = G.input != GovernorInput::none;
  const double g = d.rotors == 2 ? d.g : 0.0, I2 = d.rotors == 2 ? d.I2 : 0.0;
  const double dQ2 = d.rotors == 2 ? d.dQ2_dOmega : 0.0, dQ2t = d.rotors == 2 ? d.dQ2_dtheta : 0.0;
  const double rE2 = d.rE * d.rE;
  // Full coordinates q = (psi_s, psi_l, psi_e) (docs/theory/drive-train.md, eqs. 3-6).
  Eigen::Matrix3d M, Cd, K;
  M << d.I1 + g * g * I2 + rE2 * d.IE, g * I2, rE2 * d.IE,  //
      g * I2, I2, 0.0,                                       //
      rE2 * d.IE, 0.0, rE2 * d.IE;
  Cd << rE2 * d.Q_Omega + d.dQ1_dOmega + g * g * dQ2, g * dQ2, rE2 * d.Q_Omega,  //
      g * dQ2, dQ2, 0.0,                                                           //
      rE2 * d.Q_Omega, 0.0, rE2 * d.Q_Omega;
  K.setZero();
  K(1, 1) = d.KL;
  K(2, 2) = d.KE;
  Eigen::Matrix<double, 3, 2> BQ;  // the rotors' load torques (against the rotation)
  BQ << -1.0, -g, 0.0, -1.0, 0.0, 0.0;
  const Eigen::Vector3d Bt = d.rE * d.Q_t * Eigen::Vector3d(1.0, 0.0, 1.0);  // throttle
  const Eigen::Vector3d Bc(-(d.dQ1_dtheta + g * dQ2t), -dQ2t, 0.0);         // collective
  const Eigen::Vector3d Bg = G.input == GovernorInput::throttle ? Bt
                             : G.input == GovernorInput::collective ? Bc
                                                                    : Eigen::Vector3d::Zero();
  // Sign of the feedback so that positive gains oppose an overspeed (more throttle speeds the
  // rotor up, more collective slows it).
  const double sense = G.input == GovernorInput::collective ? 1.0 : -1.0;

  // Kept coordinates: psi_s always (its rate is the rotor speed); psi_l, psi_e when elastic.
  std::vector<int> keep = {0};
  if (d.rotors == 2 && d.KL > 0) keep.push_back(1);
  if (d.KE > 0) keep.push_back(2);
  const int n = static_cast<int>(keep.size());
  Eigen::MatrixXd Mk(n, n), Ck(n, n), Kk(n, n), BQk(n, d.rotors), Btk(n, 1), Bgk(n, 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Mk(i, j) = M(keep[i], keep[j]);
      Ck(i, j) = Cd(keep[i], keep[j]);
      Kk(i, j) = K(keep[i], keep[j]);
    }
    for (int r = 0; r < d.rotors; ++r) BQk(i, r) = BQ(keep[i], r);
    Btk(i, 0) = Bt[keep[i]];
    Bgk(i, 0) = Bg[keep[i]];
  }
  const Eigen::MatrixXd Minv = Mk.inverse();

  // State layout: [psi_s if integral action] [psi_l, psi_e kept] [rates of all kept] [governor].
  const bool integral = gov && G.KI != 0.0;
  const int governor_states = !gov ? 0 : G.tau2 > 0 ? 2 : G.tau1 > 0 ? 1 : 0;
  std::vector<int> position_states;  // indices into keep whose position is a state
  for (int i = 0; i < n; ++i)
    if (keep[i] != 0 || integral) position_states.push_back(i);
  const int np = static_cast<int>(position_states.size());
  const int N = np + n + governor_states;
  const int inputs = d.rotors + 1;
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(N, N);
  s.B = Eigen::MatrixXd::Zero(N, inputs);
  s.C = Eigen::MatrixXd::Zero(3, N);
  s.D = Eigen::MatrixXd::Zero(3, inputs);
  const char* names[3] = {"psi_s", "psi_l", "psi_e"};
  for (int p : position_states) s.states.push_back(names[keep[p]]);
  for (int i = 0; i < n; ++i) s.states.push_back(std::string(names[keep[i]]) + "_rate");
  if (governor_states >= 1) s.states.push_back("governor");
  if (governor_states == 2) s.states.push_back("governor_rate");
  for (int r = 0; r < d.rotors; ++r) s.inputs.push_back("Q" + std::to_string(r + 1) + "_load");
  s.inputs.push_back("throttle");
  s.outputs = {"rotor_speed", "engine_speed", "governor"};

  // Where each coordinate's position and rate sit in x (-1: the position is not a state).
  std::vector<int> pos(n, -1), rate(n);
  for (int k = 0; k < np; ++k) pos[position_states[k]] = k;
  for (int i = 0; i < n; ++i) rate[i] = np + i;
  const int gov0 = np + n;
  // The governor's right side: sense (K_p psi_s' + K_I psi_s) as a row over x.
  Eigen::RowVectorXd feedback = Eigen::RowVectorXd::Zero(N);
  if (gov) {
    feedback[rate[0]] = sense * G.Kp;
    if (integral) feedback[pos[0]] = sense * G.KI;
  }
  // dtheta as a row over x: a state, or algebraic (no lag).
  Eigen::RowVectorXd dtheta = Eigen::RowVectorXd::Zero(N);
  if (governor_states >= 1) dtheta[gov0] = 1.0;
  else if (gov) dtheta = feedback;

  for (int k = 0; k < np; ++k) s.A(k, rate[position_states[k]]) = 1.0;
  // Mk q'' = -Ck q' - Kk q + BQk Q + Btk theta_t + Bgk dtheta.
  Eigen::MatrixXd forces = Eigen::MatrixXd::Zero(n, N);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      forces(i, rate[j]) -= Ck(i, j);
      if (pos[j] >= 0) forces(i, pos[j]) -= Kk(i, j);
    }
    forces.row(i) += Bgk(i, 0) * dtheta;
  }
  s.A.middleRows(np, n) = Minv * forces;
  s.B.block(np, 0, n, d.rotors) = Minv * BQk;
  s.B.block(np, d.rotors, n, 1) = Minv * Btk;
  if (governor_states == 2) {  // tau2 dtheta'' = -tau1 dtheta' - dtheta + feedback
    s.A(gov0, gov0 + 1) = 1.0;
    s.A.row(gov0 + 1) = feedback / G.tau2;
    s.A(gov0 + 1, gov0) -= 1.0 / G.tau2;
    s.A(gov0 + 1, gov0 + 1) -= G.tau1 / G.tau2;
  } else if (governor_states == 1) {  // tau1 dtheta' = -dtheta + feedback
    s.A.row(gov0) = feedback / G.tau1;
    s.A(gov0, gov0) -= 1.0 / G.tau1;
  }
  // Outputs: rotor speed psi_s', engine speed r_E (psi_s' + psi_e'), dtheta.
  s.C(0, rate[0]) = 1.0;
  s.C(1, rate[0]) = d.rE;
  for (int i = 0; i < n; ++i)
    if (keep[i] == 2) s.C(1, rate[i]) += d.rE;
  s.C.row(2) = dtheta;
  return s;
}

Eigen::MatrixXcd frequency_response(const StateSpace& s, double omega) {
  const Eigen::Index N = s.A.rows();
  const Eigen::MatrixXcd sI_A =
      std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(N, N) - s.A.cast<std::complex<double>>();
  return s.C.cast<std::complex<double>>() * sI_A.partialPivLu().solve(s.B.cast<std::complex<double>>()) +
         s.D.cast<std::complex<double>>();
}

}  // namespace rotorcraft::aircraft
