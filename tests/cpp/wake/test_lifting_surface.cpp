// Lifting-surface correction for close blade-vortex encounters (seed Part I section 3.1,
// docs/theory/lifting-surface-correction.md). The Theodorsen and Sears functions against textbook
// values, their limits and a frequency-domain vortex lattice; the spanwise response fit against a
// spanwise-periodic vortex lattice written here; the tabulated ratio against its quadrature.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "core/wake/lifting_surface.hpp"

namespace rotorcraft::wake {
namespace {

constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;
const cd I(0.0, 1.0);

// ---------------------------------------------------------------------------------------------
// Theodorsen and Sears functions.

TEST(LiftingSurface, TheodorsenMatchesTextbookValues) {
  // Tabulated C(k) = F + i G (Bisplinghoff, Ashley & Halfman, to 3 decimals): tolerance 1e-3
  // covers the rounding of the table.
  EXPECT_EQ(theodorsen(0.0), cd(1.0, 0.0));
  const struct { double k, F, G; } table[] = {
      {0.05, 0.909, -0.130}, {0.1, 0.832, -0.172}, {0.2, 0.728, -0.189},
      {0.5, 0.598, -0.151},  {1.0, 0.539, -0.100}};
  for (const auto& t : table) {
    EXPECT_NEAR(theodorsen(t.k).real(), t.F, 1e-3) << "k " << t.k;
    EXPECT_NEAR(theodorsen(t.k).imag(), t.G, 1e-3) << "k " << t.k;
  }
  // Limits: Re C -> 1 - pi k / 2 at small k (next term O(k^2 ln^2 k), 8e-7 at k = 1e-4);
  // C -> 1/2 at large k (with the O(1/k) tail, tolerance 1/(4k)).
  EXPECT_NEAR(theodorsen(1e-4).real(), 1 - pi / 2 * 1e-4, 3e-6);
  EXPECT_NEAR(std::abs(theodorsen(1e3) - 0.5), 0.0, 2.5e-4);
  EXPECT_EQ(theodorsen(-0.3), std::conj(theodorsen(0.3)));
}

TEST(LiftingSurface, SearsLimits) {
  EXPECT_EQ(sears(0.0), cd(1.0, 0.0));
  EXPECT_EQ(sears(-0.7), std::conj(sears(0.7)));
  // Small sigma: |S| = 1 - pi sigma / 2 + O(sigma ln^2 sigma) (the log terms of G); at
  // sigma = 1e-4 that remainder is ~ 1e-7 ln^2 ... < 1e-5.
  EXPECT_NEAR(std::abs(sears(1e-4)), 1 - pi / 2 * 1e-4, 1e-5);
  // Large sigma: |S| sqrt(2 pi sigma) = 1 - 1/(32 sigma^2) + O(sigma^-4); tolerance 1e-5 at
  // sigma >= 10 (measured remainder 2e-6 at 10).
  for (double s : {10.0, 30.0, 100.0, 200.0}) {
    EXPECT_NEAR(std::abs(sears(s)) * std::sqrt(2 * pi * s), 1 - 1 / (32 * s * s), 1e-5)
        << "sigma " << s;
  }
  // sears_magnitude switches to that asymptote above 200: continuous there to 1e-10.
  EXPECT_NEAR(sears_magnitude(200.0) / std::abs(sears(200.0)), 1.0, 1e-10);
  EXPECT_NEAR(sears_magnitude(200.0 + 1e-9) / std::abs(sears(200.0)), 1.0, 1e-10);
  // |S| decreases monotonically (the proof that the ratio is positive uses it).
  double previous = 1.0;
  for (double s = 0.01; s < 300; s *= 1.05) {
    EXPECT_LT(sears_magnitude(s), previous) << "sigma " << s;
    previous = sears_magnitude(s);
  }
}

// E1(i z) = int_z^inf e^{-i u} / u du (z > 0), by turning the ray to u = z - i t, where the
// integrand decays as e^{-t}: -i e^{-i z} int_0^inf e^{-t} / (z - i t) dt, 8-point
// Gauss-Legendre on panels of 0.25 up to t = 45.
cd e1_imaginary(double z) {
  static const double xg[4] = {0.183434642495649805, 0.525532409916328986,
                               0.796666477413626740, 0.960289856497536232};
  static const double wg[4] = {0.362683783378361983, 0.313706645877887287,
                               0.222381034453374471, 0.101228536290376259};
  cd sum = 0;
  for (double a = 0; a < 45; a += 0.25)
    for (int j = 0; j < 4; ++j)
      for (double sgn : {-1.0, 1.0}) {
        const double t = a + 0.125 * (1 + sgn * xg[j]);
        sum += 0.125 * wg[j] * std::exp(-t) / (z - I * t);
      }
  return -I * std::exp(-I * z) * sum;
}

// Frequency-domain 2D vortex lattice for the gust w0 e^{i sigma (t - x)} (semichord units):
// N panels, vortices at the quarter chords, collocation at three-quarter chords; the shed wake
// gamma_w(xi) = -i sigma Gamma_total e^{-i sigma (xi - 1)} (convected at V = 1) is lumped the
// same way on 4N wake panels of the same length, and continuous beyond (E1). Lift from the
// unsteady Kutta-Joukowski pressure rho (V gamma + d/dt int gamma): L / (2 pi rho V b w0).
cd sears_vortex_lattice(double sigma, int n) {
  const double dx = 2.0 / n;
  const int m = 4 * n;
  std::vector<double> xv(n), xc(n);
  for (int j = 0; j < n; ++j) {
    xv[j] = -1 + (j + 0.25) * dx;
    xc[j] = -1 + (j + 0.75) * dx;
  }
  const double x0 = 1 + m * dx;  // start of the continuous wake
  Eigen::MatrixXcd a(n, n);
  Eigen::VectorXcd rhs(n);
  for (int i = 0; i < n; ++i) {
    cd wake = 0;  // upwash at xc[i] per unit total bound circulation
    for (int k = 0; k < m; ++k) {
      const double xw = 1 + (k + 0.25) * dx;
      wake += -1 / (2 * pi * (xc[i] - xw)) * (-I * sigma * std::exp(-I * sigma * (xw - 1)) * dx);
    }
    const double d = x0 - xc[i];
    wake += -I * sigma / (2 * pi) * std::exp(-I * sigma * (x0 - 1)) * std::exp(I * sigma * d) *
            e1_imaginary(sigma * d);
    for (int j = 0; j < n; ++j) a(i, j) = -1 / (2 * pi * (xc[i] - xv[j])) + wake;
    rhs(i) = -std::exp(-I * sigma * xc[i]);
  }
  const Eigen::VectorXcd gamma = a.partialPivLu().solve(rhs);
  cd lift = 0;
  for (int j = 0; j < n; ++j) lift += gamma(j) * (1.0 + I * sigma * (1 - xv[j]));
  return lift / (2 * pi);
}

TEST(LiftingSurface, SearsMatchesFrequencyDomainVortexLattice) {
  // The lattice converges as 1/N (the shed-wake start at the trailing edge); Richardson
  // extrapolation from N = 64 and 128 leaves 2e-5 for sigma <= 2 and 1.2e-4 at sigma = 4
  // (measured against the Bessel form): tolerance 2.5e-4 on the complex value, which also
  // checks the phase convention (gust phase referred to mid-chord).
  for (double sigma : {0.1, 0.5, 1.0, 2.0, 4.0}) {
    const cd coarse = sears_vortex_lattice(sigma, 64), fine = sears_vortex_lattice(sigma, 128);
    const cd extrapolated = 2.0 * fine - coarse;
    EXPECT_LT(std::abs(extrapolated - sears(sigma)), 2.5e-4) << "sigma " << sigma;
    EXPECT_LT(std::abs(fine - coarse), 0.01) << "sigma " << sigma;  // converging
  }
}

// ---------------------------------------------------------------------------------------------
// Steady spanwise response: the flat plate x in [-1, 1] in the upwash w0 cos(kappa y).

// int_0^z K0(t) dt = pi/2 - int_z^inf K0 = pi/2 - int_0^inf e^{-z cosh u} / cosh u du; the
// integrand is even and analytic in |Im u| < pi/2, so the trapezoidal rule with step 0.1 is
// accurate to ~e^{-pi^2 / 0.1}.
double k0_integral(double z) {
  const double step = 0.1;
  double tail = 0.5 * std::exp(-z);
  for (double u = step; z * std::cosh(u) < 60; u += step)
    tail += std::exp(-z * std::cosh(u)) / std::cosh(u);
  return 0.5 * pi - step * tail;
}

// Upwash at distance d = x - x_j behind a spanwise vortex line of strength cos(kappa y) at x_j
// with its trailed sheet (strength kappa sin(kappa y), from x_j to +inf), in the plane y = 0:
// bound line -(kappa/2pi) sgn(d) K1(kappa |d|) (from int cos(kappa eta)/(d^2 + eta^2)^{3/2} =
// 2 kappa K1(kappa |d|)/|d|) and sheet -(kappa^2/2pi) int_{x_j}^inf K0(kappa |x - xi|) dxi.
double spanwise_kernel(double d, double kappa) {
  const double z = kappa * std::abs(d), sgn = d > 0 ? 1.0 : -1.0;
  return -kappa / (2 * pi) * (sgn * std::cyl_bessel_k(1.0, z) + 0.5 * pi + sgn * k0_integral(z));
}

TEST(LiftingSurface, SpanwiseKernelLimits) {
  // Small kappa: the 2D vortex -1/(2 pi d) plus the lifting-line trailed-wake downwash -kappa/4
  // (half the infinite sheet's kappa/2): tolerance O(kappa^2 d ln) ~ 1e-7 at kappa = 1e-4.
  for (double d : {-1.5, -0.5, 0.5, 1.5})
    EXPECT_NEAR(spanwise_kernel(d, 1e-4), -1 / (2 * pi * d) - 1e-4 / 4, 1e-7) << "d " << d;
  // Far ahead nothing; far behind the full 2D sheet -kappa/2 (K1 and the K0 tail ~ e^{-z}).
  EXPECT_NEAR(spanwise_kernel(-40.0, 1.0), 0.0, 1e-15);
  EXPECT_NEAR(spanwise_kernel(40.0, 1.0), -0.5, 1e-15);
}

// Lift / strip lift (2 pi w0) of the spanwise-periodic vortex lattice with n uniform chordwise
// panels (horseshoes at the quarter chords, collocation at three-quarter chords).
double spanwise_vortex_lattice(double kappa, int n) {
  const double dx = 2.0 / n;
  // Uniform panels: the influence depends only on i - j (distance (i - j + 1/2) dx).
  std::vector<double> kernel(2 * n - 1);
  for (int k = -(n - 1); k <= n - 1; ++k)
    kernel[k + n - 1] = spanwise_kernel((k + 0.5) * dx, kappa);
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = kernel[i - j + n - 1];
  const Eigen::VectorXd gamma = a.partialPivLu().solve(Eigen::VectorXd::Constant(n, -1.0));
  return gamma.sum() / (2 * pi);
}

TEST(LiftingSurface, SpanwiseResponseMatchesPeriodicVortexLattice) {
  // The lattice error is O(N^-2) (1e-6 relative at N = 128); the fit claims 2e-4 relative over
  // kappa in [0, 12] (measured 1.6e-4 against a finer lattice): tolerance 2.5e-4 relative.
  for (double kappa : {0.01, 0.05, 0.2, 0.35, 0.5, 1.0, 2.0, 2.8, 4.0, 8.0, 12.0}) {
    const double coarse = spanwise_vortex_lattice(kappa, 64);
    const double fine = spanwise_vortex_lattice(kappa, 128);
    EXPECT_NEAR(fine / coarse, 1.0, 2e-5) << "kappa " << kappa;  // converged
    EXPECT_NEAR(spanwise_response(kappa) / fine, 1.0, 2.5e-4) << "kappa " << kappa;
  }
}

TEST(LiftingSurface, SpanwiseResponseLimits) {
  // Lifting line: one chordwise panel is the lifting line with its trailed wake, Prandtl's
  // 1 / (1 + pi kappa / 2) to O(kappa^2 ln kappa); the converged lattice has the same slope
  // 1 - pi kappa / 2 (its kappa^2 term is ~ -kappa^2 (ln kappa)/2): tolerance kappa^2 (|ln| + 2).
  for (double kappa : {1e-3, 1e-2}) {
    const double tol = kappa * kappa * (std::abs(std::log(kappa)) + 2);
    EXPECT_NEAR(spanwise_vortex_lattice(kappa, 1), 1 / (1 + pi * kappa / 2), tol);
    EXPECT_NEAR(spanwise_vortex_lattice(kappa, 128), 1 - pi * kappa / 2, tol);
    EXPECT_NEAR(spanwise_response(kappa), 1 - pi * kappa / 2, tol);
  }
  // Short waves: the loading collapses to the leading edge and the lift to the crossflow
  // potential jump 2 w0 / kappa, T = 1 / (pi kappa), up to terms ~ e^{-2 kappa} (the lattice
  // gives 2e-8 relative at kappa = 8; the lifting line is off by a factor 2 there).
  EXPECT_NEAR(spanwise_vortex_lattice(8.0, 128) * pi * 8.0, 1.0, 1e-5);
  EXPECT_NEAR(spanwise_response(8.0) * pi * 8.0, 1.0, 1e-6);
  EXPECT_NEAR(spanwise_response(1e6) * pi * 1e6, 1.0, 1e-12);
  EXPECT_EQ(spanwise_response(0.0), 1.0);
  EXPECT_EQ(spanwise_response(-0.4), spanwise_response(0.4));
  double previous = 1.0;
  for (double kappa = 1e-3; kappa < 100; kappa *= 1.1) {
    const double t = spanwise_response(kappa);
    EXPECT_LT(t, previous) << "kappa " << kappa;
    EXPECT_GT(t, 0.0);
    previous = t;
  }
}

// ---------------------------------------------------------------------------------------------
// The ratio L_ls / L_ll.

TEST(LiftingSurface, RatioQuadratureExactCases) {
  // R = 1: strip theory itself; R = e^{-b k}: int e^{-k (h + b)} sin(k x) dk =
  // x / (x^2 + (h + b)^2), so the ratio is (x^2 + h^2) / (x^2 + (h + b)^2). The h = 0 cases run
  // the alternating tail. Tolerance 1e-8 (the quadrature aims at 1e-10).
  for (double x : {0.0, 0.3, 2.0, 40.0})
    for (double h : {0.0, 0.1, 1.0, 8.0}) {
      if (x == 0 && h == 0) continue;
      EXPECT_NEAR(ratio_for_response(x, h, [](double) { return 1.0; }), 1.0, 1e-8);
      for (double b : {0.05, 1.0}) {
        const double exact = (x * x + h * h) / (x * x + (h + b) * (h + b));
        EXPECT_NEAR(ratio_for_response(x, h, [b](double k) { return std::exp(-b * k); }), exact,
                    1e-8)
            << "x " << x << " h " << h << " b " << b;
      }
    }
  // Slowly decaying responses (|S| ~ k^{-1/2} at A = 0) against QUADPACK's QAWF Fourier
  // integrator (scipy.integrate.quad, weight 'sin', h = 1e-9 for h = 0) with the same R:
  // tolerance 1e-7 (QAWF's own accuracy).
  const struct { double x, h, A, ratio; } qawf[] = {
      {1, 0, 0, 0.474144714},     {1, 0, pi / 2, 0.392787881}, {0.5, 0.05, pi / 4, 0.109109024},
      {10, 1, 0, 0.912061868},    {0, 1, pi / 2, 0.236736750}, {3, 0, 1.0, 0.619560503},
      {0.2, 0, 0.2, 0.084433584}};
  for (const auto& q : qawf)
    EXPECT_NEAR(lifting_surface_ratio_reference(q.x, q.h, q.A), q.ratio, 1e-7)
        << "x " << q.x << " h " << q.h << " A " << q.A;
}

TEST(LiftingSurface, TableMatchesReference) {
  // Tricubic interpolation of ln(ratio): measured 1.6e-4 at worst over 3000 random points;
  // tolerance 5e-4 absolute (and 5e-3 relative where the ratio is small).
  for (double x : {0.0, -0.1, 0.5, 1.0, -2.0, 5.0, 20.0})
    for (double h : {0.0, 0.05, 0.2, 0.5, 1.0, 2.0, 5.0, 20.0})
      for (double A : {0.0, 0.3, pi / 4, 1.2, pi / 2, 2.5, -1.0}) {
        if (std::hypot(x, h) < kLiftingSurfaceMinDistance) continue;
        const double table = lifting_surface_ratio(x, h, A);
        const double reference = lifting_surface_ratio_reference(x, h, A);
        EXPECT_NEAR(table, reference, std::min(5e-4, 5e-3 * reference))
            << "x " << x << " h " << h << " A " << A;
      }
}

TEST(LiftingSurface, RatioLimits) {
  // Far away the ratio tends to 1: 1 - ratio = pi (|cos A| + |sin A|) h / rho^2 from the
  // slopes of |S| and T at 0, with log corrections (10% at h = 200; the Sears term's
  // sigma ln^2 sigma): tolerance 10%. Exactly 1 at infinity and for non-finite input.
  for (double A : {0.0, pi / 4, pi / 2}) {
    const double h = 200, deficit = pi * (std::abs(std::cos(A)) + std::abs(std::sin(A))) / h;
    EXPECT_NEAR((1 - lifting_surface_ratio(0.0, h, A)) / deficit, 1.0, 0.1) << "A " << A;
    EXPECT_NEAR(lifting_surface_ratio(0.0, 1e7, A), 1.0, 1e-6);
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(lifting_surface_ratio(0.0, inf, 0.3), 1.0);
  EXPECT_EQ(lifting_surface_ratio(inf, 1.0, 0.3), 1.0);
  EXPECT_EQ(lifting_surface_ratio(nan, 1.0, 0.3), 1.0);
  EXPECT_EQ(lifting_surface_ratio(1.0, 1.0, nan), 1.0);
  // Finite at x = 0 (where F and G both vanish), continuous and even in x.
  for (double h : {0.05, 0.5, 3.0}) {
    const double at_zero = lifting_surface_ratio(0.0, h, 0.7);
    EXPECT_GT(at_zero, 0.0);
    EXPECT_NEAR(lifting_surface_ratio(1e-7, h, 0.7), at_zero, 1e-7);
    EXPECT_EQ(lifting_surface_ratio(-0.3 * h, h, 0.7), lifting_surface_ratio(0.3 * h, h, 0.7));
    EXPECT_EQ(lifting_surface_ratio(0.3 * h, -h, 0.7), lifting_surface_ratio(0.3 * h, h, 0.7));
  }
  // Below the table's distance the point is moved out to it along the same direction.
  EXPECT_EQ(lifting_surface_ratio(0.0, 0.0, 0.7),
            lifting_surface_ratio(0.0, kLiftingSurfaceMinDistance, 0.7));
  EXPECT_NEAR(lifting_surface_ratio(0.001, 0.001, 0.7),
              lifting_surface_ratio(0.01 / std::sqrt(2), 0.01 / std::sqrt(2), 0.7), 1e-12);
  // A enters through |cos A| and |sin A| only.
  for (double A : {0.4, 1.1})
    for (double B : {-A, pi - A, pi + A})
      EXPECT_NEAR(lifting_surface_ratio(0.6, 0.4, B), lifting_surface_ratio(0.6, 0.4, A), 1e-12);
}

TEST(LiftingSurface, ParallelAndPerpendicularVorticesUseOneFactor) {
  // A = 90 deg (vortex along the chord): steady spanwise wave only, R = T; A = 0 (vortex along
  // the span): chordwise gust only, R = |S|. The reference equals the one-factor quadrature to
  // 1e-9 (cos(pi/2) = 6e-17 leaves |S| = 1 - 1e-16), the table to its 5e-4.
  const auto steady = [](double k) { return spanwise_response(k); };
  const auto gust = [](double k) { return sears_magnitude(k); };
  for (double x : {0.0, 0.4, 3.0})
    for (double h : {0.1, 1.0}) {
      const double r90 = ratio_for_response(x, h, steady), r0 = ratio_for_response(x, h, gust);
      EXPECT_NEAR(lifting_surface_ratio_reference(x, h, pi / 2), r90, 1e-9);
      EXPECT_NEAR(lifting_surface_ratio_reference(x, h, 0.0), r0, 1e-9);
      EXPECT_NEAR(lifting_surface_ratio(x, h, pi / 2), r90, 5e-4);
      EXPECT_NEAR(lifting_surface_ratio(x, h, 0.0), r0, 5e-4);
    }
  for (double k : {0.0, 0.3, 5.0}) {
    EXPECT_NEAR(oblique_gust_response(k, pi / 2), spanwise_response(k), 1e-15);
    EXPECT_EQ(oblique_gust_response(k, 0.0), sears_magnitude(k));
  }
}

TEST(LiftingSurface, RatioIsPositiveAndGrowsWithDistance) {
  // R decreases from 1, so e^{-kh} R(k) is positive and decreasing and its sine transform is
  // positive: 0 < ratio. The ratio grows with the distance rho along every ray x/h = const
  // (up to rho = 20 on h = 0), and with |x| at fixed h. It is not monotone in h at fixed x:
  // for |x| > h the far-field deficit pi (|cos A| + |sin A|) h / rho^2 grows with h, so raising
  // the vortex first lowers the ratio (minimum near h ~ |x|). Near h = 0 the ratio passes 1 by
  // up to 1.3e-3 around |x| ~ 50 before returning to 1 (the lift spread along the span by the
  // lifting surface), so the bound checked there is 1.002.
  for (double A : {0.0, 0.5, pi / 4, 1.3, pi / 2}) {
    for (double theta : {0.0, 0.3, 0.8, 1.2, 1.45, pi / 2}) {
      double previous = 0.0;
      for (double rho : {0.02, 0.1, 0.3, 1.0, 3.0, 10.0, 20.0}) {
        const double r = lifting_surface_ratio_reference(rho * std::sin(theta),
                                                         rho * std::cos(theta), A);
        EXPECT_GT(r, previous) << "A " << A << " theta " << theta << " rho " << rho;
        previous = r;
      }
    }
    for (double h : {0.0, 0.1, 1.0, 5.0}) {
      double previous = 0.0;
      for (double x : {0.0, 0.2, 1.0, 5.0, 20.0}) {
        if (x == 0 && h == 0) continue;
        const double r = lifting_surface_ratio_reference(x, h, A);
        EXPECT_GT(r, previous) << "A " << A << " x " << x << " h " << h;
        previous = r;
      }
    }
    for (double x : {30.0, 56.0, 100.0, 300.0}) {
      const double r = lifting_surface_ratio_reference(x, 0.0, A);
      EXPECT_GT(r, 0.99);
      EXPECT_LT(r, 1.002);
    }
  }
  // At fixed x = 5 the ratio dips as the vortex is raised towards h ~ x, then recovers.
  const double low = lifting_surface_ratio_reference(5.0, 0.1, pi / 2);
  const double mid = lifting_surface_ratio_reference(5.0, 4.0, pi / 2);
  const double high = lifting_surface_ratio_reference(5.0, 100.0, pi / 2);
  EXPECT_LT(mid, low);
  EXPECT_LT(mid, high);
}

}  // namespace
}  // namespace rotorcraft::wake
