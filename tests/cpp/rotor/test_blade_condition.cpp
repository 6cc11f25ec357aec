// Blade components as immutable models (blade_component.hpp): the forcing is a pure function of
// (model, BladeCondition, psi, q, q') with the caller's workspace. The stored condition of
// set_condition is only a convenience: evaluating at an explicit condition gives the same bits,
// two conditions can be evaluated on one component, and the elastic blade's buffers live in the
// workspace (several threads on one component agree bitwise with a serial evaluation).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "core/io/case_models.hpp"
#include "base/error.hpp"
#include "core/rotor/elastic_blade.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

rotor::BladeCondition forward_flight(double mu, double theta0) {
  rotor::BladeCondition c;
  c.flight.mu_x = mu;
  c.flight.mu_z = -mu * std::sin(4 * deg);
  c.flight.hub_rate_y = 0.01;
  c.controls = {theta0, 1 * deg, -5 * deg};
  c.inflow.mu_z = c.flight.mu_z;
  c.inflow.lambda_i = 0.02;
  c.inflow.kappa_x = 1.0;
  return c;
}

TEST(BladeCondition, RigidForcingIsAPureFunctionOfTheCondition) {
  const rotor::RotorModel m = io::build_rotor_model(testing::model_rotor(0.3));
  const rotor::RigidBladeComponent blade(m);  // const: nothing is stored for these evaluations
  const auto a = forward_flight(0.3, 10 * deg), b = forward_flight(0.2, 6 * deg);
  const auto w = blade.make_workspace();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 3 * deg);
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, 0.01);
  Eigen::VectorXd ga(1), gb(1), ga2(1);
  blade.forcing(a, 0.7, q, qd, *w, ga);
  blade.forcing(b, 0.7, q, qd, *w, gb);
  blade.forcing(a, 0.7, q, qd, *w, ga2);
  EXPECT_EQ(ga[0], ga2[0]);  // no hidden state between calls
  EXPECT_NE(ga[0], gb[0]);
  // The stored condition (the dynamic interface's forcing) gives the same bits.
  rotor::RigidBladeComponent stored(m);
  stored.set_condition(a);
  Eigen::VectorXd gs(1);
  stored.forcing(0.7, q, qd, gs);
  EXPECT_EQ(gs[0], ga[0]);
}

TEST(BladeCondition, ElasticForcingUsesTheCallersWorkspace) {
  io::Case c = testing::model_rotor(0.3);
  c.rotor.blade.lock_number = io::unset;
  c.rotor.blade.mass_per_length = io::RadialTable::constant(0.5);
  c.rotor.blade.root_cutout_over_R = 0.0;
  const rotor::RotorModel m = io::build_rotor_model(c);
  const auto structure = structure::uniform_blade(m.radius, 0.5, 50.0, 5e4, 1.0, 1.0);
  structure::BendingModeOptions o;
  o.root = structure::RootRestraint::cantilever;  // flap and lag bending: every grid buffer used
  o.collective = 8 * deg;
  rotor::ElasticBladeComponent blade(m, rotor::modal_blade(m, structure, o, 3));
  const auto cond = forward_flight(0.3, 10 * deg);
  blade.set_condition(cond);
  const int n = blade.dof_count();
  Eigen::VectorXd q(n), qd(n);
  for (int k = 0; k < n; ++k) {
    q[k] = 0.01 * (k + 1);
    qd[k] = -0.003 * (k + 1);
  }
  // J azimuths evaluated serially with one workspace, and on two threads of one component with
  // a workspace each: the same bits (no buffer is shared).
  const int J = 24;
  Eigen::MatrixXd serial(n, J), threaded(n, J);
  {
    const auto w = blade.make_workspace();
    Eigen::VectorXd g(n);
    for (int j = 0; j < J; ++j) {
      blade.forcing(cond, 2 * std::numbers::pi * j / J, q, qd, *w, g);
      serial.col(j) = g;
    }
  }
  auto half = [&](int first) {
    const auto w = blade.make_workspace();
    Eigen::VectorXd g(n);
    for (int j = first; j < J; j += 2) {
      blade.forcing(cond, 2 * std::numbers::pi * j / J, q, qd, *w, g);
      threaded.col(j) = g;
    }
  };
  std::thread t0(half, 0), t1(half, 1);
  t0.join();
  t1.join();
  for (int j = 0; j < J; ++j)
    for (int k = 0; k < n; ++k) EXPECT_EQ(threaded(k, j), serial(k, j)) << k << ", " << j;
  // The convenience (own workspace, stored condition) agrees; a workspace of another component
  // is refused by name.
  Eigen::VectorXd g(n);
  blade.forcing(0.0, q, qd, g);
  EXPECT_EQ(g, serial.col(0));
  dynamics::Workspace foreign;
  EXPECT_THROW(blade.forcing(cond, 0.0, q, qd, foreign, g), InputError);
}

}  // namespace
}  // namespace rotorcraft
