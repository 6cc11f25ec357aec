#pragma once
// Test-only reference for the blade modes (tests/cpp/structure/test_blade_modes.cpp): an
// independent fine-mesh finite-element solution of the same physics as core/structure/modes.hpp,
// sharing nothing with the implementation but the plain data types (SectionTable, SectionAt).
// Its own table interpolation, quadrature and eigen solution live here.
//
// Bending (rotating, coupled flap-lag): Euler-Bernoulli beam on [e, R] (rotation axis at r = 0),
// cubic Hermite elements, degrees of freedom (w, w', v, v') per node, w flap (out of plane),
// v lag (in plane). Energies per unit length
//   strain    (EI_ww w''^2 + 2 EI_wv w'' v'' + EI_vv v''^2) / 2
//             + Omega^2 T (w'^2 + v'^2) / 2 - Omega^2 m v^2 / 2,   T(r) = int_r^R m rho drho,
//   kinetic   omega^2 m (w^2 + v^2) / 2,
// the stiffness dyadic rotated by the pitch theta = collective + twist(r):
//   EI_ww = EI_f c^2 + EI_l s^2,  EI_vv = EI_f s^2 + EI_l c^2,  EI_wv = (EI_l - EI_f) s c.
// (The sign of EI_wv only flips the sign of v in the shapes; frequencies do not depend on it.)
// Root at r = e (separately for flap and lag; inboard of its offset a direction is held rigid):
// clamped (value and slope zero) or hinged (value zero, rotational spring K on the slope).
// Tip free (natural conditions). Generalised symmetric eigenproblem K x = omega^2 M x, dense,
// solved shifted and inverted with Eigen's GeneralizedSelfAdjointEigenSolver (solve_inverted).
// 6-point Gauss per element (exact for piecewise linear properties at zero twist: the
// integrands are polynomials of degree <= 7; T(r) at a Gauss point is integrated exactly over
// [r, element end] with the same rule).
//
// Accuracy (checked in test_blade_modes.cpp, BladeModesReference.*): frequencies converge as
// h^4; with 100 elements the first four modes are within ~1e-7 of the converged values and of
// the closed forms, and rounding, which grows as h^-4 (~2e-8 at 100 elements, 2e-7 at 200, 4e-6
// at 400 on the first mode), stays below that: 100 elements is the default. Cost: dense
// O((4 n)^3), 0.15 s at 100 elements, 0.8 s at 200.
//
// Torsion (nonrotating): (GJ theta')' + I_theta omega^2 theta = 0 on [e, R], quadratic Lagrange
// (C0) elements, so that theta' may jump where GJ steps; root theta = 0, or a control-system
// spring K_theta theta(e)^2 / 2; tip free.
//
// Element boundaries: the mesh always has nodes at the offsets and at the `breaks` given (use
// table_breaks() for the stations of a SectionTable: steps and kinks), the remaining elements
// spread over the segments in proportion to their length. Properties are sampled at interior
// Gauss points only, so a step at an element boundary is integrated exactly.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/structure/blade_properties.hpp"

namespace rotorcraft::structure::fe_reference {

using Properties = std::function<SectionAt(double r)>;

// ---------------------------------------------------------------------------------------------
// Gauss-Legendre rule on [-1, 1] by Newton iteration on P_n (independent of base/gauss_legendre).
struct Rule {
  std::vector<double> x, w;
};

inline Rule gauss_rule(int n) {
  Rule q;
  q.x.resize(n);
  q.w.resize(n);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // recompute derivative at the converged root
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (x * p1 - p0) / (x * x - 1.0);
    q.x[i] = x;
    q.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return q;
}

// int_a^b f(r) dr with an n-point rule.
template <class F>
double integrate(const F& f, double a, double b, const Rule& q) {
  const double h = 0.5 * (b - a), c = 0.5 * (a + b);
  double s = 0.0;
  for (std::size_t i = 0; i < q.x.size(); ++i) s += q.w[i] * f(c + h * q.x[i]);
  return s * h;
}

// ---------------------------------------------------------------------------------------------
// Properties.

// The reference's own reading of a SectionTable (deliberately not structure::section_at):
// linear between stations; at a repeated station the outboard value when `outboard`.
inline SectionAt interpolate(const SectionTable& t, double r, bool outboard = true) {
  const auto& x = t.r;
  const std::size_t n = x.size();
  if (n == 0) throw std::invalid_argument("fe_reference: empty table");
  auto at = [&](std::size_t i) {
    return SectionAt{t.mass[i], t.EI_flap[i], t.EI_lag[i], t.GJ[i], t.I_theta[i], t.twist[i]};
  };
  // first and last index of the stations equal to x[k]
  auto first_of = [&](std::size_t k) {
    while (k > 0 && x[k - 1] == x[k]) --k;
    return k;
  };
  auto last_of = [&](std::size_t k) {
    while (k + 1 < n && x[k + 1] == x[k]) ++k;
    return k;
  };
  if (r < x.front()) return at(0);
  if (r > x.back()) return at(n - 1);
  if (r == x.front() && (!outboard || last_of(0) == n - 1)) return at(outboard ? last_of(0) : 0);
  if (r == x.back()) return at(outboard ? n - 1 : first_of(n - 1));
  std::size_t i, j;
  if (outboard) {  // x[i] <= r < x[j]
    j = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), r) - x.begin());
    i = j - 1;
  } else {  // x[i] < r <= x[j]
    j = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), r) - x.begin());
    i = j - 1;
  }
  const double u = (r - x[i]) / (x[j] - x[i]);
  auto lin = [&](const std::vector<double>& f) { return f[i] + u * (f[j] - f[i]); };
  return SectionAt{lin(t.mass), lin(t.EI_flap), lin(t.EI_lag), lin(t.GJ), lin(t.I_theta),
                   lin(t.twist)};
}

inline Properties from_table(const SectionTable& t) {
  return [t](double r) { return interpolate(t, r); };
}

inline Properties uniform(double mass, double EI_flap, double EI_lag, double GJ = 1.0,
                          double I_theta = 1.0, double twist = 0.0) {
  return [=](double) { return SectionAt{mass, EI_flap, EI_lag, GJ, I_theta, twist}; };
}

// Stations of the table strictly inside (lo, hi), each once.
inline std::vector<double> table_breaks(const SectionTable& t, double lo, double hi) {
  std::vector<double> b;
  for (double r : t.r)
    if (r > lo && r < hi && (b.empty() || r != b.back())) b.push_back(r);
  return b;
}

// ---------------------------------------------------------------------------------------------
// Mesh: nodes from lo to hi including every break, `elements` in all (at least one a segment).
inline std::vector<double> mesh(double lo, double hi, std::vector<double> breaks, int elements) {
  breaks.push_back(lo);
  breaks.push_back(hi);
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> p;
  for (double b : breaks)
    if (b >= lo && b <= hi && (p.empty() || b - p.back() > 1e-12 * (hi - lo))) p.push_back(b);
  if (p.back() < hi) p.back() = hi;
  std::vector<double> nodes{p.front()};
  for (std::size_t s = 0; s + 1 < p.size(); ++s) {
    const double len = p[s + 1] - p[s];
    const int k = std::max(1, static_cast<int>(std::lround(elements * len / (hi - lo))));
    for (int j = 1; j <= k; ++j) nodes.push_back(j == k ? p[s + 1] : p[s] + len * j / k);
  }
  return nodes;
}

// ---------------------------------------------------------------------------------------------
// Eigen solution. The direct form K x = omega^2 M x loses the low modes of a fine mesh to round
// off (the absolute error of every eigenvalue is ~ eps * omega_max^2, and omega_max^2 grows as
// EI / (m h^4)). Solved instead as M x = mu (K + sigma M) x with K + sigma M positive definite
// (sigma > -omega_1^2): the largest mu are the lowest modes, now with relative error ~ eps.
// Returns omega^2 ascending and the eigenvectors.
inline std::pair<Eigen::VectorXd, Eigen::MatrixXd> solve_inverted(const Eigen::MatrixXd& K,
                                                                  const Eigen::MatrixXd& M,
                                                                  double sigma) {
  const Eigen::MatrixXd A = K + sigma * M;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(M, A);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("fe_reference: eigen solve failed (K + sigma M not definite?)");
  const int n = static_cast<int>(K.rows());
  Eigen::VectorXd w2(n);
  Eigen::MatrixXd vec(n, n);
  for (int i = 0; i < n; ++i) {  // mu ascending -> omega^2 descending: reverse
    const int j = n - 1 - i;
    w2(i) = 1.0 / es.eigenvalues()(j) - sigma;
    vec.col(i) = es.eigenvectors().col(j);
  }
  return {w2, vec};
}

// A positive frequency^2 scale for the shift: mean EI_flap / (mean m L^4) (the nonrotating
// cantilever has omega_1^2 = 12.4 times this); with the centrifugal shift Omega^2 added, K +
// sigma M is positive definite (the -Omega^2 m v^2 term is cancelled, everything else is >= 0).
template <class P>
double stiffness_scale(const P& props, double lo, double hi, const Rule& q) {
  const double L = hi - lo;
  const double EI = integrate([&](double r) { return props(r).EI_flap; }, lo, hi, q);
  const double m = integrate([&](double r) { return props(r).mass; }, lo, hi, q);
  return EI / (m * L * L * L * L);
}

// ---------------------------------------------------------------------------------------------
// Bending.
struct BendingOptions {
  double radius = 1.0;
  double flap_offset = 0.0, lag_offset = 0.0;
  bool hinged = false;
  double flap_spring = 0.0, lag_spring = 0.0;  // N m / rad (hinged only)
  double collective = 0.0;                     // rad
  int elements = 100;
  int gauss_points = 6;
  std::vector<double> breaks;  // radii that must be element boundaries (steps, kinks)
};

struct Bending {
  Eigen::VectorXd omega2;  // eigenvalues omega^2, ascending (may be ~0 or slightly negative)
  Eigen::VectorXd omega;   // sqrt(max(omega^2, 0)), rad/s
  std::vector<double> nodes;
  Eigen::MatrixXd x;       // (4 nodes, modes): full vectors [w, w', v, v'] per node
  Eigen::VectorXd flap_fraction;  // kinetic-energy fraction of each mode in w

  // Hermite interpolation of mode k at r: which = 0 value, 1 slope, 2 curvature; dir 0 w, 1 v.
  double eval(int k, double r, int dir, int which = 0) const {
    const std::size_t n = nodes.size();
    std::size_t e = static_cast<std::size_t>(
        std::upper_bound(nodes.begin(), nodes.end(), r) - nodes.begin());
    e = std::clamp<std::size_t>(e, 1, n - 1) - 1;
    const double a = nodes[e], h = nodes[e + 1] - a, s = (r - a) / h;
    const int o = 2 * dir;
    const double q[4] = {x(4 * e + o, k), x(4 * e + o + 1, k), x(4 * (e + 1) + o, k),
                         x(4 * (e + 1) + o + 1, k)};
    double N[4];
    if (which == 0) {
      N[0] = 1 - 3 * s * s + 2 * s * s * s;
      N[1] = h * (s - 2 * s * s + s * s * s);
      N[2] = 3 * s * s - 2 * s * s * s;
      N[3] = h * (-s * s + s * s * s);
    } else if (which == 1) {
      N[0] = (-6 * s + 6 * s * s) / h;
      N[1] = 1 - 4 * s + 3 * s * s;
      N[2] = (6 * s - 6 * s * s) / h;
      N[3] = -2 * s + 3 * s * s;
    } else {
      N[0] = (-6 + 12 * s) / (h * h);
      N[1] = (-4 + 6 * s) / h;
      N[2] = (6 - 12 * s) / (h * h);
      N[3] = (-2 + 6 * s) / h;
    }
    return N[0] * q[0] + N[1] * q[1] + N[2] * q[2] + N[3] * q[3];
  }
  // Indices of the modes whose kinetic energy is mostly flap (or mostly lag), ascending.
  std::vector<int> modes(bool flap) const {
    std::vector<int> k;
    for (int i = 0; i < flap_fraction.size(); ++i)
      if ((flap_fraction(i) > 0.5) == flap) k.push_back(i);
    return k;
  }
};

inline Bending bending(const Properties& P, double Omega, const BendingOptions& o) {
  const double e0 = std::min(o.flap_offset, o.lag_offset);
  std::vector<double> br = o.breaks;
  br.push_back(o.flap_offset);
  br.push_back(o.lag_offset);
  Bending res;
  res.nodes = mesh(e0, o.radius, br, o.elements);
  const auto& nd = res.nodes;
  const int nn = static_cast<int>(nd.size()), ne = nn - 1, ndof = 4 * nn;
  const Rule q = gauss_rule(o.gauss_points);
  auto mrho = [&](double r) { return P(r).mass * r; };

  // T at the nodes, from the tip
  std::vector<double> Tn(nn, 0.0);
  for (int e = ne - 1; e >= 0; --e) Tn[e] = Tn[e + 1] + integrate(mrho, nd[e], nd[e + 1], q);

  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof), M = Eigen::MatrixXd::Zero(ndof, ndof),
                  Mw = Eigen::MatrixXd::Zero(ndof, ndof);
  const double W2 = Omega * Omega;
  // A direction's energies are integrated over [its offset, R] only: inboard of its offset it
  // is held rigid (zero), and no inboard element may touch the slope at its hinge node.
  const double tol = 1e-12 * o.radius;
  for (int e = 0; e < ne; ++e) {
    const double a = nd[e], b = nd[e + 1], h = b - a;
    const bool has_w = a >= o.flap_offset - tol, has_v = a >= o.lag_offset - tol;
    const int iw[4] = {4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5};
    const int iv[4] = {4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7};
    for (std::size_t g = 0; g < q.x.size(); ++g) {
      const double s = 0.5 * (1 + q.x[g]), r = a + h * s, wg = 0.5 * h * q.w[g];
      const SectionAt p = P(r);
      const double th = o.collective + p.twist, c = std::cos(th), sn = std::sin(th);
      const double Kww = p.EI_flap * c * c + p.EI_lag * sn * sn;
      const double Kvv = p.EI_flap * sn * sn + p.EI_lag * c * c;
      const double Kwv = (p.EI_lag - p.EI_flap) * sn * c;
      const double T = Tn[e + 1] + integrate(mrho, r, b, q);
      const double N[4] = {1 - 3 * s * s + 2 * s * s * s, h * (s - 2 * s * s + s * s * s),
                           3 * s * s - 2 * s * s * s, h * (-s * s + s * s * s)};
      const double D[4] = {(-6 * s + 6 * s * s) / h, 1 - 4 * s + 3 * s * s,
                           (6 * s - 6 * s * s) / h, -2 * s + 3 * s * s};
      const double C[4] = {(-6 + 12 * s) / (h * h), (-4 + 6 * s) / h, (6 - 12 * s) / (h * h),
                           (-2 + 6 * s) / h};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double cc = C[i] * C[j], dd = D[i] * D[j], nn2 = N[i] * N[j];
          if (has_w) {
            K(iw[i], iw[j]) += wg * (Kww * cc + W2 * T * dd);
            M(iw[i], iw[j]) += wg * p.mass * nn2;
            Mw(iw[i], iw[j]) += wg * p.mass * nn2;
          }
          if (has_v) {
            K(iv[i], iv[j]) += wg * (Kvv * cc + W2 * T * dd - W2 * p.mass * nn2);
            M(iv[i], iv[j]) += wg * p.mass * nn2;
          }
          if (has_w && has_v) {
            K(iw[i], iv[j]) += wg * Kwv * cc;
            K(iv[j], iw[i]) += wg * Kwv * cc;
          }
        }
    }
  }

  // constraints
  std::vector<bool> fixed(ndof, false);
  for (int dir = 0; dir < 2; ++dir) {
    const double ed = dir == 0 ? o.flap_offset : o.lag_offset;
    const double Ks = dir == 0 ? o.flap_spring : o.lag_spring;
    for (int j = 0; j < nn; ++j) {
      const int i0 = 4 * j + 2 * dir;
      if (nd[j] < ed - tol) {
        fixed[i0] = fixed[i0 + 1] = true;
      } else if (std::abs(nd[j] - ed) <= tol) {
        fixed[i0] = true;
        if (o.hinged)
          K(i0 + 1, i0 + 1) += Ks;
        else
          fixed[i0 + 1] = true;
      }
    }
  }
  std::vector<int> free;
  for (int i = 0; i < ndof; ++i)
    if (!fixed[i]) free.push_back(i);
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd Kf(nf, nf), Mf(nf, nf);
  for (int i = 0; i < nf; ++i)
    for (int j = 0; j < nf; ++j) {
      Kf(i, j) = K(free[i], free[j]);
      Mf(i, j) = M(free[i], free[j]);
    }
  // Shift and invert: M x = mu (K + sigma M) x, omega^2 = 1/mu - sigma (see solve_inverted).
  const double sigma = W2 + stiffness_scale(P, e0, o.radius, q);
  const auto [w2, vec] = solve_inverted(Kf, Mf, sigma);
  res.omega2 = w2;
  res.omega = res.omega2.cwiseMax(0.0).cwiseSqrt();
  res.x = Eigen::MatrixXd::Zero(ndof, nf);
  for (int i = 0; i < nf; ++i) res.x.row(free[i]) = vec.row(i);
  res.flap_fraction.resize(nf);
  for (int k = 0; k < nf; ++k) {
    const Eigen::VectorXd xk = res.x.col(k);
    res.flap_fraction(k) = xk.dot(Mw * xk) / xk.dot(M * xk);
  }
  return res;
}

// ---------------------------------------------------------------------------------------------
// Torsion (nonrotating).
struct TorsionOptions {
  double radius = 1.0;
  double offset = 0.0;
  double control_stiffness = -1.0;  // < 0: theta(e) = 0
  int elements = 200;
  int gauss_points = 6;
  std::vector<double> breaks;
};

struct Torsion {
  Eigen::VectorXd omega;  // rad/s ascending
  std::vector<double> nodes;  // element end nodes
  Eigen::MatrixXd x;      // (2 elements + 1, modes): nodal theta (end, mid, end, mid, ...)
};

inline Torsion torsion(const Properties& P, const TorsionOptions& o) {
  Torsion res;
  res.nodes = mesh(o.offset, o.radius, o.breaks, o.elements);
  const auto& nd = res.nodes;
  const int ne = static_cast<int>(nd.size()) - 1, ndof = 2 * ne + 1;
  const Rule q = gauss_rule(o.gauss_points);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof), M = Eigen::MatrixXd::Zero(ndof, ndof);
  for (int e = 0; e < ne; ++e) {
    const double a = nd[e], h = nd[e + 1] - a;
    const int id[3] = {2 * e, 2 * e + 1, 2 * e + 2};
    for (std::size_t g = 0; g < q.x.size(); ++g) {
      const double s = 0.5 * (1 + q.x[g]), r = a + h * s, wg = 0.5 * h * q.w[g];
      const SectionAt p = P(r);
      const double N[3] = {(1 - s) * (1 - 2 * s), 4 * s * (1 - s), s * (2 * s - 1)};
      const double D[3] = {(4 * s - 3) / h, (4 - 8 * s) / h, (4 * s - 1) / h};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          K(id[i], id[j]) += wg * p.GJ * D[i] * D[j];
          M(id[i], id[j]) += wg * p.I_theta * N[i] * N[j];
        }
    }
  }
  int first = 0;
  if (o.control_stiffness < 0)
    first = 1;
  else
    K(0, 0) += o.control_stiffness;
  const int nf = ndof - first;
  double scale = 0.0;  // GJ / (I_theta L^2), mean over the span
  {
    const double L = o.radius - o.offset;
    scale = integrate([&](double r) { return P(r).GJ; }, o.offset, o.radius, q) /
            integrate([&](double r) { return P(r).I_theta; }, o.offset, o.radius, q) / (L * L);
  }
  const auto [w2, vec] = solve_inverted(K.bottomRightCorner(nf, nf), M.bottomRightCorner(nf, nf),
                                        scale);
  res.omega = w2.cwiseMax(0.0).cwiseSqrt();
  res.x = Eigen::MatrixXd::Zero(ndof, nf);
  res.x.bottomRows(nf) = vec;
  return res;
}

}  // namespace rotorcraft::structure::fe_reference
