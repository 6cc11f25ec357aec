// Models separate from their state (ARCHITECTURE.md, "Shape of a physical module"): the
// finite-difference Jacobian of the rigid-blade harmonic-balance residual (harmonic_balance.hpp)
// at the trimmed model rotor, taken column by column on 2 TBB threads from ONE model, ONE blade
// component and ONE harmonic-balance solver, each column with its own workspace, is bitwise the
// serial Jacobian; and it is a Jacobian (directional differences agree with J d).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "base/parallel.hpp"
#include "core/io/case_models.hpp"
#include "core/rotor/blade_component.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

using Harmonics = solvers::HarmonicBalance::Harmonics;

// The trimmed model rotor (cases.hpp, mu = 0.15): its converged harmonics and the blade
// condition it was trimmed at.
struct Trimmed {
  io::Case c = testing::model_rotor(0.15);
  rotor::RotorModel model;
  rotor::BladeCondition condition;
  solvers::RotorSolver::State state;
};

Trimmed trimmed_model_rotor() {
  Trimmed t;
  const io::CaseModels models = io::case_models(t.c);
  solvers::RotorSolver solver(models.rotors.front());
  const solvers::RotorSolution s = solvers::trim_rotor(solver, models.trim);
  EXPECT_EQ(s.trim.status, SolverStatus::converged);
  t.model = solver.model();
  t.state = solver.state();
  t.condition.flight.mu_x = s.mu;
  t.condition.flight.mu_z = s.mu_z;
  t.condition.controls = {s.collective, s.cyclic_cos, s.cyclic_sin};
  t.condition.inflow = t.state.inflow;
  return t;
}

solvers::HarmonicBalanceOptions options_of(const io::Case& c) {
  solvers::HarmonicBalanceOptions o;
  o.azimuth_steps = c.solution.azimuth_steps;
  o.harmonics = c.solution.harmonics;
  o.tolerance = 1e-12;
  o.max_revolutions = 500;
  return o;
}

// Central difference of the residual along direction d with step h (packed unknowns).
void directional_difference(const solvers::HarmonicBalance& hb, const Eigen::VectorXd& y0,
                            const Eigen::VectorXd& d, double h,
                            solvers::HarmonicBalance::Workspace& w, Eigen::VectorXd& out) {
  Harmonics yp, ym;
  hb.unpack(y0 + h * d, yp);
  hb.unpack(y0 - h * d, ym);
  Eigen::VectorXd rp, rm;
  hb.residual(yp, w, rp);
  hb.residual(ym, w, rm);
  out = (rp - rm) / (2.0 * h);
}

Eigen::MatrixXd jacobian_serial(const solvers::HarmonicBalance& hb, const Eigen::VectorXd& y0,
                                double h) {
  const int U = hb.unknown_count();
  Eigen::MatrixXd J(U, U);
  auto w = hb.make_workspace();  // one workspace reused for every column
  Eigen::VectorXd col;
  for (int k = 0; k < U; ++k) {
    directional_difference(hb, y0, Eigen::VectorXd::Unit(U, k), h, w, col);
    J.col(k) = col;
  }
  return J;
}

TEST(ParallelJacobian, TwoThreadsOnOneModelAreBitwiseSerial) {
  const Trimmed t = trimmed_model_rotor();
  rotor::RigidBladeComponent blade(t.model);
  blade.set_condition(t.condition);
  solvers::HarmonicBalance hb(blade, options_of(t.c));
  hb.set_state(t.state.beta, t.state.last_forcing);
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);  // tighten the trimmed point
  Eigen::VectorXd y0;
  hb.pack(hb.coefficients(), y0);
  const int U = hb.unknown_count();
  ASSERT_EQ(U, hb.dof_count() * (2 * hb.harmonics() + 1));

  // A realistic point: the residual (units of the flap equation, 1/rev^2 rad) is at the level
  // the converged iteration leaves, far below the O(1) forcing terms.
  {
    auto w = hb.make_workspace();
    Eigen::VectorXd r;
    hb.residual(hb.coefficients(), w, r);
    std::printf("|R| at the trimmed point: %.3e\n", r.cwiseAbs().maxCoeff());
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
  }

  const double h = 1e-6;  // rad: central-difference step on each real harmonic coefficient
  const Eigen::MatrixXd serial = jacobian_serial(hb, y0, h);

  // The same columns on 2 threads, each column with its own workspace made before the loop.
  std::vector<solvers::HarmonicBalance::Workspace> workspaces;
  for (int k = 0; k < U; ++k) workspaces.push_back(hb.make_workspace());
  Eigen::MatrixXd parallel = Eigen::MatrixXd::Constant(U, U, NAN);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  set_thread_count(2);
  parallel_for(static_cast<std::size_t>(U), 1, [&](std::size_t begin, std::size_t end) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      threads.insert(std::this_thread::get_id());
    }
    Eigen::VectorXd col;
    for (std::size_t k = begin; k < end; ++k) {
      const int kk = static_cast<int>(k);
      directional_difference(hb, y0, Eigen::VectorXd::Unit(U, kk), h, workspaces[k], col);
      parallel.col(kk) = col;
    }
  });
  set_thread_count(0);
  std::printf("%d columns on %zu thread(s)\n", U, threads.size());

  for (int i = 0; i < U; ++i)
    for (int k = 0; k < U; ++k) EXPECT_EQ(parallel(i, k), serial(i, k)) << i << ", " << k;
  EXPECT_EQ(std::memcmp(parallel.data(), serial.data(), sizeof(double) * U * U), 0);
}

TEST(ParallelJacobian, ItIsTheResidualsJacobian) {
  const Trimmed t = trimmed_model_rotor();
  rotor::RigidBladeComponent blade(t.model);
  blade.set_condition(t.condition);
  solvers::HarmonicBalance hb(blade, options_of(t.c));
  hb.set_state(t.state.beta, t.state.last_forcing);
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  Eigen::VectorXd y0;
  hb.pack(hb.coefficients(), y0);
  const int U = hb.unknown_count();
  const Eigen::MatrixXd J = jacobian_serial(hb, y0, 1e-6);
  // Its dominant part is known: R_n = H_n beta_n - K_n F_n, with F_n's own derivative the
  // aerodynamic damping and spring, so the diagonal of the 0/rev block is K + S - dF_0/dbeta_0,
  // near nu^2 plus the aerodynamic spring: positive and O(1).
  EXPECT_GT(J(0, 0), 0.5);
  EXPECT_LT(J(0, 0), 3.0);
  // J times a fixed direction against a directional difference of another step (1e-5): both are
  // central differences of a function that is smooth apart from the airfoil table's bilinear
  // kinks, so they agree to O(h^2) truncation (~1e-10 relative) plus the round-off of the
  // residual's sums (eps |R terms| / h ~ 1e-16 / 1e-6) -- 1e-6 relative to |J d| leaves room
  // for a section crossing a table breakpoint inside the step.
  Eigen::VectorXd d(U);
  for (int k = 0; k < U; ++k) d[k] = std::sin(1.0 + 0.7 * k);
  d /= d.norm();
  auto w = hb.make_workspace();
  Eigen::VectorXd dd;
  directional_difference(hb, y0, d, 1e-5, w, dd);
  const Eigen::VectorXd Jd = J * d;
  const double err = (Jd - dd).cwiseAbs().maxCoeff() / Jd.cwiseAbs().maxCoeff();
  std::printf("max |J d - directional difference| / max |J d| = %.3e\n", err);
  EXPECT_LT(err, 1e-6);
}

}  // namespace
}  // namespace rotorcraft
