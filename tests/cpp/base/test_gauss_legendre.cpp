// Gauss-Legendre quadrature (base/gauss_legendre.hpp): exactness to degree 2n - 1,
// weights, node ordering and placement, for n = 1..40 on several intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "base/gauss_legendre.hpp"

namespace rotorcraft::numerics {
namespace {

constexpr int kMaxPoints = 40;
const std::vector<std::pair<double, double>> kIntervals = {
    {-1.0, 1.0}, {0.0, 1.0}, {0.2, 0.97}, {-3.0, 5.0}, {0.97, 1.0}};

// Rounding budget: nodes and weights are accurate to a few ulps, and a rule sums n <= 40
// products, so errors stay below ~n * 1e-16 of the sum of |terms|; 1e-13 of that sum bounds it
// with margin while still catching any wrong node or weight (those give errors >= 1e-8 here).
constexpr double kRoundingRel = 1e-13;

TEST(GaussLegendre, WeightsSumToIntervalLength) {
  for (const auto& [a, b] : kIntervals) {
    for (int n = 1; n <= kMaxPoints; ++n) {
      const Quadrature q = gauss_legendre(n, a, b);
      ASSERT_EQ(q.nodes.size(), static_cast<std::size_t>(n));
      ASSERT_EQ(q.weights.size(), static_cast<std::size_t>(n));
      double sum = 0.0;
      for (double w : q.weights) {
        EXPECT_GT(w, 0.0) << "n " << n;
        sum += w;
      }
      EXPECT_NEAR(sum, b - a, kRoundingRel * (b - a))
          << "n " << n << " on [" << a << ", " << b << "]";
    }
  }
}

TEST(GaussLegendre, NodesIncreasingInsideAndSymmetric) {
  for (const auto& [a, b] : kIntervals) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int n = 1; n <= kMaxPoints; ++n) {
      const Quadrature q = gauss_legendre(n, a, b);
      for (int i = 0; i < n; ++i) {
        EXPECT_GT(q.nodes[i], a) << "n " << n << " i " << i;
        EXPECT_LT(q.nodes[i], b) << "n " << n << " i " << i;
        if (i > 0) {
          EXPECT_GT(q.nodes[i], q.nodes[i - 1]) << "n " << n << " i " << i;
        }
        // Symmetry about the midpoint (nodes and weights), to rounding of the interval map.
        EXPECT_NEAR(q.nodes[i] - mid, mid - q.nodes[n - 1 - i], 1e-14 * (half + std::abs(mid)))
            << "n " << n << " i " << i;
        EXPECT_NEAR(q.weights[i], q.weights[n - 1 - i], kRoundingRel * half);
      }
      if (n % 2 == 1) {
        EXPECT_NEAR(q.nodes[n / 2], mid, 1e-14 * (half + std::abs(mid)));
      }
    }
  }
}

TEST(GaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  // Monomials of the normalised variable t = (x - mid) / half in [-1, 1]:
  //   int_a^b t^k dx = half * (1 + (-1)^k) / (k + 1).
  // (Powers of t keep every term bounded by |w|, so the tolerance is not swamped by
  // cancellation as it would be for powers of x on [-3, 5].) Recovering t from a stored node
  // costs an absolute rounding of ~ulp(|a| + |b|) / half in t, which t^k amplifies k times: on a
  // short interval far from zero ([0.97, 1]) that, not the rule, dominates. The tolerance is
  // therefore 1e-14 (k + 1) (1 + (|a| + |b|) / (b - a)) of the sum of |terms|.
  for (const auto& [a, b] : kIntervals) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const double conditioning = 1.0 + (std::abs(a) + std::abs(b)) / (b - a);
    for (int n = 1; n <= kMaxPoints; ++n) {
      const Quadrature q = gauss_legendre(n, a, b);
      for (int k = 0; k <= 2 * n - 1; ++k) {
        double sum = 0.0, scale = 0.0;
        for (int i = 0; i < n; ++i) {
          const double term = q.weights[i] * std::pow((q.nodes[i] - mid) / half, k);
          sum += term;
          scale += std::abs(term);
        }
        const double exact = k % 2 == 0 ? 2.0 * half / (k + 1) : 0.0;
        EXPECT_NEAR(sum, exact, 1e-14 * (k + 1) * conditioning * scale)
            << "n " << n << " degree " << k << " on [" << a << ", " << b << "]";
      }
    }
  }
}

TEST(GaussLegendre, ExactForPowersOfXOnPositiveInterval) {
  // Plain powers of x on an interval away from zero (all terms positive, no cancellation):
  //   int_a^b x^k dx = (b^(k+1) - a^(k+1)) / (k + 1).
  const double a = 0.2, b = 0.97;
  for (int n = 1; n <= kMaxPoints; ++n) {
    const Quadrature q = gauss_legendre(n, a, b);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += q.weights[i] * std::pow(q.nodes[i], k);
      const double exact = (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
      EXPECT_NEAR(sum, exact, kRoundingRel * exact) << "n " << n << " degree " << k;
    }
  }
}

TEST(GaussLegendre, NotExactForDegree2n) {
  // The rule error for t^(2n) on [-1, 1] is 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) (Abramowitz &
  // Stegun 25.4.30 with f^(2n) = (2n)!): about 0.67 for n = 1, 3e-6 for n = 10. Checked where it
  // is far above rounding (n <= 10), which shows degree 2n - 1 is the real limit.
  for (int n = 1; n <= 10; ++n) {
    const Quadrature q = gauss_legendre(n, -1.0, 1.0);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += q.weights[i] * std::pow(q.nodes[i], 2 * n);
    const double exact = 2.0 / (2 * n + 1);
    double factor = std::pow(2.0, 2 * n + 1) / (2 * n + 1);
    for (int j = 1; j <= n; ++j) factor *= std::pow(j, 4);
    for (int j = 1; j <= 2 * n; ++j) factor /= static_cast<double>(j) * j;
    // Gauss under-integrates even powers (the error term is positive): exact - rule = factor.
    // Relative 1e-8: the rule sum itself is good to 1e-15, the closed form to rounding.
    EXPECT_NEAR(exact - sum, factor, 1e-8 * factor + 1e-15) << "n " << n;
  }
}

TEST(GaussLegendre, RejectsFewerThanOnePoint) {
  EXPECT_THROW(gauss_legendre(0, 0.0, 1.0), InputError);
  EXPECT_THROW(gauss_legendre(-3, 0.0, 1.0), InputError);
}

}  // namespace
}  // namespace rotorcraft::numerics
