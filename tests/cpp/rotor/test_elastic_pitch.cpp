// Elastic blade: the rigid pitch degree of freedom, the chordwise cg couplings and the lag
// damper relief against closed forms (core/rotor/elastic_twist.cpp; derivation in
// docs/theory/elastic-blade-pitch.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/io/case_models.hpp"
#include "core/rotor/elastic_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/time_marching.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

io::Case uniform_mass_case() {
  io::Case c = testing::model_rotor(0.2);
  c.rotor.blade.lock_number = io::unset;
  c.rotor.blade.mass_per_length = io::RadialTable::constant(0.5);
  c.rotor.blade.root_cutout_over_R = 0.0;
  return c;
}

// A centrally hinged uniform blade in its rigid flap mode (w = r) with a rigid pitch dof and a
// uniform chordwise cg offset x_I: the classical pitch-flap equations (W. Johnson, Helicopter
// Theory, 1980, pitch-flap flutter): I_b (beta'' + beta) - I_x (theta'' + theta) = ... and
// I_f (theta'' + omega_theta^2 theta) - I_x (beta'' + beta) = ..., with I_x = int m x_I r dr,
// I_f = int I_theta dr and omega_theta^2 = K_theta / I_f + 1 (per rev^2).
TEST(ElasticPitch, RigidPitchAndFlapWithCgOffsetAreJohnsonsEquations) {
  const io::Case c = uniform_mass_case();
  const rotor::RotorModel m = io::build_rotor_model(c);
  const double R = m.radius, mass = 0.5, xI = 0.004, I_theta = mass * xI * xI + 2e-5;
  auto blade = structure::uniform_blade(R, mass, 50.0, 5e4, 10.0, I_theta);
  blade.sections.cg = {xI, xI};
  structure::BendingModeOptions o;
  o.root = structure::RootRestraint::hinged;
  o.collective = 0.0;
  const auto all = structure::bending_modes(blade, m.omega, o);
  int flap = -1;
  for (int k = 0; k < all.omega.size(); ++k)
    if (std::abs(all.per_rev[k] - 1.0) < 1e-9 && std::abs(all.flap(all.r.size() - 1, k)) > 0.5) flap = k;
  ASSERT_GE(flap, 0);
  rotor::ModalBlade b = rotor::modal_blade(m, blade, o, 0, {flap});
  rotor::TwistOptions t;
  const double K_theta = 30.0;  // N m / rad
  t.torsion.control_stiffness = K_theta;
  t.torsion.offset = 0.0;
  rotor::add_twist(b, m, blade, t);
  ASSERT_EQ(b.pitch_dof, 1);
  Eigen::MatrixXd M, K;
  rotor::assemble_couplings(b, m, M, K);
  // Normalised as the equations: inertias / (rho R^5).
  const double rho_R5 = m.density * std::pow(R, 5);
  const double I_b = mass * R * R * R / 3 / rho_R5, I_x = mass * xI * R * R / 2 / rho_R5;
  const double I_f = I_theta * R / rho_R5;
  const double nu_theta2 = K_theta / (I_theta * R * m.omega * m.omega) + 1.0;
  // 101-point trapezoid on the grid: O(h^2) = 1e-4 relative for r^2.
  EXPECT_NEAR(M(0, 0), I_b, 1e-10 * I_b);  // the mode's Gauss-quadrature generalised mass
  EXPECT_NEAR(K(0, 0), I_b, 1e-10 * I_b);
  EXPECT_NEAR(M(0, 1), -I_x, 1e-4 * I_x);
  EXPECT_NEAR(M(1, 0), -I_x, 1e-4 * I_x);
  EXPECT_NEAR(K(0, 1), -I_x, 1e-4 * I_x);
  EXPECT_NEAR(K(1, 0), -I_x, 1e-4 * I_x);
  EXPECT_NEAR(M(1, 1), I_f, 1e-12 * I_f);
  EXPECT_NEAR(K(1, 1), nu_theta2 * I_f, 1e-12 * nu_theta2 * I_f);
  EXPECT_NEAR(b.nu2[1], nu_theta2, 1e-12);
}

TEST(ElasticPitch, KinematicCouplingLoadsTheTwistInertia) {
  // delta3: the commanded pitch has -tan(delta3) beta, whose acceleration and propeller moment
  // load the rigid pitch: M_pb = K_pb = -I_f tan(delta3) (the blade's own twist inertia).
  io::Case c = uniform_mass_case();
  c.rotor.hub.delta3_deg = 30.0;
  const rotor::RotorModel m = io::build_rotor_model(c);
  auto blade = structure::uniform_blade(m.radius, 0.5, 50.0, 5e4, 10.0, 1e-4);
  structure::BendingModeOptions o;
  o.root = structure::RootRestraint::hinged;
  const auto all = structure::bending_modes(blade, m.omega, o);
  int flap = -1;
  for (int k = 0; k < all.omega.size(); ++k)
    if (std::abs(all.per_rev[k] - 1.0) < 1e-9 && std::abs(all.flap(all.r.size() - 1, k)) > 0.5) flap = k;
  rotor::ModalBlade b = rotor::modal_blade(m, blade, o, 0, {flap});
  rotor::TwistOptions t;
  t.torsion.control_stiffness = 10.0;
  rotor::add_twist(b, m, blade, t);
  Eigen::MatrixXd M, K;
  rotor::assemble_couplings(b, m, M, K);
  const double kp = std::tan(30.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(b.pitch_coupling[0], kp, 1e-9);
  EXPECT_NEAR(M(1, 0), -kp * M(1, 1), 1e-12 * M(1, 1));
  EXPECT_NEAR(K(1, 0), -kp * M(1, 1), 1e-12 * M(1, 1));
  EXPECT_DOUBLE_EQ(M(0, 1), 0.0);  // no cg offset: the flap does not see the pitch inertia
}

TEST(ElasticPitch, LagDamperMomentIsLimited) {
  // Relief valve: the damper moment is C zeta' up to M_max, then M_max. With a lag rate far
  // above the relief rate the generalised forces of a limited and an unlimited damper differ by
  // (C zeta' - M_max) v'(e) exactly.
  io::Case c = uniform_mass_case();
  c.rotor.hub.lag = true;
  c.rotor.hub.lag_hinge_over_R = 0.05;
  c.rotor.hub.flap_hinge_over_R = 0.05;
  c.rotor.hub.lag_damper = 5.0;
  const rotor::RotorModel m = io::build_rotor_model(c);
  auto blade = structure::uniform_blade(m.radius, 0.5, 50.0, 5e2, 10.0, 1e-4);
  structure::BendingModeOptions o;
  o.root = structure::RootRestraint::hinged;
  o.flap_offset = o.lag_offset = 0.05 * m.radius;
  rotor::ModalBlade b = rotor::modal_blade(m, blade, o, 3);
  ASSERT_GT(b.lag_damper, 0.0);
  rotor::ModalBlade limited = b;
  limited.lag_damper_limit = 1e-4;
  rotor::ElasticBladeComponent free_damper(m, b), relief(m, limited);
  rotor::FlightCondition f;
  rotor::ControlAngles u;
  rotor::InflowField in;
  free_damper.set_condition(f, u, in);
  relief.set_condition(f, u, in);
  const int n = free_damper.dof_count();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = Eigen::VectorXd::Zero(n), g1(n), g2(n);
  int lag = 0;
  for (int k = 0; k < n; ++k)
    if (std::abs(b.lag_root_slope[k]) > std::abs(b.lag_root_slope[lag])) lag = k;
  qd[lag] = 1.0;
  free_damper.forcing(0.3, q, qd, g1);
  relief.forcing(0.3, q, qd, g2);
  const double rate = b.lag_root_slope.dot(qd), moment = b.lag_damper * rate;
  ASSERT_GT(std::abs(moment), 10 * limited.lag_damper_limit);
  const Eigen::VectorXd expected =
      (moment - std::copysign(limited.lag_damper_limit, moment)) * b.lag_root_slope;
  EXPECT_LT((g2 - g1 - expected).norm(), 1e-12 * expected.norm());
}

TEST(ElasticPitch, HarmonicBalanceMatchesTimeIntegration) {
  // The whole elastic blade with every coupling of this file (3 bending modes, the rigid pitch
  // with control stiffness and damping, one torsion mode, cg offset, delta3, precone, droop,
  // torque offset, gravity, lag damper relief) at mu = 0.3: the harmonic-balance periodic solution
  // against a fourth-order Runge-Kutta integration to periodicity of the same equations (an
  // independent method; it does not use the damping or spring estimates). Harmonics 0-2 of
  // every dof within 1 % of that dof's largest harmonic: the harmonic balance with J = 72 carries
  // an O((pi / J)^2) = 2e-3 representation error of the forcing (measured 0.04-0.15 %).
  io::Case c = uniform_mass_case();
  c.rotor.hub.delta3_deg = 15.0;
  const rotor::RotorModel m = io::build_rotor_model(c);
  const double xI = 0.002;
  auto blade = structure::uniform_blade(m.radius, 0.5, 60.0, 3e3, 15.0, 0.5 * xI * xI + 3e-5,
                                        -8.0 * std::numbers::pi / 180.0);
  blade.sections.cg = {xI, xI};
  blade.structural_damping = 0.04;  // the time integration's transients decay in ~100 revolutions
  structure::BendingModeOptions o;
  o.root = structure::RootRestraint::cantilever;
  o.flap_offset = o.lag_offset = 0.05 * m.radius;
  o.collective = 0.15;
  rotor::ModalBlade b = rotor::modal_blade(m, blade, o, 3);
  rotor::TwistOptions t;
  t.torsion.offset = 0.05 * m.radius;
  t.torsion.control_stiffness = 40.0;
  t.control_damping = 0.05;
  t.count = 1;
  rotor::add_twist(b, m, blade, t);
  b.precone = 0.03;
  b.droop = 0.01;
  b.torque_offset = 0.005;
  b.gravity = m.gravity / (m.omega * m.omega * m.radius);
  rotor::ElasticBladeComponent elastic(m, b);
  rotor::FlightCondition f{0.3, 0.0, -0.3 * std::sin(4 * std::numbers::pi / 180.0), 0.07};
  rotor::ControlAngles u{0.16, 0.02, -0.08};
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  in.lambda_i = 0.02;
  in.kappa_x = 1.0;
  elastic.set_condition(f, u, in);
  solvers::HarmonicBalanceOptions ho;
  ho.azimuth_steps = 72;
  ho.harmonics = 24;
  ho.tolerance = 1e-12;
  ho.max_revolutions = 2000;
  solvers::HarmonicBalance hb(elastic, ho);
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  solvers::TimeMarchingOptions to;
  to.steps_per_revolution = 360;
  to.tolerance = 1e-10;
  to.max_revolutions = 600;
  const int n = elastic.dof_count();
  const auto tm = solvers::march_to_periodic(elastic, Eigen::VectorXd::Zero(n),
                                             Eigen::VectorXd::Zero(n), 2, to);
  ASSERT_EQ(tm.status, SolverStatus::converged) << tm.revolutions;
  std::printf("time integration: %d revolutions\n", tm.revolutions);
  for (int d = 0; d < n; ++d) {
    double scale = 0, worst = 0;
    for (int h = 0; h <= 2; ++h) {
      scale = std::max(scale, std::abs(tm.harmonics(d, h)));
      worst = std::max(worst, std::abs(hb.coefficients()(d, h) - tm.harmonics(d, h)));
    }
    EXPECT_LT(worst, 0.01 * scale) << "dof " << d << ": " << worst / scale;
    std::printf("dof %d: largest harmonic %.3e, relative difference %.2e\n", d, scale,
                worst / scale);
  }
  EXPECT_GT(std::abs(tm.harmonics(b.pitch_dof, 0)), 1e-4);  // the pitch dof deflects
}

}  // namespace
}  // namespace rotorcraft
