// The built-in NACA 0012 table against the published properties it was built from
// (docs/theory/naca0012.md) and against the symmetry of the section.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/airfoil/naca0012.hpp"
#include "base/error.hpp"

namespace rotorcraft::airfoil {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

double cl_at(const AirfoilTable& t, double alpha_deg, double mach) {
  return t.evaluate(alpha_deg * kRadPerDeg, mach).cl;
}
double cd_at(const AirfoilTable& t, double alpha_deg, double mach) {
  return t.evaluate(alpha_deg * kRadPerDeg, mach).cd;
}
double cm_at(const AirfoilTable& t, double alpha_deg, double mach) {
  return t.evaluate(alpha_deg * kRadPerDeg, mach).cm;
}

TEST(Naca0012, GridCoversAllAnglesAndMoreThanNineMachNumbers) {
  const AirfoilTable t = naca0012();
  EXPECT_EQ(t.name(), "naca0012");
  EXPECT_DOUBLE_EQ(t.cl().alpha_deg.front(), -180.0);
  EXPECT_DOUBLE_EQ(t.cl().alpha_deg.back(), 180.0);
  EXPECT_LE(t.cl().alpha_deg.size(), 99u);  // fits the 2-column C81 count fields
  EXPECT_GT(t.cl().mach.size(), 9u);        // exercises C81 continuation lines
  EXPECT_DOUBLE_EQ(t.cl().mach.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.cl().mach.back(), 1.0);
}

TEST(Naca0012, LiftSlopeFollowsPrandtlGlauertAtMach03) {
  const AirfoilTable t = naca0012();
  // McCroskey (1987): beta * dcl/dalpha = 0.1025 per deg. The model is exactly linear below
  // stall, so the table slope should match to rounding; 2% is the tolerance the requirement
  // states and leaves room for a stall transition that starts to round the curve earlier.
  const double expected = 0.1025 / std::sqrt(1.0 - 0.3 * 0.3);
  const double slope = (cl_at(t, 1.0, 0.3) - cl_at(t, -1.0, 0.3)) / 2.0;
  EXPECT_NEAR(slope, expected, 0.02 * expected);
  // Incompressible value at M = 0 (same reasoning).
  EXPECT_NEAR(cl_at(t, 2.0, 0.0) / 2.0, 0.1025, 0.02 * 0.1025);
}

TEST(Naca0012, SymmetricSection) {
  const AirfoilTable t = naca0012();
  const std::size_t n = t.cl().alpha_deg.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = n - 1 - i;
    EXPECT_EQ(t.cl().alpha_deg[i], -t.cl().alpha_deg[k]);
    for (Eigen::Index j = 0; j < t.cl().values.cols(); ++j) {
      // Built by mirroring, so exactly odd / even.
      EXPECT_EQ(t.cl().values(i, j), -t.cl().values(k, j));
      EXPECT_EQ(t.cd().values(i, j), t.cd().values(k, j));
      EXPECT_EQ(t.cm().values(i, j), -t.cm().values(k, j));
    }
  }
  // Between grid points too (interpolation preserves the symmetry; tolerance for rounding of
  // the radian to degree conversion).
  for (double a = 0.37; a < 180.0; a += 4.1) {
    for (double m : {0.0, 0.45, 0.77, 0.95}) {
      EXPECT_NEAR(cl_at(t, a, m), -cl_at(t, -a, m), 1e-12);
      EXPECT_NEAR(cd_at(t, a, m), cd_at(t, -a, m), 1e-12);
      EXPECT_NEAR(cm_at(t, a, m), -cm_at(t, -a, m), 1e-12);
    }
  }
  EXPECT_EQ(cl_at(t, 0.0, 0.5), 0.0);
  EXPECT_EQ(cl_at(t, 180.0, 0.5), 0.0);
}

// First local maximum of cl over the table's angles > 0 at Mach column j (the stall peak; the
// flat-plate second peak near 45 deg is not cl_max).
double stall_peak(const AirfoilTable& t, Eigen::Index j) {
  const auto& a = t.cl().alpha_deg;
  const auto& v = t.cl().values;
  for (std::size_t i = 1; i + 1 < a.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    if (a[i] > 0.0 && v(r, j) >= v(r - 1, j) && v(r, j) > v(r + 1, j)) return v(r, j);
  }
  return NAN;
}

TEST(Naca0012, MaximumLiftDecreasesWithMach) {
  const AirfoilTable t = naca0012();
  const auto& mach = t.cl().mach;
  double previous = 10.0;
  for (std::size_t j = 0; j < mach.size(); ++j) {
    const double peak = stall_peak(t, static_cast<Eigen::Index>(j));
    EXPECT_LT(peak, previous) << "Mach " << mach[j];
    previous = peak;
    // Published anchors (docs/theory/naca0012.md table 2); 0.05 covers the 1 deg table
    // spacing, which can miss the continuous peak by up to ~0.03 where stall is abrupt.
    if (mach[j] == 0.0) {
      EXPECT_NEAR(peak, 1.5, 0.05);
    } else if (mach[j] == 0.5) {
      EXPECT_NEAR(peak, 1.1, 0.05);
    } else if (mach[j] == 0.7) {
      EXPECT_NEAR(peak, 0.8, 0.05);
    }
  }
}

TEST(Naca0012, DragDivergesPastMach08) {
  const AirfoilTable t = naca0012();
  // Below M_crit (0.64 at cl = 0 from Korn's equation) the drag is the profile drag.
  for (double m : {0.0, 0.3, 0.6}) EXPECT_NEAR(cd_at(t, 0.0, m), 0.008, 1e-6);
  // Drag divergence: dcd/dM > 0.1 (the definition Lock's law is built on) past M = 0.8, and
  // several times the low-speed drag by M = 0.9.
  const double slope = (cd_at(t, 0.0, 0.85) - cd_at(t, 0.0, 0.8)) / 0.05;
  EXPECT_GT(slope, 0.1);
  EXPECT_GT(cd_at(t, 0.0, 0.9), 4.0 * cd_at(t, 0.0, 0.7));
  EXPECT_LT(cd_at(t, 0.0, 0.7), 0.01);
}

TEST(Naca0012, ValuesFiniteAndPhysicallyBounded) {
  const AirfoilTable t = naca0012();
  for (const CoefficientTable* c : {&t.cl(), &t.cd(), &t.cm()}) {
    EXPECT_TRUE(c->values.allFinite());
  }
  // Bounds from the model: |cl| <= cl_max(0) or the flat-plate 1.0, cd <= 2 + cd0 + wave-drag
  // cap, |cm| about the flat-plate 0.58 peak.
  EXPECT_LE(t.cl().values.cwiseAbs().maxCoeff(), 1.55);
  EXPECT_GT(t.cd().values.minCoeff(), 0.0);
  EXPECT_LE(t.cd().values.maxCoeff(), 2.0 + 0.008 + 0.15 + 1e-9);
  EXPECT_LE(t.cm().values.cwiseAbs().maxCoeff(), 0.6);
}

TEST(Naca0012, DragNeverFallsFromZeroToNinetyDegrees) {
  const AirfoilTable t = naca0012();
  const auto& a = t.cd().alpha_deg;
  for (Eigen::Index j = 0; j < t.cd().values.cols(); ++j) {
    for (std::size_t i = 1; i < a.size(); ++i) {
      if (a[i - 1] < 0.0 || a[i] > 90.0) continue;
      const auto r = static_cast<Eigen::Index>(i);
      EXPECT_GE(t.cd().values(r, j), t.cd().values(r - 1, j)) << a[i] << " deg, column " << j;
    }
  }
  // Flat plate normal to the flow: CD90 = 2.0 (Hoerner) plus friction.
  EXPECT_NEAR(cd_at(t, 90.0, 0.3), 2.008, 1e-9);
}

TEST(Naca0012, StallIsContinuousAndMomentNoseDownAfterStall) {
  const AirfoilTable t = naca0012();
  const auto& a = t.cl().alpha_deg;
  for (Eigen::Index j = 0; j < t.cl().values.cols(); ++j) {
    for (std::size_t i = 1; i < a.size(); ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      // Steepest change is the low-Mach leading-edge stall (about 0.44 per deg); 0.5 per deg
      // of table spacing flags a jump without forbidding an abrupt but resolved stall.
      const double per_deg =
          std::abs(t.cl().values(r, j) - t.cl().values(r - 1, j)) / (a[i] - a[i - 1]);
      EXPECT_LT(per_deg, 0.5) << a[i] << " deg, column " << j;
    }
  }
  for (double m : {0.0, 0.5, 0.8}) {
    // Attached flow: moment about the quarter chord is zero (symmetric section).
    // (1e-15: evaluate() converts radians back to degrees, so alpha = 3 may land a few ulps
    // into the next cell, whose far end is already in the stall transition at M = 0.8.)
    for (double alpha = -3.0; alpha <= 3.0; alpha += 1.0) {
      EXPECT_NEAR(cm_at(t, alpha, m), 0.0, 1e-15);
    }
    EXPECT_LT(cm_at(t, 30.0, m), -0.05);
    EXPECT_NEAR(cm_at(t, 90.0, m), -0.5, 1e-9);  // normal force 2.0 at mid chord
  }
}

TEST(Naca0012, ReverseFlowHasShortLinearRangeThenStall) {
  const AirfoilTable t = naca0012();
  // Near 180 deg the sharp edge leads: cl falls linearly through 180 (negative slope for
  // alpha < 180), then stalls at a lower peak than in forward flow.
  const double slope = (cl_at(t, 178.0, 0.3) - cl_at(t, 180.0, 0.3)) / -2.0;
  EXPECT_GT(slope, 0.05);
  // Reverse stall peak (model: 0.45 cl_max(M), docs table 1) well below the forward 1.35.
  double peak = 0.0;
  for (double alpha = 168.0; alpha <= 180.0; alpha += 1.0) {
    peak = std::max(peak, std::abs(cl_at(t, alpha, 0.3)));
  }
  EXPECT_GT(peak, 0.3);
  EXPECT_LT(peak, 0.5 * 1.35);
  EXPECT_NEAR(cd_at(t, 180.0, 0.3), 0.016, 1e-9);  // Critzos et al.: about twice cd(0)
}

TEST(Naca0012, BuiltinTableByName) {
  const AirfoilTable t = builtin_table("naca0012");
  EXPECT_EQ(t.name(), "naca0012");
  EXPECT_EQ(builtin_table("NACA0012").cl().values, naca0012().cl().values);
  try {
    builtin_table("foo", "rotor.blade.airfoils[0].table");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rotor.blade.airfoils[0].table"), std::string::npos) << what;
    EXPECT_NE(what.find("'foo'"), std::string::npos) << what;
    EXPECT_NE(what.find("naca0012"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rotorcraft::airfoil
