// Free-wake relaxation of the tip vortices (groundwork of the free-wake issue): the marching
// along characteristics against closed forms, convergence and physical behaviour in hover.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/wake/free_wake.hpp"
#include "core/wake/free_wake_detail.hpp"

namespace rotorcraft::wake {
namespace {

constexpr double pi = std::numbers::pi;

LatticeOptions rotor_wake(double mu_x, double K) {
  LatticeOptions o;
  o.blades = 2;
  o.azimuth_steps = 24;
  o.turns = 3;
  o.far_turns = 0;
  o.far_model = FarModel::none;
  inboard_sheet(o, 0.2, 4);
  o.r_root = 0.2;
  o.tip_radius = 0.97;
  o.tip_core = 0.05;
  o.inboard_core = 0.2;
  o.tip = rigid(K);
  o.sheet = rigid(K);
  o.convection = {mu_x, 0.0, 0.0};
  return o;
}

TEST(FreeWake, WithoutCirculationTheNodesConvectWithTheFreeStream) {
  // No vorticity: V = mu everywhere, so the characteristics are straight lines and
  // r(psi, phi) = r_tip(psi - phi) + mu phi exactly (trapezoid of a constant); the start (a
  // rigid geometry with K = 0.03) must relax to it.
  const double mu = 0.15;
  const LatticeOptions o = rotor_wake(mu, 0.03);
  const std::vector<double> gamma(o.azimuth_steps, 0.0);
  FreeWakeOptions opt;
  opt.relaxation = 1.0;
  opt.free_turns = o.turns;  // every turn free (automatic: two in forward flight)
  const FreeWakeResult r = relax_tip_vortex(o, gamma, opt);
  ASSERT_EQ(r.status, SolverStatus::converged);
  const int J = o.azimuth_steps, K = o.turns * J;
  double worst = 0;
  for (int l = 0; l < J; ++l)
    for (int k = 0; k <= K; ++k) {
      const double created = (l - k) * 2 * pi / J, phi = k * 2 * pi / J;
      const Point3& p = (*r.nodes)[l * (K + 1) + k];
      worst = std::max({worst, std::abs(p[0] - (o.tip_radius * std::cos(created) + mu * phi)),
                        std::abs(p[1] - o.tip_radius * std::sin(created)), std::abs(p[2])});
    }
  EXPECT_LT(worst, 1e-12);  // rounding only
  EXPECT_LE(r.iterations, 3);  // omega = 1: exact after one sweep, confirmed by the next
}

TEST(FreeWakeHover, ConvergesToADescendingContractingHelix) {
  // Two-bladed rotor in hover, Gamma_max = 0.03 at every azimuth (C_T about 0.006), started
  // from a rigid wake. The relaxation must converge, the geometry must stay axisymmetric
  // (every azimuth the same helix rotated: the free wake keeps the symmetry of its data), and
  // the tip vortex must contract and descend with age, faster after the first blade passage
  // (seed section 3.1, the two-stage behaviour the prescribed models fit).
  LatticeOptions o = rotor_wake(0.0, 0.05);
  o.far_model = FarModel::cylinder;
  o.far_turns = 20;
  const std::vector<double> gamma(o.azimuth_steps, 0.03);
  const FreeWakeResult r = relax_tip_vortex(o, gamma, {});
  ASSERT_EQ(r.status, SolverStatus::converged) << r.iterations;
  const int J = o.azimuth_steps, K = o.turns * J;
  auto node = [&](int l, int k) { return (*r.nodes)[l * (K + 1) + k]; };
  for (int l = 1; l < J; ++l)
    for (int k = 0; k <= K; k += 6) {
      const Point3 a = node(0, k), b = node(l, k);
      // 1e-6 R: the node velocities come from the single-precision kernel (about 1e-6 of the
      // velocity, different round-off at each azimuth), integrated over a few sweeps.
      EXPECT_NEAR(std::hypot(a[0], a[1]), std::hypot(b[0], b[1]), 1e-6);
      EXPECT_NEAR(a[2], b[2], 1e-6);
    }
  // Just after release the vortex may rise a little (it sits outboard of the previous, contracted
  // vortex, where that one induces upwash); from 90 deg of age on it descends.
  for (int k = 1; k <= K; ++k) {
    EXPECT_LT(node(0, k)[2], 0.01) << k;
    if (k > J / 4) {
      EXPECT_LT(node(0, k)[2], node(0, k - 1)[2]) << k;
    }
  }
  const double z_passage = node(0, J / 2)[2], z_turn = node(0, J)[2];
  const double r_passage = std::hypot(node(0, J / 2)[0], node(0, J / 2)[1]);
  EXPECT_LT(r_passage, o.tip_radius);
  EXPECT_GT(r_passage, 0.78 * o.tip_radius);
  // Second half-turn descends faster than the first (first blade passage at 180 deg).
  EXPECT_GT(z_passage - z_turn, -z_passage);
  EXPECT_GT(r.far_K2, 0.0);
  std::printf("free hover wake: %d sweeps, at 180 deg r = %.3f z = %.3f, at 360 deg z = %.3f, "
              "far K2 %.4f\n", r.iterations, r_passage, z_passage, z_turn, r.far_K2);
}

TEST(AndersonMixing, ReachesTheFixedPointOfALinearMapInFewerSteps) {
  // x = G(x) = A x + b, A symmetric with eigenvalues spread over [0, 0.95] (a slow contraction,
  // as the relaxation of a hover wake is): the plain relaxation by beta = 0.5 contracts by
  // 1 - 0.5 (1 - 0.95) = 0.975 per step at worst; Anderson mixing of depth 5 must reach the
  // exact fixed point (A - I)^{-1}(-b) to 1e-9 in well under half as many steps.
  const int n = 40;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)  // a fixed orthogonal matrix: products of Givens rotations
    for (int j = i + 1; j < n; j += 7) {
      const double c = std::cos(0.3 * (i + j)), s = std::sin(0.3 * (i + j));
      const Eigen::VectorXd qi = Q.col(i), qj = Q.col(j);
      Q.col(i) = c * qi - s * qj;
      Q.col(j) = s * qi + c * qj;
    }
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = 0.95 * i / (n - 1.0);
  const Eigen::MatrixXd A = Q * eig.asDiagonal() * Q.transpose();
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(1.0 + i);
  const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - A).lu().solve(b);
  auto steps_to_converge = [&](int depth) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), g(n), next(n);
    std::optional<detail::AndersonMixing> mixing;
    if (depth > 0) mixing.emplace(n, depth);
    for (int k = 1; k <= 2000; ++k) {
      g = A * x + b;
      if ((g - x).norm() < 1e-11) {
        EXPECT_LT((x - exact).norm(), 1e-9) << depth;
        return k;
      }
      if (mixing) mixing->step(x.data(), g.data(), 0.5, next.data());
      else next = x + 0.5 * (g - x);
      x = next;
    }
    return 2001;
  };
  const int plain = steps_to_converge(0), mixed = steps_to_converge(5);
  EXPECT_LT(plain, 2001);
  EXPECT_LT(mixed, plain / 2) << plain;
  std::printf("linear fixed point to 1e-11: plain relaxation %d steps, Anderson(5) %d\n", plain,
              mixed);
}

TEST(FreeWakeHover, AndersonMixingConvergesToTheSameGeometryInFewerSweeps) {
  // The hover wake of ConvergesToADescendingContractingHelix, relaxed plainly and with the
  // case default depth 5, both to a tolerance 10x tighter than the default (5e-5 R): the two
  // geometries must agree to twice that tolerance (rms; measured 2.2e-5 R), with fewer sweeps
  // mixed.
  LatticeOptions o = rotor_wake(0.0, 0.05);
  o.far_model = FarModel::cylinder;
  o.far_turns = 20;
  const std::vector<double> gamma(o.azimuth_steps, 0.03);
  FreeWakeOptions plain;
  plain.tolerance = 5e-5;
  plain.max_iterations = 400;
  FreeWakeOptions mixed = plain;
  mixed.anderson_depth = 5;
  const FreeWakeResult a = relax_tip_vortex(o, gamma, plain);
  const FreeWakeResult b = relax_tip_vortex(o, gamma, mixed);
  ASSERT_EQ(a.status, SolverStatus::converged);
  ASSERT_EQ(b.status, SolverStatus::converged);
  double d2 = 0;
  for (std::size_t i = 0; i < a.nodes->size(); ++i)
    for (int c = 0; c < 3; ++c) d2 += std::pow((*a.nodes)[i][c] - (*b.nodes)[i][c], 2);
  const double rms = std::sqrt(d2 / a.nodes->size());
  EXPECT_LT(rms, 1e-4);
  EXPECT_LT(b.iterations, a.iterations);
  std::printf("hover relaxation to 5e-5 R: plain %d sweeps, Anderson(5) %d, rms difference "
              "%.1e R\n", a.iterations, b.iterations, rms);
}

TEST(FreeWake, RejectsBadOptions) {
  const LatticeOptions o = rotor_wake(0.1, 0.03);
  FreeWakeOptions opt;
  opt.relaxation = 0.0;
  EXPECT_THROW(relax_tip_vortex(o, std::vector<double>(24, 0.0), opt), std::invalid_argument);
  EXPECT_THROW(relax_tip_vortex(o, std::vector<double>(5, 0.0), {}), std::invalid_argument);
  FreeWakeOptions deep;
  deep.anderson_depth = 21;
  EXPECT_THROW(relax_tip_vortex(o, std::vector<double>(24, 0.0), deep), std::invalid_argument);
}

}  // namespace
}  // namespace rotorcraft::wake
