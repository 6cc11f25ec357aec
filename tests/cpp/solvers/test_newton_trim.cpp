// The generic trim (trim_problem.hpp) on systems with known solutions, independent of the rotor:
// the wind-tunnel trim is one instance of it, the free-flight trim will be another.
#include <gtest/gtest.h>

#include <cmath>

#include "core/solvers/trim_problem.hpp"

namespace rotorcraft {
namespace {

// M(v) = A v + b sin(v) (componentwise): smooth, nonlinear, invertible near 0.
class AlgebraicSystem final : public solvers::TrimSystem {
 public:
  Eigen::VectorXd start = Eigen::VectorXd::Zero(2);
  int evaluations = 0, increments = 0;
  bool fail_at_far_points = false;

  Eigen::VectorXd variables() const override { return start; }
  solvers::SolveInfo evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& M,
                              const Monitor&) override {
    ++evaluations;
    M.resize(2);
    M[0] = 2.0 * v[0] + 0.5 * v[1] + 0.1 * std::sin(v[0]);
    M[1] = -0.3 * v[0] + 1.5 * v[1] + 0.2 * std::sin(v[1]);
    solvers::SolveInfo si;
    if (fail_at_far_points && std::abs(v[0]) > 0.5) si.status = SolverStatus::diverged;
    return si;
  }
  void begin_increments() override { ++increments; }
  void restore() override {}
  void end_increments() override {}
  std::string progress_stage() const override { return "trim: algebraic"; }
};

solvers::TrimProblem problem(double t0, double t1) {
  solvers::TrimProblem p;
  p.variables = {"a", "b"};
  p.targets = {"M0", "M1"};
  p.target_values = Eigen::Vector2d(t0, t1);
  p.residual_scale = Eigen::Vector2d::Ones();
  p.settings.tolerance = 1e-12;
  return p;
}

TEST(NewtonTrim, ReachesTheTargetsOfANonlinearSystem) {
  AlgebraicSystem s;
  const auto info = solvers::newton_trim(problem(0.3, -0.2), s, {});
  ASSERT_EQ(info.status, SolverStatus::converged) << info.message;
  // Residual below the 1e-12 tolerance on each target (scale 1).
  EXPECT_LT(info.residuals.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(info.variables, (std::vector<std::string>{"a", "b"}));
  // Broyden updates keep the Jacobian current: one finite-difference Jacobian suffices.
  EXPECT_EQ(s.increments, 1);
}

TEST(NewtonTrim, DampedStepsStayWithinTheStepLimit) {
  AlgebraicSystem s;
  auto p = problem(0.3, -0.2);
  p.settings.max_step = 0.01;  // the solution is about 0.18 away: many limited steps
  p.settings.max_iterations = 100;
  const auto info = solvers::newton_trim(p, s, {});
  ASSERT_EQ(info.status, SolverStatus::converged) << info.message;
  EXPECT_GT(info.iterations, 10);
}

TEST(NewtonTrim, FailedEvaluationIsAStatusNotAnException) {
  AlgebraicSystem s;
  s.fail_at_far_points = true;
  const auto info = solvers::newton_trim(problem(3.0, 0.0), s, {});
  EXPECT_EQ(info.status, SolverStatus::diverged);
  EXPECT_NE(info.message.find("failed"), std::string::npos) << info.message;
}

TEST(NewtonTrim, UnreachableTargetsReportTheVariableLimit) {
  AlgebraicSystem s;
  auto p = problem(100.0, 0.0);
  p.settings.max_step = 10.0;
  const auto info = solvers::newton_trim(p, s, {});
  EXPECT_EQ(info.status, SolverStatus::diverged);
  EXPECT_NE(info.message.find("+-60 deg"), std::string::npos) << info.message;
}

}  // namespace
}  // namespace rotorcraft
