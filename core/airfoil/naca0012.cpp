// The project's NACA 0012 table, generated from the section model written out in
// docs/theory/naca0012.md (equation numbers (N1)-(N14) below refer to that page). Every
// constant here appears in table 1 of that page with its source; change both together.
#include "core/airfoil/naca0012.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "base/error.hpp"

namespace rotorcraft::airfoil {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Lift (N1)-(N3).
constexpr double kLiftSlope0 = 0.1025;      // beta * dcl/dalpha, per deg (McCroskey 1987)
constexpr double kPrandtlGlauertCap = 0.8;  // Mach where the 1/beta growth stops
constexpr double kSonicSlopeFactor = 1.0;   // compressibility factor reached at M = 1
// cl_max(M) anchors (N4): Abbott & von Doenhoff 1959 (low Mach), McCroskey 1987 (trend).
constexpr std::array<double, 10> kClMaxMach = {0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr std::array<double, 10> kClMaxValue = {1.50, 1.45, 1.35, 1.22, 1.10,
                                                0.95, 0.80, 0.70, 0.62, 0.55};
constexpr double kStallWidth0 = 3.0;        // deg, transition width at M = 0 (N5)
constexpr double kStallWidthPerMach = 3.0;  // deg per unit Mach: gentler shock-induced stall
// Separated flow (N7): flat-plate normal force, Hoerner 1965; Critzos et al. 1955.
constexpr double kCd90 = 2.0;
// Reverse flow (N8): sharp edge leading.
constexpr double kReverseSlopeFactor = 0.8;
constexpr double kReverseClMaxFactor = 0.45;
constexpr double kReverseWidth = 4.0;  // deg
// Drag (N9)-(N12).
constexpr double kCd0 = 0.008;
constexpr double kCdAlpha2 = 5.0e-5;        // per deg^2
constexpr double kCd0Reverse = 2.0 * kCd0;  // Critzos et al. 1955: c_d(180) ~ 2 c_d(0)
constexpr double kKornFactor = 0.87;        // conventional (non-supercritical) section
constexpr double kThickness = 0.12;
constexpr double kWaveDragCap = 0.15;  // soft cap of Lock's law far past M_crit

// Grids. Alpha: 1 deg steps within +-25 deg (stall at every Mach lies inside), coarser in
// separated flow, 2 deg steps near +-180 deg for the reverse-flow stall. 99 angles in all, so
// the counts fit the 2-column C81 header fields. Mach: 12 values (two lines per C81 row).
constexpr std::array<double, 24> kAlphaOutside = {27,  30,  35,  40,  45,  50,  60,  70,
                                                  80,  90,  100, 110, 120, 130, 140, 150,
                                                  160, 165, 170, 172, 174, 176, 178, 180};
constexpr std::array<double, 12> kMachGrid = {0.0, 0.2,  0.3, 0.4,  0.5, 0.6,
                                              0.7, 0.75, 0.8, 0.85, 0.9, 1.0};

// (N2): Prandtl-Glauert growth up to the cap, then a linear decline through transonic flow.
double compressibility_factor(double mach) {
  const double m = std::clamp(mach, 0.0, 1.0);
  if (m <= kPrandtlGlauertCap) return 1.0 / std::sqrt(1.0 - m * m);
  const double at_cap = 1.0 / std::sqrt(1.0 - kPrandtlGlauertCap * kPrandtlGlauertCap);
  return at_cap +
         (kSonicSlopeFactor - at_cap) * (m - kPrandtlGlauertCap) / (1.0 - kPrandtlGlauertCap);
}

double lift_slope(double mach) { return kLiftSlope0 * compressibility_factor(mach); }

// (N4): piecewise linear in Mach between the anchors.
double cl_max(double mach) {
  const double m = std::clamp(mach, kClMaxMach.front(), kClMaxMach.back());
  std::size_t j = 1;
  while (j + 1 < kClMaxMach.size() && m > kClMaxMach[j]) ++j;
  const double t = (m - kClMaxMach[j - 1]) / (kClMaxMach[j] - kClMaxMach[j - 1]);
  return kClMaxValue[j - 1] + t * (kClMaxValue[j] - kClMaxValue[j - 1]);
}

double stall_width(double mach) { return kStallWidth0 + kStallWidthPerMach * mach; }

// (N5): quintic smoothstep, C2, exactly 0 below and 1 above the transition.
double smoothstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

// Fraction of separated flow at angle x (deg, measured from the edge facing the flow).
double separation(double x, double center, double width) {
  return smoothstep((x - (center - 0.5 * width)) / width);
}

// (N6)-(N7) for one edge: attached straight line blended into the flat-plate lift. `x` is the
// angle from the edge facing the flow (deg), `slope` per deg.
double branch_lift(double x, double slope, double center, double width) {
  const double s = separation(x, center, width);
  const double r = x * kDegToRad;
  return (1.0 - s) * slope * x + s * kCd90 * std::sin(r) * std::cos(r);
}

// Stall peak of branch_lift: below the transition the curve is a rising straight line, above
// it the flat plate (whose own peak, at 45 deg, is the second lift peak and is not cl_max), so
// the first peak lies inside the transition and a fine scan of it suffices.
double first_peak(double slope, double center, double width) {
  constexpr int kSamples = 1000;
  double peak = 0.0;
  for (int k = 0; k <= kSamples; ++k) {
    const double x = center - 0.5 * width + width * k / kSamples;
    peak = std::max(peak, branch_lift(x, slope, center, width));
  }
  return peak;
}

// (N6): the transition centre that makes the stall peak equal the target cl_max. The peak
// grows monotonically with the centre (the straight line lies above the flat plate), so
// bisection converges; 50 halvings of a 60 deg bracket are far below table precision.
double calibrate_center(double slope, double target, double width) {
  double lo = 0.5 * width;  // transition starting at zero incidence
  double hi = 60.0;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (first_peak(slope, mid, width) > target ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// (N11)-(N12): Korn's drag-divergence Mach number, Lock's fourth-power law, soft cap.
double wave_drag(double mach, double cl) {
  const double m_dd = kKornFactor - kThickness - 0.1 * std::abs(cl);
  const double m_crit = m_dd - std::cbrt(0.1 / 80.0);
  if (mach <= m_crit) return 0.0;
  const double dm = mach - m_crit;
  const double lock = 20.0 * dm * dm * dm * dm;
  return kWaveDragCap * std::tanh(lock / kWaveDragCap);
}

struct MachModel {
  double mach;
  double slope;     // forward lift slope, per deg
  double cl_max;    // forward stall peak
  double center;    // forward transition centre, deg
  double width;     // forward transition width, deg
  double slope_r;   // reverse-flow lift slope, per deg
  double cl_max_r;  // reverse-flow stall peak
  double center_r;  // reverse-flow transition centre, deg from 180
};

MachModel make_model(double mach) {
  MachModel m{};
  m.mach = mach;
  m.slope = lift_slope(mach);
  m.cl_max = cl_max(mach);
  m.width = stall_width(mach);
  m.center = calibrate_center(m.slope, m.cl_max, m.width);
  m.slope_r = kReverseSlopeFactor * m.slope;
  m.cl_max_r = kReverseClMaxFactor * m.cl_max;
  m.center_r = calibrate_center(m.slope_r, m.cl_max_r, kReverseWidth);
  return m;
}

// (N13)-(N14): all three coefficients at 0 <= alpha <= 180 deg; negative angles follow from
// the symmetry of the section.
Coefficients section(const MachModel& m, double alpha) {
  const double delta = 180.0 - alpha;  // angle from the sharp trailing edge in reverse flow
  const double r = alpha * kDegToRad;
  const double sin_a = std::sin(r);
  const double cos_a = std::cos(r);

  // Separated flow: flat plate (N7), centre of pressure moving aft with alpha (N13).
  const double cn_fp = kCd90 * sin_a;
  const double cl_fp = cn_fp * cos_a;
  const double cd_fp = kCd0 + cn_fp * sin_a;
  const double cm_fp = -cn_fp * (alpha / 360.0);

  // Attached flow, rounded edge leading.
  const double cl_f = m.slope * alpha;
  const double cd_f = kCd0 + kCdAlpha2 * alpha * alpha;

  // Attached flow, sharp edge leading (reverse flow); lift acts at 3/4 chord.
  const double cl_r = -m.slope_r * delta;
  const double cd_r = kCd0Reverse + kCdAlpha2 * delta * delta;
  const double cm_r = -0.5 * (cl_r * cos_a + cd_r * sin_a);

  // Weights (N14): they sum to one; at most two are non-zero at any angle.
  const double s_f = separation(alpha, m.center, m.width);
  const double s_r = separation(delta, m.center_r, kReverseWidth);
  const double w_sep = s_f * s_r;
  const double w_f = 1.0 - s_f;
  const double w_r = s_f * (1.0 - s_r);

  Coefficients c;
  c.cl = w_sep * cl_fp + w_f * cl_f + w_r * cl_r;
  c.cd = w_sep * cd_fp + w_f * cd_f + w_r * cd_r;
  c.cm = w_sep * cm_fp + w_r * cm_r;
  // Wave drag (N12) on top of every regime: the drag of separated flow also rises through
  // transonic speeds, and adding it only to attached flow would make drag fall at stall. The
  // Korn lift coefficient is the attached-flow lift clamped at cl_max(M): it never decreases
  // towards 90 deg (so neither does the wave drag), and the flat-plate lift (up to 1 at 45 deg)
  // cannot push M_crit below the range Korn's equation was made for.
  const double cl_korn = std::min(m.slope * std::min(alpha, delta), m.cl_max);
  c.cd += wave_drag(m.mach, cl_korn);
  if (alpha == 180.0) {  // sin(pi) is 1.2e-16 in floating point; the symmetry demands 0
    c.cl = 0.0;
    c.cm = 0.0;
  }
  return c;
}

AirfoilTable generate() {
  std::vector<double> half;  // 0 .. 180 deg
  for (int a = 0; a <= 25; ++a) half.push_back(a);
  half.insert(half.end(), kAlphaOutside.begin(), kAlphaOutside.end());
  std::vector<double> alpha;
  for (auto it = half.rbegin(); it != half.rend(); ++it) {
    if (*it > 0.0) alpha.push_back(-*it);
  }
  alpha.insert(alpha.end(), half.begin(), half.end());

  const auto na = static_cast<Eigen::Index>(alpha.size());
  const auto nm = static_cast<Eigen::Index>(kMachGrid.size());
  const auto mid = static_cast<Eigen::Index>(half.size()) - 1;  // row of alpha = 0
  CoefficientTable cl{alpha, {kMachGrid.begin(), kMachGrid.end()}, Eigen::MatrixXd(na, nm)};
  CoefficientTable cd = cl;
  CoefficientTable cm = cl;
  for (Eigen::Index j = 0; j < nm; ++j) {
    const MachModel model = make_model(kMachGrid[static_cast<std::size_t>(j)]);
    for (Eigen::Index k = 0; k <= mid; ++k) {
      const Coefficients c = section(model, half[static_cast<std::size_t>(k)]);
      // Symmetric section: cl and cm odd, cd even in alpha (exactly, by construction).
      cl.values(mid + k, j) = c.cl;
      cl.values(mid - k, j) = 0.0 - c.cl;  // 0 - x, not -x: no negative zeros
      cd.values(mid + k, j) = c.cd;
      cd.values(mid - k, j) = c.cd;
      cm.values(mid + k, j) = c.cm;
      cm.values(mid - k, j) = 0.0 - c.cm;
    }
    cl.values(mid, j) = 0.0;
    cm.values(mid, j) = 0.0;
  }
  return AirfoilTable("naca0012", std::move(cl), std::move(cd), std::move(cm), "builtin naca0012");
}

}  // namespace

AirfoilTable naca0012() {
  // Generated once (the stall calibration does a few million sine evaluations) and copied out;
  // a function-local static is initialised thread-safely.
  static const AirfoilTable table = generate();
  return table;
}

AirfoilTable builtin_table(const std::string& name, const std::string& key) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "naca0012") return naca0012();
  throw InputError(key, "'" + name + "'", "expected one of the built-in airfoil tables: naca0012");
}

}  // namespace rotorcraft::airfoil
