#include "core/structure/beam_functions.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "base/error.hpp"

namespace rotorcraft::structure {

namespace {

double solve_eigenvalue(BeamEnd end, int n) {
  constexpr double pi = std::numbers::pi;
  // Newton on a form without overflow: cos b + 1 / cosh b (clamped-free) and
  // sin b - cos b tanh b (pinned-free); the roots approach (2n - 1) pi / 2 and (4n + 1) pi / 4.
  double b = end == BeamEnd::clamped_free ? (n == 1 ? 1.8751 : (2 * n - 1) * pi / 2)
                                          : (4 * n + 1) * pi / 4;
  for (int it = 0; it < 50; ++it) {
    double g, dg;
    if (end == BeamEnd::clamped_free) {
      g = std::cos(b) + 1.0 / std::cosh(b);
      dg = -std::sin(b) - std::tanh(b) / std::cosh(b);
    } else {
      const double th = std::tanh(b);
      g = std::sin(b) - std::cos(b) * th;
      dg = std::cos(b) + std::sin(b) * th - std::cos(b) * (1 - th * th);
    }
    const double step = g / dg;
    b -= step;
    if (std::abs(step) < 1e-15 * b) break;
  }
  return b;
}

constexpr int kTabulated = 64;

}  // namespace

double beam_eigenvalue(BeamEnd end, int n) {
  require(n >= 1, "beam mode number", n, "must be >= 1");
  // The first modes of both ends, solved once (thread-safe static initialisation): the basis
  // functions are evaluated at every quadrature point.
  static const auto table = [] {
    std::array<std::array<double, kTabulated>, 2> t{};
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < kTabulated; ++k)
        t[e][k] = solve_eigenvalue(e == 0 ? BeamEnd::clamped_free : BeamEnd::pinned_free, k + 1);
    return t;
  }();
  if (n <= kTabulated) return table[end == BeamEnd::clamped_free ? 0 : 1][n - 1];
  return solve_eigenvalue(end, n);
}

std::array<double, 3> beam_function(BeamEnd end, int n, double x) {
  const double b = beam_eigenvalue(end, n);
  const double eb = std::exp(-b);
  if (end == BeamEnd::clamped_free) {
    // phi = cosh bx - cos bx - s (sinh bx - sin bx), s = (sinh b - sin b) / (cosh b + cos b);
    // cosh bx - s sinh bx = a e^{b (x - 1)} + (1 + s) / 2 e^{-bx} with
    // a = (1 - s) e^b / 2 = (e^-b + cos b + sin b) / (1 + e^-2b + 2 cos b e^-b).
    const double den = 1 + eb * eb + 2 * std::cos(b) * eb;
    const double s = (1 - eb * eb - 2 * std::sin(b) * eb) / den;
    const double a = (eb + std::cos(b) + std::sin(b)) / den;
    const double grow = a * std::exp(b * (x - 1)), decay = 0.5 * (1 + s) * std::exp(-b * x);
    const double c = std::cos(b * x), sn = std::sin(b * x);
    return {grow + decay - c + s * sn, b * (grow - decay + sn + s * c),
            b * b * (grow + decay + c - s * sn)};
  }
  // phi = sin bx + (sin b / sinh b) sinh bx, with sinh bx / sinh b written in exponentials.
  const double k = std::sin(b) / (1 - eb * eb);
  const double e1 = std::exp(b * (x - 1)), e2 = std::exp(-b * (x + 1));
  const double c = std::cos(b * x), sn = std::sin(b * x);
  return {sn + k * (e1 - e2), b * (c + k * (e1 + e2)), b * b * (-sn + k * (e1 - e2))};
}

}  // namespace rotorcraft::structure
