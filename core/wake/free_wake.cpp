#include "core/wake/free_wake.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "core/wake/free_wake_detail.hpp"

namespace rotorcraft::wake {

namespace detail {

LatticeOptions node_field(const LatticeOptions& o) {
  LatticeOptions field = o;
  field.near_steps = 0;
  field.reference_bound = true;
  return field;
}

Point3 local_induction(const LatticeOptions& o, const std::vector<Point3>& nodes,
                       const std::vector<double>& gamma, int l, int k) {
  const int J = o.azimuth_steps, K = o.turns * J;
  if (k <= 0 || k >= K) return {0.0, 0.0, 0.0};
  const Point3& p0 = nodes[node_at(J, K, l, k - 1)];
  const Point3& p1 = nodes[node_at(J, K, l, k)];
  const Point3& p2 = nodes[node_at(J, K, l, k + 1)];
  const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double b[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const double ab[3] = {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double nab = std::sqrt(ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
  const double length = 0.5 * (na + nb);
  const double dpsi = 2.0 * std::numbers::pi / J;
  const double core = tip_core_at(o, l, k * dpsi);
  if (!(na > 0 && nb > 0 && nab > 0) || length <= core) return {0.0, 0.0, 0.0};
  // kappa b = 2 (a x b) / (|a| |b| |a + b|) (circle through the three nodes).
  const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                       a[0] * b[1] - a[1] * b[0]};
  const double g = gamma[static_cast<std::size_t>(((l - k) % J + J) % J)];
  const double f =
      g / (4.0 * std::numbers::pi) * std::log(length / core) * 2.0 / (na * nb * nab);
  return {f * c[0], f * c[1], f * c[2]};
}

int checked_free_turns(const LatticeOptions& o, const std::vector<double>& gamma,
                       int max_iterations, double relaxation, int free_turns) {
  const int J = o.azimuth_steps;
  require(static_cast<int>(gamma.size()) == J, "gamma", gamma.size(),
          "the J = " + std::to_string(J) + " far-wake strengths");
  require(max_iterations >= 1, "inflow.wake.free_iterations", max_iterations, "must be >= 1");
  require(relaxation > 0 && relaxation <= 1, "inflow.wake.free_relaxation", relaxation,
          "0 < omega <= 1");
  require(free_turns >= 0, "inflow.wake.free_turns", free_turns,
          "0 (automatic) or the revolutions of distorted wake");
  return free_turns > 0 ? std::min(free_turns, o.turns)
                        : automatic_free_turns(std::hypot(o.convection.mu_x, o.convection.mu_y),
                                               o.turns);
}

double far_descent(const LatticeOptions& o, const std::vector<Point3>& nodes) {
  const int J = o.azimuth_steps, K = o.turns * J;
  double descent = 0.0;
  if (K >= J) {
    for (int l = 0; l < J; ++l)
      descent += nodes[node_at(J, K, l, K - J)][2] - nodes[node_at(J, K, l, K)][2];
    descent /= J * 2.0 * std::numbers::pi;
  }
  return std::max(descent - o.convection.mu_z, 0.0);
}

AndersonMixing::AndersonMixing(Eigen::Index n, int depth)
    : depth_(depth), dF_(n, depth), dG_(n, depth), f_(n), f_last_(n), g_last_(n) {}

void AndersonMixing::step(const double* x_ptr, const double* g_ptr, double beta, double* out_ptr) {
  const Eigen::Index n = f_.size();
  Eigen::Map<const Eigen::VectorXd> x(x_ptr, n), g(g_ptr, n);
  Eigen::Map<Eigen::VectorXd> out(out_ptr, n);
  f_ = g - x;
  const double norm = f_.norm();
  if (have_last_ && norm > 2.0 * norm_last_) stored_ = next_ = 0;  // restart on growth
  else if (have_last_) {
    dF_.col(next_) = f_ - f_last_;
    dG_.col(next_) = g - g_last_;
    next_ = (next_ + 1) % depth_;
    stored_ = std::min(stored_ + 1, depth_);
  }
  f_last_ = f_;
  g_last_ = g;
  norm_last_ = norm;
  have_last_ = true;
  out = x + beta * f_;
  if (stored_ == 0) return;
  // Least squares by the normal equations of the (small, m <= 20) Gram matrix, with a relative
  // Tikhonov floor: the columns become nearly dependent as the iteration converges.
  const auto F = dF_.leftCols(stored_);
  Eigen::MatrixXd gram = F.transpose() * F;
  gram.diagonal().array() += 1e-10 * gram.diagonal().maxCoeff() + 1e-300;
  const Eigen::VectorXd theta = gram.ldlt().solve(F.transpose() * f_);
  if (!theta.allFinite()) return;
  for (int q = 0; q < stored_; ++q)
    out -= theta[q] * ((dG_.col(q) - dF_.col(q)) + beta * dF_.col(q));
}

}  // namespace detail

FreeWakeResult relax_tip_vortex(const LatticeOptions& o, const std::vector<double>& gamma,
                                const FreeWakeOptions& options, const Monitor& monitor) {
  const int J = o.azimuth_steps, K = o.turns * J;
  const int m = detail::checked_free_turns(o, gamma, options.max_iterations, options.relaxation,
                                           options.free_turns);
  const double dpsi = 2.0 * std::numbers::pi / J;
  const std::size_t stride = static_cast<std::size_t>(K) + 1;
  auto at = [stride](int l, int k) { return static_cast<std::size_t>(l) * stride + k; };

  LatticeOptions field = detail::node_field(o);
  auto nodes = std::make_shared<std::vector<Point3>>(J * stride);
  for (int l = 0; l < J; ++l)
    for (int k = 0; k <= K; ++k) (*nodes)[at(l, k)] = tip_node(o, l, k);
  const std::vector<Point3> start = *nodes;
  const Point3 mu{o.convection.mu_x, -o.convection.mu_y, -o.convection.mu_z};
  const int Km = m * J;

  FreeWakeResult result;
  result.free_turns = m;
  std::vector<Point3> V(J * stride), next(J * stride);
  require(options.anderson_depth >= 0 && options.anderson_depth <= 20,
          "inflow.wake.free_anderson_depth", options.anderson_depth, "0 to 20");
  std::optional<detail::AndersonMixing> mixing;
  if (options.anderson_depth > 0)
    mixing.emplace(static_cast<Eigen::Index>(3 * next.size()), options.anderson_depth);
  std::atomic<double> interactions{0.0}, kernel_seconds{0.0};
  for (int it = 1; it <= options.max_iterations; ++it) {
    field.tip_nodes = nodes;
    // Velocity at every node from the wake seen at its own time psi_l.
    parallel_for(static_cast<std::size_t>(J), 1, [&](std::size_t begin, std::size_t end) {
      // Only the free revolutions move with their own velocity (ages 0 .. Km).
      const std::size_t n = static_cast<std::size_t>(Km) + 1;
      std::vector<double> x(n), y(n), z(n), u(n), v(n), w(n);
      for (std::size_t l = begin; l < end; ++l) {
        const int li = static_cast<int>(l);
        for (int k = 0; k <= Km; ++k) {
          const Point3& p = (*nodes)[at(li, k)];
          x[k] = p[0];
          y[k] = p[1];
          z[k] = p[2];
        }
        // Single precision with double accumulation (nbody.hpp: ~1e-6 relative) is ample for
        // the node velocities and twice as fast.
        const LatticeField f = lattice_field(field, li, gamma);
        {
          const detail::KernelTimer timer(kernel_seconds);
          f.velocity(x.data(), y.data(), z.data(), n, u.data(), v.data(), w.data(), 1,
                     wake_kernels::Precision::float32, o.core);
        }
        interactions += static_cast<double>(f.size() * n);
        for (int k = 0; k <= Km; ++k)
          V[at(li, k)] = detail::add({mu[0] + u[k], mu[1] + v[k], mu[2] + w[k]},
                              detail::local_induction(o, *nodes, gamma, li, k));
      }
    });
    // March along the characteristics from the blade (age 0 is the blade tip, fixed).
    for (int l = 0; l < J; ++l) next[at(l, 0)] = wake_node(o, o.tip, l * dpsi, 0.0, o.tip_radius);
    // Past the m free revolutions each filament keeps the shape of the start geometry.
    for (int k = 1; k <= K; ++k)
      for (int l = 0; l < J; ++l) {
        const int lp = (l + J - 1) % J;
        const Point3& a = next[at(lp, k - 1)];
        if (k > Km) {
          const Point3& s0 = start[at(lp, k - 1)];
          const Point3& s1 = start[at(l, k)];
          for (int c = 0; c < 3; ++c) next[at(l, k)][c] = a[c] + s1[c] - s0[c];
          continue;
        }
        const Point3& va = V[at(lp, k - 1)];
        const Point3& vb = V[at(l, k)];
        for (int c = 0; c < 3; ++c) next[at(l, k)][c] = a[c] + 0.5 * dpsi * (va[c] + vb[c]);
      }
    double change2 = 0.0;
    for (std::size_t i = 0; i < next.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        const double d = next[i][c] - (*nodes)[i][c];
        change2 += d * d;
      }
    const double change = std::sqrt(change2 / static_cast<double>(next.size()));
    result.history.push_back(change);
    result.iterations = it;
    if (!std::isfinite(change)) {
      result.status = SolverStatus::diverged;
      break;
    }
    // A new array each sweep: the lattice of the last sweep (field.tip_nodes) holds the old one.
    auto relaxed = std::make_shared<std::vector<Point3>>(*nodes);
    if (mixing) {
      mixing->step(nodes->front().data(), next.front().data(), options.relaxation,
                   relaxed->front().data());
    } else {
      for (std::size_t i = 0; i < next.size(); ++i)
        for (int c = 0; c < 3; ++c)
          (*relaxed)[i][c] += options.relaxation * (next[i][c] - (*relaxed)[i][c]);
    }
    nodes = relaxed;
    if (change < options.tolerance) {
      result.status = SolverStatus::converged;
      break;
    }
    if (monitor.stop_requested()) {
      result.status = SolverStatus::interrupted;
      break;
    }
  }
  result.far_K2 = detail::far_descent(o, *nodes);
  result.interactions = interactions.load();
  result.kernel_seconds = kernel_seconds.load();
  result.nodes = nodes;
  return result;
}

}  // namespace rotorcraft::wake
