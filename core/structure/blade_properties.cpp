#include "core/structure/blade_properties.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"

namespace rotorcraft::structure {
namespace {

const std::vector<double>& field(const SectionTable& t, int which) {
  switch (which) {
    case 0: return t.mass;
    case 1: return t.EI_flap;
    case 2: return t.EI_lag;
    case 3: return t.GJ;
    case 4: return t.I_theta;
    case 5: return t.twist;
    default: return t.cg;
  }
}

}  // namespace

SectionAt section_at(const SectionTable& t, double r, bool outboard) {
  const std::size_t n = t.r.size();
  // The segment [r_i, r_i+1] holding r; at a repeated station the outboard or inboard segment.
  std::size_t i = 0;
  if (n >= 2) {
    const auto it = outboard ? std::upper_bound(t.r.begin(), t.r.end(), r)
                             : std::lower_bound(t.r.begin(), t.r.end(), r);
    const std::size_t k = static_cast<std::size_t>(it - t.r.begin());
    i = std::clamp<std::size_t>(k == 0 ? 0 : k - 1, 0, n - 2);
    while (i + 1 < n - 1 && t.r[i + 1] == t.r[i]) ++i;  // skip zero-length segments
  }
  const int fields = t.cg.empty() ? 6 : 7;
  double v[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int f = 0; f < fields; ++f) {
    const auto& y = field(t, f);
    if (n == 1) {
      v[f] = y[0];
      continue;
    }
    const double r0 = t.r[i], r1 = t.r[i + 1];
    const double s = r1 > r0 ? std::clamp((r - r0) / (r1 - r0), 0.0, 1.0) : 0.0;
    v[f] = y[i] + s * (y[i + 1] - y[i]);
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
}

void validate(const BladeStructure& b, const std::string& key) {
  const SectionTable& t = b.sections;
  require(std::isfinite(b.radius) && b.radius > 0, key + ".radius", b.radius, "must be > 0 m");
  require(t.r.size() >= 1, key + ".r", t.r.size(), "at least one station");
  const char* names[6] = {"mass", "EI_flap", "EI_lag", "GJ", "I_theta", "twist"};
  for (int f = 0; f < 6; ++f)
    require(field(t, f).size() == t.r.size(), key + "." + names[f], field(t, f).size(),
            "one value per station (" + std::to_string(t.r.size()) + ")");
  require(t.cg.empty() || t.cg.size() == t.r.size(), key + ".cg_offset", t.cg.size(),
          "one value per station (" + std::to_string(t.r.size()) + ")");
  for (std::size_t i = 0; i < t.r.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    require(std::isfinite(t.r[i]) && t.r[i] >= 0, key + ".r" + at, t.r[i], "a radius >= 0 m");
    if (i > 0)
      require(t.r[i] >= t.r[i - 1], key + ".r" + at, t.r[i],
              "non-decreasing radii (a repeated radius is a step change)");
    if (i > 1) require(!(t.r[i] == t.r[i - 1] && t.r[i] == t.r[i - 2]), key + ".r" + at, t.r[i],
                       "a radius at most twice (a step)");
    for (int f = 0; f < 5; ++f)
      require(std::isfinite(field(t, f)[i]) && field(t, f)[i] > 0, key + "." + names[f] + at,
              field(t, f)[i], "must be > 0");
    require(std::isfinite(t.twist[i]), key + ".twist" + at, t.twist[i], "a finite angle");
    if (!t.cg.empty()) {
      require(std::isfinite(t.cg[i]), key + ".cg_offset" + at, t.cg[i], "a finite offset (m)");
      // The polar inertia about the elastic axis includes the cg's transfer term.
      require(t.I_theta[i] >= t.mass[i] * t.cg[i] * t.cg[i] * (1 - 1e-12),
              key + ".polar_inertia" + at, t.I_theta[i],
              ">= mass_per_length * cg_offset^2 = " +
                  std::to_string(t.mass[i] * t.cg[i] * t.cg[i]) +
                  " kg m (the inertia about the elastic axis includes the cg offset)");
    }
  }
  require(t.r.size() == 1 || t.r.back() >= b.radius * (1 - 1e-12), key + ".r", t.r.back(),
          "the table must reach the rotor radius " + std::to_string(b.radius) + " m");
  require(std::isfinite(b.structural_damping) && b.structural_damping >= 0,
          key + ".structural_damping", b.structural_damping, "must be >= 0");
}

std::vector<double> breakpoints(const SectionTable& t, double lo, double hi) {
  std::vector<double> out;
  for (double r : t.r)
    if (r > lo && r < hi && (out.empty() || out.back() != r)) out.push_back(r);
  return out;
}

BladeStructure uniform_blade(double radius, double mass, double EI_flap, double EI_lag,
                             double GJ, double I_theta, double twist) {
  BladeStructure b;
  b.radius = radius;
  b.sections.r = {0.0, radius};
  b.sections.mass = {mass, mass};
  b.sections.EI_flap = {EI_flap, EI_flap};
  b.sections.EI_lag = {EI_lag, EI_lag};
  b.sections.GJ = {GJ, GJ};
  b.sections.I_theta = {I_theta, I_theta};
  b.sections.twist = {twist, twist};
  return b;
}

}  // namespace rotorcraft::structure
