#pragma once
// Lifting-surface correction for close blade-vortex encounters (seed Part I section 3.1 and its
// ref. [22], Johnson 1971). Derivation, fit and limits: docs/theory/lifting-surface-correction.md.
//
// Model problem, all lengths divided by the blade semichord b: an infinite-span flat plate of
// chord 2 in a free stream V along the chord, and a straight infinite vortex Gamma in a plane
// parallel to the wing, a distance h below it, at angle A to the span axis (A = 0: parallel to
// the span; A = pi/2: parallel to the free stream), convected with the free stream. At a blade
// point whose in-plane distance from the projected vortex line is x (= y sin A along the span),
// strip theory gives the section lift L_ll = rho V Gamma G, G = -x / (x^2 + h^2); the
// lifting-surface approximation gives L_ls = rho V Gamma F,
//   F(x, h, A) = -int_0^inf e^{-k h} R(k) sin(k x) dk,   R(k) = |S(k |cos A|)| T(k |sin A|),
// the response of the wing to each Fourier component (an oblique frozen gust of wavenumber k
// normal to the vortex line) relative to its strip value. The correction multiplies the
// segment's induced velocity by L_ls / L_ll = F / G.
#include <complex>
#include <functional>

namespace rotorcraft::wake {

// Theodorsen's lift-deficiency function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = H_n^(2) =
// J_n - i Y_n (k reduced frequency omega b / V). C(0) = 1; C(-k) = conj(C(k)).
std::complex<double> theodorsen(double k);

// Sears function for a frozen sinusoidal gust w0 exp(i sigma (t - x)) (x from mid-chord):
// S = [J0 - i J1] C + i J1, lift 2 pi rho V b w0 S exp(i sigma t). S(0) = 1, S(-s) = conj(S(s)).
std::complex<double> sears(double sigma);

// |S(sigma)|: the Bessel closed form up to |sigma| = 200, beyond it the asymptotic
// (2 pi sigma)^{-1/2} (1 - 1/(32 sigma^2)) (relative error < 1e-10 there).
double sears_magnitude(double sigma);

// T(kappa): steady lift of the infinite flat plate in the upwash w0 cos(kappa y), relative to
// strip theory (2 pi w0 per unit V), kappa the spanwise wavenumber (/ semichord), |kappa| used.
// Fit to the spanwise-periodic vortex-lattice solution (docs, section 4):
//   1/T = pi kappa + exp(-2 kappa) [1 + (2 - pi/2) kappa - 0.0223 kappa^2
//                                   - 0.376 kappa^2 ln(kappa / (1 + kappa))],
// relative error < 2e-4 for kappa in [0, 12]; exact limits 1 - pi kappa / 2 (lifting line) at
// small kappa and 1 / (pi kappa) (exponentially close) at large kappa.
double spanwise_response(double kappa);

// R: the modelled response to the Fourier component of wavenumber k (/ semichord) normal to a
// vortex line at angle A: |S(k |cos A|)| T(k |sin A|) (product form; the Sears phase dropped).
double oblique_gust_response(double k, double A);

// F / G for an arbitrary real response R(k) (R(0) = 1, R >= 0), by quadrature of
// int_0^inf e^{-k h} R(k) sin(k x) dk over the closed form x / (x^2 + h^2) (x = 0: the limit
// h^2 int_0^inf k e^{-k h} R(k) dk). |x| and |h| are used; x = h = 0 returns 0 (the limit of
// any response that decays at large k). `tolerance`: absolute, on the ratio.
double ratio_for_response(double x, double h, const std::function<double(double)>& response,
                          double tolerance = 1e-10);

inline constexpr double kLiftingSurfaceMinDistance = 0.01;  // rho clamp (semichords)

// L_ls / L_ll for the blade point at in-plane distance x (either sign) from the projected
// vortex line, vortex height h (|h| used) and crossing angle A (rad, any value), x and h in
// semichords of the local blade. Tricubic interpolation of a table built at first use
// (thread-safe) over (ln(1 + |cos A| / (rho xi0)), ln(1 + |sin A| / (rho xi0)), atan2(|x|, |h|)),
// rho = sqrt(x^2 + h^2); absolute error < 5e-4 against lifting_surface_ratio_reference (1.6e-4
// measured). The first call builds the table (~0.13 s; other callers wait for it).
// Result in (0, 1.0013): it grows with |x| at fixed h and with rho along each ray x/h, tends to 0
// at the vortex (~ rho^p, p = 1/2 at A = 0, 1 at A = pi/2, 3/2 between) and to 1 far away,
// 1 - ratio ~ pi (|cos A| + |sin A|) h / rho^2, slowly: 0.7 at x = 0, h = 8 (four chords).
// Near h = 0 it passes 1 by up to 1.3e-3 around |x| ~ 50. rho below kLiftingSurfaceMinDistance
// is raised to it (keeping x/h), which over-estimates the ratio there, inside any vortex core.
// Exactly 1 at rho = inf and for non-finite input.
double lifting_surface_ratio(double x, double h, double A);

// The same by direct quadrature with the Bessel-function Sears magnitude (slow: ~1 ms).
double lifting_surface_ratio_reference(double x, double h, double A);

}  // namespace rotorcraft::wake
