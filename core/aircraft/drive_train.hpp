#pragma once
// Drive train, engine and rotor-speed governor (seed Part II section 1.3; the equations, which the
// seed leaves to its Ref. [2], are derived in docs/theory/drive-train.md). Linear perturbation
// model about a trim, dimensional SI:
//   degrees of freedom psi_s (rotor 1 azimuth perturbation), psi_l = psi_2 - g psi_s (twist of
//   the interconnect path, at rotor 2) and psi_e (engine-shaft twist, referred to rotor 1);
//   M q'' + C q' + K q = B_Q Q_ext + B_t theta_t + (governor), with the engine
//   I_E Omega_E' = Q_E - Q_Omega Omega_E + Q_t theta_t and the governor
//   tau_2 dtheta'' + tau_1 dtheta' + dtheta = -(K_p psi_s' + K_I psi_s)   (throttle)
//                                           = +(K_p psi_s' + K_I psi_s)   (collective)
// (positive gains oppose an overspeed in both cases; the seed writes the right side with the
// gains' sign left to the user).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rotorcraft::aircraft {

enum class GovernorInput { none, throttle, collective };

struct Governor {
  GovernorInput input = GovernorInput::none;
  double tau1 = 0.0, tau2 = 0.0;  // s, s^2: the governor's second-order lag
  double Kp = 0.0;                // per (rad/s) of rotor speed: throttle units or collective rad
  double KI = 0.0;                // per rad of rotor azimuth
};

struct DriveTrain {
  int rotors = 1;                          // 1 or 2
  double I1 = 0.0, I2 = 0.0;               // rotor polar inertia about the shaft, kg m^2
  double IE = 0.0;                         // engine rotary inertia, kg m^2 (engine shaft)
  double rE = 1.0;                         // engine speed / rotor 1 speed (r_E)
  double g = 1.0;                          // rotor 2 speed / rotor 1 speed (r_I1 / r_I2)
  double KL = 0.0;                         // interconnect path stiffness at rotor 2, N m/rad;
                                           // 0: rigid (psi_l not a degree of freedom)
  double KE = 0.0;                         // engine shaft stiffness at rotor 1, N m/rad; 0: rigid
  double Q_Omega = 0.0;                    // engine speed damping, N m s/rad (engine shaft)
  double Q_t = 0.0;                        // engine torque per unit throttle, N m
  double dQ1_dOmega = 0.0, dQ2_dOmega = 0.0;  // rotor aerodynamic torque per rotor speed,
                                              // N m s/rad (the rotor's own speed damping)
  double dQ1_dtheta = 0.0, dQ2_dtheta = 0.0;  // rotor torque per collective, N m/rad
  Governor governor;
};

// First-order form x' = A x + B u, y = C x + D u. States: the kept degrees of freedom (psi_s
// only with integral governor action: nothing else depends on it; psi_l, psi_e when their
// shafts are elastic), their rates, then the governor's states (tau_2 > 0: dtheta and its rate;
// tau_2 = 0 < tau_1: dtheta; both 0: none, dtheta algebraic). Inputs: the rotors' external load
// torques Q1, [Q2] (N m, positive against the rotation) and the throttle command theta_t.
// Outputs: rotor 1 speed perturbation (rad/s), engine speed perturbation (rad/s), the
// governor's dtheta (throttle units or rad).
struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> states, inputs, outputs;
};

// Throws InputError naming the parameter for a non-physical value (negative inertia or
// stiffness, no inertia on a degree of freedom, rotors not 1 or 2).
StateSpace drive_train_state_space(const DriveTrain& d);

// G(i omega) = C (i omega I - A)^-1 B + D, outputs x inputs.
Eigen::MatrixXcd frequency_response(const StateSpace& s, double omega);

}  // namespace rotorcraft::aircraft
