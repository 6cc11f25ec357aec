// Drive train, engine and governor (issue 16, must-show 4; seed Part II section 1.3, derivation
// docs/theory/drive-train.md): the state-space model against the closed-form transfer functions
// of the drive-train equations, the governor's steady state, and the torsion mode.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "base/error.hpp"
#include "core/aircraft/drive_train.hpp"

namespace rotorcraft::aircraft {
namespace {

using cd = std::complex<double>;

// A single main rotor of UH-60A size (rotor polar inertia 4 x 2050.8 kg m^2 about the shaft,
// the blades' flap inertia), an engine geared 77.6 : 1 with 0.35 kg m^2 (assumed values of the
// right order), rotor speed damping 2 Q / Omega at 675 kW and 27 rad/s.
DriveTrain single_rotor() {
  DriveTrain d;
  d.rotors = 1;
  d.I1 = 4 * 2050.8;
  d.IE = 0.35;
  d.rE = 77.6;
  d.Q_Omega = 0.02;   // N m s/rad on the engine shaft
  d.Q_t = 300.0;      // N m per unit throttle on the engine shaft
  d.dQ1_dOmega = 2.0 * (675e3 / 27.0) / 27.0;
  return d;
}

// psi_s' / Q_load of the rigid drive train with a throttle governor (the closed form of the
// equations: J s^2 psi + D s psi = -Q + r_E Q_t dtheta, (tau2 s^2 + tau1 s + 1) dtheta =
// -(K_p s + K_I) psi), J = I_1 + r_E^2 I_E, D = r_E^2 Q_Omega + dQ/dOmega.
cd closed_form_speed_per_load(const DriveTrain& d, cd s) {
  const double J = d.I1 + d.rE * d.rE * d.IE;
  const double D = d.rE * d.rE * d.Q_Omega + d.dQ1_dOmega;
  const auto& G = d.governor;
  const cd lag = G.tau2 * s * s + G.tau1 * s + 1.0;
  const cd gov = G.input == GovernorInput::throttle ? d.rE * d.Q_t * (G.Kp * s + G.KI) : 0.0;
  return -s * lag / ((J * s * s + D * s) * lag + gov);
}

TEST(DriveTrain, RigidShaftsMatchTheClosedFormTransferFunction) {
  for (int order = 0; order <= 2; ++order) {
    DriveTrain d = single_rotor();
    d.governor.input = GovernorInput::throttle;
    d.governor.Kp = 2.0;   // throttle per rad/s
    d.governor.KI = 1.5;   // throttle per rad
    d.governor.tau1 = order >= 1 ? 0.1 : 0.0;
    d.governor.tau2 = order == 2 ? 0.002 : 0.0;
    const StateSpace s = drive_train_state_space(d);
    EXPECT_EQ(s.A.rows(), 2 + order);  // psi_s, its rate, the governor's lag states
    for (double w : {1e-3, 0.01, 0.1, 1.0, 3.0, 10.0, 100.0}) {
      const cd got = frequency_response(s, w)(0, 0);
      const cd want = closed_form_speed_per_load(d, cd(0.0, w));
      // The same rational function: round-off only (1e-10 of its size).
      EXPECT_LT(std::abs(got - want), 1e-10 * std::abs(want)) << order << " " << w;
    }
  }
}

TEST(DriveTrain, IntegralGovernorHoldsTheSteadyRotorSpeed) {
  // A step in the rotor's load torque: with integral action the steady speed error is zero
  // (the transfer function has a zero at s = 0); with proportional action alone it droops by
  // dQ / (D + r_E Q_t K_p). Checked on the state space: the steady state x = -A^-1 B u, and
  // by integrating the step response (RK4) until it settles.
  DriveTrain d = single_rotor();
  d.governor.input = GovernorInput::throttle;
  d.governor.Kp = 2.0;
  d.governor.KI = 1.5;
  d.governor.tau1 = 0.1;
  const StateSpace s = drive_train_state_space(d);
  const double load = 1000.0;  // N m more on the rotor
  Eigen::VectorXd u = Eigen::VectorXd::Zero(s.B.cols());
  u[0] = load;
  const Eigen::VectorXd steady = -s.A.partialPivLu().solve(s.B * u);
  EXPECT_NEAR((s.C * steady)(0), 0.0, 1e-12);
  // The throttle settles where the engine's torque carries the extra load:
  // r_E Q_t dtheta = load (referred to the rotor).
  EXPECT_NEAR((s.C * steady)(2), load / (d.rE * d.Q_t), 1e-9);
  // Time integration of the step, from rest: the speed error peaks and returns to zero.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.A.rows());
  auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return s.A * y + s.B * u; };
  double peak = 0.0;
  const double dt = 1e-3;
  for (int k = 0; k < 200000; ++k) {
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                          k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    peak = std::min(peak, (s.C * x)(0));
  }
  EXPECT_LT(peak, -1e-3);                        // the load slowed the rotor first
  EXPECT_NEAR((s.C * x)(0), 0.0, 1e-6 * -peak);  // and the governor restored its speed

  DriveTrain p = d;
  p.governor.KI = 0.0;
  const StateSpace sp = drive_train_state_space(p);
  Eigen::VectorXd up = Eigen::VectorXd::Zero(sp.B.cols());
  up[0] = load;
  const Eigen::VectorXd droop = -sp.A.partialPivLu().solve(sp.B * up);
  const double D = d.rE * d.rE * d.Q_Omega + d.dQ1_dOmega;
  EXPECT_NEAR((sp.C * droop)(0), -load / (D + d.rE * d.Q_t * p.governor.Kp), 1e-12);
}

TEST(DriveTrain, CollectiveGovernorOpposesAnOverspeed) {
  // Collective feedback: more collective means more rotor torque, which slows the rotor, so
  // the governor raises the collective for an overspeed (dtheta > 0 for a load decrease).
  DriveTrain d = single_rotor();
  d.dQ1_dtheta = 2.0e5;  // N m per rad of collective
  d.governor.input = GovernorInput::collective;
  d.governor.Kp = 0.05;
  d.governor.KI = 0.05;
  d.governor.tau1 = 0.05;
  const StateSpace s = drive_train_state_space(d);
  for (const auto& e : s.A.eigenvalues()) EXPECT_LT(e.real(), 0.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(s.B.cols());
  u[0] = -1000.0;  // the load falls
  const Eigen::VectorXd steady = -s.A.partialPivLu().solve(s.B * u);
  EXPECT_NEAR((s.C * steady)(0), 0.0, 1e-12);
  EXPECT_NEAR((s.C * steady)(2), 1000.0 / d.dQ1_dtheta, 1e-12);
}

TEST(DriveTrain, InterconnectTorsionModeOfTwoRotors) {
  // Two rotors on an elastic interconnect, rigid engine shaft, no damping, no governor: the
  // torsion mode of two inertias on a spring, omega^2 = K_L (1 / I_2 + g^2 / J_1) with
  // J_1 = I_1 + r_E^2 I_E (rotor 1 and the engine) referred to rotor 2 by the speed ratio g.
  DriveTrain d;
  d.rotors = 2;
  d.I1 = 8200.0;
  d.I2 = 12.0;
  d.IE = 0.35;
  d.rE = 77.6;
  d.g = 4.6156;
  d.KL = 2.0e5;
  const StateSpace s = drive_train_state_space(d);
  const double J1 = d.I1 + d.rE * d.rE * d.IE;
  const double w = std::sqrt(d.KL * (1.0 / d.I2 + d.g * d.g / J1));
  double found = 0.0;
  for (const auto& e : s.A.eigenvalues()) found = std::max(found, std::abs(e.imag()));
  EXPECT_NEAR(found, w, 1e-9 * w);
}

TEST(DriveTrain, RejectsNonPhysicalParameters) {
  DriveTrain d = single_rotor();
  d.IE = -1.0;
  try {
    drive_train_state_space(d);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("engine_inertia"), std::string::npos);
  }
  DriveTrain k = single_rotor();
  k.KE = 1e5;
  k.IE = 0.0;
  EXPECT_THROW(drive_train_state_space(k), InputError);
  DriveTrain r = single_rotor();
  r.rotors = 3;
  EXPECT_THROW(drive_train_state_space(r), InputError);
}

}  // namespace
}  // namespace rotorcraft::aircraft
