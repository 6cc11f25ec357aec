// The seed's free-wake solver: integration of the tip-vortex distortion along the wake age
// (Part I section 3.2). See free_wake.hpp for the scheme and docs/theory/free-wake.md.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "core/wake/free_wake.hpp"
#include "core/wake/free_wake_detail.hpp"
#include "wake_kernels/nbody.hpp"

namespace rotorcraft::wake {
namespace {

// A tip-vortex segment near an element, identified by the material node it starts from
// (creation index c, age k at the time it was found): after s more steps it joins nodes
// (c + k + s, k + s) and (c + k + s, k + s + 1).
struct NearSegment {
  int creation, age;
  double strength, core;
};

// The far part of one element's velocity and the segments recomputed between its updates.
struct ElementState {
  bool valid = false;
  int steps = 0;  // since the last full evaluation
  Point3 far{};
  std::vector<NearSegment> near;
};

double distance_to_segment(const Point3& p, const Point3& a, const Point3& b) {
  double ab[3], ap[3], t = 0.0, L2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    ab[d] = b[d] - a[d];
    ap[d] = p[d] - a[d];
    L2 += ab[d] * ab[d];
    t += ab[d] * ap[d];
  }
  t = L2 > 0.0 ? std::clamp(t / L2, 0.0, 1.0) : 0.0;
  double h2 = 0.0;
  for (int d = 0; d < 3; ++d) h2 += (ap[d] - t * ab[d]) * (ap[d] - t * ab[d]);
  return std::sqrt(h2);
}


// A few segments gathered for one velocity at one point (the near / far economy below): SoA
// buffers reused between evaluations (one per thread), evaluated by the optimised
// single-point kernel in index order.
struct SegmentBatch {
  std::vector<double> ax, ay, az, bx, by, bz, gamma, core;
  void clear() {
    for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &gamma, &core}) v->clear();
  }
  void add(const Point3& a, const Point3& b, double strength, double rc) {
    ax.push_back(a[0]);
    ay.push_back(a[1]);
    az.push_back(a[2]);
    bx.push_back(b[0]);
    by.push_back(b[1]);
    bz.push_back(b[2]);
    gamma.push_back(strength);
    core.push_back(rc);
  }
  Point3 velocity(const Point3& p, const wake_kernels::CoreParameters& model) const {
    const wake_kernels::SegmentsView s{ax.data(), ay.data(), az.data(), bx.data(),
                                       by.data(), bz.data(), gamma.data(), nullptr,
                                       core.data(), ax.size()};
    const wake_kernels::Velocity v = wake_kernels::induced_velocity_at(p[0], p[1], p[2], s, model);
    return {v.x, v.y, v.z};
  }
};

}  // namespace

using detail::add;

int automatic_free_turns(double mu, int turns) {
  // Hover and axial flight: the whole stored wake stays under the rotor. Forward flight: two
  // revolutions (the seed's choice for its model rotor, Part II section 4; more turns of the
  // wake piling up under the rotor at low speed do not settle to a periodic geometry), one
  // once a revolution carries the wake more than a diameter behind (mu > 1 / pi).
  const int all = std::max(turns, 1);
  if (mu < 0.02) return all;
  return std::min(all, 2.0 * std::numbers::pi * mu > 2.0 ? 1 : 2);
}

FreeWakeResult integrate_tip_vortex_age(const LatticeOptions& o, const std::vector<double>& gamma,
                                        const AgeIntegrationOptions& options,
                                        const Monitor& monitor) {
  const int J = o.azimuth_steps, K = o.turns * J;
  const int m = detail::checked_free_turns(o, gamma, options.max_iterations, options.relaxation,
                                           options.free_turns);
  require(options.near_radius >= 0, "inflow.wake.near_radius_over_R", options.near_radius,
          "must be >= 0");
  for (const auto& [v, key] : {std::pair{options.boundary_update_deg, "boundary_update_deg"},
                               std::pair{options.side_update_deg, "side_update_deg"},
                               std::pair{options.general_update_deg, "general_update_deg"}})
    require(v > 0, std::string("inflow.wake.") + key, v, "must be > 0 deg");
  const double dpsi = 2.0 * std::numbers::pi / J;
  const double step_deg = 360.0 / J;
  auto steps_of = [step_deg](double deg) {
    return std::max(1, static_cast<int>(std::lround(deg / step_deg)));
  };
  const int front_steps = steps_of(options.boundary_update_deg);
  const int side_steps = steps_of(options.side_update_deg);
  const int general_steps = steps_of(options.general_update_deg);
  const int Km = m * J;
  auto at = [J, K](int l, int k) { return detail::node_at(J, K, l, k); };
  auto wrap = [J](int j) { return ((j % J) + J) % J; };

  std::vector<Point3> nodes(static_cast<std::size_t>(J) * (K + 1));
  for (int l = 0; l < J; ++l)
    for (int k = 0; k <= K; ++k) nodes[at(l, k)] = tip_node(o, l, k);
  const Point3 mu{o.convection.mu_x, -o.convection.mu_y, -o.convection.mu_z};
  LatticeOptions field = detail::node_field(o);

  // Moves node (l, k) to p and the older part of its filament (same creation azimuth) with it.
  auto move_node = [&](int l, int k, const Point3& p) {
    const Point3 d{p[0] - nodes[at(l, k)][0], p[1] - nodes[at(l, k)][1],
                   p[2] - nodes[at(l, k)][2]};
    for (int j = 0; k + j <= K; ++j) {
      Point3& q = nodes[at(l + j, k + j)];
      for (int c = 0; c < 3; ++c) q[c] += d[c];
    }
  };

  // The vortex leaves the blade tip of this solution's flapping.
  for (int l = 0; l < J; ++l) move_node(l, 0, wake_node(o, o.tip, l * dpsi, 0.0, o.tip_radius));

  FreeWakeResult result;
  result.free_turns = m;
  std::atomic<double> interactions{0.0}, kernel_seconds{0.0};
  std::vector<LatticeField> fields(J);
  std::vector<ElementState> state(J);
  std::vector<Point3> V(J);  // velocity of the boundary element at each time
  std::vector<Point3> V_previous(J), corrected(J);
  std::vector<Point3> all;   // general updating: velocities at every node upstream
  for (int it = 1; it <= options.max_iterations; ++it) {
    const std::vector<Point3> previous = nodes;
    // Built from this iteration's start: the far wake past the stored turns is extrapolated
    // from it (and refreshed at the general updates); the stored nodes follow by refresh.
    field.tip_nodes = std::make_shared<const std::vector<Point3>>(nodes);
    parallel_for(static_cast<std::size_t>(J), 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t l = begin; l < end; ++l)
        fields[l] = lattice_field(field, static_cast<int>(l), gamma);
    });
    for (auto& s : state) s.valid = false;
    for (int k = 1; k <= Km; ++k) {
      const int b = k - 1;  // the boundary: elements of age b get their velocity
      if (b > 0 && b % general_steps == 0) {
        // General updating: all elements upstream of the boundary, re-integrated.
        // The fields are rebuilt, so that the far wake follows the moved filaments too.
        all.assign(static_cast<std::size_t>(J) * (b + 1), Point3{});
        field.tip_nodes = std::make_shared<const std::vector<Point3>>(nodes);
        parallel_for(static_cast<std::size_t>(J), 1, [&](std::size_t begin, std::size_t end) {
          std::vector<double> x(b + 1), y(b + 1), z(b + 1), u(b + 1), v(b + 1), w(b + 1);
          for (std::size_t l = begin; l < end; ++l) {
            const int li = static_cast<int>(l);
            fields[l] = lattice_field(field, li, gamma);
            for (int q = 0; q <= b; ++q) {
              const Point3& p = nodes[at(li, q)];
              x[q] = p[0];
              y[q] = p[1];
              z[q] = p[2];
            }
            {
              const detail::KernelTimer timer(kernel_seconds);
              fields[l].velocity(x.data(), y.data(), z.data(), b + 1, u.data(), v.data(),
                                 w.data(), 1, wake_kernels::Precision::float32, o.core);
            }
            interactions += static_cast<double>(fields[l].size() * (b + 1));
            for (int q = 0; q <= b; ++q)
              all[l * (b + 1) + q] = add({mu[0] + u[q], mu[1] + v[q], mu[2] + w[q]},
                                         detail::local_induction(o, nodes, gamma, li, q));
          }
        });
        // Re-integrated with the trapezoidal rule (the velocities of this update at both ends).
        for (int q = 1; q <= b; ++q)
          for (int l = 0; l < J; ++l) {
            const Point3& a = nodes[at(l - 1, q - 1)];
            const Point3& va = all[wrap(l - 1) * (b + 1) + q - 1];
            const Point3& vb = all[l * (b + 1) + q];
            move_node(l, q, {a[0] + 0.5 * dpsi * (va[0] + vb[0]),
                             a[1] + 0.5 * dpsi * (va[1] + vb[1]),
                             a[2] + 0.5 * dpsi * (va[2] + vb[2])});
          }
        for (int l = 0; l < J; ++l) V_previous[l] = all[l * (b + 1) + b - 1];  // age b - 1
        for (auto& s : state) s.valid = false;
      }
      parallel_for(static_cast<std::size_t>(J), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t l = begin; l < end; ++l) {
          const int li = static_cast<int>(l);
          ElementState& s = state[wrap(li - b)];
          const Point3 p = nodes[at(li, b)];
          // Boundary updating: every side_update_deg where the element is on the sides of the
          // disk (|sin psi| > sin 45 deg, where the distortion is greater), else every
          // boundary_update_deg.
          const bool side = std::abs(p[1]) > std::abs(p[0]);
          const bool full = !s.valid || s.steps + 1 >= (side ? side_steps : front_steps);
          LatticeField& f = fields[l];
          Point3 v{};
          if (full) {
            f.refresh(nodes);
            double u[1], vv[1], w[1];
            {
              const detail::KernelTimer timer(kernel_seconds);
              f.velocity(&p[0], &p[1], &p[2], 1, u, vv, w, 1, wake_kernels::Precision::float64,
                         o.core);
            }
            interactions += static_cast<double>(f.size());
            // The tip-vortex segments near the element, recomputed until its next update.
            s.near.clear();
            thread_local SegmentBatch batch;
            batch.clear();
            for (std::size_t i = 0; i < f.size(); ++i) {
              if (f.node_a[i] < 0 || f.node_b[i] < 0) continue;  // not a free tip segment
              const int na = f.node_a[i], K1 = K + 1;
              const int la = na / K1, ka = na % K1;
              if (f.node_b[i] != na + 1) continue;
              const Point3 a{f.ax[i], f.ay[i], f.az[i]}, bb{f.bx[i], f.by[i], f.bz[i]};
              if (distance_to_segment(p, a, bb) > options.near_radius) continue;
              s.near.push_back({wrap(la - ka), ka, f.strength[i], f.core[i]});
              batch.add(a, bb, f.strength[i], f.core[i]);
            }
            const Point3 near = batch.velocity(p, o.core);
            s.far = {u[0] - near[0], vv[0] - near[1], w[0] - near[2]};
            s.steps = 0;
            s.valid = true;
            v = {u[0], vv[0], w[0]};
          } else {
            const detail::KernelTimer timer(kernel_seconds);
            s.steps += 1;
            thread_local SegmentBatch batch;
            batch.clear();
            for (const NearSegment& n : s.near) {
              const int ka = n.age + s.steps;
              if (ka + 1 > K) continue;
              batch.add(nodes[at(n.creation + ka, ka)], nodes[at(n.creation + ka, ka + 1)],
                        n.strength, n.core);
            }
            // The wake created since the last full evaluation (ages below `steps`).
            std::size_t created = 0;
            for (std::size_t i = 0; i < f.size(); ++i) {
              if (f.age[i] >= s.steps) continue;
              ++created;
              f.refresh(nodes, i);
              batch.add({f.ax[i], f.ay[i], f.az[i]}, {f.bx[i], f.by[i], f.bz[i]}, f.strength[i],
                        f.core[i]);
            }
            v = add(s.far, batch.velocity(p, o.core));
            interactions += static_cast<double>(s.near.size() + created);
          }
          V[l] = add(add(mu, v), detail::local_induction(o, nodes, gamma, li, b));
        }
      });
      // D(psi, delta) = D(psi, delta - dpsi) + dpsi q along each element's path, in
      // predict-evaluate-correct form: the boundary element, placed by the Euler step (the
      // seed's) and now evaluated there, is corrected with the trapezoidal rule (second order,
      // and the same discrete equation as the relaxation solver's), then the next one
      // predicted.
      if (b >= 1) {
        for (int l = 0; l < J; ++l) {
          const Point3& a = nodes[at(l - 1, b - 1)];
          const Point3& va = V_previous[wrap(l - 1)];
          const Point3& vb = V[l];
          corrected[l] = {a[0] + 0.5 * dpsi * (va[0] + vb[0]), a[1] + 0.5 * dpsi * (va[1] + vb[1]),
                          a[2] + 0.5 * dpsi * (va[2] + vb[2])};
        }
        for (int l = 0; l < J; ++l) move_node(l, b, corrected[l]);
      }
      for (int l = 0; l < J; ++l) {
        const Point3& a = nodes[at(l - 1, b)];
        const Point3& va = V[wrap(l - 1)];
        corrected[l] = {a[0] + dpsi * va[0], a[1] + dpsi * va[1], a[2] + dpsi * va[2]};
      }
      for (int l = 0; l < J; ++l) move_node(l, k, corrected[l]);
      V_previous.swap(V);
      if (monitor.stop_requested()) break;
    }
    double change2 = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        nodes[i][c] = previous[i][c] + options.relaxation * (nodes[i][c] - previous[i][c]);
        const double d = nodes[i][c] - previous[i][c];
        change2 += d * d;
      }
    const double change = std::sqrt(change2 / static_cast<double>(nodes.size()));
    result.history.push_back(change);
    result.iterations = it;
    if (!std::isfinite(change)) {
      result.status = SolverStatus::diverged;
      nodes = previous;
      break;
    }
    if (monitor.stop_requested()) {
      result.status = SolverStatus::interrupted;
      break;
    }
    if (change < options.tolerance) {
      result.status = SolverStatus::converged;
      break;
    }
  }
  result.far_K2 = detail::far_descent(o, nodes);
  result.interactions = interactions.load();
  result.kernel_seconds = kernel_seconds.load();
  result.nodes = std::make_shared<const std::vector<Point3>>(std::move(nodes));
  return result;
}

}  // namespace rotorcraft::wake
