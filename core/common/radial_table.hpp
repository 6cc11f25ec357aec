#pragma once
// "Not given" for a double option, and a quantity given vs r/R. Shared by every module's options
// (core/common: below all modules), reachable as io::unset, io::is_set and io::RadialTable too.
#include <cmath>
#include <limits>
#include <vector>

namespace rotorcraft {

inline constexpr double unset = std::numeric_limits<double>::quiet_NaN();
inline bool is_set(double v) { return !std::isnan(v); }

// A quantity given vs r/R: a constant (r_over_R empty, value = {c}) or a piecewise-linear table.
struct RadialTable {
  std::vector<double> r_over_R;
  std::vector<double> value;
  static RadialTable constant(double c) { return {{}, {c}}; }
  double operator()(double r) const;  // linear interpolation, held constant outside the table
  // False for the "not given" constant (one unset value).
  bool given() const { return !(r_over_R.empty() && value.size() == 1 && !is_set(value.front())); }
};

}  // namespace rotorcraft
