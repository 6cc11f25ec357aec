#include "core/wake/vortex_encounter.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "core/wake/lifting_surface.hpp"
#include "wake_kernels/nbody.hpp"

namespace rotorcraft::wake {

long long correct_vortex_encounters(const LatticeOptions& o, const std::vector<double>& r,
                                    const std::vector<double>& chord,
                                    const EncounterCorrection& options,
                                    std::vector<std::vector<double>>& C) {
  const int J = o.azimuth_steps;
  const std::size_t P = r.size();
  const std::size_t U = static_cast<std::size_t>(o.unknowns());
  require(chord.size() == P, "blade chords", chord.size(), "one per blade point");
  require(C.size() == static_cast<std::size_t>(J), "influence matrices", C.size(),
          "one per azimuth step");
  require(options.cutoff_chords > 0, "inflow.wake.lifting_surface_cutoff_chords",
          options.cutoff_chords, "must be > 0");
  const int first_passage = J / o.blades;
  std::atomic<long long> corrected{0};
  parallel_for(static_cast<std::size_t>(J), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t l = begin; l < end; ++l) {
      const LatticeSegments s = build_lattice(o, static_cast<int>(l));
      const double psi = 2.0 * std::numbers::pi * static_cast<double>(l) / J;
      const double er[2] = {std::cos(psi), std::sin(psi)};  // blade span direction
      std::vector<double>& c = C[l];
      for (std::size_t p = 0; p < P; ++p) {
        const double point[3] = {r[p] * er[0], r[p] * er[1],
                                 blade_height(o, static_cast<int>(l), r[p])};
        const double semichord = 0.5 * chord[p], cutoff = options.cutoff_chords * chord[p];
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (!s.tip[i] || s.age[i] < first_passage) continue;
          const double a[3] = {s.ax[i], s.ay[i], s.az[i]}, b[3] = {s.bx[i], s.by[i], s.bz[i]};
          double ab[3], ap[3], L2 = 0, t = 0;
          for (int d = 0; d < 3; ++d) {
            ab[d] = b[d] - a[d];
            ap[d] = point[d] - a[d];
            L2 += ab[d] * ab[d];
            t += ab[d] * ap[d];
          }
          if (!(L2 > 0)) continue;
          t = std::clamp(t / L2, 0.0, 1.0);
          double q[3], dist2 = 0;
          for (int d = 0; d < 3; ++d) {
            q[d] = a[d] + t * ab[d] - point[d];
            dist2 += q[d] * q[d];
          }
          const double dist = std::sqrt(dist2);
          if (dist >= cutoff) continue;
          // Height of the vortex above the blade, in-plane distance from the projected vortex
          // line, and the angle of that line to the span (seed: w ~ -x / (x^2 + h^2), x = r sin A).
          const double h = std::abs(q[2]) / semichord;
          const double sl = std::hypot(ab[0], ab[1]);
          if (!(sl > 0)) continue;
          const double cross = ab[0] * er[1] - ab[1] * er[0];
          const double along = ab[0] * er[0] + ab[1] * er[1];
          const double A = std::atan2(std::abs(cross), std::abs(along));
          const double x = std::abs(ap[0] * ab[1] - ap[1] * ab[0]) / sl / semichord;
          const double weight = std::clamp(2.0 * (cutoff - dist) / cutoff, 0.0, 1.0);
          const double factor = weight * (lifting_surface_ratio(x, h, A) - 1.0);
          if (factor == 0.0) continue;
          // The segment's velocity per unit unknown (the optimised single-point kernel).
          const wake_kernels::SegmentsView one{a,     a + 1, a + 2, b, b + 1, b + 2, &s.weight[i],
                                               nullptr, &s.core[i], 1};
          const wake_kernels::Velocity w =
              wake_kernels::induced_velocity_at(point[0], point[1], point[2], one, o.core);
          const double v[3] = {w.x, w.y, w.z};
          const std::size_t u = static_cast<std::size_t>(s.index[i]);
          for (int d = 0; d < 3; ++d) c[(3 * p + d) * U + u] += factor * v[d];
          ++corrected;
        }
      }
    }
  });
  return corrected.load();
}

}  // namespace rotorcraft::wake
