#include "core/common/radial_table.hpp"

#include <algorithm>
#include <cstddef>

namespace rotorcraft {

double RadialTable::operator()(double r) const {
  if (value.empty()) return unset;
  if (r_over_R.empty() || value.size() == 1) return value.front();
  if (std::isnan(r)) return unset;
  const std::size_t n = std::min(r_over_R.size(), value.size());
  if (r <= r_over_R.front()) return value.front();
  if (r >= r_over_R[n - 1]) return value[n - 1];
  // First entry strictly greater than r: in 1..n-1 for a validated (increasing) table; clamped
  // so that an unvalidated table cannot read outside the vectors.
  const auto it = std::upper_bound(r_over_R.begin(), r_over_R.begin() + n, r);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - r_over_R.begin()), 1, n - 1);
  const double r0 = r_over_R[i - 1], r1 = r_over_R[i];
  const double t = (r - r0) / (r1 - r0);
  return value[i - 1] + t * (value[i] - value[i - 1]);
}

}  // namespace rotorcraft
