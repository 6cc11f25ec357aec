// CoefficientTable / AirfoilTable: interpolation, clamping, alpha wrapping, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/airfoil/airfoil_table.hpp"
#include "base/error.hpp"

namespace rotorcraft::airfoil {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// f(alpha, M) = 1 + 2 alpha + 3 M + 0.5 alpha M is bilinear, so bilinear interpolation must
// reproduce it to rounding anywhere inside the grid (non-uniform on purpose).
double bilinear(double alpha, double mach) {
  return 1.0 + 2.0 * alpha + 3.0 * mach + 0.5 * alpha * mach;
}

CoefficientTable make_table(const std::vector<double>& alpha, const std::vector<double>& mach,
                            double (*f)(double, double)) {
  CoefficientTable t{alpha, mach, Eigen::MatrixXd(alpha.size(), mach.size())};
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    for (std::size_t j = 0; j < mach.size(); ++j) {
      t.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = f(alpha[i], mach[j]);
    }
  }
  return t;
}

const std::vector<double> kAlpha = {-10.0, -3.0, 0.0, 4.0, 12.0};
const std::vector<double> kMach = {0.0, 0.3, 0.5, 0.9};

TEST(AirfoilTable, BilinearInterpolationIsExactForBilinearData) {
  const CoefficientTable t = make_table(kAlpha, kMach, bilinear);
  // Sweep the interior, including cell edges and nodes. Tolerance: a few ulps of values of
  // order 30 (rounding of the two interpolation weights).
  for (double a = -10.0; a <= 12.0; a += 0.37) {
    for (double m = 0.0; m <= 0.9; m += 0.041) {
      EXPECT_NEAR(t(a, m), bilinear(a, m), 1e-12) << "alpha " << a << " Mach " << m;
    }
  }
  for (double a : kAlpha) {
    for (double m : kMach) EXPECT_DOUBLE_EQ(t(a, m), bilinear(a, m));
  }
}

TEST(AirfoilTable, ClampsToTheGridInsteadOfExtrapolating) {
  const CoefficientTable t = make_table(kAlpha, kMach, bilinear);
  // Outside the grid the value is that at the nearest edge (exact: weights are 0 and 1).
  EXPECT_DOUBLE_EQ(t(-50.0, 0.4), t(-10.0, 0.4));
  EXPECT_DOUBLE_EQ(t(99.0, 0.4), t(12.0, 0.4));
  EXPECT_DOUBLE_EQ(t(2.0, -1.0), t(2.0, 0.0));
  EXPECT_DOUBLE_EQ(t(2.0, 3.0), t(2.0, 0.9));
  EXPECT_DOUBLE_EQ(t(-1e300, 1e300), bilinear(-10.0, 0.9));
  EXPECT_DOUBLE_EQ(t(std::numeric_limits<double>::infinity(), 0.0), bilinear(12.0, 0.0));
}

TEST(AirfoilTable, SingleMachColumnIsMachIndependent) {
  const CoefficientTable t = make_table(kAlpha, {0.3}, bilinear);
  EXPECT_DOUBLE_EQ(t(4.0, 0.0), bilinear(4.0, 0.3));
  EXPECT_DOUBLE_EQ(t(4.0, 0.95), bilinear(4.0, 0.3));
  EXPECT_NEAR(t(1.0, 0.7), 0.75 * bilinear(0.0, 0.3) + 0.25 * bilinear(4.0, 0.3), 1e-12);
}

TEST(AirfoilTable, NanInputGivesNanAndEmptyTablesDoNotCrash) {
  const CoefficientTable t = make_table(kAlpha, kMach, bilinear);
  EXPECT_TRUE(std::isnan(t(std::numeric_limits<double>::quiet_NaN(), 0.3)));
  EXPECT_TRUE(std::isnan(t(1.0, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(CoefficientTable{}(1.0, 0.3)));
  const AirfoilTable empty;
  const Coefficients c = empty.evaluate(0.1, 0.3);
  EXPECT_TRUE(std::isnan(c.cl) && std::isnan(c.cd) && std::isnan(c.cm));
}

// cl = alpha (deg) on a -180..180 grid: evaluate() then returns the wrapped angle in degrees.
double alpha_only(double alpha, double) { return alpha; }
double two_alpha(double alpha, double mach) { return 2.0 * alpha + mach; }
double minus_alpha(double alpha, double mach) { return -alpha * (1.0 + mach); }

AirfoilTable periodic_table() {
  const std::vector<double> alpha = {-180.0, -170.0, -90.0, -10.0, 0.0, 10.0, 90.0, 170.0, 180.0};
  return AirfoilTable("linear", make_table(alpha, kMach, alpha_only),
                      make_table(alpha, kMach, two_alpha), make_table(alpha, kMach, minus_alpha));
}

TEST(AirfoilTable, EvaluateWrapsAlphaIntoMinusPiToPi) {
  const AirfoilTable t = periodic_table();
  // Tolerance 1e-9 deg: the radian round trip loses a few ulps of 2 pi k for k up to 1000.
  EXPECT_NEAR(t.evaluate(190.0 * kRadPerDeg, 0.3).cl, -170.0, 1e-9);
  EXPECT_NEAR(t.evaluate(190.0 * kRadPerDeg, 0.3).cl, t.evaluate(-170.0 * kRadPerDeg, 0.3).cl,
              1e-9);
  EXPECT_NEAR(t.evaluate(-190.0 * kRadPerDeg, 0.3).cl, 170.0, 1e-9);
  EXPECT_NEAR(t.evaluate(5.0 * kRadPerDeg, 0.3).cl, 5.0, 1e-9);
  // +pi belongs to [-pi, pi) as -pi.
  EXPECT_NEAR(t.evaluate(std::numbers::pi, 0.3).cl, -180.0, 1e-9);
  EXPECT_NEAR(t.evaluate(-std::numbers::pi, 0.3).cl, -180.0, 1e-9);
  for (int k = -1000; k <= 1000; k += 7) {
    const double a = 37.0 * kRadPerDeg + 2.0 * std::numbers::pi * k;
    EXPECT_NEAR(t.evaluate(a, 0.3).cl, 37.0, 1e-9) << "k = " << k;
  }
}

TEST(AirfoilTable, EvaluateMatchesTheIndividualTables) {
  const AirfoilTable shared = periodic_table();
  // Different grids per coefficient take the general path; both must agree with operator().
  const AirfoilTable separate(
      "separate", make_table({-180.0, 0.0, 180.0}, {0.0, 1.0}, bilinear),
      make_table({-180.0, -20.0, 20.0, 180.0}, {0.5}, two_alpha),
      make_table({-180.0, -90.0, 90.0, 180.0}, {0.0, 0.4, 0.8}, minus_alpha));
  for (const AirfoilTable* t : {&shared, &separate}) {
    for (double a = -179.0; a < 180.0; a += 13.3) {
      for (double m : {0.0, 0.25, 0.6, 1.2}) {
        const Coefficients c = t->evaluate(a * kRadPerDeg, m);
        // Same arithmetic except the degree conversion: agree to a few ulps.
        EXPECT_NEAR(c.cl, t->cl()(a, m), 1e-12 * (1.0 + std::abs(c.cl)));
        EXPECT_NEAR(c.cd, t->cd()(a, m), 1e-12 * (1.0 + std::abs(c.cd)));
        EXPECT_NEAR(c.cm, t->cm()(a, m), 1e-12 * (1.0 + std::abs(c.cm)));
      }
    }
  }
}

// evaluate() finds cells through a bucket index built by the constructor; the binary search
// of CoefficientTable::operator() is its reference. Grids: uniform, irregular, and one so
// finely clustered that the bucket count is capped (lookups then scan several cells).
TEST(AirfoilTable, BucketIndexMatchesBinarySearchReference) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> grids;
  grids.push_back({});
  for (int i = 0; i <= 72; ++i) grids.back().push_back(-180.0 + 5.0 * i);
  grids.push_back({-180.0});
  while (grids.back().back() < 170.0)
    grids.back().push_back(grids.back().back() + 0.3 + 9 * unit(rng));
  grids.back().push_back(180.0);
  grids.push_back({-180.0});
  for (int i = 1; i <= 20000; ++i) grids.back().push_back(-10.0 + 1e-3 * i);  // 0.001 deg steps
  grids.back().push_back(180.0);
  const std::vector<double> mach = {0.0, 0.2, 0.25, 0.7, 0.71, 1.0};
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // as in evaluate()
  for (const auto& alpha : grids) {
    const AirfoilTable t("grid", make_table(alpha, mach, bilinear),
                         make_table(alpha, mach, two_alpha), make_table(alpha, mach, minus_alpha));
    for (int k = 0; k < 20000; ++k) {
      const double a = std::numbers::pi * (2.0 * unit(rng) - 1.0);
      const double m = 1.2 * unit(rng) - 0.1;
      const Coefficients c = t.evaluate(a, m);
      // Inverse widths multiply where the reference divides: equal to a few ulps.
      EXPECT_NEAR(c.cl, t.cl()(a * kDegPerRad, m), 1e-12 * (1.0 + std::abs(c.cl)));
      EXPECT_NEAR(c.cd, t.cd()(a * kDegPerRad, m), 1e-12 * (1.0 + std::abs(c.cd)));
      EXPECT_NEAR(c.cm, t.cm()(a * kDegPerRad, m), 1e-12 * (1.0 + std::abs(c.cm)));
    }
    // Grid nodes and values a hair either side of them (cell boundaries; +-180 excluded,
    // where a hair outside wraps to the other end of the table).
    for (double g : alpha) {
      if (std::abs(g) == 180.0) continue;
      for (double x : {g, std::nextafter(g, -1e9), std::nextafter(g, 1e9)}) {
        const Coefficients c = t.evaluate(x / kDegPerRad, 0.5);
        EXPECT_NEAR(c.cl, t.cl()((x / kDegPerRad) * kDegPerRad, 0.5),
                    1e-12 * (1.0 + std::abs(c.cl)));
      }
    }
  }
}

// The constructor names the source, the coefficient, the entry and what is allowed.
void expect_input_error(const CoefficientTable& bad_cl, const std::string& fragment) {
  const CoefficientTable good = make_table(kAlpha, kMach, bilinear);
  try {
    AirfoilTable("bad", bad_cl, good, good, "my.c81");
    FAIL() << "no InputError for " << fragment;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("my.c81 cl"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(AirfoilTable, ConstructorValidatesGridsAndValues) {
  CoefficientTable t = make_table({-10.0, 0.0, 0.0, 10.0}, kMach, bilinear);
  expect_input_error(t, "alpha_deg[2]");
  t = make_table(kAlpha, {0.0, 0.5, 0.4}, bilinear);
  expect_input_error(t, "mach[2]");
  t = make_table(kAlpha, {-0.1, 0.5}, bilinear);
  expect_input_error(t, ">= 0");
  t = make_table(kAlpha, kMach, bilinear);
  t.values(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_input_error(t, "values(2, 1)");
  t = make_table(kAlpha, kMach, bilinear);
  t.alpha_deg[0] = -std::numeric_limits<double>::infinity();
  expect_input_error(t, "finite");
  t = make_table(kAlpha, kMach, bilinear);
  t.values.resize(3, 4);
  expect_input_error(t, "expected 5 x 4");
  t = make_table({0.0, 1e-310, 1.0}, kMach, bilinear);  // 1 / 1e-310 overflows
  expect_input_error(t, "alpha_deg[1]");
  t = CoefficientTable{};
  expect_input_error(t, "at least one");
}

}  // namespace
}  // namespace rotorcraft::airfoil
