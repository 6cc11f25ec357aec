// Airfoil tables: validation once at construction, then allocation-free bilinear lookup.
// evaluate() sits in the innermost loop of the rotor solution (every blade section, every
// azimuth, every iteration), so it does no allocation and no exceptions, and finds its cell
// through a bucket index built here once (CoefficientTable::operator(), which has no index,
// binary-searches and is the reference the index is tested against).
#include "core/airfoil/airfoil_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "base/error.hpp"

namespace rotorcraft::airfoil {

namespace {

// Position of x in a strictly increasing grid: interval index i and fraction t in [0, 1] such
// that x = g[i] + t (g[i+1] - g[i]); clamped at both ends (no extrapolation). A one-point grid
// gives i = 0, t = 0 (the coefficient does not depend on that variable). NaN gives t = NaN so
// that a NaN input shows up as a NaN coefficient instead of a plausible number.
struct Bracket {
  Eigen::Index i;
  double t;
};

inline Bracket locate(const std::vector<double>& g, double x) {
  const std::size_t n = g.size();
  if (n < 2 || x <= g.front()) return {0, 0.0};
  if (x >= g.back()) return {static_cast<Eigen::Index>(n - 2), 1.0};
  // First element greater than x among g[1..n-2]; the interval is the one before it. For NaN
  // every comparison is false, so this returns g.end() - 1 and t becomes NaN below.
  const auto it = std::upper_bound(g.begin() + 1, g.end() - 1, x);
  const auto i = static_cast<std::size_t>(it - g.begin()) - 1;
  return {static_cast<Eigen::Index>(i), (x - g[i]) / (g[i + 1] - g[i])};
}

// The same with the constructor-built bucket index: O(1) instead of a binary search, and a
// multiplication by the stored inverse width instead of a division.
inline Bracket locate(const std::vector<double>& g, const detail::GridIndex& ix, double x) {
  const std::size_t n = g.size();
  if (n < 2 || x <= g.front()) return {0, 0.0};
  if (x >= g.back()) return {static_cast<Eigen::Index>(n - 2), 1.0};
  if (std::isnan(x)) return {0, x};
  // Here g.front() < x < g.back(), so u is finite and >= 0.
  const double u = (x - ix.origin) * ix.buckets_per_unit;
  const std::size_t k = std::min(static_cast<std::size_t>(u), ix.first.size() - 1);
  auto i = static_cast<std::size_t>(ix.first[k]);
  // Buckets are no wider than the finest spacing, so this is at most one step unless the
  // bucket count was capped; the second loop absorbs rounding of the bucket edge.
  while (i + 2 < n && g[i + 1] <= x) ++i;
  while (i > 0 && g[i] > x) --i;
  return {static_cast<Eigen::Index>(i), (x - g[i]) * ix.inverse_step[i]};
}

detail::GridIndex build_index(const std::vector<double>& g) {
  // Bounds memory for grids with a tiny finest spacing; lookups then scan a few intervals.
  constexpr double kMaxBuckets = 4096.0;
  detail::GridIndex ix;
  if (g.size() < 2) return ix;
  double finest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < g.size(); ++i) {
    const double step = g[i + 1] - g[i];
    ix.inverse_step.push_back(1.0 / step);
    finest = std::min(finest, step);
  }
  const double range = g.back() - g.front();
  const double buckets = std::clamp(std::ceil(range / finest), 1.0, kMaxBuckets);
  ix.origin = g.front();
  ix.buckets_per_unit = std::isfinite(range) ? buckets / range : 0.0;
  ix.first.resize(static_cast<std::size_t>(buckets));
  std::size_t i = 0;
  for (std::size_t k = 0; k < ix.first.size(); ++k) {
    const double start =
        ix.buckets_per_unit > 0.0 ? g.front() + k / ix.buckets_per_unit : g.front();
    while (i + 2 < g.size() && g[i + 1] <= start) ++i;
    ix.first[k] = static_cast<int>(i);
  }
  return ix;
}

inline double interpolate(const Eigen::MatrixXd& v, Bracket a, Bracket m) {
  // With a one-point grid the "next" index is the same point (weight irrelevant).
  const Eigen::Index i1 = v.rows() > 1 ? a.i + 1 : a.i;
  const Eigen::Index j1 = v.cols() > 1 ? m.i + 1 : m.i;
  const double lo = (1.0 - m.t) * v(a.i, m.i) + m.t * v(a.i, j1);
  const double hi = (1.0 - m.t) * v(i1, m.i) + m.t * v(i1, j1);
  return (1.0 - a.t) * lo + a.t * hi;
}

inline bool well_formed(const CoefficientTable& c) {
  return !c.alpha_deg.empty() && !c.mach.empty() &&
         c.values.rows() == static_cast<Eigen::Index>(c.alpha_deg.size()) &&
         c.values.cols() == static_cast<Eigen::Index>(c.mach.size());
}

// Wraps an angle into [-pi, pi) and converts it to degrees. The common case (already in range)
// costs two comparisons.
inline double wrapped_degrees(double alpha_rad) {
  constexpr double pi = std::numbers::pi;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  constexpr double deg_per_rad = 180.0 / std::numbers::pi;
  double a = alpha_rad;
  if (a < -pi || a >= pi) {
    a -= two_pi * std::floor((a + pi) / two_pi);
    // Rounding can land exactly on +pi (or a hair below -pi); fold those onto -pi.
    if (a >= pi) a -= two_pi;
    if (a < -pi) a = -pi;
  }
  return a * deg_per_rad;
}

// Messages are built only on failure: tables can have thousands of entries.
void validate_grid(const std::vector<double>& g, const std::string& key, bool non_negative,
                   const std::string& what) {
  if (g.empty()) throw InputError(key, "an empty list", "expected at least one " + what);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const bool finite = std::isfinite(g[i]);
    const bool sign_ok = !non_negative || g[i] >= 0.0;
    // The spacing and its inverse must be representable too (the lookup multiplies by 1/step).
    const bool increasing = i == 0 || (g[i] > g[i - 1] && std::isfinite(1.0 / (g[i] - g[i - 1])) &&
                                       std::isfinite(g[i] - g[i - 1]));
    if (finite && sign_ok && increasing) continue;
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!finite) throw InputError(k, to_text(g[i]), "expected a finite " + what);
    if (!sign_ok) throw InputError(k, to_text(g[i]), "expected a " + what + " >= 0");
    const std::string spacing =
        g[i] > g[i - 1] ? " with a spacing whose inverse is representable" : "";
    throw InputError(k, to_text(g[i]),
                     "expected strictly increasing values" + spacing + " (previous " + what + " " +
                         to_text(g[i - 1]) + ")");
  }
}

void validate(const CoefficientTable& c, const std::string& source, const char* label) {
  const std::string key = source + " " + label;
  validate_grid(c.alpha_deg, key + " alpha_deg", false, "angle of attack (degrees)");
  validate_grid(c.mach, key + " mach", true, "Mach number");
  if (c.values.rows() != static_cast<Eigen::Index>(c.alpha_deg.size()) ||
      c.values.cols() != static_cast<Eigen::Index>(c.mach.size())) {
    throw InputError(key + " values",
                     std::to_string(c.values.rows()) + " x " + std::to_string(c.values.cols()),
                     "expected " + std::to_string(c.alpha_deg.size()) + " x " +
                         std::to_string(c.mach.size()) + " (alpha_deg x mach)");
  }
  for (Eigen::Index j = 0; j < c.values.cols(); ++j) {
    for (Eigen::Index i = 0; i < c.values.rows(); ++i) {
      if (std::isfinite(c.values(i, j))) continue;
      throw InputError(key + " values(" + std::to_string(i) + ", " + std::to_string(j) + ")",
                       to_text(c.values(i, j)), "expected a finite coefficient");
    }
  }
}

bool same_grid(const CoefficientTable& a, const CoefficientTable& b) {
  return a.alpha_deg == b.alpha_deg && a.mach == b.mach;
}

}  // namespace

double CoefficientTable::operator()(double alpha_deg_value, double mach_value) const {
  // A default-constructed or hand-edited table must not read out of bounds; the check is a few
  // integer comparisons.
  if (!well_formed(*this)) return std::numeric_limits<double>::quiet_NaN();
  return interpolate(values, locate(alpha_deg, alpha_deg_value), locate(mach, mach_value));
}

AirfoilTable::AirfoilTable(std::string name, CoefficientTable cl, CoefficientTable cd,
                           CoefficientTable cm, const std::string& source)
    : name_(std::move(name)), cl_(std::move(cl)), cd_(std::move(cd)), cm_(std::move(cm)) {
  validate(cl_, source, "cl");
  validate(cd_, source, "cd");
  validate(cm_, source, "cm");
  shared_grid_ = same_grid(cl_, cd_) && same_grid(cl_, cm_);
  const CoefficientTable* tables[3] = {&cl_, &cd_, &cm_};
  for (int k = 0; k < (shared_grid_ ? 1 : 3); ++k) {
    alpha_index_[k] = build_index(tables[k]->alpha_deg);
    mach_index_[k] = build_index(tables[k]->mach);
  }
}

Coefficients AirfoilTable::evaluate(double alpha_rad, double mach) const {
  const double alpha_deg = wrapped_degrees(alpha_rad);
  if (shared_grid_) {
    const Bracket a = locate(cl_.alpha_deg, alpha_index_[0], alpha_deg);
    const Bracket m = locate(cl_.mach, mach_index_[0], mach);
    return {interpolate(cl_.values, a, m), interpolate(cd_.values, a, m),
            interpolate(cm_.values, a, m)};
  }
  // A default-constructed table has empty grids: NaN, as from CoefficientTable.
  if (!well_formed(cl_)) return {cl_(alpha_deg, mach), cd_(alpha_deg, mach), cm_(alpha_deg, mach)};
  const CoefficientTable* tables[3] = {&cl_, &cd_, &cm_};
  double out[3];
  for (int k = 0; k < 3; ++k) {
    const CoefficientTable& t = *tables[k];
    out[k] = interpolate(t.values, locate(t.alpha_deg, alpha_index_[k], alpha_deg),
                         locate(t.mach, mach_index_[k], mach));
  }
  return {out[0], out[1], out[2]};
}

}  // namespace rotorcraft::airfoil
