// The drive train in the stability analysis (core/stability/drive_system.hpp; seed Part II
// section 1.3, docs/theory/drive-train.md "In the stability analysis"): the rotor azimuth and
// the engine shaft as degrees of freedom of the fixed system, and the governor's states.
//
// Two independent checks:
// - mechanical (no air loads): the collective lag, the rotor azimuth and an elastic engine shaft
//   against the closed form of three inertias (Lagrange's equations with the model's hinge
//   integrals): T = 1/2 [J psi'^2 + J_E (psi' + psi_e')^2] + N/2 [(I + 2 e S + e^2 M) psi'^2
//   - 2 (I + e S) psi' zeta' + I zeta'^2], V = 1/2 K_E psi_e^2 + N/2 I nu^2 zeta^2;
// - governed hover (rotor and inflow quasistatic): the closed loop against the characteristic
//   polynomial of the drive train (J s^2 + D s) L(s) + G (K_p s + K_I) = 0, with the rotor's
//   speed damping dQ/dOmega and collective sensitivity dQ/dtheta from the nonlinear rotor solved
//   at perturbed speed and collective (central differences), so that the blade equations' rotor
//   speed terms (FlightCondition::hub_rate_z) and the linearisation's collective column are
//   checked against the periodic solution itself.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "base/error.hpp"
#include "core/io/case_models.hpp"
#include "core/io/case_stability.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;

// The nearest eigenvalue of the analysis (1/s) to s.
double distance(const stability::StabilityResult& r, cd s) {
  double best = INFINITY;
  for (const cd& e : r.eigenvalues) best = std::min(best, std::abs(e - std::conj(s)));
  for (const cd& e : r.eigenvalues) best = std::min(best, std::abs(e - s));
  return best;
}

io::Case mechanical_case() {
  io::Case c = testing::model_rotor(0.0);
  c.trim.type = io::TrimType::none;
  c.trim.targets.clear();
  c.trim.variables.clear();
  c.controls.collective_deg = 0.0;
  c.environment.gravity = 1e-6;  // no coning: the in-plane inertias are the closed form's
  c.rotor.hub.flap_hinge_over_R = 0.05;
  c.rotor.hub.lag_hinge_over_R = 0.05;
  c.rotor.hub.lag = true;
  c.stability.aerodynamics = false;
  c.stability.method = stability::StabilityMethod::constant;
  c.drive_train.enabled = true;
  c.drive_train.rotor_inertia = 0.05;     // kg m^2
  c.drive_train.engine_inertia = 1.0e-3;  // kg m^2 at engine speed
  c.drive_train.engine_gear_ratio = 10.0;
  c.drive_train.engine_shaft_stiffness = 2.0e3;  // N m/rad at the rotor
  return c;
}

TEST(DriveSystem, MechanicalLagAndEngineShaftMatchClosedForm) {
  const io::Case c = mechanical_case();
  const auto r = io::stability_case(c);
  ASSERT_EQ(r.status, "converged") << r.message;
  const rotor::RotorModel m = io::build_rotor_model(c);
  const double R5 = m.density * std::pow(m.radius, 5), W = m.omega;
  const auto& l = m.lag;
  const double N = m.blades, e = l.e;
  const double J = c.drive_train.rotor_inertia / R5;
  const double JE = 100.0 * c.drive_train.engine_inertia / R5;
  const double KE = c.drive_train.engine_shaft_stiffness / (R5 * W * W);
  Eigen::Matrix3d M, K;
  M << J + JE + N * (l.inertia + 2 * e * l.first_moment + e * e * l.mass), JE,
      -N * (l.inertia + e * l.first_moment),  //
      JE, JE, 0.0,                            //
      -N * (l.inertia + e * l.first_moment), 0.0, N * l.inertia;
  K.setZero();
  K(1, 1) = KE;
  K(2, 2) = N * l.inertia * l.nu2;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> g(K, M);
  // One zero (the free rotor azimuth) and two oscillations, per rev.
  EXPECT_LT(std::abs(g.eigenvalues()[0]), 1e-12);
  for (int k = 1; k < 3; ++k) {
    const double w = std::sqrt(g.eigenvalues()[k]) * W;  // rad/s
    const double d = distance(r, cd(0.0, w));
    std::cout << "closed form " << w / (2 * pi) << " Hz, analysis within " << d / w << "\n";
    // Exact to the finite differences' round-off: the inertial terms are linear in the hub
    // accelerations (one-sided differences exact) and quadratic in the motion.
    EXPECT_LT(d, 1e-6 * w);
  }
  EXPECT_LT(distance(r, cd(0.0, 0.0)), 1e-6 * W);
  // The state names and labels of the new degrees of freedom.
  EXPECT_EQ(r.state_names[r.state_names.size() - 2], "rotor azimuth");
  EXPECT_EQ(r.state_names.back(), "engine shaft");
  bool shaft = false;
  for (const auto& s : r.labels) shaft |= s == "engine shaft";
  EXPECT_TRUE(shaft);
}

TEST(DriveSystem, RigidShaftAddsTheEngineInertiaToTheRotor) {
  // Without the shaft spring the engine turns with the rotor: the collective lag with the
  // inertia J + J_E on the azimuth (the 2 x 2 closed form).
  io::Case c = mechanical_case();
  c.drive_train.engine_shaft_stiffness = io::unset;
  const auto r = io::stability_case(c);
  ASSERT_EQ(r.status, "converged") << r.message;
  const rotor::RotorModel m = io::build_rotor_model(c);
  const double R5 = m.density * std::pow(m.radius, 5);
  const auto& l = m.lag;
  const double N = m.blades, e = l.e;
  const double J = (c.drive_train.rotor_inertia + 100.0 * c.drive_train.engine_inertia) / R5;
  const double a = J + N * (l.inertia + 2 * e * l.first_moment + e * e * l.mass);
  const double b = N * (l.inertia + e * l.first_moment), d = N * l.inertia;
  // det(K - w^2 M) = 0 with K = diag(0, d nu^2): w^2 = d nu^2 a / (a d - b^2).
  const double w = std::sqrt(d * l.nu2 * a / (a * d - b * b)) * m.omega;
  EXPECT_LT(distance(r, cd(0.0, w)), 1e-6 * w);
  EXPECT_EQ(r.state_names.back(), "rotor azimuth");
}

// Hover, classical blade, ideal momentum inflow; rotor and inflow quasistatic: the remaining
// states are the rotor azimuth, its rate and the governor's.
io::Case governed_case(aircraft::GovernorInput input, double tau1, double tau2) {
  io::Case c = testing::classical_blade(0.0, 8.0);
  c.inflow.kappa_hover = 1.0;
  c.controls.collective_deg = 8.0;
  c.environment.gravity = 1e-6;  // (> 0 required) axial symmetry
  c.stability.inflow_dynamics = stability::InflowDynamicsModel::quasistatic;
  c.stability.quasistatic = {stability::QuasistaticSet::rotor};
  c.stability.method = stability::StabilityMethod::constant;
  auto& d = c.drive_train;
  d.enabled = true;
  d.rotor_inertia = 0.1;
  d.engine_inertia = 1.0e-3;
  d.engine_gear_ratio = 10.0;
  d.engine_damping = 2.0e-3;  // N m s/rad at engine speed: 0.2 at the rotor
  d.throttle_torque = 5.0;    // N m per unit throttle at engine speed
  d.governor.input = input;
  d.governor.tau1 = tau1;
  d.governor.tau2 = tau2;
  if (input == aircraft::GovernorInput::throttle) {
    d.governor.Kp = 0.02;  // throttle per rad/s
    d.governor.KI = 0.05;
  } else {
    d.governor.Kp = 2.0e-3;  // rad of collective per rad/s
    d.governor.KI = 5.0e-3;
  }
  return c;
}

// The rotor's torque (N m) solved at the case's controls with its speed and collective changed.
double torque(io::Case c, double speed_factor, double collective_deg) {
  c.rotor.tip_speed *= speed_factor;
  c.controls.collective_deg = collective_deg;
  const io::CaseModels models = io::case_models(c);
  const solvers::RotorSolution s =
      solvers::solve_rotor(models.rotors.front(), models.trim, false);
  EXPECT_EQ(s.info.status, SolverStatus::converged);
  const rotor::RotorModel& m = *models.rotors.front().rotor;
  const double V = m.omega * m.radius;
  return s.hub.CQ * m.density * pi * m.radius * m.radius * V * V * m.radius;
}

void check_governor(aircraft::GovernorInput input, double tau1, double tau2) {
  const io::Case c = governed_case(input, tau1, tau2);
  const io::CaseStability cs = io::stability_problem(c);
  ASSERT_EQ(cs.status, "converged") << cs.message;
  const auto r = stability::analyse_stability(cs.problem);
  const rotor::RotorModel& m = *cs.problem.blades[0].model;
  const double W = m.omega, R5 = m.density * std::pow(m.radius, 5);
  // The rotor's speed damping and collective sensitivity from the nonlinear rotor.
  const double h = 1e-4, th = c.controls.collective_deg;
  const double dQ_dW =
      (torque(c, 1 + h, th) - torque(c, 1 - h, th)) / (2 * h * W);
  const double dQ_dth =
      (torque(c, 1, th + 0.01) - torque(c, 1, th - 0.01)) / (2 * 0.01 * pi / 180.0);
  // The polar inertia of the coned flap-hinged blades about the shaft.
  const double beta = cs.problem.blades[0].trim.harmonics(0, 0).real();
  const auto& f = m.flap;
  const double cb = std::cos(beta), e = f.e;
  const auto& d = c.drive_train;
  const double rE = d.engine_gear_ratio;
  const double J = d.rotor_inertia + rE * rE * d.engine_inertia +
                   m.blades * R5 * (e * e * f.mass + 2 * e * f.first_moment * cb +
                                    f.inertia * cb * cb);
  const double D = rE * rE * d.engine_damping + dQ_dW;
  const double G = input == aircraft::GovernorInput::throttle ? rE * d.throttle_torque : dQ_dth;
  // (J s^2 + D s)(tau2 s^2 + tau1 s + 1) + G (Kp s + KI), highest power first.
  const double Kp = d.governor.Kp, KI = d.governor.KI;
  const Eigen::Vector<double, 5> p(J * tau2, J * tau1 + D * tau2, J + D * tau1, D + G * Kp,
                                   G * KI);
  int first = 0;
  while (std::abs(p[first]) == 0.0) ++first;
  const int deg = 4 - first;
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(deg, deg);
  for (int k = 0; k < deg; ++k) comp(0, k) = -p[first + 1 + k] / p[first];
  for (int k = 1; k < deg; ++k) comp(k, k - 1) = 1.0;
  const Eigen::VectorXcd roots = comp.eigenvalues();
  std::cout << "governor (" << aircraft::to_string(input) << ", tau1 " << tau1 << ", tau2 "
            << tau2 << "): dQ/dOmega " << dQ_dW << " N m s, dQ/dtheta " << dQ_dth
            << " N m/rad, J " << J << " kg m^2\n";
  ASSERT_EQ(static_cast<int>(r.state_names.size()), deg - 1)
      << "the azimuth and the governor's states";
  for (int k = 0; k < deg; ++k) {
    const double dist = distance(r, roots[k]);
    std::cout << "  closed form " << roots[k] << " 1/s, analysis within "
              << dist / std::abs(roots[k]) << "\n";
    // 1e-5 of |s|: the torque derivatives by central differences of solved rotors (solution
    // tolerance and O(h^2) truncation); measured 1e-8 to 8e-7.
    EXPECT_LT(dist, 1e-5 * std::abs(roots[k]));
  }
}

TEST(DriveSystem, ThrottleGovernorClosedLoopMatchesTheDriveTrainPolynomial) {
  check_governor(aircraft::GovernorInput::throttle, 0.1, 0.0);
  check_governor(aircraft::GovernorInput::throttle, 0.1, 0.004);
}

TEST(DriveSystem, CollectiveGovernorClosedLoopMatchesTheDriveTrainPolynomial) {
  check_governor(aircraft::GovernorInput::collective, 0.1, 0.0);
  check_governor(aircraft::GovernorInput::collective, 0.2, 0.01);
}

TEST(DriveSystem, AlgebraicGovernorHasNoStates) {
  check_governor(aircraft::GovernorInput::throttle, 0.0, 0.0);
}

TEST(DriveSystem, BadDriveTrainKeysAreNamed) {
  io::Case c = mechanical_case();
  c.drive_train.engine_inertia = 0.0;
  EXPECT_THROW(
      {
        try {
          io::validate(c);
        } catch (const InputError& err) {
          EXPECT_NE(std::string(err.what()).find("drive_train.engine_inertia"),
                    std::string::npos)
              << err.what();
          throw;
        }
      },
      InputError);
  c = mechanical_case();
  c.support.degrees_of_freedom = {stability::SupportDof::yaw};
  c.support.mass[5] = 1.0;
  EXPECT_THROW(io::validate(c), InputError);
  c = mechanical_case();
  c.drive_train.governor.input = aircraft::GovernorInput::throttle;
  c.drive_train.throttle_torque = 0.0;
  try {
    io::validate(c);
    ADD_FAILURE() << "no error for a throttle governor without throttle torque";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("drive_train.throttle_torque"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotorcraft
