// A rotor-speed change as a blade input (FlightCondition::hub_rate_z, the drive train's degree
// of freedom and a support's yaw rate in the stability analysis): the blades then turn at
// Omega (1 + s) in space, so their speed through the air, their centrifugal and their Coriolis
// forces change. Checked against the rotor run at the speed Omega (1 + s) itself: in hover (the
// wind axial, so the slowly turning hub frame sees no azimuthal change) the rigid articulated
// rotor with flap and lag hinges, a lag spring and momentum inflow, at fixed pitch: its
// dimensional thrust, torque, coning and lag angle, differentiated in s by central
// differences (s = +-1e-4) both ways, agree to 1e-5 relative (the two differ at O(s^2), the
// differences' truncation is 1e-8, the solutions converge to 1e-12).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/case_models.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

struct Result {
  double thrust, torque, beta0, zeta0;  // N / (rho pi R^2 (Omega_0 R)^2) etc.: see below
};

io::Case hover_rotor(double tip_speed) {
  io::Case c = testing::model_rotor(0.0);
  c.rotor.tip_speed = tip_speed;
  c.rotor.hub.flap_hinge_over_R = 0.04;
  c.rotor.hub.lag_hinge_over_R = 0.04;
  c.rotor.hub.lag = true;
  c.rotor.hub.lag_spring = 500.0;  // N m/rad: the lag angle set by drag and spring
  c.operating.shaft_angle_deg = 0.0;
  c.trim.type = io::TrimType::none;
  c.trim.targets.clear();
  c.trim.variables.clear();
  c.controls.collective_deg = 8.0;
  c.solution.tolerance = 1e-12;
  return c;
}

// Thrust and torque relative to the nominal tip speed's scale (rho pi R^2 V^2, and R), so
// that the two ways compare dimensionally.
Result solve(double tip_speed, double spin, double nominal) {
  const io::CaseModels models = io::case_models(hover_rotor(tip_speed));
  solvers::RotorSolver solver(models.rotors[0]);
  solvers::OperatingPoint op = solver.initial_point();
  op.hub = solvers::HubCondition{};
  op.hub->rate_z = spin;
  const auto info = solver.solve(op);
  EXPECT_EQ(info.status, SolverStatus::converged) << info.message;
  const auto& L = solver.mean_loads();
  const double k = (tip_speed / nominal) * (tip_speed / nominal);
  const auto s = solver.solution();
  return {k * L.CT, k * L.CQ, L.beta0, s.zeta0};
}

TEST(RotorSpeed, HubSpinRateIsTheRotorAtThatSpeed) {
  const double V = 137.0, d = 1e-4;
  const Result spin_p = solve(V, d, V), spin_m = solve(V, -d, V);
  const Result speed_p = solve(V * (1 + d), 0.0, V), speed_m = solve(V * (1 - d), 0.0, V);
  auto derivative = [&](double Result::*f, const Result& p, const Result& m) {
    return (p.*f - m.*f) / (2 * d);
  };
  for (auto f : {&Result::thrust, &Result::torque, &Result::beta0, &Result::zeta0}) {
    const double a = derivative(f, spin_p, spin_m), b = derivative(f, speed_p, speed_m);
    EXPECT_NE(b, 0.0);
    EXPECT_NEAR(a, b, 1e-5 * std::abs(b)) << "spin " << a << " speed " << b;
  }
}

}  // namespace
}  // namespace rotorcraft
