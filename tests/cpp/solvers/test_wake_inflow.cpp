// Vortex-wake inflow in the rotor solution (groundwork of the nonuniform-inflow issue; the case
// keys are not exposed yet): the circulation iteration converges for a hovering rotor with a
// rigid wake, the inflow is nonuniform and positive, and the far wake raises the inflow at the
// disk (seed Part II section 4: without it the induced velocity is underestimated).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/case_models.hpp"
#include "base/error.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

io::Case hover_wake_case(int far_turns) {
  io::Case c = testing::model_rotor(0.0);
  c.operating.shaft_angle_deg = 0.0;
  c.trim.type = io::TrimType::none;
  c.controls.collective_deg = 14.0;
  c.inflow.model = io::InflowModel::prescribed_wake;
  c.inflow.wake.geometry = io::WakeGeometry::rigid;
  c.inflow.wake.far_turns = far_turns;
  return c;
}

TEST(WakeInflow, HoverRigidWakeConvergesToANonuniformInflow) {
  const auto s = io::solve_case(hover_wake_case(30), false);
  ASSERT_EQ(s.info.status, SolverStatus::converged) << s.info.message;
  EXPECT_GT(s.hub.CT, 0.0);
  EXPECT_GT(s.lambda_i_mean, 0.0);
  // Nonuniform along the span (tip vortex of the preceding blade), but axisymmetric in hover:
  // every azimuth sees the same distribution (the hover shortcut of the seed, here a check).
  const auto& li = s.inflow_induced;
  EXPECT_GT(li.col(0).maxCoeff() - li.col(0).minCoeff(), 0.1 * s.lambda_i_mean);
  for (int j = 1; j < li.cols(); ++j)
    EXPECT_NEAR((li.col(j) - li.col(0)).cwiseAbs().maxCoeff(), 0.0, 1e-6 * s.lambda_i_mean);
}

TEST(WakeInflow, FarWakeRaisesTheInducedVelocity) {
  const auto far = io::solve_case(hover_wake_case(30), false);
  const auto near = io::solve_case(hover_wake_case(0), false);
  ASSERT_EQ(far.info.status, SolverStatus::converged);
  ASSERT_EQ(near.info.status, SolverStatus::converged);
  EXPECT_GT(far.lambda_i_mean, near.lambda_i_mean * 1.05);
  EXPECT_LT(far.hub.CT, near.hub.CT);  // more inflow, less thrust at the same collective
}

TEST(WakeInflow, WakeNeedsAzimuthStepsMultipleOfBlades) {
  io::Case c = hover_wake_case(0);
  c.solution.azimuth_steps = 30;  // not a multiple of 4
  EXPECT_THROW(io::solve_case(c, false), InputError);
}

}  // namespace
}  // namespace rotorcraft
