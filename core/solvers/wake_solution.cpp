// The vortex wake of a prescribed-wake solution as reported to users (WakeSolution): the
// tip-vortex geometry behind the reference blade at every azimuth, the far-wake strengths, and
// the velocity the wake induces at field points off the blade (seed Part I section 3.1: points
// at the airframe, the other rotor's hub, or anywhere in the flow).
#include <numbers>

#include "base/error.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "core/wake/blade_vortex.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::solvers {

void RotorSolver::fill_wake_solution(WakeSolution& w) const {
  const auto& o = *wake_->options;
  const int J = o.azimuth_steps, K = o.turns * J;
  w.present = true;
  w.geometry = io::to_string(case_.inflow.wake.geometry);
  w.far_wake = wake::to_string(o.far_model);
  w.K1 = wake_->K1;
  w.K2 = wake_->K2;
  w.K3 = wake_->K3;
  w.K4 = wake_->K4;
  w.age.resize(K + 1);
  for (int k = 0; k <= K; ++k) w.age[k] = k * 2.0 * std::numbers::pi / J;
  w.tip_vortex.resize(static_cast<Eigen::Index>(J) * (K + 1), 3);
  for (int l = 0; l < J; ++l) {
    const auto nodes = wake::tip_vortex_nodes(o, l);
    for (int k = 0; k <= K; ++k)
      for (int c = 0; c < 3; ++c) w.tip_vortex(l * (K + 1) + k, c) = nodes[k][c];
  }
  w.gamma_max = gamma_used_.head(J);
  w.flap = Eigen::Map<const Eigen::VectorXd>(o.flap.data(), static_cast<Eigen::Index>(o.flap.size()));
  w.flap_hinge = o.flap_hinge;
  const auto bv = wake::blade_vortex_passages(o, model_->root_cutout, 0.2);
  w.intersection_age =
      Eigen::Map<const Eigen::VectorXd>(bv.intersection_age.data(), J);
  w.passages.resize(static_cast<Eigen::Index>(bv.passages.size()), 6);
  for (std::size_t i = 0; i < bv.passages.size(); ++i) {
    const auto& p = bv.passages[i];
    w.passages.row(static_cast<Eigen::Index>(i)) << p.azimuth_index, p.blade, p.age, p.radius,
        p.miss, p.angle;
  }
  w.circulation_iterations = wake_iterations_;
  w.geometry_updates = wake_updates_;
  w.lattice = wake_->options;
  w.unknowns = gamma_used_;
}

Eigen::MatrixXd wake_induced_velocity(const RotorSolution& s, const Eigen::MatrixXd& points,
                                      int azimuth_index) {
  require(s.wake.present && s.wake.lattice != nullptr, "solution.wake", "absent",
          "field-point velocities need a vortex-wake solution (inflow.model = prescribed_wake or free_wake)");
  require(points.cols() == 3, "points", std::to_string(points.cols()) + " columns",
          "an array of shape (P, 3): x, y, z / R");
  require(points.allFinite(), "points", "non-finite", "finite coordinates");
  const int J = s.wake.lattice->azimuth_steps;
  require(azimuth_index >= 0 && azimuth_index < J, "azimuth_index", azimuth_index,
          "0 <= index < " + std::to_string(J));
  // The near wake belongs to the reference blade's own points; off the blade the far-wake model
  // stands in for it (seed), so only the J far-wake unknowns are used.
  wake::LatticeOptions o = *s.wake.lattice;
  o.near_steps = 0;
  const Eigen::Index P = points.rows();
  std::vector<double> x(P), y(P), z(P);
  for (Eigen::Index p = 0; p < P; ++p) {
    x[p] = points(p, 0);
    y[p] = points(p, 1);
    z[p] = points(p, 2);
  }
  const auto C = wake::lattice_influence(o, azimuth_index, x, y, z);
  const int U = o.unknowns();
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(P, 3);
  for (Eigen::Index p = 0; p < P; ++p)
    for (int c = 0; c < 3; ++c) {
      const double* row = &C[(3 * static_cast<std::size_t>(p) + c) * U];
      for (int u = 0; u < U; ++u) v(p, c) += row[u] * s.wake.unknowns[u];
    }
  return v;
}

}  // namespace rotorcraft::solvers
