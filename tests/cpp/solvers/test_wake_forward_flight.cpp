// Prescribed-wake inflow in forward flight (nonuniform-inflow issue, must-show 3): the model
// rotor of seed Part II section 4, trimmed to C_T / sigma = 0.08 and beta_1c = 0 at shaft angle
// 1 deg aft, with the rigid wake. Checked against the classical linear-inflow models:
//   lambda_i = lambda_0 (1 + kappa_x r cos psi + kappa_y r sin psi),
//   Coleman kappa_x = tan(chi / 2), Drees kappa_x = 4/3 (1 - cos chi - 1.8 mu^2) / sin chi,
// with the wake skew angle chi = atan(mu / lambda). kappa_x of the wake is the area-weighted
// least-squares fit of that form to lambda_i(r, psi) over the lifting span. The seed (Part II
// section 4) also finds the lateral flapping more negative with a vortex wake than with uniform
// inflow (the lateral inflow gradient and the front-of-disk upwash).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "core/io/case_models.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

struct Fit {
  double lambda0, kappa_x, kappa_y;
};

Fit fit_linear_inflow(const solvers::RotorSolution& s) {
  const int P = static_cast<int>(s.r.size()), J = static_cast<int>(s.psi.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(P * J, 3);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(P * J);
  for (int i = 0; i + 1 < P; ++i) {
    if (!(s.circulation.row(i).cwiseAbs().maxCoeff() > 0)) continue;  // drag-only tip points
    const double r = s.r[i];
    const double w = std::sqrt(r * (s.r[i + 1] - s.r[i]));  // area weight r dr
    for (int j = 0; j < J; ++j) {
      A.row(i * J + j) << w, w * r * std::cos(s.psi[j]), w * r * std::sin(s.psi[j]);
      y[i * J + j] = w * s.inflow_induced(i, j);
    }
  }
  const Eigen::Vector3d k = A.colPivHouseholderQr().solve(y);
  return {k[0], k[1] / k[0], k[2] / k[0]};
}

TEST(WakeForwardFlight, LongitudinalGradientAndLateralFlappingAgainstClassicalModels) {
  for (double mu : {0.1, 0.2, 0.3}) {
    io::Case c = testing::model_rotor(mu);
    // 7.5 deg steps: the fitted gradient changes by 3 % from 15 deg to 7.5 deg at mu = 0.3
    // (0.686 -> 0.708), so the finer step keeps the comparison off the discretisation error.
    c.solution.azimuth_steps = 48;
    const auto uniform = io::solve_case(c, true);
    c.inflow.model = io::InflowModel::prescribed_wake;
    const auto wake = io::solve_case(c, true);
    ASSERT_EQ(uniform.trim.status, SolverStatus::converged);
    ASSERT_EQ(wake.trim.status, SolverStatus::converged) << wake.trim.message;
    ASSERT_EQ(wake.trim.stages.size(), 2u);  // uniform stage, then the wake
    const Fit fit = fit_linear_inflow(wake);
    const double chi = std::atan2(mu, wake.lambda_mean);
    const double coleman = std::tan(chi / 2);
    const double drees = 4.0 / 3.0 * (1 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
    std::printf("mu %.1f: wake kappa_x %.3f (Coleman %.3f, Drees %.3f), kappa_y %.3f; beta_1s "
                "%.2f deg (uniform %.2f)\n",
                mu, fit.kappa_x, coleman, drees, fit.kappa_y, wake.beta1s * 180 / M_PI,
                uniform.beta1s * 180 / M_PI);
    // Same sign and magnitude within 30 % of Coleman (the criterion): -18, -9 and
    // -27 % here. Against Drees the wake is 26-37 % lower (reported, not asserted).
    EXPECT_GT(fit.kappa_x, 0.0);
    EXPECT_NEAR(fit.kappa_x / coleman, 1.0, 0.3) << "mu " << mu;
    // Lateral flapping more negative with the wake (seed Part II section 4), by > 0.5 deg here.
    EXPECT_LT(wake.beta1s, uniform.beta1s - 0.5 * M_PI / 180) << "mu " << mu;
  }
}

}  // namespace
}  // namespace rotorcraft
