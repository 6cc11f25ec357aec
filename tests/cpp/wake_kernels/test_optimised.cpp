// Optimised wake kernels (wake_kernels/nbody.hpp, wake_kernels/influence.hpp) against the scalar
// reference kernels (wake_kernels/reference.hpp): issue 3, must-show 2 (optimised == reference
// to 1e-13 relative in double, 1e-5 in float, for 1 and 2 threads, bitwise identical between
// thread counts) and the input checks of must-show 4.
//
// Error measure. For target i the optimised result v_i is compared with the reference sum
// V_i = sum_j v_ij (v_ij from segment_velocity / segment_linear, summed in index order) as
//     |v_i - V_i| <= tol * S_i,   S_i = sum_j |v_ij|,
// the "magnitude of the sum" in the sense of the round-off bound of a sum: contributions of
// either sign may cancel in V_i, and the round-off of any evaluation of the sum scales with
// S_i, not with |V_i|. A target that gets nothing (S_i = 0: on every line, or no segments)
// must get exactly 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "wake_kernels/influence.hpp"
#include "wake_kernels/nbody.hpp"
#include "wake_kernels/reference.hpp"

namespace rotorcraft::wake_kernels {
namespace {

// Tolerances (issue 3): double, 1e-13 relative to S_i (plus the slack of reference() below for
// terms near a line). The optimised kernel evaluates the same closed form as the reference
// (reference.cpp: c = (b - a) x r1, the cancellation-free D) with a reciprocal square root
// accurate to ~1 ulp and one division, so each term differs by a few ulp (measured max 5e-15
// of S_i on the AVX-512 build); 1e-13 leaves more than an order of magnitude for the sum.
// Float: 1e-5 relative to S_i; u = 6e-8, the tile-centred coordinates are split into high and
// low float parts, so a term's error is ~u |r1| / h near a line (measured max 8e-6 with
// targets 1e-2 of a length from the filaments and no core; the float geometry keeps targets
// at least that far from the lines).
constexpr double kTolDouble = 1e-13;
constexpr double kTolFloat = 1e-5;

const CoreParameters kNone{CoreModel::none, 2.0};
const CoreParameters kSolid{CoreModel::solid_body, 2.0};
const CoreParameters kDistributed{CoreModel::distributed, 2.0};
const CoreParameters kLambOseen{CoreModel::lamb_oseen, 2.0};
CoreParameters vatistas(double n) { return {CoreModel::vatistas, n}; }

std::vector<CoreParameters> all_cores() {
  return {kNone, kSolid, kDistributed, vatistas(2.0), vatistas(3.0), vatistas(1.0), kLambOseen};
}

std::string core_name(const CoreParameters& c) {
  std::string s = to_string(c.model);
  if (c.model == CoreModel::vatistas) s += "(n=" + std::to_string(c.vatistas_exponent) + ")";
  return s;
}

// SoA problem: targets, segments (a, b, gamma_a, gamma_b, core radius).
struct Problem {
  std::vector<double> px, py, pz;
  std::vector<double> ax, ay, az, bx, by, bz, ga, gb, rc;
  std::size_t targets() const { return px.size(); }
  std::size_t segments() const { return ax.size(); }
  void add_target(const Vec3& p) {
    px.push_back(p[0]);
    py.push_back(p[1]);
    pz.push_back(p[2]);
  }
  void add_segment(const Vec3& a, const Vec3& b, double g1, double g2, double r) {
    ax.push_back(a[0]);
    ay.push_back(a[1]);
    az.push_back(a[2]);
    bx.push_back(b[0]);
    by.push_back(b[1]);
    bz.push_back(b[2]);
    ga.push_back(g1);
    gb.push_back(g2);
    rc.push_back(r);
  }
  Vec3 a(std::size_t j) const { return {ax[j], ay[j], az[j]}; }
  Vec3 b(std::size_t j) const { return {bx[j], by[j], bz[j]}; }
  Vec3 p(std::size_t i) const { return {px[i], py[i], pz[i]}; }
};

Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

// A unit vector perpendicular to d.
Vec3 perpendicular(const Vec3& d, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 r{n(rng), n(rng), n(rng)};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double k = (r[0] * d[0] + r[1] * d[1] + r[2] * d[2]) / dd;
  r = {r[0] - k * d[0], r[1] - k * d[1], r[2] - k * d[2]};
  const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  return {r[0] / len, r[1] / len, r[2] / len};
}

// Random segments in [-1, 1]^3 (lengths 0.02 .. 0.3, some zero), circulations in [-1, 1],
// core radii 0 .. 0.05 (some 0); targets: random in the box, plus, for some segments, points
// near the filament (distances `near` times the length from interior points, and near the
// endpoints) and degenerate targets (on the segment, at the endpoints, on its extension).
// Counts are not multiples of the vector width or the tiles, to exercise the padding.
Problem random_problem(std::size_t n_targets, std::size_t n_segments, std::uint64_t seed,
                       const std::vector<double>& near, bool degenerate_targets) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Problem pr;
  for (std::size_t j = 0; j < n_segments; ++j) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    Vec3 d{u(rng), u(rng), u(rng)};
    const double len = 0.02 + 0.28 * u01(rng);
    const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    d = {d[0] * len / dn, d[1] * len / dn, d[2] * len / dn};
    const bool zero_length = j % 37 == 5;
    const Vec3 b = zero_length ? a : Vec3{a[0] + d[0], a[1] + d[1], a[2] + d[2]};
    const double r = (j % 11 == 3) ? 0.0 : 0.05 * u01(rng);
    pr.add_segment(a, b, u(rng), u(rng), r);
  }
  for (std::size_t i = 0; i < n_targets; ++i) pr.add_target({u(rng), u(rng), u(rng)});
  for (std::size_t j = 0; j < n_segments; j += 7) {
    const Vec3 a = pr.a(j), b = pr.b(j);
    const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len == 0.0) continue;
    for (double h : near) {
      const Vec3 e = perpendicular(d, rng);
      const Vec3 m = lerp(a, b, 0.1 + 0.8 * u01(rng));
      pr.add_target({m[0] + h * len * e[0], m[1] + h * len * e[1], m[2] + h * len * e[2]});
      const Vec3 q = lerp(a, b, 1.0 + h);  // near b, beyond it
      pr.add_target({q[0] + h * len * e[0], q[1] + h * len * e[1], q[2] + h * len * e[2]});
    }
    if (degenerate_targets) {  // exactly at the endpoints (r1 or r2 == 0 exactly)
      pr.add_target(a);
      pr.add_target(b);
    }
  }
  return pr;
}

struct Result {
  std::vector<double> x, y, z;
};

Result run(const Problem& pr, bool linear, const CoreParameters& core, Precision precision,
           int threads) {
  Result r;
  const std::size_t n = pr.targets();
  r.x.assign(n, -1.0);
  r.y.assign(n, -1.0);
  r.z.assign(n, -1.0);
  SegmentsView s{pr.ax.data(), pr.ay.data(), pr.az.data(), pr.bx.data(),
                 pr.by.data(), pr.bz.data(), pr.ga.data(), linear ? pr.gb.data() : nullptr,
                 pr.rc.data(), pr.segments()};
  NBodyOptions opt;
  opt.core = core;
  opt.precision = precision;
  opt.threads = threads;
  induced_velocity(PointsView{pr.px.data(), pr.py.data(), pr.pz.data(), n}, s,
                   VelocityView{r.x.data(), r.y.data(), r.z.data(), n}, opt);
  return r;
}

// Distance from p to the line through a, b and the condition number |r1| |L| / |L x r1| of
// the cross product (h = 0 and 1 for a == b).
struct LineGeometry {
  double h2 = 0.0, condition = 1.0;
};
LineGeometry line_geometry(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 l{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 r{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const Vec3 c{l[1] * r[2] - l[2] * r[1], l[2] * r[0] - l[0] * r[2], l[0] * r[1] - l[1] * r[0]};
  const double l2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
  const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  LineGeometry g;
  if (l2 == 0.0 || c2 == 0.0) return g;
  g.h2 = c2 / l2;
  g.condition = std::sqrt(l2 * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) / c2);
  return g;
}

// Reference sums, the scales S_i, and an allowance slack_i for an effect that no evaluation
// order controls (0 for terms well away from the lines):
//  - conditioning: c = L x r1 cancels for targets near the line through a segment, with
//    relative round-off ~eps |r1| |L| / |c| = eps |r1| / h; whether the compiler fuses one or
//    the other product of a cross-product component into a multiply-add (it may differ between
//    the scalar reference and the vector code, and between ISAs) moves the term by that much:
//    slack 4 eps |r1| / h |v_ij|. (On the AVX-512 build both happen to fuse alike; measured
//    errors there stay ~1e-15 of S_i even at h = 1e-8 |L|.)
//  (The reference's Lamb-Oseen factor uses expm1, so it needs no allowance near the axis.)
struct ReferenceSums {
  std::vector<Vec3> v;
  std::vector<double> scale, slack;
};

ReferenceSums reference(const Problem& pr, bool linear, const CoreParameters& core) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  ReferenceSums out;
  out.v.assign(pr.targets(), Vec3{0.0, 0.0, 0.0});
  out.scale.assign(pr.targets(), 0.0);
  out.slack.assign(pr.targets(), 0.0);
  for (std::size_t i = 0; i < pr.targets(); ++i) {
    const Vec3 p = pr.p(i);
    for (std::size_t j = 0; j < pr.segments(); ++j) {
      Vec3 v;
      if (linear) {
        const LinearCoefficients f = segment_linear(p, pr.a(j), pr.b(j), pr.rc[j], core);
        for (int k = 0; k < 3; ++k) v[k] = pr.ga[j] * f.f1[k] + pr.gb[j] * f.f2[k];
      } else {
        v = segment_velocity(p, pr.a(j), pr.b(j), pr.ga[j], pr.rc[j], core);
      }
      for (int k = 0; k < 3; ++k) out.v[i][k] += v[k];
      const double mag = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      out.scale[i] += mag;
      if (mag == 0.0) continue;
      const LineGeometry g = line_geometry(p, pr.a(j), pr.b(j));
      out.slack[i] += mag * 4.0 * eps * g.condition;
    }
  }
  return out;
}

// Largest (|v_i - V_i| - slack_i) / S_i; exact zero required where S_i = 0.
double worst_error(const Result& r, const ReferenceSums& ref, std::size_t* worst_index) {
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.v.size(); ++i) {
    const double ex = r.x[i] - ref.v[i][0], ey = r.y[i] - ref.v[i][1], ez = r.z[i] - ref.v[i][2];
    const double e = std::max(0.0, std::sqrt(ex * ex + ey * ey + ez * ez) - ref.slack[i]);
    EXPECT_TRUE(std::isfinite(r.x[i]) && std::isfinite(r.y[i]) && std::isfinite(r.z[i]))
        << "target " << i;
    double rel;
    if (ref.scale[i] == 0.0) {
      rel = e == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    } else {
      rel = e / ref.scale[i];
    }
    if (!(rel <= worst)) {
      worst = rel;
      if (worst_index) *worst_index = i;
    }
  }
  return worst;
}

bool bitwise_equal(const Result& a, const Result& b) {
  const std::size_t bytes = a.x.size() * sizeof(double);
  return a.x.size() == b.x.size() && std::memcmp(a.x.data(), b.x.data(), bytes) == 0 &&
         std::memcmp(a.y.data(), b.y.data(), bytes) == 0 &&
         std::memcmp(a.z.data(), b.z.data(), bytes) == 0;
}

// ---------------------------------------------------------------------------------------------

// Double: every core model, constant and linear strength, 1 and 2 threads; targets as close
// as 1e-8 of a length to the filaments, degenerate targets and zero-length segments.
TEST(WakeKernelsNBody, DoubleEqualsReferenceAllCoresOneAndTwoThreads) {
  const Problem pr = random_problem(301, 283, 11, {1e-8, 1e-5, 1e-3, 1e-1}, true);
  for (bool linear : {false, true}) {
    for (const CoreParameters& core : all_cores()) {
      const ReferenceSums ref = reference(pr, linear, core);
      const Result r1 = run(pr, linear, core, Precision::float64, 1);
      const Result r2 = run(pr, linear, core, Precision::float64, 2);
      std::size_t at = 0;
      const double e = worst_error(r1, ref, &at);
      EXPECT_LE(e, kTolDouble) << core_name(core) << (linear ? " linear" : " constant")
                               << ", worst target " << at;
      EXPECT_TRUE(bitwise_equal(r1, r2)) << core_name(core) << (linear ? " linear" : "");
    }
  }
}

// The single-point kernel (what production code calls for a few segments at one point) is the
// N-body sum for one target: bitwise equal to induced_velocity for every target, every core
// model, constant and linear strength (283 segments: several of its 64-segment record chunks),
// hence within kTolDouble of the reference like it.
TEST(WakeKernelsNBody, SinglePointEqualsNBodyBitwise) {
  const Problem pr = random_problem(97, 283, 13, {1e-8, 1e-3, 1e-1}, true);
  for (bool linear : {false, true}) {
    for (const CoreParameters& core : all_cores()) {
      const Result r = run(pr, linear, core, Precision::float64, 1);
      const SegmentsView s{pr.ax.data(), pr.ay.data(), pr.az.data(), pr.bx.data(),
                           pr.by.data(), pr.bz.data(), pr.ga.data(),
                           linear ? pr.gb.data() : nullptr, pr.rc.data(), pr.segments()};
      for (std::size_t i = 0; i < pr.targets(); ++i) {
        const Velocity v = induced_velocity_at(pr.px[i], pr.py[i], pr.pz[i], s, core);
        EXPECT_EQ(std::memcmp(&v.x, &r.x[i], sizeof(double)), 0) << core_name(core) << " " << i;
        EXPECT_EQ(std::memcmp(&v.y, &r.y[i], sizeof(double)), 0) << core_name(core) << " " << i;
        EXPECT_EQ(std::memcmp(&v.z, &r.z[i], sizeof(double)), 0) << core_name(core) << " " << i;
      }
    }
  }
  const SegmentsView none{};
  const Velocity zero = induced_velocity_at(0.1, 0.2, 0.3, none, kDistributed);
  EXPECT_EQ(zero.x, 0.0);
  EXPECT_EQ(zero.y, 0.0);
  EXPECT_EQ(zero.z, 0.0);
  SegmentsView bad = none;
  bad.n = 1;  // null arrays for one segment
  EXPECT_THROW(induced_velocity_at(0.0, 0.0, 0.0, bad, kDistributed), std::invalid_argument);
}

// Float arithmetic with double accumulation: 1e-5; targets no closer than 1e-2 of a length
// (see kTolFloat), degenerate targets (exactly on the lines) still give finite values.
TEST(WakeKernelsNBody, FloatEqualsReferenceAllCoresOneAndTwoThreads) {
  const Problem pr = random_problem(301, 283, 12, {1e-2, 1e-1}, true);
  for (bool linear : {false, true}) {
    for (const CoreParameters& core : all_cores()) {
      const ReferenceSums ref = reference(pr, linear, core);
      const Result r1 = run(pr, linear, core, Precision::float32, 1);
      const Result r2 = run(pr, linear, core, Precision::float32, 2);
      std::size_t at = 0;
      const double e = worst_error(r1, ref, &at);
      EXPECT_LE(e, kTolFloat) << core_name(core) << (linear ? " linear" : " constant")
                              << ", worst target " << at;
      EXPECT_TRUE(bitwise_equal(r1, r2)) << core_name(core);
    }
  }
}

// More targets than tiles (several target tiles and source tiles, uneven tails) and the
// default thread count: bitwise equal to 1 and 2 threads, and equal to the reference.
TEST(WakeKernelsNBody, ManyTilesDeterministicForAnyThreadCount) {
  const Problem pr = random_problem(1000, 1100, 13, {1e-2}, false);
  for (Precision prec : {Precision::float64, Precision::float32}) {
    const Result r1 = run(pr, true, kDistributed, prec, 1);
    const Result r2 = run(pr, true, kDistributed, prec, 2);
    const Result r0 = run(pr, true, kDistributed, prec, 0);
    const Result r3 = run(pr, true, kDistributed, prec, 3);
    EXPECT_TRUE(bitwise_equal(r1, r2)) << to_string(prec);
    EXPECT_TRUE(bitwise_equal(r1, r0)) << to_string(prec);
    EXPECT_TRUE(bitwise_equal(r1, r3)) << to_string(prec);
    const double e = worst_error(r1, reference(pr, true, kDistributed), nullptr);
    EXPECT_LE(e, prec == Precision::float64 ? kTolDouble : kTolFloat) << to_string(prec);
  }
}

// Targets exactly on the segments / lines and zero-length segments: exactly 0 from those
// segments (reference: 0), no NaN, in both precisions and for every core.
TEST(WakeKernelsNBody, DegenerateInputsGiveExactZero) {
  // Dyadic coordinates: the targets are exactly on the line in floating point (c == 0).
  Problem pr;
  const Vec3 a{0.125, -0.25, 0.375}, b{0.625, 0.0, -0.125};
  pr.add_segment(a, b, 1.3, -0.4, 0.05);
  pr.add_segment(b, b, 2.0, 2.0, 0.05);  // zero length
  pr.add_segment(a, b, 0.7, 0.7, 0.0);   // no core
  for (double t : {0.0, 1.0, 0.5, 0.25, 2.0, -1.0, 0.75}) pr.add_target(lerp(a, b, t));
  for (Precision prec : {Precision::float64, Precision::float32}) {
    for (const CoreParameters& core : all_cores()) {
      for (bool linear : {false, true}) {
        const Result r = run(pr, linear, core, prec, 1);
        for (std::size_t i = 0; i < pr.targets(); ++i) {
          EXPECT_EQ(r.x[i], 0.0) << core_name(core) << " target " << i;
          EXPECT_EQ(r.y[i], 0.0) << core_name(core) << " target " << i;
          EXPECT_EQ(r.z[i], 0.0) << core_name(core) << " target " << i;
        }
      }
    }
  }
}

// Strided inputs (NumPy (n, 3) rows, stride 3; one core radius, stride 0; gamma (S, 2) rows,
// stride 2) give bitwise the same as the SoA views.
TEST(WakeKernelsNBody, StridedInputsEqualSoA) {
  const Problem pr = random_problem(70, 45, 14, {1e-3}, true);
  const std::size_t n = pr.targets(), m = pr.segments();
  std::vector<double> pts(3 * n), a(3 * m), b(3 * m), g(2 * m), out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    pts[3 * i] = pr.px[i];
    pts[3 * i + 1] = pr.py[i];
    pts[3 * i + 2] = pr.pz[i];
  }
  for (std::size_t j = 0; j < m; ++j) {
    a[3 * j] = pr.ax[j];
    a[3 * j + 1] = pr.ay[j];
    a[3 * j + 2] = pr.az[j];
    b[3 * j] = pr.bx[j];
    b[3 * j + 1] = pr.by[j];
    b[3 * j + 2] = pr.bz[j];
    g[2 * j] = pr.ga[j];
    g[2 * j + 1] = pr.gb[j];
  }
  const double rc = 0.03;
  Problem soa = pr;
  std::fill(soa.rc.begin(), soa.rc.end(), rc);
  for (Precision prec : {Precision::float64, Precision::float32}) {
    PointsView t{{pts.data(), 3}, {pts.data() + 1, 3}, {pts.data() + 2, 3}, n};
    SegmentsView s;
    s.ax = {a.data(), 3};
    s.ay = {a.data() + 1, 3};
    s.az = {a.data() + 2, 3};
    s.bx = {b.data(), 3};
    s.by = {b.data() + 1, 3};
    s.bz = {b.data() + 2, 3};
    s.gamma_a = {g.data(), 2};
    s.gamma_b = {g.data() + 1, 2};
    s.core_radius = {&rc, 0};
    s.n = m;
    NBodyOptions opt;
    opt.precision = prec;
    induced_velocity(t, s, VelocityView{{out.data(), 3}, {out.data() + 1, 3}, {out.data() + 2, 3}, n},
                     opt);
    const Result r = run(soa, true, kDistributed, prec, 1);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(std::memcmp(&out[3 * i], &r.x[i], sizeof(double)), 0) << i;
      EXPECT_EQ(std::memcmp(&out[3 * i + 1], &r.y[i], sizeof(double)), 0) << i;
      EXPECT_EQ(std::memcmp(&out[3 * i + 2], &r.z[i], sizeof(double)), 0) << i;
    }
  }
}

TEST(WakeKernelsNBody, NoSegmentsOrNoTargets) {
  Problem pr;
  pr.add_target({0.0, 0.0, 0.0});
  pr.add_target({1.0, 0.0, 0.0});
  Result r = run(pr, false, kDistributed, Precision::float64, 0);
  EXPECT_EQ(r.x, std::vector<double>(2, 0.0));
  EXPECT_EQ(r.z, std::vector<double>(2, 0.0));
  Problem none;
  none.add_segment({0, 0, 0}, {1, 0, 0}, 1.0, 1.0, 0.1);
  EXPECT_NO_THROW(run(none, false, kDistributed, Precision::float32, 2));
}

// Bad input: std::invalid_argument whose message names the argument.
TEST(WakeKernelsNBody, BadInputThrowsNamingTheArgument) {
  Problem pr = random_problem(5, 4, 15, {}, false);
  auto expect_message = [&](const Problem& p, const NBodyOptions& opt, std::size_t out_n,
                            const std::string& needle) {
    std::vector<double> x(out_n), y(out_n), z(out_n);
    SegmentsView s{p.ax.data(), p.ay.data(), p.az.data(), p.bx.data(), p.by.data(),
                   p.bz.data(), p.ga.data(), nullptr,     p.rc.data(), p.segments()};
    try {
      induced_velocity(PointsView{p.px.data(), p.py.data(), p.pz.data(), p.targets()}, s,
                       VelocityView{x.data(), y.data(), z.data(), out_n}, opt);
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const NBodyOptions ok;
  expect_message(pr, ok, pr.targets() + 1, "output length");
  Problem neg = pr;
  neg.rc[2] = -0.1;
  expect_message(neg, ok, neg.targets(), "core_radius[2]");
  Problem nan_r = pr;
  nan_r.rc[1] = std::numeric_limits<double>::quiet_NaN();
  expect_message(nan_r, ok, nan_r.targets(), "core_radius[1]");
  Problem nan_p = pr;
  nan_p.py[3] = std::numeric_limits<double>::infinity();
  expect_message(nan_p, ok, nan_p.targets(), "targets.y[3]");
  Problem nan_a = pr;
  nan_a.bz[0] = std::numeric_limits<double>::quiet_NaN();
  expect_message(nan_a, ok, nan_a.targets(), "segments.bz");
  Problem nan_g = pr;
  nan_g.ga[3] = std::numeric_limits<double>::quiet_NaN();
  expect_message(nan_g, ok, nan_g.targets(), "gamma_a[3]");
  NBodyOptions bad_threads;
  bad_threads.threads = -2;
  expect_message(pr, bad_threads, pr.targets(), "threads: got -2");
  NBodyOptions bad_n;
  bad_n.core = vatistas(0.5);
  expect_message(pr, bad_n, pr.targets(), "vatistas_exponent");
}

// Lamb-Oseen close to the axis (h from 1e-8 r_c to r_c), where the reference's 1 - exp(-x)
// cancels: the optimised kernel against the same closed form in long double with expm1l,
// to 1e-13 relative to S_i (the terms are then accurate to a few ulp).
TEST(WakeKernelsNBody, LambOseenNearTheAxisMatchesLongDouble) {
  Problem pr;
  const Vec3 a{-0.3, 0.1, 0.2}, b{0.2, -0.1, 0.25};
  pr.add_segment(a, b, 1.1, 0.6, 0.05);
  pr.add_segment(b, {0.4, 0.3, 0.1}, -0.7, 0.9, 0.02);
  std::mt19937_64 rng(31);
  for (double h : {1e-8, 1e-6, 1e-4, 1e-2, 0.2, 1.0}) {
    const Vec3 e = perpendicular({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, rng);
    const Vec3 m = lerp(a, b, 0.37);
    pr.add_target({m[0] + h * 0.05 * e[0], m[1] + h * 0.05 * e[1], m[2] + h * 0.05 * e[2]});
  }
  for (bool linear : {false, true}) {
    const Result r = run(pr, linear, kLambOseen, Precision::float64, 1);
    for (std::size_t i = 0; i < pr.targets(); ++i) {
      std::array<long double, 3> sum{0, 0, 0};
      long double scale = 0;
      for (std::size_t j = 0; j < pr.segments(); ++j) {
        const Vec3 p = pr.p(i), sa = pr.a(j), sb = pr.b(j);
        long double r1[3], r2[3], l[3];
        for (int k = 0; k < 3; ++k) {
          r1[k] = static_cast<long double>(p[k]) - sa[k];
          r2[k] = static_cast<long double>(p[k]) - sb[k];
          l[k] = static_cast<long double>(sb[k]) - sa[k];
        }
        const long double c[3] = {l[1] * r1[2] - l[2] * r1[1], l[2] * r1[0] - l[0] * r1[2],
                                  l[0] * r1[1] - l[1] * r1[0]};
        const long double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        const long double l2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
        const long double n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
        const long double n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
        const long double d = r1[0] * r2[0] + r1[1] * r2[1] + r1[2] * r2[2];
        const long double big_d = d >= 0 ? n1 * n2 + d : c2 / (n1 * n2 - d);
        const long double rc = pr.rc[j];
        const long double factor = -std::expm1(-1.25643L * (c2 / l2) / (rc * rc));
        const long double g1 = pr.ga[j], g2 = linear ? pr.gb[j] : pr.ga[j];
        const long double k =
            (g1 / n1 + g2 / n2) * factor / (4 * std::numbers::pi_v<long double> * big_d);
        for (int q = 0; q < 3; ++q) sum[q] += k * c[q];
        scale += std::abs(k) * std::sqrt(c2);
      }
      const long double ex = r.x[i] - sum[0], ey = r.y[i] - sum[1], ez = r.z[i] - sum[2];
      EXPECT_LE(static_cast<double>(std::sqrt(ex * ex + ey * ey + ez * ez) / scale), kTolDouble)
          << "target " << i << (linear ? " linear" : "");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Influence matrix.

struct InfluenceProblem {
  Problem geometry;  // gamma fields unused
  std::vector<std::int64_t> ia, ib;
  std::vector<double> wa, wb;
  std::size_t unknowns = 0;
};

InfluenceProblem random_influence(std::size_t n_points, std::size_t n_segments,
                                  std::size_t unknowns, std::uint64_t seed) {
  InfluenceProblem ip;
  ip.geometry = random_problem(n_points, n_segments, seed, {1e-6, 1e-2}, true);
  ip.unknowns = unknowns;
  std::mt19937_64 rng(seed + 1);
  std::uniform_int_distribution<std::int64_t> idx(0, static_cast<std::int64_t>(unknowns) - 1);
  std::uniform_real_distribution<double> w(-1.5, 1.5);
  for (std::size_t j = 0; j < n_segments; ++j) {
    ip.ia.push_back(idx(rng));
    ip.ib.push_back(j % 5 == 0 ? ip.ia.back() : idx(rng));  // some segments on one unknown
    ip.wa.push_back(w(rng));
    ip.wb.push_back(w(rng));
  }
  return ip;
}

std::vector<double> run_influence(const InfluenceProblem& ip, const CoreParameters& core,
                                  int threads) {
  const Problem& g = ip.geometry;
  std::vector<double> c(3 * g.targets() * ip.unknowns, -7.0);
  SegmentsView s;
  SegmentUnknowns u;
  s.ax = {g.ax.data(), 1};
  s.ay = {g.ay.data(), 1};
  s.az = {g.az.data(), 1};
  s.bx = {g.bx.data(), 1};
  s.by = {g.by.data(), 1};
  s.bz = {g.bz.data(), 1};
  s.core_radius = {g.rc.data(), 1};
  u.start_index = ip.ia.data();
  u.end_index = ip.ib.data();
  u.start_weight = {ip.wa.data(), 1};
  u.end_weight = {ip.wb.data(), 1};
  s.n = g.segments();
  PointsView t{{g.px.data(), 1}, {g.py.data(), 1}, {g.pz.data(), 1}, g.targets()};
  InfluenceOptions opt;
  opt.core = core;
  opt.threads = threads;
  influence_matrix(t, s, u, ip.unknowns, c.data(), opt);
  return c;
}

// C Gamma equals the direct linear-strength evaluation with Gamma_a = w_a Gamma[i_a],
// Gamma_b = w_b Gamma[i_b], and the reference; C is bitwise the same for 1 and 2 threads.
// Tolerance: the matrix-vector product regroups the sum by unknown, so compare both with the
// reference at kTolDouble relative to S_i.
TEST(WakeKernelsInfluence, MatrixTimesGammaEqualsDirectEvaluation) {
  for (const CoreParameters& core : all_cores()) {
    const InfluenceProblem ip = random_influence(77, 150, 9, 21);
    const std::vector<double> c1 = run_influence(ip, core, 1);
    const std::vector<double> c2 = run_influence(ip, core, 2);
    ASSERT_EQ(c1.size(), c2.size());
    EXPECT_EQ(std::memcmp(c1.data(), c2.data(), c1.size() * sizeof(double)), 0) << core_name(core);

    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> gamma(ip.unknowns);
    for (double& x : gamma) x = u(rng);
    Problem direct = ip.geometry;
    for (std::size_t j = 0; j < direct.segments(); ++j) {
      direct.ga[j] = ip.wa[j] * gamma[static_cast<std::size_t>(ip.ia[j])];
      direct.gb[j] = ip.wb[j] * gamma[static_cast<std::size_t>(ip.ib[j])];
    }
    const ReferenceSums ref = reference(direct, true, core);
    const Result nb = run(direct, true, core, Precision::float64, 1);
    Result cg;
    const std::size_t n = direct.targets(), nu = ip.unknowns;
    cg.x.assign(n, 0.0);
    cg.y.assign(n, 0.0);
    cg.z.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < nu; ++k) {
        cg.x[i] += c1[(3 * i + 0) * nu + k] * gamma[k];
        cg.y[i] += c1[(3 * i + 1) * nu + k] * gamma[k];
        cg.z[i] += c1[(3 * i + 2) * nu + k] * gamma[k];
      }
    }
    std::size_t at = 0;
    EXPECT_LE(worst_error(cg, ref, &at), kTolDouble) << core_name(core) << " target " << at;
    EXPECT_LE(worst_error(nb, ref, &at), kTolDouble) << core_name(core) << " target " << at;
  }
}

// Columns against the reference coefficients directly: C[3p+k][i] = sum over segments of
// w_a f1 (i_a = i) + w_b f2 (i_b = i).
TEST(WakeKernelsInfluence, ColumnsEqualReferenceCoefficients) {
  const InfluenceProblem ip = random_influence(19, 40, 6, 22);
  const std::vector<double> c = run_influence(ip, kDistributed, 0);
  const Problem& g = ip.geometry;
  const std::size_t nu = ip.unknowns;
  for (std::size_t i = 0; i < g.targets(); ++i) {
    // Per column: the scale S (sum of |term|) and the conditioning slack of reference().
    std::vector<double> expect(3 * nu, 0.0), scale(nu, 0.0), slack(nu, 0.0);
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (std::size_t j = 0; j < g.segments(); ++j) {
      const LinearCoefficients f = segment_linear(g.p(i), g.a(j), g.b(j), g.rc[j], kDistributed);
      const auto ia = static_cast<std::size_t>(ip.ia[j]), ib = static_cast<std::size_t>(ip.ib[j]);
      for (int k = 0; k < 3; ++k) {
        expect[3 * ia + k] += ip.wa[j] * f.f1[k];
        expect[3 * ib + k] += ip.wb[j] * f.f2[k];
      }
      const double m1 =
          std::abs(ip.wa[j]) * std::sqrt(f.f1[0] * f.f1[0] + f.f1[1] * f.f1[1] + f.f1[2] * f.f1[2]);
      const double m2 =
          std::abs(ip.wb[j]) * std::sqrt(f.f2[0] * f.f2[0] + f.f2[1] * f.f2[1] + f.f2[2] * f.f2[2]);
      const double cond = line_geometry(g.p(i), g.a(j), g.b(j)).condition;
      scale[ia] += m1;
      scale[ib] += m2;
      slack[ia] += 4.0 * eps * cond * m1;
      slack[ib] += 4.0 * eps * cond * m2;
    }
    for (std::size_t u = 0; u < nu; ++u) {
      for (int k = 0; k < 3; ++k) {
        const double got = c[(3 * i + k) * nu + u];
        EXPECT_LE(std::abs(got - expect[3 * u + k]), kTolDouble * scale[u] + slack[u])
            << "point " << i << " component " << k << " unknown " << u;
      }
    }
  }
}

TEST(WakeKernelsInfluence, BadIndicesAndWeightsThrow) {
  InfluenceProblem ip = random_influence(5, 6, 3, 23);
  ip.ib[4] = 3;  // == unknowns
  try {
    run_influence(ip, kDistributed, 1);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("end_index[4]: got 3"), std::string::npos) << e.what();
  }
  ip = random_influence(5, 6, 3, 23);
  ip.ia[0] = -1;
  EXPECT_THROW(run_influence(ip, kDistributed, 1), std::invalid_argument);
  ip = random_influence(5, 6, 3, 23);
  ip.wa[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(run_influence(ip, kDistributed, 1), std::invalid_argument);
  ip = random_influence(5, 6, 3, 23);
  ip.geometry.rc[1] = -1.0;
  EXPECT_THROW(run_influence(ip, kDistributed, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rotorcraft::wake_kernels
