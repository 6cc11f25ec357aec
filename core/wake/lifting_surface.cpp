#include "core/wake/lifting_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace rotorcraft::wake {

namespace {

constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Quadrature for ratio_for_response.

// Gauss-Kronrod 7/15 (QUADPACK qk15): abscissae of the 15-point rule on [-1, 1], the Kronrod
// weights, and the 7-point Gauss weights (Gauss nodes are the odd entries).
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double a, b, value, error;
};

template <class F>
Piece gauss_kronrod(const F& f, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const double fc = f(mid);
  double kronrod = kWgk[7] * fc, gauss = kWg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double sum = f(mid - half * kXgk[j]) + f(mid + half * kXgk[j]);
    kronrod += kWgk[j] * sum;
    if (j % 2 == 1) gauss += kWg[j / 2] * sum;
  }
  return {a, b, kronrod * half, std::abs((kronrod - gauss) * half)};
}

// Globally adaptive: split the piece with the largest error estimate until the total is below
// the absolute tolerance (or the piece budget is spent; the estimate |K15 - G7| is pessimistic).
template <class F>
double adaptive(const F& f, double a, double b, double tolerance) {
  std::vector<Piece> heap{gauss_kronrod(f, a, b)};
  const auto by_error = [](const Piece& p, const Piece& q) { return p.error < q.error; };
  double error = heap.front().error;
  for (int split = 0; error > tolerance && split < 2000; ++split) {
    std::pop_heap(heap.begin(), heap.end(), by_error);
    const Piece worst = heap.back();
    heap.pop_back();
    const double mid = 0.5 * (worst.a + worst.b);
    for (const Piece& p : {gauss_kronrod(f, worst.a, mid), gauss_kronrod(f, mid, worst.b)}) {
      heap.push_back(p);
      std::push_heap(heap.begin(), heap.end(), by_error);
    }
    error = 0;
    for (const Piece& p : heap) error += p.error;
  }
  double value = 0;
  for (const Piece& p : heap) value += p.value;
  return value;
}

// int_0^inf f(q) dq for f = e^{-q c} R(q / rho) sin(q s) / s (c = h / rho, s = |x| / rho), the
// ratio in the variable q = k rho. The factor e^{-q c} ends the range at q = 40 / c; where it
// decays slowly (h << |x|) the rest is an alternating series over half periods pi / s, summed
// by Euler's transform (repeated averaging of the partial sums), which converges quickly since
// R varies smoothly there.
template <class F>
double ratio_integral(const F& f, double c, double s, double tolerance) {
  constexpr double kDecay = 40.0;     // e^{-40} ~ 4e-18
  constexpr double kResolved = 10.0;  // q beyond which R(q / rho) is a smooth tail, roughly
  constexpr int kTerms = 40, kAverages = 20;
  const double q_decay = c > 0 ? kDecay / c : std::numeric_limits<double>::infinity();
  const double period = s > 0 ? pi / s : std::numeric_limits<double>::infinity();
  if (period >= q_decay) return adaptive(f, 0.0, q_decay, tolerance);
  const double q0 = period * std::ceil(std::min(kResolved, q_decay) / period);
  double value = adaptive(f, 0.0, q0, 0.5 * tolerance);
  std::array<double, kTerms + 1> partial{};
  int n = 0;
  double sum = 0;
  for (; n < kTerms && q0 + n * period < q_decay; ++n) {
    partial[n] = sum;
    sum += gauss_kronrod(f, q0 + n * period, q0 + (n + 1) * period).value;
  }
  partial[n] = sum;
  if (n < kTerms) return value + sum;  // the decay ended the series
  const int m = kAverages;
  for (int level = 0; level < m; ++level)
    for (int j = n - m; j < n - level; ++j) partial[j] = 0.5 * (partial[j] + partial[j + 1]);
  return value + partial[n - m];
}

// ---------------------------------------------------------------------------------------------
// Four-point Lagrange interpolation on a uniform grid, for both tables below.

struct Stencil {
  int first;  // index of the first of the four nodes
  double w[4];
};

// s: position in node units (0 .. n - 1), clamped to the grid; edge cells use the one-sided
// stencil of their neighbour.
Stencil stencil(double s, int n) {
  s = std::clamp(s, 0.0, static_cast<double>(n - 1));
  const int i = std::clamp(static_cast<int>(s), 1, n - 3);
  const double t = s - i;
  return {i - 1,
          {-t * (t - 1) * (t - 2) / 6, (t + 1) * (t - 1) * (t - 2) / 2,
           -(t + 1) * t * (t - 2) / 2, (t + 1) * t * (t - 1) / 6}};
}

// |S(sigma)| for the table build, where the Bessel functions would cost seconds: the smooth
// f(v) = |S| sqrt(1 + 2 pi sigma) (1 at sigma = 0 and at infinity) tabulated over
// v = sigma / (1 + sigma) in [0, 1]. Relative error < 3e-6 (largest near sigma = 1e-3, from
// the log terms of C), far below the table's own interpolation error.
class SearsMagnitudeTable {
 public:
  SearsMagnitudeTable() {
    for (int j = 0; j < kNodes; ++j) {
      const double v = static_cast<double>(j) / (kNodes - 1);
      const double sigma = v / (1 - v);
      f_[j] = j == kNodes - 1 ? 1.0 : sears_magnitude(sigma) * std::sqrt(1 + 2 * pi * sigma);
    }
  }
  double operator()(double sigma) const {
    const Stencil st = stencil(sigma / (1 + sigma) * (kNodes - 1), kNodes);
    double f = 0;
    for (int a = 0; a < 4; ++a) f += st.w[a] * f_[st.first + a];
    return f / std::sqrt(1 + 2 * pi * sigma);
  }

 private:
  static constexpr int kNodes = 513;
  std::array<double, kNodes> f_{};
};

// ---------------------------------------------------------------------------------------------
// The ratio table. The ratio depends on (x, h, A) only through xi1 = |cos A| / rho,
// xi2 = |sin A| / rho (the two wavenumber scales of R(q / rho)) and theta = atan2(|x|, |h|).
// Coordinates u = ln(1 + xi / xi0) resolve both the far field (ratio -> 1 linearly in xi as
// xi -> 0, reached exactly at u = 0) and the near field (ln ratio ~ -p ln xi). The table holds
// ln(ratio), smooth in all three coordinates.
constexpr double kXi0 = 1e-3;
constexpr double kXiMax = 1 / kLiftingSurfaceMinDistance;
constexpr int kNu = 28, kNtheta = 12;

class RatioTable {
 public:
  RatioTable() {
    const SearsMagnitudeTable sears_fast;
    const double du = u_max() / (kNu - 1), dtheta = 0.5 * pi / (kNtheta - 1);
    for (int i1 = 0; i1 < kNu; ++i1)
      for (int i2 = 0; i2 < kNu; ++i2) {
        const double xi1 = kXi0 * std::expm1(i1 * du), xi2 = kXi0 * std::expm1(i2 * du);
        for (int it = 0; it < kNtheta; ++it) {
          double& v = value_[(i1 * kNu + i2) * kNtheta + it];
          if (i1 == 0 && i2 == 0) {
            v = 0;  // rho = infinity
            continue;
          }
          const double rho = 1 / std::hypot(xi1, xi2), theta = it * dtheta;
          const double cos_a = xi1 * rho, sin_a = xi2 * rho;
          const auto response = [&](double k) {
            return sears_fast(k * cos_a) * spanwise_response(k * sin_a);
          };
          v = std::log(ratio_for_response(rho * std::sin(theta), rho * std::cos(theta), response,
                                          1e-8));
        }
      }
  }

  double operator()(double xi1, double xi2, double theta) const {
    const double scale = (kNu - 1) / u_max();
    const Stencil s1 = stencil(std::log1p(xi1 / kXi0) * scale, kNu);
    const Stencil s2 = stencil(std::log1p(xi2 / kXi0) * scale, kNu);
    const Stencil st = stencil(theta * (kNtheta - 1) / (0.5 * pi), kNtheta);
    double v = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double* row = &value_[((s1.first + a) * kNu + s2.first + b) * kNtheta + st.first];
        const double w = s1.w[a] * s2.w[b];
        v += w * (st.w[0] * row[0] + st.w[1] * row[1] + st.w[2] * row[2] + st.w[3] * row[3]);
      }
    return v;
  }

 private:
  static double u_max() { return std::log1p(kXiMax / kXi0); }
  std::vector<double> value_ = std::vector<double>(kNu * kNu * kNtheta);
};

}  // namespace

// ---------------------------------------------------------------------------------------------

std::complex<double> theodorsen(double k) {
  if (k == 0) return 1.0;
  if (k < 0) return std::conj(theodorsen(-k));
  const std::complex<double> i(0, 1);
  const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + i * h0);
}

std::complex<double> sears(double sigma) {
  if (sigma == 0) return 1.0;
  if (sigma < 0) return std::conj(sears(-sigma));
  const std::complex<double> i(0, 1);
  const double j0 = std::cyl_bessel_j(0.0, sigma), j1 = std::cyl_bessel_j(1.0, sigma);
  return (j0 - i * j1) * theodorsen(sigma) + i * j1;
}

double sears_magnitude(double sigma) {
  sigma = std::abs(sigma);
  if (sigma > 200) return (1 - 1 / (32 * sigma * sigma)) / std::sqrt(2 * pi * sigma);
  return std::abs(sears(sigma));
}

double spanwise_response(double kappa) {
  kappa = std::abs(kappa);
  if (kappa == 0) return 1.0;
  // Beyond kappa = 50 the exponential term is below 1e-43 (and its kappa^2 factor would
  // overflow to inf * 0 at kappa = inf).
  if (kappa > 50) return 1 / (pi * kappa);
  const double g = std::exp(-2 * kappa) *
                   (1 + (2 - 0.5 * pi) * kappa - 0.0223 * kappa * kappa -
                    0.376 * kappa * kappa * std::log(kappa / (1 + kappa)));
  return 1 / (pi * kappa + g);
}

double oblique_gust_response(double k, double A) {
  return sears_magnitude(k * std::cos(A)) * spanwise_response(k * std::sin(A));
}

double ratio_for_response(double x, double h, const std::function<double(double)>& response,
                          double tolerance) {
  x = std::abs(x);
  h = std::abs(h);
  const double rho = std::hypot(x, h);
  if (rho == 0) return 0.0;
  const double c = h / rho, s = x / rho;
  const auto f = [&](double q) {
    const double sinc = s > 0 ? std::sin(q * s) / s : q;  // sin(k x) / x in units of rho
    return std::exp(-q * c) * response(q / rho) * sinc;
  };
  return ratio_integral(f, c, s, tolerance);
}

double lifting_surface_ratio_reference(double x, double h, double A) {
  return ratio_for_response(x, h, [A](double k) { return oblique_gust_response(k, A); }, 1e-11);
}

double lifting_surface_ratio(double x, double h, double A) {
  static const RatioTable table;
  x = std::abs(x);
  h = std::abs(h);
  if (!std::isfinite(x) || !std::isfinite(h) || !std::isfinite(A)) return 1.0;
  double rho = std::hypot(x, h);
  if (rho < kLiftingSurfaceMinDistance) {
    // Keep the direction x / h; at x = h = 0 take the vortex straight below (x = 0).
    if (rho == 0) h = rho = kLiftingSurfaceMinDistance;
    x *= kLiftingSurfaceMinDistance / rho;
    h *= kLiftingSurfaceMinDistance / rho;
    rho = kLiftingSurfaceMinDistance;
  }
  return std::exp(table(std::abs(std::cos(A)) / rho, std::abs(std::sin(A)) / rho,
                        std::atan2(x, h)));
}

}  // namespace rotorcraft::wake
