#include "core/wake/blade_vortex.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "wake_kernels/proximity.hpp"

namespace rotorcraft::wake {

BladeVortexPassages blade_vortex_passages(const LatticeOptions& o, double r_root,
                                          double max_miss, double min_age) {
  require(max_miss >= 0, "max_miss", max_miss, "must be >= 0");
  const int J = o.azimuth_steps, N = o.blades, K = o.turns * J;
  const double dpsi = 2.0 * std::numbers::pi / J;
  if (min_age < 0) min_age = 0.5 * dpsi;
  BladeVortexPassages out;
  out.intersection_age.assign(J, NAN);
  std::vector<double> ax(K), ay(K), az(K), bx(K), by(K), bz(K);
  std::vector<double> cx(N), cy(N), cz(N), dx(N), dy(N), dz(N);
  wake_kernels::SegmentBvh bvh;
  std::vector<wake_kernels::Crossing> crossings;
  const double normal[3] = {0.0, 0.0, 1.0};
  for (int l = 0; l < J; ++l) {
    for (int k = 0; k < K; ++k) {
      const Point3 a = tip_node(o, l, k), b = tip_node(o, l, k + 1);
      ax[k] = a[0]; ay[k] = a[1]; az[k] = a[2];
      bx[k] = b[0]; by[k] = b[1]; bz[k] = b[2];
    }
    const wake_kernels::SegmentsView vortex = wake_kernels::segments_geometry(
        ax.data(), ay.data(), az.data(), bx.data(), by.data(), bz.data(),
        static_cast<std::size_t>(K));
    // The vortex moves from one azimuth to the next with the same segment count: refit.
    if (l == 0)
      bvh.build(vortex);
    else
      bvh.refit(vortex);
    for (int m = 0; m < N; ++m) {
      const int lm = l + m * J / N;
      const double psi = lm * dpsi;
      cx[m] = r_root * std::cos(psi);
      cy[m] = r_root * std::sin(psi);
      cz[m] = blade_height(o, lm, r_root);
      dx[m] = o.tip_radius * std::cos(psi);
      dy[m] = o.tip_radius * std::sin(psi);
      dz[m] = blade_height(o, lm, o.tip_radius);
    }
    const wake_kernels::SegmentsView blades = wake_kernels::segments_geometry(
        cx.data(), cy.data(), cz.data(), dx.data(), dy.data(), dz.data(),
        static_cast<std::size_t>(N));
    bvh.crossings(blades, normal, crossings);
    std::vector<Passage> here;
    for (const auto& c : crossings) {
      const double age = (static_cast<double>(c.segment) + c.t) * dpsi;
      if (age < min_age) continue;
      Passage p;
      p.azimuth_index = l;
      p.blade = static_cast<int>(c.query);
      p.age = age;
      p.radius = r_root + c.s * (o.tip_radius - r_root);
      p.miss = c.miss;
      p.angle = c.angle;
      if (std::isnan(out.intersection_age[l]) || age < out.intersection_age[l])
        out.intersection_age[l] = age;
      if (std::abs(c.miss) <= max_miss) here.push_back(p);
    }
    // A crossing at a shared vertex is reported by both segments: keep one.
    std::sort(here.begin(), here.end(), [](const Passage& a, const Passage& b) {
      return a.age < b.age || (a.age == b.age && a.blade < b.blade);
    });
    here.erase(std::unique(here.begin(), here.end(),
                           [](const Passage& a, const Passage& b) {
                             return a.blade == b.blade && std::abs(a.age - b.age) < 1e-12;
                           }),
               here.end());
    out.passages.insert(out.passages.end(), here.begin(), here.end());
  }
  return out;
}

std::vector<double> growth_ages_from_intersections(const std::vector<double>& intersection_age,
                                                   double increment, double rate, int turns) {
  const int J = static_cast<int>(intersection_age.size());
  double youngest = INFINITY;
  for (double a : intersection_age)
    if (std::isfinite(a)) youngest = std::min(youngest, a);
  if (!std::isfinite(youngest)) return {};
  const double dpsi = 2.0 * std::numbers::pi / J;
  std::vector<double> ages(J);
  for (int l = 0; l < J; ++l) {
    double front = INFINITY;
    for (int s = 0; s < J * std::max(turns, 1); ++s) {
      const double a = intersection_age[static_cast<std::size_t>(((l - s) % J + J) % J)];
      if (std::isfinite(a)) front = std::min(front, a + increment + (1.0 - rate) * s * dpsi);
    }
    ages[l] = std::max(front, youngest);
  }
  return ages;
}

}  // namespace rotorcraft::wake
