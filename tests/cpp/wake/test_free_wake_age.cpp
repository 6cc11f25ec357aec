// The seed's age-integration free-wake solver (free_wake_age.cpp): closed form without
// vorticity, the near / far economy against full sums at every step, agreement with the
// relaxation solver, and the core-growth ages from the intersection ages.
//
// Kernels: the near / far economy evaluates its few segments per element with the optimised
// single-point kernel (wake_kernels::induced_velocity_at) since the base-layer refactor; it used
// the scalar reference kernel before. Measured difference of the node positions between the
// two (the 4-blade wake of rotor_wake at mu 0.15 and 0, forward_flight_gamma, 1 iteration and
// converged; GCC 12 -O3 -march=native): max |dx| 5.6e-16 R for |x| <= 2.96 R, i.e. round-off;
// the tolerances below are unaffected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/wake/blade_vortex.hpp"
#include "core/wake/free_wake.hpp"

namespace rotorcraft::wake {
namespace {

constexpr double pi = std::numbers::pi;

LatticeOptions rotor_wake(double mu_x, double K) {
  LatticeOptions o;
  o.blades = 4;
  o.azimuth_steps = 24;
  o.turns = 2;
  o.far_turns = 2;
  o.far_model = FarModel::helix;
  inboard_sheet(o, 0.2, 2);
  o.r_root = 0.2;
  o.tip_radius = 0.97;
  o.tip_core = 0.05;
  o.inboard_core = 0.2;
  o.tip = rigid(K);
  o.sheet = rigid(K);
  o.convection = {mu_x, 0.0, 0.0};
  return o;
}

double rms_difference(const std::vector<Point3>& a, const std::vector<Point3>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) s += (a[i][c] - b[i][c]) * (a[i][c] - b[i][c]);
  return std::sqrt(s / a.size());
}

TEST(FreeWakeAge, WithoutCirculationTheNodesConvectWithTheFreeStream) {
  // V = mu everywhere: D(psi, delta) = D(psi, delta - dpsi) + dpsi mu is exact, for every
  // revolution (free_turns = turns), from a rigid start with K = 0.03.
  const double mu = 0.15;
  const LatticeOptions o = rotor_wake(mu, 0.03);
  AgeIntegrationOptions opt;
  opt.free_turns = o.turns;
  const FreeWakeResult r = integrate_tip_vortex_age(o, std::vector<double>(24, 0.0), opt);
  ASSERT_EQ(r.status, SolverStatus::converged);
  EXPECT_LE(r.iterations, 2);  // exact after one iteration, confirmed by the next
  const int J = o.azimuth_steps, K = o.turns * J;
  double worst = 0;
  for (int l = 0; l < J; ++l)
    for (int k = 0; k <= K; ++k) {
      const double created = (l - k) * 2 * pi / J, phi = k * 2 * pi / J;
      const Point3& p = (*r.nodes)[l * (K + 1) + k];
      worst = std::max({worst, std::abs(p[0] - (o.tip_radius * std::cos(created) + mu * phi)),
                        std::abs(p[1] - o.tip_radius * std::sin(created)), std::abs(p[2])});
    }
  EXPECT_LT(worst, 1e-12);
}

TEST(FreeWakeAge, AutomaticRevolutionsDecreaseWithSpeed) {
  // Every turn in hover; two in forward flight (the seed's model rotor); one above 1 / pi.
  EXPECT_EQ(automatic_free_turns(0.0, 3), 3);
  EXPECT_EQ(automatic_free_turns(0.01, 4), 4);
  EXPECT_EQ(automatic_free_turns(0.05, 4), 2);
  EXPECT_EQ(automatic_free_turns(0.20, 4), 2);
  EXPECT_EQ(automatic_free_turns(0.30, 4), 2);
  EXPECT_EQ(automatic_free_turns(0.40, 4), 1);
  EXPECT_EQ(automatic_free_turns(0.10, 1), 1);
}

// Four-bladed rotor at mu = 0.15 with Gamma_max = 0.008 (C_T about 0.006), a first-harmonic
// variation as in trimmed forward flight.
std::vector<double> forward_flight_gamma(int J) {
  std::vector<double> g(J);
  for (int j = 0; j < J; ++j) g[j] = 0.008 * (1.0 - 0.3 * std::sin(2 * pi * j / J));
  return g;
}

TEST(FreeWakeAge, EconomyStaysCloseToFullSumsAtEveryStep) {
  // The near / far economy keeps the far part of each element's velocity between updates. With
  // updates at every step (every interval one azimuth step, no general updating inside the
  // wake) every velocity is a full sum. The two geometries must agree to a tenth of the
  // distortion itself (rms): the error of the far part held for 45-90 deg of age.
  const LatticeOptions o = rotor_wake(0.15, 0.03);
  const auto gamma = forward_flight_gamma(o.azimuth_steps);
  AgeIntegrationOptions economy;
  AgeIntegrationOptions full = economy;
  full.boundary_update_deg = full.side_update_deg = 15.0;  // one step
  const FreeWakeResult a = integrate_tip_vortex_age(o, gamma, economy);
  const FreeWakeResult b = integrate_tip_vortex_age(o, gamma, full);
  ASSERT_EQ(a.status, SolverStatus::converged);
  ASSERT_EQ(b.status, SolverStatus::converged);
  const double difference = rms_difference(*a.nodes, *b.nodes);
  const double distortion = [&] {
    std::vector<Point3> start;
    for (int l = 0; l < o.azimuth_steps; ++l)
      for (int k = 0; k <= o.turns * o.azimuth_steps; ++k) start.push_back(tip_node(o, l, k));
    return rms_difference(*b.nodes, start);
  }();
  EXPECT_LT(difference, 0.1 * distortion);
  // The economy saves the boundary sums between updates; the general updating (every element
  // upstream, every 180 deg) is the same in both and is most of the remaining work.
  EXPECT_LT(a.interactions, 0.8 * b.interactions);
  std::printf("age integration, mu 0.15: %d / %d iterations; economy vs full sums %.4f R rms "
              "(distortion %.4f R); interactions %.3g vs %.3g\n", a.iterations, b.iterations,
              difference, distortion, a.interactions, b.interactions);
}

TEST(FreeWakeAge, AgreesWithTheRelaxationSolver) {
  // Two solvers for the same periodic wake: explicit integration along the age (Euler, the
  // seed's) and the relaxed trapezoidal march. With dpsi = 15 deg they differ by the O(dpsi)
  // truncation of the Euler step over the distorted turns; asserted: within 0.02 R rms (the
  // distortion is about 0.05 R), and the same far-wake descent within 15 %.
  LatticeOptions o = rotor_wake(0.15, 0.03);
  const auto gamma = forward_flight_gamma(o.azimuth_steps);
  AgeIntegrationOptions age;
  age.free_turns = o.turns;
  const FreeWakeResult a = integrate_tip_vortex_age(o, gamma, age);
  const FreeWakeResult r = relax_tip_vortex(o, gamma, {});
  ASSERT_EQ(a.status, SolverStatus::converged);
  ASSERT_EQ(r.status, SolverStatus::converged);
  const double difference = rms_difference(*a.nodes, *r.nodes);
  EXPECT_LT(difference, 0.02);
  EXPECT_NEAR(a.far_K2, r.far_K2, 0.15 * r.far_K2);
  std::printf("age integration vs relaxation: %.4f R rms; far K2 %.4f vs %.4f; iterations %d "
              "vs sweeps %d\n", difference, a.far_K2, r.far_K2, a.iterations, r.iterations);
}

TEST(FreeWakeAge, RejectsBadOptions) {
  const LatticeOptions o = rotor_wake(0.1, 0.03);
  const std::vector<double> g(24, 0.0);
  AgeIntegrationOptions opt;
  opt.side_update_deg = 0.0;
  EXPECT_THROW(integrate_tip_vortex_age(o, g, opt), std::invalid_argument);
  opt = {};
  opt.relaxation = 1.5;
  EXPECT_THROW(integrate_tip_vortex_age(o, g, opt), std::invalid_argument);
  EXPECT_THROW(integrate_tip_vortex_age(o, std::vector<double>(5, 0.0), {}),
               std::invalid_argument);
}

TEST(CoreGrowth, HoverStartsTheIncrementAfterTheFirstPassage) {
  // Every azimuth intersects at 2 pi / N: phi_b = 2 pi / N + increment everywhere, whatever
  // the (sub-unit) propagation rate, since the newest front is the youngest.
  const int J = 24;
  const std::vector<double> inter(J, pi / 2);
  for (double rate : {0.0, 0.5}) {
    const auto ages = growth_ages_from_intersections(inter, pi / 2, rate, 2);
    ASSERT_EQ(ages.size(), static_cast<std::size_t>(J));
    for (double a : ages) EXPECT_NEAR(a, pi, 1e-12);
  }
  EXPECT_TRUE(growth_ages_from_intersections(std::vector<double>(J, NAN), 1.0, 0.0, 2).empty());
}

TEST(CoreGrowth, FrontPropagatesUpTheVortexAtTheRate) {
  // One intersection only, at psi_0 and age 1 rad, increment 0.5 rad: s steps later the front
  // is at 1.5 + (1 - V_b) s dpsi (V_b = 0: it ages with the vortex element; V_b = 0.5: half as
  // fast), never younger than the intersection itself.
  const int J = 24;
  const double dpsi = 2 * pi / J;
  std::vector<double> inter(J, NAN);
  inter[0] = 1.0;
  for (double rate : {0.0, 0.5, 2.0}) {
    const auto ages = growth_ages_from_intersections(inter, 0.5, rate, 1);
    for (int s = 0; s < J; ++s)
      EXPECT_NEAR(ages[s], std::max(1.5 + (1.0 - rate) * s * dpsi, 1.0), 1e-12)
          << rate << " " << s;
  }
}

}  // namespace
}  // namespace rotorcraft::wake
