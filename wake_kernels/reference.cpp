// Plain scalar reference kernels (the test oracle). Derivations of every formula here:
// docs/theory/vortex-elements.md; the seed reference is Part I section 3.1.
#include "wake_kernels/reference.hpp"

#include "base/gauss_legendre.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace rotorcraft::wake_kernels {
namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// ---------------------------------------------------------------------------------------------
// Line segment.

// What every segment kernel needs: c / D with c = r1 x r2 and D = |r1||r2| + r1.r2, the two
// distances and h^2. `on_line` is set when c vanishes in floating point (zero length, or p on
// the infinite line through the segment, endpoints included); the kernels then return 0.
struct SegmentGeometry {
  Vec3 c_over_d{};
  double n1 = 0.0, n2 = 0.0, h2 = 0.0;
  bool on_line = true;
};

SegmentGeometry segment_geometry(const Vec3& p, const Vec3& a, const Vec3& b) {
  SegmentGeometry g;
  const Vec3 r1 = p - a;
  const Vec3 r2 = p - b;
  const Vec3 d = b - a;
  // r1 x r2 = r1 x (r1 - d) = d x r1 exactly; d x r1 does not suffer the cancellation of the
  // direct product when r1 ~ r2 (p far away compared with the length).
  const Vec3 c = cross(d, r1);
  const double c2 = dot(c, c);
  const double l2 = dot(d, d);
  g.n1 = norm(r1);
  g.n2 = norm(r2);
  // p at an endpoint is on the line; test it separately because with fused multiply-adds
  // (-march=native contracts a*b - c*d) d x r1 need not round to exactly 0 when r1 == d.
  if (c2 == 0.0 || l2 == 0.0 || g.n1 == 0.0 || g.n2 == 0.0) return g;
  g.on_line = false;
  const double r12 = dot(r1, r2);
  // D = |r1||r2| + r1.r2 -> 0 for p close to the segment itself (r1, r2 antiparallel); there
  // (r1.r2 < 0) use the identity (|r1||r2| + r1.r2)(|r1||r2| - r1.r2) = |r1 x r2|^2, in which
  // nothing cancels. For r1.r2 >= 0 the direct sum has no cancellation either.
  const double big_d = r12 >= 0.0 ? g.n1 * g.n2 + r12 : c2 / (g.n1 * g.n2 - r12);
  // c / D before any core factor: |c| / D ~ 1/h stays representable even where 1 / D ~ 1/h^2
  // would overflow.
  g.c_over_d = {c[0] / big_d, c[1] / big_d, c[2] / big_d};
  g.h2 = c2 / l2;  // |d x r1| = |d| h
  return g;
}

// ---------------------------------------------------------------------------------------------
// Rectangular sheet, local frame (x trailed, y shed, z normal; origin at corner c1).

// ln(a0 + R(a0)) - ln(a1 + R(a1)), R(a) = sqrt(a^2 + rho2), a0 < a1: one row (or column) of the
// double difference of the antiderivative -ln(a + R). For a < 0, a + R = rho2 / (R - a)
// (no cancellation); the ln(rho2) parts of two negative-a corners cancel analytically, which
// keeps the extension of an edge line finite. ln(rho2) survives only when a0 < 0 <= a1 (the
// point alongside the edge): the logarithmic edge singularity, rho = distance to the edge line.
// rho2 is floored at the smallest normal double so that z * row() stays finite (z * ln z -> 0)
// when that row is multiplied by z = 0.
double log_row(double a0, double a1, double rho2) {
  const double r0 = std::sqrt(a0 * a0 + rho2);
  const double r1 = std::sqrt(a1 * a1 + rho2);
  if (a0 >= 0.0) return std::log((a0 + r0) / (a1 + r1));
  if (a1 <= 0.0) return std::log((r1 - a1) / (r0 - a0));
  const double rho2_safe = std::max(rho2, std::numeric_limits<double>::min());
  return std::log(rho2_safe) - std::log(r0 - a0) - std::log(a1 + r1);
}

// arctan(u w / (z R)): antiderivative of z / R^3 (the solid-angle term). At z = 0 it is 0,
// the mean of the values on the two sides of the sheet.
double atan_corner(double u, double w, double z) {
  if (z == 0.0) return 0.0;
  const double r = std::sqrt(u * u + w * w + z * z);
  const double s = std::atan2(u * w, std::abs(z) * r);
  return z > 0.0 ? s : -s;
}

// The 16-point Gauss-Legendre rule on [-1, 1] of the base layer, computed once (the reference
// allocates nothing per call). Its nodes are increasing; the sums below run over them in
// decreasing order, the order of the rule this file had before it used the shared one, so the
// far-field panel values are unchanged bitwise.
constexpr int kGaussPoints = 16;
const numerics::Quadrature& gauss_rule() {
  static const numerics::Quadrature rule = numerics::gauss_legendre(kGaussPoints, -1.0, 1.0);
  return rule;
}

// Distance from t to the interval [lo, hi] (0 inside).
double outside(double t, double lo, double hi) { return t < lo ? lo - t : (t > hi ? t - hi : 0.0); }

// C1 smoothstep weight of the exact sheet: 0 for d <= e/2, 1 for d >= e.
double sheet_weight(double d, double edge_core) {
  if (d == 0.0) return 0.0;
  if (edge_core <= 0.0) return 1.0;
  const double t = std::clamp((d - 0.5 * edge_core) / (0.5 * edge_core), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Local frame components -> global.
Vec3 to_global(const Vec3& v, const Vec3& ex, const Vec3& ey, const Vec3& ez) {
  return v[0] * ex + v[1] * ey + v[2] * ez;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Vec3 segment_velocity(const Vec3& p, const Vec3& a, const Vec3& b, double gamma, double rc,
                      const CoreParameters& core) {
  const SegmentGeometry g = segment_geometry(p, a, b);
  if (g.on_line) return {0.0, 0.0, 0.0};
  // (|r1| + |r2|) / (|r1||r2|) = 1/|r1| + 1/|r2|: f1 + f2 of the linear kernel.
  const double k = gamma * kInv4Pi * (1.0 / g.n1 + 1.0 / g.n2) * core_factor(core, g.h2, rc * rc);
  return k * g.c_over_d;
}

LinearCoefficients segment_linear(const Vec3& p, const Vec3& a, const Vec3& b, double rc,
                                  const CoreParameters& core) {
  LinearCoefficients out;
  const SegmentGeometry g = segment_geometry(p, a, b);
  if (g.on_line) return out;
  const double k = kInv4Pi * core_factor(core, g.h2, rc * rc);
  out.f1 = (k / g.n1) * g.c_over_d;
  out.f2 = (k / g.n2) * g.c_over_d;
  return out;
}

LinearCoefficients segment_stepped(const Vec3& p, const Vec3& a, const Vec3& b, double rc,
                                   const CoreParameters& core) {
  const Vec3 m = 0.5 * (a + b);
  return {segment_velocity(p, a, m, 1.0, rc, core), segment_velocity(p, m, b, 1.0, rc, core)};
}

namespace detail {

// Closed form (docs/theory/vortex-elements.md, "Rectangular sheet"). With u = x - x', w = y - y'
// over the sheet (x' in [0, lt], y' in [0, ls]) and R^2 = u^2 + w^2 + z^2, the four integrals
//     P0 = int z/R^3,  Qu = int u/R^3,  Qw = int w/R^3,  Quw = int u w/R^3   (du dw)
// are double differences of atan(u w/(z R)), -ln(w + R), -ln(u + R), -R over the corners, and
//     v_t1 = K (0, -((lt - x) P0 + z Qu), (lt - x) Qw + Quw)
//     v_t2 = K (0, -(x P0 - z Qu),        x Qw - Quw)
//     v_s1 = K (-((ls - y) P0 + z Qw), 0, (ls - y) Qu + Quw)
//     v_s3 = K (-(y P0 - z Qw),        0, y Qu - Quw),          K = 1 / (4 pi lt ls).
PanelCoefficients panel_sheet_closed_form(double x, double y, double z, double lt, double ls) {
  const double u0 = x - lt, u1 = x;  // u over the sheet, increasing
  const double w0 = y - ls, w1 = y;
  const double z2 = z * z;
  // Qw = D[-ln(u + R)]: rows w = w1 (+) and w = w0 (-); singular on the side edges y' = 0, ls.
  const double qw = log_row(u0, u1, w1 * w1 + z2) - log_row(u0, u1, w0 * w0 + z2);
  // Qu = D[-ln(w + R)]: columns u = u1 (+), u = u0 (-); singular on the front/rear edges.
  const double qu = log_row(w0, w1, u1 * u1 + z2) - log_row(w0, w1, u0 * u0 + z2);
  const double p0 = atan_corner(u1, w1, z) - atan_corner(u0, w1, z) - atan_corner(u1, w0, z) +
                    atan_corner(u0, w0, z);
  auto big_r = [z2](double u, double w) { return std::sqrt(u * u + w * w + z2); };
  const double quw = -(big_r(u1, w1) - big_r(u0, w1) - big_r(u1, w0) + big_r(u0, w0));
  // z Qu, z Qw: bounded (z ln z -> 0) and exactly 0 in the plane of the sheet.
  const double zqu = z == 0.0 ? 0.0 : z * qu;
  const double zqw = z == 0.0 ? 0.0 : z * qw;
  const double k = kInv4Pi / (lt * ls);
  PanelCoefficients c;
  c.v_t1 = {0.0, -k * ((lt - x) * p0 + zqu), k * ((lt - x) * qw + quw)};
  c.v_t2 = {0.0, -k * (x * p0 - zqu), k * (x * qw - quw)};
  c.v_s1 = {-k * ((ls - y) * p0 + zqw), 0.0, k * ((ls - y) * qu + quw)};
  c.v_s3 = {-k * (y * p0 - zqw), 0.0, k * (y * qu - quw)};
  return c;
}

// Tensor Gauss-Legendre over the sheet of v = (1/4 pi) int omega x r / R^3 dA with the four unit
// vorticity distributions of the four-term form:
//     t1: omega = x^ (lt - x')/(lt ls),  t2: x^ x'/(lt ls),
//     s1: omega = -y^ (ls - y')/(lt ls), s3: -y^ y'/(lt ls).
PanelCoefficients panel_sheet_quadrature(double x, double y, double z, double lt, double ls) {
  const numerics::Quadrature& g = gauss_rule();
  // Node k of the decreasing order (see gauss_rule).
  auto node = [&g](int k) { return g.nodes[kGaussPoints - 1 - k]; };
  auto weight = [&g](int k) { return g.weights[kGaussPoints - 1 - k]; };
  PanelCoefficients c;
  for (int i = 0; i < kGaussPoints; ++i) {
    const double xq = 0.5 * lt * (1.0 + node(i));
    const double u = x - xq;
    for (int j = 0; j < kGaussPoints; ++j) {
      const double yq = 0.5 * ls * (1.0 + node(j));
      const double w = y - yq;
      const double r2 = u * u + w * w + z * z;
      // weight * dA / (4 pi lt ls R^3); dA = (lt/2)(ls/2) w_i w_j.
      const double k = 0.25 * weight(i) * weight(j) * kInv4Pi / (r2 * std::sqrt(r2));
      // x^ x r = (0, -z, w), y^ x r = (z, 0, -u).
      const double kt1 = k * (lt - xq), kt2 = k * xq;
      const double ks1 = -k * (ls - yq), ks3 = -k * yq;
      c.v_t1[1] -= kt1 * z;
      c.v_t1[2] += kt1 * w;
      c.v_t2[1] -= kt2 * z;
      c.v_t2[2] += kt2 * w;
      c.v_s1[0] += ks1 * z;
      c.v_s1[2] -= ks1 * u;
      c.v_s3[0] += ks3 * z;
      c.v_s3[2] -= ks3 * u;
    }
  }
  return c;
}

}  // namespace detail

PanelCoefficients panel(const Vec3& p, const Vec3& c1, const Vec3& c2, const Vec3& c3,
                        const Vec3& c4, double edge_core) {
  const double rc = std::max(edge_core, 0.0);
  const CoreParameters line_core{CoreModel::distributed, 2.0};

  // Line representation of each part (seed: a sheet collapsed to shed and trailed lines in
  // the middle of the panel). Trailed: front-edge midpoint -> rear-edge midpoint carrying
  // (G1 - G3) at the front and (G2 - G4) at the rear. Shed: inner-side midpoint -> outer-side
  // midpoint carrying -(G1 - G2) at the inner and -(G3 - G4) at the outer end.
  const Vec3 m13 = 0.5 * (c1 + c3), m24 = 0.5 * (c2 + c4);
  const Vec3 m12 = 0.5 * (c1 + c2), m34 = 0.5 * (c3 + c4);
  auto trailed_line = [&]() { return segment_linear(p, m13, m24, rc, line_core); };
  auto shed_line = [&]() { return segment_linear(p, m12, m34, rc, line_core); };

  // Best-fit rectangle (exact for a rectangle): centre, trailed axis ex, normal ez, shed ey.
  const Vec3 centre = 0.25 * (c1 + c2 + c3 + c4);
  const Vec3 et = 0.5 * ((c2 - c1) + (c4 - c3));
  const Vec3 es = 0.5 * ((c3 - c1) + (c4 - c2));
  const double lt = norm(et);
  const Vec3 nraw = cross(et, es);
  const double nlen = norm(nraw);

  PanelCoefficients out;
  if (lt == 0.0 || nlen == 0.0) {
    // Zero width across a part's vorticity: the part is its line (the limit of the sheet); a
    // line of zero length gives zero.
    const LinearCoefficients t = trailed_line(), s = shed_line();
    out.v_t1 = t.f1;
    out.v_t2 = t.f2;
    out.v_s1 = -1.0 * s.f1;
    out.v_s3 = -1.0 * s.f2;
    return out;
  }
  const Vec3 ex = (1.0 / lt) * et;
  const Vec3 ez = (1.0 / nlen) * nraw;
  const Vec3 ey = cross(ez, ex);
  const double ls = dot(es, ey);
  const Vec3 q = p - centre;
  const double x = dot(q, ex) + 0.5 * lt;
  const double y = dot(q, ey) + 0.5 * ls;
  const double z = dot(q, ez);

  // Distances to the singular edges of each part (finite edge segments: corners included).
  const double z2 = z * z;
  const double ox = outside(x, 0.0, lt), oy = outside(y, 0.0, ls);
  const double d_t = std::sqrt(z2 + ox * ox + std::min(y * y, (y - ls) * (y - ls)));
  const double d_s = std::sqrt(z2 + oy * oy + std::min(x * x, (x - lt) * (x - lt)));
  const double wt = sheet_weight(d_t, rc);
  const double ws = sheet_weight(d_s, rc);

  PanelCoefficients sheet;
  if (wt > 0.0 || ws > 0.0) {
    const double dc2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
    const bool far = dc2 >= lt * lt + ls * ls;  // |p - centre| >= diagonal
    sheet = far ? detail::panel_sheet_quadrature(x, y, z, lt, ls)
                : detail::panel_sheet_closed_form(x, y, z, lt, ls);
    sheet.v_t1 = to_global(sheet.v_t1, ex, ey, ez);
    sheet.v_t2 = to_global(sheet.v_t2, ex, ey, ez);
    sheet.v_s1 = to_global(sheet.v_s1, ex, ey, ez);
    sheet.v_s3 = to_global(sheet.v_s3, ex, ey, ez);
  }
  // Blend per part; the weight is exactly 0 or 1 outside the blend zone, and the sheet value is
  // not touched where its weight is 0 (it may be singular there).
  auto blend = [](double w, const Vec3& sheet_v, const Vec3& line_v) -> Vec3 {
    if (w == 1.0) return sheet_v;
    if (w == 0.0) return line_v;
    return w * sheet_v + (1.0 - w) * line_v;
  };
  const LinearCoefficients t = wt < 1.0 ? trailed_line() : LinearCoefficients{};
  const LinearCoefficients s = ws < 1.0 ? shed_line() : LinearCoefficients{};
  out.v_t1 = blend(wt, sheet.v_t1, t.f1);
  out.v_t2 = blend(wt, sheet.v_t2, t.f2);
  out.v_s1 = blend(ws, sheet.v_s1, -1.0 * s.f1);
  out.v_s3 = blend(ws, sheet.v_s3, -1.0 * s.f2);
  return out;
}

}  // namespace rotorcraft::wake_kernels
