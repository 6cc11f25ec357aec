// The velocity a solution's vortex wake induces at field points off the blade (seed Part I
// section 3.1: points at the airframe, the other rotor's hub, or anywhere in the flow).
#include <numbers>

#include "base/error.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::solvers {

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
  // Off the blade every blade's bound vortex acts, the reference blade's too (on the blade the
  // lifting line leaves its own out); without it the field was not N/rev periodic.
  o.reference_bound = true;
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
