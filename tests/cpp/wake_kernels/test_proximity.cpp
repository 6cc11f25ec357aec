// Proximity and crossing queries (wake_kernels/proximity.hpp, issue 5) against brute-force scans
// written here, on random segment soups and on helical tip-vortex geometries.
//
// Comparison of sets. SegmentBvh decides each candidate in double with the formulas of
// proximity.hpp; the brute force below evaluates the same mathematics in its own code (a
// separate translation unit, so FMA contraction may round differently). The sets must be
// equal, except for pairs that sit on the boundary to rounding: |d - (R + r_i)| <= kBand for
// within(), s or t within kBand of 0 or 1 for crossings(). Distances agree to a few ulps of the
// coordinates (1e-14 here), parameters to a few ulps over the conditioning of the formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "wake_kernels/proximity.hpp"

namespace rotorcraft::wake_kernels {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBand = 1e-12;  // boundary band (coordinates O(1): ~1e4 ulps, rounding ~10)

struct Segs {
  std::vector<double> ax, ay, az, bx, by, bz, r;
  void add(double x0, double y0, double z0, double x1, double y1, double z1, double rr = 0.0) {
    ax.push_back(x0);
    ay.push_back(y0);
    az.push_back(z0);
    bx.push_back(x1);
    by.push_back(y1);
    bz.push_back(z1);
    r.push_back(rr);
  }
  std::size_t n() const { return ax.size(); }
  SegmentsView view() const {
    return segments_geometry(ax.data(), ay.data(), az.data(), bx.data(), by.data(), bz.data(),
                             n());
  }
};

struct Pts {
  std::vector<double> x, y, z;
  void add(double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
  }
  PointsView view() const { return {x.data(), y.data(), z.data(), x.size()}; }
};

// ---------------------------------------------------------------------------------------------
// Brute force: point-segment distance via the closest point on the segment.
void closest(const Segs& s, std::size_t j, double px, double py, double pz, double& d, double& t) {
  const double dx = s.bx[j] - s.ax[j], dy = s.by[j] - s.ay[j], dz = s.bz[j] - s.az[j];
  const double wx = px - s.ax[j], wy = py - s.ay[j], wz = pz - s.az[j];
  const double l2 = dx * dx + dy * dy + dz * dz;
  t = 0.0;
  if (l2 > 0.0) {
    t = (wx * dx + wy * dy + wz * dz) / l2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  }
  const double ex = wx - t * dx, ey = wy - t * dy, ez = wz - t * dz;
  d = std::sqrt(ex * ex + ey * ey + ez * ez);
}

// All (point, segment, distance, t), sorted, and every pair's distance for the band check.
std::vector<Proximity> brute_within(const Segs& s, bool inflate, const Pts& p, double R) {
  std::vector<Proximity> out;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    for (std::size_t j = 0; j < s.n(); ++j) {
      double d, t;
      closest(s, j, p.x[i], p.y[i], p.z[i], d, t);
      if (d <= R + (inflate ? s.r[j] : 0.0)) out.push_back({i, j, d, t});
    }
  }
  return out;
}

struct Tally {
  std::size_t pairs = 0;       // pairs found by both
  std::size_t borderline = 0;  // in one set only, within the band
};

// got == brute force, up to borderline pairs.
void expect_within_equal(const std::vector<Proximity>& got, const Segs& s, bool inflate,
                         const Pts& p, double R, Tally& tally, const std::string& label) {
  const std::vector<Proximity> ref = brute_within(s, inflate, p, R);
  for (std::size_t k = 1; k < got.size(); ++k) {
    ASSERT_TRUE(got[k - 1].point < got[k].point ||
                (got[k - 1].point == got[k].point && got[k - 1].segment < got[k].segment))
        << label << ": not sorted / duplicated at " << k;
  }
  auto band = [&](std::size_t i, std::size_t j) {
    double d, t;
    closest(s, j, p.x[i], p.y[i], p.z[i], d, t);
    return std::fabs(d - (R + (inflate ? s.r[j] : 0.0))) <= kBand;
  };
  std::size_t a = 0, b = 0;
  while (a < got.size() || b < ref.size()) {
    const bool take_a =
        b == ref.size() ||
        (a < got.size() && (got[a].point < ref[b].point ||
                            (got[a].point == ref[b].point && got[a].segment < ref[b].segment)));
    const bool take_b =
        a == got.size() ||
        (b < ref.size() && (ref[b].point < got[a].point ||
                            (ref[b].point == got[a].point && ref[b].segment < got[a].segment)));
    if (take_a) {
      EXPECT_TRUE(band(got[a].point, got[a].segment))
          << label << ": extra pair point " << got[a].point << " segment " << got[a].segment
          << " d " << got[a].distance;
      ++tally.borderline;
      ++a;
    } else if (take_b) {
      EXPECT_TRUE(band(ref[b].point, ref[b].segment))
          << label << ": missing pair point " << ref[b].point << " segment " << ref[b].segment
          << " d " << ref[b].distance;
      ++tally.borderline;
      ++b;
    } else {
      // Distances: a few ulps of the O(1) coordinates. t: the same over |b - a|^2 >= 1e-6 here
      // (zero-length segments give exactly 0 in both).
      EXPECT_NEAR(got[a].distance, ref[b].distance, 1e-14) << label;
      EXPECT_NEAR(got[a].t, ref[b].t, 1e-11) << label;
      ++tally.pairs;
      ++a;
      ++b;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Geometries.

// Random soup in [-1, 1]^3: lengths up to 0.3, every 25th of zero length, radii in [0, 0.02]
// (every 7th exactly 0).
Segs soup(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), l(0.0, 0.15), rr(0.0, 0.02);
  Segs s;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const double h = j % 25 == 0 ? 0.0 : l(rng);
    s.add(x, y, z, x + h * u(rng), y + h * u(rng), z + h * u(rng), j % 7 == 0 ? 0.0 : rr(rng));
  }
  return s;
}

// Tip vortices of a rotor turning counterclockwise (seen from +z): blade b at azimuth
// 2 pi b / B, the vortex element of age w at azimuth 2 pi b / B - w, radius
// r_inf + (1 - r_inf) exp(-decay w), height -descent w; segments from age k step to (k+1) step.
struct HelixParams {
  int blades = 4;
  int turns = 4;
  double step_deg = 10.0;
  double r_inf = 0.78;
  double decay = 0.145;
  double descent = 0.01;
};
double helix_radius(const HelixParams& h, double w) {
  return h.r_inf + (1.0 - h.r_inf) * std::exp(-h.decay * w);
}
Segs helix(const HelixParams& h, double inflation_per_length = 0.0) {
  Segs s;
  const int k_max = static_cast<int>(std::lround(h.turns * 360.0 / h.step_deg));
  const double dw = h.step_deg * kPi / 180.0;
  for (int b = 0; b < h.blades; ++b) {
    const double th0 = 2.0 * kPi * b / h.blades;
    for (int k = 0; k < k_max; ++k) {
      const double w0 = k * dw, w1 = (k + 1) * dw;
      const double r0 = helix_radius(h, w0), r1 = helix_radius(h, w1);
      const double x0 = r0 * std::cos(th0 - w0), y0 = r0 * std::sin(th0 - w0);
      const double x1 = r1 * std::cos(th0 - w1), y1 = r1 * std::sin(th0 - w1);
      const double len = std::hypot(x1 - x0, y1 - y0, h.descent * dw);
      s.add(x0, y0, -h.descent * w0, x1, y1, -h.descent * w1, inflation_per_length * len);
    }
  }
  return s;
}

// The helix nodes plus random points in the cylinder around the wake.
Pts wake_points(const Segs& s, std::size_t n_random, unsigned seed) {
  Pts p;
  for (std::size_t j = 0; j < s.n(); ++j) p.add(s.ax[j], s.ay[j], s.az[j]);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.1, 1.1), z(-0.3, 0.05);
  for (std::size_t i = 0; i < n_random; ++i) p.add(u(rng), u(rng), z(rng));
  return p;
}

// ---------------------------------------------------------------------------------------------
// within()

TEST(Proximity, WithinMatchesBruteForceOnSoups) {
  Tally tally;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Segs s = soup(500, seed);
    Pts p;
    std::mt19937_64 rng(100 + seed);
    std::uniform_real_distribution<double> u(-1.1, 1.1);
    for (int i = 0; i < 600; ++i) p.add(u(rng), u(rng), u(rng));
    // Points exactly on segments: the endpoints (distance exactly 0) and interior points.
    for (std::size_t j = 0; j < s.n(); j += 5) {
      p.add(s.ax[j], s.ay[j], s.az[j]);
      p.add(s.bx[j], s.by[j], s.bz[j]);
      p.add(s.ax[j] + 0.375 * (s.bx[j] - s.ax[j]), s.ay[j] + 0.375 * (s.by[j] - s.ay[j]),
            s.az[j] + 0.375 * (s.bz[j] - s.az[j]));
    }
    SegmentBvh bvh;
    for (bool inflate : {false, true}) {
      bvh.build(s.view(), inflate ? s.r.data() : nullptr);
      EXPECT_EQ(bvh.size(), s.n());
      for (double R : {0.0, 0.01, 0.05, 0.2, 1.0}) {
        std::vector<Proximity> got;
        bvh.within(p.view(), R, got);
        expect_within_equal(got, s, inflate, p, R, tally,
                            "soup " + std::to_string(seed) + " R " + std::to_string(R));
      }
    }
  }
  std::printf("  soups: %zu pairs equal to brute force, %zu borderline\n", tally.pairs,
              tally.borderline);
  EXPECT_GT(tally.pairs, 10000u);
  // With the same formula in double, disagreements at the boundary are rare (a few ulps):
  EXPECT_LE(tally.borderline, 20u);
}

TEST(Proximity, PointsExactlyOnSegmentsAndZeroLength) {
  // Axis-aligned segments with dyadic coordinates: interior points exactly on them have
  // distance exactly 0 (every operation exact), found with R = 0 and no inflation.
  Segs s;
  s.add(0.25, 0.5, 0.0, 0.75, 0.5, 0.0);   // 0: along x
  s.add(0.0, -0.5, 1.0, 0.0, -0.5, 3.0);   // 1: along z
  s.add(2.0, 2.0, 2.0, 2.0, 2.0, 2.0);     // 2: zero length (a point)
  s.add(-1.0, -1.0, -1.0, 1.0, 1.0, 1.0);  // 3: diagonal
  Pts p;
  p.add(0.5, 0.5, 0.0);   // on 0 at t = 0.5
  p.add(0.0, -0.5, 2.5);  // on 1 at t = 0.75
  p.add(2.0, 2.0, 2.0);   // on 2 (t = 0)
  p.add(0.75, 0.5, 0.0);  // endpoint b of 0
  p.add(2.0, 2.0, 2.5);   // 0.5 from the point segment 2
  p.add(0.0, 0.0, 0.0);   // on 3 at t = 0.5 (exact)
  SegmentBvh bvh;
  bvh.build(s.view());
  std::vector<Proximity> got;
  bvh.within(p.view(), 0.0, got);
  ASSERT_EQ(got.size(), 5u);
  const std::size_t pt[] = {0, 1, 2, 3, 5}, sg[] = {0, 1, 2, 0, 3};
  const double tt[] = {0.5, 0.75, 0.0, 1.0, 0.5};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(got[k].point, pt[k]);
    EXPECT_EQ(got[k].segment, sg[k]);
    EXPECT_EQ(got[k].distance, 0.0);
    EXPECT_EQ(got[k].t, tt[k]);
  }
  // The zero-length segment is a point: within 0.5 of point 4 exactly, not within 0.4999.
  bvh.within(PointsView{p.x.data() + 4, p.y.data() + 4, p.z.data() + 4, 1}, 0.5, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].segment, 2u);
  EXPECT_EQ(got[0].distance, 0.5);
  EXPECT_EQ(got[0].t, 0.0);
  bvh.within(PointsView{p.x.data() + 4, p.y.data() + 4, p.z.data() + 4, 1}, 0.4999, got);
  EXPECT_TRUE(got.empty());
  // Inflation: segment 2 inflated by 0.5 is found with R = 0.
  const double r[] = {0.0, 0.0, 0.5, 0.0};
  bvh.build(s.view(), r);
  bvh.within(PointsView{p.x.data() + 4, p.y.data() + 4, p.z.data() + 4, 1}, 0.0, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].segment, 2u);
}

TEST(Proximity, RadiiAtTheScaleOfFloatRounding) {
  // The BVH is single precision (ulp 7.5e-9 at 0.1): points 0.999 R and 1.001 R from segments
  // whose coordinates are not floats, for R down to 1e-9, must be decided in double (found /
  // not found), whatever the float rounding of the point and of the boxes.
  Segs s;
  s.add(0.1, 0.3, 0.7, 0.1, 0.3, 0.9);           // along z at x = 0.1, y = 0.3
  s.add(-0.7, 0.1, 0.2, -0.3, 0.1 + 1e-9, 0.2);  // nearly along x
  SegmentBvh bvh;
  bvh.build(s.view());
  std::size_t checked = 0;
  for (double R : {1e-9, 3e-9, 1e-8, 3e-8, 1e-7}) {
    for (double f : {0.999, 1.001}) {
      for (double side : {-1.0, 1.0}) {
        Pts p;
        p.add(0.1 + side * f * R, 0.3, 0.8);
        p.add(0.1, 0.3 + side * f * R, 0.71);
        p.add(-0.5, 0.1 + 0.5e-9 + side * f * R, 0.2);
        std::vector<Proximity> got;
        bvh.within(p.view(), R, got);
        EXPECT_EQ(got.size(), f < 1.0 ? 3u : 0u) << "R " << R << " f " << f << " side " << side;
        for (const Proximity& x : got) EXPECT_NEAR(x.distance, f * R, 1e-3 * R);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 20u);
}

TEST(Proximity, EmptyInputs) {
  const Segs s = soup(50, 9);
  Pts p;
  p.add(0.0, 0.0, 0.0);
  SegmentBvh bvh;
  std::vector<Proximity> got{{1, 2, 3.0, 0.5}};  // cleared by every call
  bvh.within(p.view(), 10.0, got);               // nothing built yet: no segments
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(bvh.size(), 0u);
  bvh.build(s.view());
  bvh.within(PointsView{}, 10.0, got);
  EXPECT_TRUE(got.empty());
  bvh.within(p.view(), 10.0, got);
  EXPECT_EQ(got.size(), s.n());
  bvh.build(SegmentsView{});
  bvh.within(p.view(), 10.0, got);
  EXPECT_TRUE(got.empty());
  bvh.refit(SegmentsView{});  // same count (0)
  std::vector<Crossing> xs{{}};
  const double n[3] = {0.0, 0.0, 1.0};
  bvh.crossings(s.view(), n, xs);
  EXPECT_TRUE(xs.empty());
  bvh.build(s.view());
  bvh.crossings(SegmentsView{}, n, xs);
  EXPECT_TRUE(xs.empty());
}

TEST(Proximity, WithinMatchesBruteForceOnHelix) {
  Tally tally;
  const HelixParams h;
  for (double inflation : {0.0, 0.5}) {
    const Segs s = helix(h, inflation);
    ASSERT_EQ(s.n(), 576u);
    const Pts p = wake_points(s, 400, 7);
    SegmentBvh bvh;
    bvh.build(s.view(), s.r.data());
    for (double R : {0.0, 0.02, 0.1, 0.3}) {
      std::vector<Proximity> got;
      bvh.within(p.view(), R, got);
      expect_within_equal(got, s, true, p, R, tally, "helix R " + std::to_string(R));
      if (R == 0.0 && inflation == 0.0) {
        // Every node is on its two adjoining segments (one at a wake end), at distance 0.
        std::size_t on = 0;
        for (const Proximity& x : got) on += x.point < s.n() && x.distance == 0.0;
        EXPECT_GE(on, 2 * s.n() - 4);
      }
    }
  }
  std::printf("  helix: %zu pairs equal to brute force, %zu borderline\n", tally.pairs,
              tally.borderline);
  EXPECT_GT(tally.pairs, 20000u);
  EXPECT_LE(tally.borderline, 20u);
}

bool same(const std::vector<Proximity>& a, const std::vector<Proximity>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].point != b[k].point || a[k].segment != b[k].segment ||
        a[k].distance != b[k].distance || a[k].t != b[k].t) {
      return false;
    }
  }
  return true;
}

TEST(Proximity, RefitEqualsFreshBuild) {
  HelixParams h0;
  HelixParams h1 = h0;  // the wake contracted further and descended faster
  h1.r_inf = 0.6;
  h1.decay = 0.4;
  h1.descent = 0.05;
  HelixParams h2 = h0;  // and a large motion: expanded and rising
  h2.r_inf = 1.3;
  h2.descent = -0.03;
  const Segs s0 = helix(h0, 0.25), s1 = helix(h1, 0.25), s2 = helix(h2, 0.1);
  const Pts p = wake_points(s0, 500, 11);
  SegmentBvh refitted;
  refitted.build(s0.view(), s0.r.data());
  Tally tally;
  for (const Segs* s : {&s1, &s2, &s0, &s1}) {
    refitted.refit(s->view(), s->r.data());
    SegmentBvh fresh;
    fresh.build(s->view(), s->r.data());
    for (double R : {0.0, 0.05, 0.2}) {
      std::vector<Proximity> a, b;
      refitted.within(p.view(), R, a);
      fresh.within(p.view(), R, b);
      EXPECT_TRUE(same(a, b)) << "refit != build, R " << R;
      expect_within_equal(a, *s, true, p, R, tally, "refit R " + std::to_string(R));
    }
  }
  std::printf("  refit: %zu pairs equal to brute force, %zu borderline\n", tally.pairs,
              tally.borderline);
  EXPECT_GT(tally.pairs, 1000u);
}

// ---------------------------------------------------------------------------------------------
// crossings()

double wrap(double a) {  // into (-pi, pi]
  while (a <= -kPi) a += 2.0 * kPi;
  while (a > kPi) a -= 2.0 * kPi;
  return a;
}

TEST(Proximity, CrossingsOfRadialLineWithHelixClosedForm) {
  // The radial line c = 0 -> d = L (cos phi, sin phi, z_b) against the contracting helix
  // projected on the z-plane. It crosses each blade's vortex once per turn, on the segment
  // whose end azimuths bracket phi. Closed form for segment A -> B (polar r_A, th_A, r_B,
  // th_B, th_A > phi > th_B): the point A + t (B - A) on the ray has
  //   t = r_A sin(th_A - phi) / (r_A sin(th_A - phi) - r_B sin(th_B - phi)),
  // s = |A + t (B - A)|_xy / L, miss = z_A + t (z_B - z_A) - s z_b, angle = the azimuth of
  // B - A minus phi. Tolerance 1e-12: the trigonometric and the linear-algebra forms each
  // round to ~1e-15 and the conditioning is ~1 / sin(10 deg) ~ 6.
  const HelixParams h;
  const Segs s = helix(h, 0.0);
  SegmentBvh bvh;
  bvh.build(s.view());
  const double n[3] = {0.0, 0.0, 1.0};
  const double L = 1.2, zb = 0.02;  // the blade line rises to zb at its tip (coning)
  const int k_max = 144;
  const double dw = 10.0 * kPi / 180.0;
  std::size_t checked = 0;
  for (double phi_deg : {3.0, 47.5, 91.0, 200.25, 333.3}) {
    const double phi = phi_deg * kPi / 180.0;
    Segs q;
    q.add(0.0, 0.0, 0.0, L * std::cos(phi), L * std::sin(phi), zb);
    std::vector<Crossing> got;
    bvh.crossings(q.view(), n, got);
    ASSERT_EQ(got.size(), 16u) << "phi " << phi_deg;  // 4 blades x 4 turns
    for (const Crossing& x : got) {
      const int b = static_cast<int>(x.segment) / k_max, k = static_cast<int>(x.segment) % k_max;
      const double th0 = 2.0 * kPi * b / h.blades;
      const double wa = k * dw, wb = (k + 1) * dw;
      // The azimuth of A in (phi, phi + 2 pi]; the segment brackets phi when B is below it.
      double tha = phi + std::fmod(th0 - wa - phi, 2.0 * kPi);
      if (tha <= phi) tha += 2.0 * kPi;
      const double thb = tha - dw;
      ASSERT_TRUE(tha > phi && phi > thb) << "segment " << x.segment << " does not bracket phi";
      const double ra = helix_radius(h, wa), rb = helix_radius(h, wb);
      const double ca = ra * std::sin(tha - phi), cb = rb * std::sin(thb - phi);
      const double t = ca / (ca - cb);
      const double ax = ra * std::cos(tha), ay = ra * std::sin(tha);
      const double bx = rb * std::cos(thb), by = rb * std::sin(thb);
      const double px = ax + t * (bx - ax), py = ay + t * (by - ay);
      const double sq = std::hypot(px, py) / L;
      const double miss = (-h.descent * wa + t * (-h.descent * (wb - wa))) - sq * zb;
      const double angle = wrap(std::atan2(by - ay, bx - ax) - phi);
      EXPECT_NEAR(x.t, t, 1e-12);
      EXPECT_NEAR(x.s, sq, 1e-12);
      EXPECT_NEAR(x.miss, miss, 1e-12);
      EXPECT_NEAR(x.angle, angle, 1e-12);
      // A nearly circular vortex crosses a radial line at nearly -90 degrees (it runs clockwise).
      EXPECT_NEAR(x.angle, -kPi / 2.0, 0.2);
      ++checked;
    }
    // One crossing per blade per turn: the 16 segments are distinct in (blade, turn).
    std::vector<int> turns(16, 0);
    for (const Crossing& x : got) {
      const int b = static_cast<int>(x.segment) / k_max, k = static_cast<int>(x.segment) % k_max;
      ++turns[b * 4 + k / 36];
    }
    for (int c : turns) EXPECT_EQ(c, 1);
  }
  EXPECT_EQ(checked, 80u);
  // max_miss keeps only the close passages: the first turns (|miss| <= 0.1 here).
  Segs q;
  q.add(0.0, 0.0, 0.0, L, 0.0, 0.0);
  std::vector<Crossing> all, close;
  bvh.crossings(q.view(), n, all);
  bvh.crossings(q.view(), n, close, 0.1);
  std::size_t expected = 0;
  for (const Crossing& x : all) expected += std::fabs(x.miss) <= 0.1;
  EXPECT_EQ(close.size(), expected);
  EXPECT_GT(expected, 0u);
  EXPECT_LT(expected, all.size());
  for (const Crossing& x : close) EXPECT_LE(std::fabs(x.miss), 0.1);
}

TEST(Proximity, CrossingAtSharedVertexCountsForBothSegments) {
  // A polyline with an exact vertex (1, 0, 0) on the query line y = 0: the end of segment 0
  // and the start of segment 1; both are reported, with t = 1 and t = 0 (inclusive ends).
  Segs s;
  s.add(1.0, 1.0, 0.0, 1.0, 0.0, 0.0);    // 0: direction -y
  s.add(1.0, 0.0, 0.0, 2.0, -1.0, -0.2);  // 1: direction (1, -1)
  s.add(3.0, 1.0, 0.0, 3.0, 2.0, 0.0);    // 2: off the line
  SegmentBvh bvh;
  bvh.build(s.view());
  Segs q;
  q.add(0.0, 0.0, 0.5, 2.0, 0.0, 0.5);
  const double n[3] = {0.0, 0.0, 2.0};  // any length
  std::vector<Crossing> got;
  bvh.crossings(q.view(), n, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].segment, 0u);
  EXPECT_EQ(got[0].t, 1.0);
  EXPECT_EQ(got[1].segment, 1u);
  EXPECT_EQ(got[1].t, 0.0);
  for (const Crossing& x : got) {
    EXPECT_EQ(x.query, 0u);
    EXPECT_EQ(x.s, 0.5);
    EXPECT_EQ(x.miss, -0.5);  // the vortex passes 0.5 below the line
  }
  EXPECT_NEAR(got[0].angle, -kPi / 2.0, 1e-15);
  EXPECT_NEAR(got[1].angle, -kPi / 4.0, 1e-15);
}

// Brute force crossings in 3-D vector form: P(x) = x - (x.n^) n^, den = (e x f).n^.
struct Vec {
  double x, y, z;
};
Vec sub(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec perp(Vec a, Vec n) {
  const double h = dot(a, n);
  return {a.x - h * n.x, a.y - h * n.y, a.z - h * n.z};
}

struct RefCrossing {
  Crossing c;
  double cond;  // |e||f| / |den|: conditioning of s and t
};

std::vector<RefCrossing> brute_crossings(const Segs& q, const Segs& s, Vec n, double max_miss,
                                         std::size_t& borderline_pairs) {
  const double len = std::sqrt(dot(n, n));
  n = {n.x / len, n.y / len, n.z / len};
  std::vector<RefCrossing> out;
  for (std::size_t i = 0; i < q.n(); ++i) {
    const Vec c{q.ax[i], q.ay[i], q.az[i]}, d{q.bx[i], q.by[i], q.bz[i]};
    for (std::size_t j = 0; j < s.n(); ++j) {
      const Vec a{s.ax[j], s.ay[j], s.az[j]}, b{s.bx[j], s.by[j], s.bz[j]};
      const Vec e = perp(sub(d, c), n), f = perp(sub(b, a), n), w = perp(sub(a, c), n);
      const double den = dot(cross(e, f), n);
      if (den == 0.0) continue;
      const double sp = dot(cross(w, f), n) / den, tp = dot(cross(w, e), n) / den;
      const double cond = std::sqrt(dot(e, e) * dot(f, f)) / std::fabs(den);
      const double tol = kBand * (1.0 + cond);
      if (std::fabs(sp) <= tol || std::fabs(sp - 1.0) <= tol || std::fabs(tp) <= tol ||
          std::fabs(tp - 1.0) <= tol) {
        ++borderline_pairs;
      }
      if (sp < 0.0 || sp > 1.0 || tp < 0.0 || tp > 1.0) continue;
      const double miss =
          dot(sub({a.x + tp * (b.x - a.x), a.y + tp * (b.y - a.y), a.z + tp * (b.z - a.z)},
                  {c.x + sp * (d.x - c.x), c.y + sp * (d.y - c.y), c.z + sp * (d.z - c.z)}),
              n);
      if (std::fabs(miss) > max_miss) continue;
      out.push_back({{i, j, sp, tp, miss, std::atan2(den, dot(e, f))}, cond});
    }
  }
  return out;
}

void expect_crossings_equal(const std::vector<Crossing>& got, const Segs& q, const Segs& s, Vec n,
                            double max_miss, std::size_t& matched, const std::string& label) {
  std::size_t borderline = 0;
  const std::vector<RefCrossing> ref = brute_crossings(q, s, n, max_miss, borderline);
  // The random geometries below stay off the boundaries (checked: no borderline pair), so the
  // sets must be equal exactly.
  ASSERT_EQ(borderline, 0u) << label;
  ASSERT_EQ(got.size(), ref.size()) << label;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const Crossing& g = got[k];
    const Crossing& r = ref[k].c;
    ASSERT_EQ(g.query, r.query) << label;
    ASSERT_EQ(g.segment, r.segment) << label;
    // s, t, miss: ~10 ulps times the conditioning; angle likewise.
    const double tol = 1e-14 * (1.0 + ref[k].cond) * 10.0;
    EXPECT_NEAR(g.s, r.s, tol) << label;
    EXPECT_NEAR(g.t, r.t, tol) << label;
    EXPECT_NEAR(g.miss, r.miss, tol) << label;
    EXPECT_NEAR(g.angle, r.angle, tol) << label;
  }
  matched += got.size();
}

TEST(Proximity, CrossingsMatchBruteForce) {
  std::size_t matched = 0;
  const HelixParams h;
  const Segs wake = helix(h, 0.0);
  SegmentBvh bvh;
  bvh.build(wake.view());
  // Blade lines (root 0.2 to tip 1.0, coned) at 72 azimuths x 4 blades, on the disk plane and
  // on a tilted tip-path plane.
  Segs blades;
  for (int a = 0; a < 72; ++a) {
    for (int b = 0; b < 4; ++b) {
      const double psi = (a * 5.0 + 0.37) * kPi / 180.0 + b * kPi / 2.0;
      blades.add(0.2 * std::cos(psi), 0.2 * std::sin(psi), 0.004, std::cos(psi), std::sin(psi),
                 0.02);
    }
  }
  for (const Vec n : {Vec{0.0, 0.0, 1.0}, Vec{0.08, -0.05, 1.0}, Vec{0.0, 0.0, -3.0}}) {
    std::vector<Crossing> got;
    bvh.crossings(blades.view(), &n.x, got);
    expect_crossings_equal(got, blades, wake, n, std::numeric_limits<double>::infinity(), matched,
                           "blades");
    bvh.crossings(blades.view(), &n.x, got, 0.05);
    expect_crossings_equal(got, blades, wake, n, 0.05, matched, "blades, max_miss");
  }
  // Random segment soups against random lines, arbitrary normals.
  for (unsigned seed : {21u, 22u}) {
    const Segs s = soup(400, seed);
    const Segs q = soup(60, seed + 50);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Segs lines;  // longer lines than the soup's segments
    for (std::size_t i = 0; i < q.n(); ++i) {
      lines.add(q.ax[i], q.ay[i], q.az[i], q.ax[i] + u(rng), q.ay[i] + u(rng), q.az[i] + u(rng));
    }
    bvh.build(s.view());
    const Vec n{u(rng), u(rng), u(rng)};
    std::vector<Crossing> got;
    bvh.crossings(lines.view(), &n.x, got);
    expect_crossings_equal(got, lines, s, n, std::numeric_limits<double>::infinity(), matched,
                           "soup " + std::to_string(seed));
  }
  std::printf("  crossings: %zu equal to brute force\n", matched);
  EXPECT_GT(matched, 3000u);
}

TEST(Proximity, ParallelAndDegenerateProjectionsAreNotCrossings) {
  Segs s;
  s.add(0.0, 0.0, 0.0, 1.0, 0.0, 0.0);    // 0: along x
  s.add(0.5, -1.0, 0.0, 0.5, -1.0, 0.0);  // 1: zero length
  s.add(0.5, 0.5, -1.0, 0.5, 0.5, 1.0);   // 2: along the normal (projects to a point)
  s.add(0.25, 1.0, 0.3, 0.75, 1.0, 0.3);  // 3: parallel to the query
  SegmentBvh bvh;
  bvh.build(s.view());
  const double n[3] = {0.0, 0.0, 1.0};
  Segs q;
  q.add(0.0, 0.0, 0.1, 1.0, 0.0, 0.1);   // collinear with segment 0 in projection
  q.add(0.5, -2.0, 0.0, 0.5, 2.0, 0.0);  // crosses 0 only (1 and 2 degenerate, on the line)
  q.add(0.2, 0.2, -1.0, 0.2, 0.2, 1.0);  // along the normal: no crossing
  std::vector<Crossing> got;
  bvh.crossings(q.view(), n, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].query, 1u);
  EXPECT_EQ(got[0].segment, 0u);
  EXPECT_EQ(got[0].s, 0.5);
  EXPECT_EQ(got[0].t, 0.5);
  EXPECT_EQ(got[0].miss, 0.0);
  EXPECT_NEAR(got[0].angle, -kPi / 2.0, 1e-15);
  EXPECT_EQ(got[1].query, 1u);
  EXPECT_EQ(got[1].segment, 3u);
  EXPECT_EQ(got[1].miss, 0.3);
}

// ---------------------------------------------------------------------------------------------
// Input checks and threads.

template <class F>
void expect_invalid(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not name " << needle;
  }
}

TEST(Proximity, BadInputThrowsNamingTheArgument) {
  Segs s = soup(20, 5);
  SegmentBvh bvh;
  bvh.build(s.view(), s.r.data());
  Pts p;
  p.add(0.0, 0.0, 0.0);
  std::vector<Proximity> out;
  std::vector<Crossing> xs;
  const double n[3] = {0.0, 0.0, 1.0};

  Segs bad = s;
  bad.bx[3] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { bvh.build(bad.view()); }, "segments.bx[3]");
  expect_invalid([&] { bvh.refit(bad.view()); }, "segments.bx[3]");
  bad = s;
  bad.az[0] = std::numeric_limits<double>::infinity();
  expect_invalid([&] { bvh.build(bad.view()); }, "segments.az[0]");
  bad = s;
  bad.ay[1] = 1e20;  // beyond what the float BVH holds
  expect_invalid([&] { bvh.build(bad.view()); }, "segments.ay[1]");
  SegmentsView nullv = s.view();
  nullv.by = nullptr;
  expect_invalid([&] { bvh.build(nullv); }, "segments.by");

  std::vector<double> r = s.r;
  r[2] = -0.1;
  expect_invalid([&] { bvh.build(s.view(), r.data()); }, "radius[2]");
  r[2] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { bvh.refit(s.view(), r.data()); }, "radius[2]");

  // Mismatched sizes: refit with another count.
  SegmentsView fewer = s.view();
  fewer.n = 19;
  expect_invalid([&] { bvh.refit(fewer); }, "segments.n");

  Pts bp = p;
  bp.z[0] = std::numeric_limits<double>::infinity();
  expect_invalid([&] { bvh.within(bp.view(), 0.1, out); }, "points.z[0]");
  PointsView pnull = p.view();
  pnull.y = nullptr;
  expect_invalid([&] { bvh.within(pnull, 0.1, out); }, "points.y");
  expect_invalid([&] { bvh.within(p.view(), -1.0, out); }, "radius_query");
  expect_invalid([&] { bvh.within(p.view(), std::numeric_limits<double>::quiet_NaN(), out); },
                 "radius_query");
  expect_invalid([&] { bvh.within(p.view(), 0.1, out, -1); }, "threads");

  const double zero[3] = {0.0, 0.0, 0.0};
  const double nan_n[3] = {0.0, std::numeric_limits<double>::quiet_NaN(), 1.0};
  expect_invalid([&] { bvh.crossings(s.view(), zero, xs); }, "normal");
  expect_invalid([&] { bvh.crossings(s.view(), nan_n, xs); }, "normal[1]");
  expect_invalid([&] { bvh.crossings(s.view(), nullptr, xs); }, "normal");
  bad = s;
  bad.ax[4] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { bvh.crossings(bad.view(), n, xs); }, "queries.ax[4]");
  expect_invalid([&] { bvh.crossings(s.view(), n, xs, -1.0); }, "max_miss");
  expect_invalid([&] { bvh.crossings(s.view(), n, xs, 1.0, -2); }, "threads");

  // A failed build or refit check leaves the object as it was.
  EXPECT_EQ(bvh.size(), s.n());
  bvh.within(p.view(), 10.0, out);
  EXPECT_EQ(out.size(), s.n());
}

TEST(Proximity, ResultsIndependentOfThreadCount) {
  const Segs s = helix(HelixParams{}, 0.3);
  const Pts p = wake_points(s, 3000, 3);  // ~56 tiles of points
  SegmentBvh bvh;
  bvh.build(s.view(), s.r.data());
  std::vector<Proximity> one, two, all;
  bvh.within(p.view(), 0.1, one, 1);
  bvh.within(p.view(), 0.1, two, 2);
  bvh.within(p.view(), 0.1, all, 0);
  EXPECT_GT(one.size(), 1000u);
  EXPECT_TRUE(same(one, two));
  EXPECT_TRUE(same(one, all));

  Segs lines;
  for (int a = 0; a < 360; ++a) {
    const double psi = (a + 0.5) * kPi / 180.0;
    lines.add(0.0, 0.0, 0.0, 1.1 * std::cos(psi), 1.1 * std::sin(psi), 0.0);
  }
  const double n[3] = {0.0, 0.0, 1.0};
  std::vector<Crossing> c1, c2, c0;
  bvh.crossings(lines.view(), n, c1, 1e300, 1);
  bvh.crossings(lines.view(), n, c2, 1e300, 2);
  bvh.crossings(lines.view(), n, c0, 1e300, 0);
  ASSERT_EQ(c1.size(), 360u * 16u);
  ASSERT_EQ(c1.size(), c2.size());
  ASSERT_EQ(c1.size(), c0.size());
  for (std::size_t k = 0; k < c1.size(); ++k) {
    for (const auto* c : {&c2, &c0}) {
      EXPECT_EQ(c1[k].query, (*c)[k].query);
      EXPECT_EQ(c1[k].segment, (*c)[k].segment);
      EXPECT_EQ(c1[k].s, (*c)[k].s);
      EXPECT_EQ(c1[k].t, (*c)[k].t);
      EXPECT_EQ(c1[k].miss, (*c)[k].miss);
      EXPECT_EQ(c1[k].angle, (*c)[k].angle);
    }
  }
}

TEST(Proximity, MovedObjectKeepsItsBvh) {
  const Segs s = soup(100, 4);
  SegmentBvh a;
  a.build(s.view());
  SegmentBvh b = std::move(a);
  Pts p;
  p.add(0.0, 0.0, 0.0);
  std::vector<Proximity> out;
  b.within(p.view(), 5.0, out);
  EXPECT_EQ(out.size(), s.n());
}

}  // namespace
}  // namespace rotorcraft::wake_kernels
