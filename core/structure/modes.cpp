#include "core/structure/modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "base/gauss_legendre.hpp"
#include "core/structure/beam_functions.hpp"

namespace rotorcraft::structure {
namespace {

constexpr double pi = std::numbers::pi;

// The basis functions of one direction on [e, R]: the rigid rotation (x, scaled to unit mean
// square) first when the root is hinged, then n nonrotating uniform-beam modes; zero inboard
// of e. A hinge with a spring also gets the first clamped-free function (after the rigid one):
// the pinned-free functions all have zero curvature at the hinge, while the spring's moment
// needs EI w'' = K_s w' there; without it the frequencies converge only as 1 / n (0.2 % at
// n = 16). eval gives f, df/dr, d2f/dr2.
struct Basis {
  double e = 0, L = 1;
  bool hinged = false;
  int elastic = 0;
  bool spring = false;
  int first_elastic() const { return (hinged ? 1 : 0) + (hinged && spring ? 1 : 0); }
  int count() const { return elastic + first_elastic(); }
  std::array<double, 3> eval(int j, double r) const {
    if (r < e) return {0.0, 0.0, 0.0};
    const double x = (r - e) / L;
    if (hinged && j == 0) return {std::sqrt(3.0) * x, std::sqrt(3.0) / L, 0.0};
    std::array<double, 3> f;
    if (hinged && spring && j == 1) {
      f = beam_function(BeamEnd::clamped_free, 1, x);
    } else {
      const int n = j - first_elastic() + 1;
      f = beam_function(hinged ? BeamEnd::pinned_free : BeamEnd::clamped_free, n, x);
    }
    return {f[0], f[1] / L, f[2] / (L * L)};
  }
};

struct QuadraturePoint {
  double r, weight, tension;  // tension T(r) = int_r^R m rho drho (per Omega^2)
  SectionAt s;
};

// Gauss points over [lo, R]: `panels` equal panels, split at the table's stations and at the
// extra radii (root offsets), 6 points each; the centrifugal tension integrated from the tip.
std::vector<QuadraturePoint> span_quadrature(const BladeStructure& b, double lo, int panels,
                                             std::vector<double> extra) {
  std::vector<double> edges;
  for (int p = 0; p <= panels; ++p) edges.push_back(lo + (b.radius - lo) * p / panels);
  for (double r : breakpoints(b.sections, lo, b.radius)) edges.push_back(r);
  for (double r : extra)
    if (r > lo && r < b.radius) edges.push_back(r);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](double a, double c) { return std::abs(a - c) < 1e-13; }),
              edges.end());
  const int G = 6;
  static const numerics::Quadrature unit = numerics::gauss_legendre(G, 0.0, 1.0);
  auto rule = [](double a, double c) {
    numerics::Quadrature g = unit;
    for (int i = 0; i < G; ++i) {
      g.nodes[i] = a + (c - a) * unit.nodes[i];
      g.weights[i] = (c - a) * unit.weights[i];
    }
    return g;
  };
  std::vector<QuadraturePoint> q;
  std::vector<double> tension_at_edge(edges.size(), 0.0);
  // m rho is integrated exactly by the same rule (m is linear inside a panel).
  auto m_rho = [&](double a, double c) {
    const auto g = rule(a, c);
    double s = 0;
    for (int i = 0; i < G; ++i)
      s += g.weights[i] * section_at(b.sections, g.nodes[i]).mass * g.nodes[i];
    return s;
  };
  for (std::size_t p = edges.size() - 1; p-- > 0;)
    tension_at_edge[p] = tension_at_edge[p + 1] + m_rho(edges[p], edges[p + 1]);
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const auto g = rule(edges[p], edges[p + 1]);
    for (int i = 0; i < G; ++i)
      q.push_back({g.nodes[i], g.weights[i],
                   tension_at_edge[p + 1] + m_rho(g.nodes[i], edges[p + 1]),
                   section_at(b.sections, g.nodes[i])});
  }
  return q;
}

Eigen::VectorXd radial_grid(double lo, double hi, int n) {
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) r[i] = n == 1 ? hi : lo + (hi - lo) * i / (n - 1);
  return r;
}

}  // namespace

BendingModes bending_modes(const BladeStructure& blade, double rotor_speed,
                           const BendingModeOptions& o) {
  validate(blade);
  const double R = blade.radius;
  require(std::isfinite(rotor_speed) && rotor_speed >= 0, "rotor_speed", rotor_speed,
          "a rotor speed >= 0 rad/s");
  require(o.basis_functions >= 1 && o.basis_functions <= 30, "basis_functions",
          o.basis_functions, "between 1 and 30 functions per direction");
  require(o.panels >= 1, "panels", o.panels, "must be >= 1");
  require(o.shape_points >= 2, "shape_points", o.shape_points, "must be >= 2");
  for (const auto& [e, key] : {std::pair{o.flap_offset, "flap_offset"},
                               std::pair{o.lag_offset, "lag_offset"}})
    require(std::isfinite(e) && e >= 0 && e < R, key, e,
            "a root offset >= 0 and below the rotor radius (m)");
  for (const auto& [k, key] : {std::pair{o.flap_spring, "flap_spring"},
                               std::pair{o.lag_spring, "lag_spring"}})
    require(std::isfinite(k) && k >= 0, key, k, "a hinge spring >= 0 N m/rad");
  require(std::isfinite(o.collective), "collective", o.collective, "a finite pitch angle (rad)");

  const bool hinged_dir[2] = {o.root == RootRestraint::hinged,
                              (o.lag_root ? *o.lag_root : o.root) == RootRestraint::hinged};
  const bool hinged = hinged_dir[0] || hinged_dir[1];
  const Basis basis[2] = {
      {o.flap_offset, R - o.flap_offset, hinged_dir[0], o.basis_functions, o.flap_spring > 0},
      {o.lag_offset, R - o.lag_offset, hinged_dir[1], o.basis_functions, o.lag_spring > 0}};
  const int Nw = basis[0].count(), N = Nw + basis[1].count();
  // Moment functions of each direction: the curvatures of its functions but the rigid rotation.
  const double spring[2] = {o.flap_spring, o.lag_spring};
  const int rigid[2] = {hinged_dir[0] ? 1 : 0, hinged_dir[1] ? 1 : 0};
  const int n_dir[2] = {basis[0].count(), basis[1].count()};
  const int n_moment[2] = {n_dir[0] - rigid[0], n_dir[1] - rigid[1]};
  const int Ne = n_moment[0] + n_moment[1];
  auto dir = [Nw](int u) { return u < Nw ? 0 : 1; };
  auto fn = [Nw](int u) { return u < Nw ? u : u - Nw; };
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(N, N), D = Eigen::MatrixXd::Zero(N, N);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(N, Ne), A = Eigen::MatrixXd::Zero(Ne, Ne);
  const double W2 = rotor_speed * rotor_speed;
  const auto points = span_quadrature(blade, std::min(o.flap_offset, o.lag_offset), o.panels,
                                      {o.flap_offset, o.lag_offset});
  // Per point: each direction's function values, slopes and curvatures, and its moment
  // functions, as vectors; then rank-one updates of the blocks (the w-w and v-v blocks of B, D,
  // C; every block of A).
  const int c_off[2] = {0, Nw};
  const int d_off[2] = {0, n_moment[0]};
  Eigen::VectorXd f0[2], f1[2], f2[2], g[2];
  for (int d = 0; d < 2; ++d) {
    f0[d].resize(n_dir[d]);
    f1[d].resize(n_dir[d]);
    f2[d].resize(n_dir[d]);
    g[d].resize(n_moment[d]);
  }
  for (const auto& q : points) {
    for (int d = 0; d < 2; ++d) {
      for (int j = 0; j < n_dir[d]; ++j) {
        const auto v = basis[d].eval(j, q.r);
        f0[d][j] = v[0];
        f1[d][j] = v[1];
        f2[d][j] = v[2];
      }
      g[d] = f2[d].tail(n_moment[d]);
    }
    // Stiffness dyadic in (w, v), rotated by the pitch; its inverse (the compliance) enters A.
    const double th = o.collective + q.s.twist, c = std::cos(th), s = std::sin(th);
    const double Eww = q.s.EI_flap * c * c + q.s.EI_lag * s * s;
    const double Evv = q.s.EI_flap * s * s + q.s.EI_lag * c * c;
    const double Ewv = (q.s.EI_lag - q.s.EI_flap) * s * c;
    const double det = Eww * Evv - Ewv * Ewv;
    double compliance[2][2] = {{Evv / det, -Ewv / det}, {-Ewv / det, Eww / det}};
    // Between different flap and lag offsets only one direction bends; the other's deflection
    // is held by the root there (its moment reacted by the hub), so the active direction's
    // compliance is 1 / EI_dd, not the full inverse's entry.
    const bool active[2] = {q.r >= basis[0].e, q.r >= basis[1].e};
    if (active[0] != active[1]) {
      compliance[0][0] = active[0] ? 1.0 / Eww : 0.0;
      compliance[1][1] = active[1] ? 1.0 / Evv : 0.0;
      compliance[0][1] = compliance[1][0] = 0.0;
    }
    for (int d = 0; d < 2; ++d) {
      const int n = n_dir[d];
      const double m = q.weight * q.s.mass;
      B.block(c_off[d], c_off[d], n, n).noalias() += m * f0[d] * f0[d].transpose();
      D.block(c_off[d], c_off[d], n, n).noalias() +=
          (q.weight * W2 * q.tension) * f1[d] * f1[d].transpose();
      if (d == 1) D.block(c_off[d], c_off[d], n, n).noalias() -= (W2 * m) * f0[d] * f0[d].transpose();
      C.block(c_off[d], d_off[d], n, n_moment[d]).noalias() += q.weight * f2[d] * g[d].transpose();
      for (int e = 0; e < 2; ++e)
        A.block(d_off[d], d_off[e], n_moment[d], n_moment[e]).noalias() +=
            (q.weight * compliance[d][e]) * g[d] * g[e].transpose();
    }
  }
  if (hinged) {
    // M(e) = K_s eta'(e) in the boundary term f_k'(e) M(e) of the integration by parts.
    for (int d = 0; d < 2; ++d) {
      if (!hinged_dir[d]) continue;
      Eigen::VectorXd root(n_dir[d]);
      for (int j = 0; j < n_dir[d]; ++j) root[j] = basis[d].eval(j, basis[d].e)[1];
      D.block(c_off[d], c_off[d], n_dir[d], n_dir[d]).noalias() +=
          spring[d] * root * root.transpose();
    }
  }
  const Eigen::MatrixXd K = C * A.ldlt().solve(C.transpose()) + D;
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Ks, B);
  require(eig.info() == Eigen::Success, "bending modes", "eigenproblem", "a solvable problem");

  BendingModes out;
  out.omega = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  out.per_rev = rotor_speed > 0 ? Eigen::VectorXd(out.omega / rotor_speed)
                                : Eigen::VectorXd::Constant(N, NAN);
  out.coefficients = eig.eigenvectors();
  const double lo = std::min(o.flap_offset, o.lag_offset);
  if (o.shape_radii.empty()) {
    out.r = radial_grid(lo, R, o.shape_points);
  } else {
    out.r = Eigen::Map<const Eigen::VectorXd>(o.shape_radii.data(),
                                              static_cast<Eigen::Index>(o.shape_radii.size()));
  }
  const int P = static_cast<int>(out.r.size());
  for (auto* m : {&out.flap, &out.lag, &out.flap_slope, &out.lag_slope, &out.flap_curvature,
                  &out.lag_curvature})
    m->setZero(P, N);
  for (int p = 0; p < P; ++p)
    for (int u = 0; u < N; ++u) {
      const auto v = basis[dir(u)].eval(fn(u), out.r[p]);
      Eigen::MatrixXd* shape[3] = {dir(u) == 0 ? &out.flap : &out.lag,
                                   dir(u) == 0 ? &out.flap_slope : &out.lag_slope,
                                   dir(u) == 0 ? &out.flap_curvature : &out.lag_curvature};
      for (int d = 0; d < 3; ++d) shape[d]->row(p) += v[d] * out.coefficients.row(u);
    }
  // Unit deflection at the tip: the larger tip component is +1.
  for (int j = 0; j < N; ++j) {
    double w = 0, v = 0;
    for (int u = 0; u < N; ++u) {
      const double tip = basis[dir(u)].eval(fn(u), R)[0] * out.coefficients(u, j);
      (dir(u) == 0 ? w : v) += tip;
    }
    const double tip = std::abs(w) >= std::abs(v) ? w : v;
    if (tip == 0.0) continue;
    for (auto* m : {&out.flap, &out.lag, &out.flap_slope, &out.lag_slope, &out.flap_curvature,
                    &out.lag_curvature})
      m->col(j) /= tip;
    out.coefficients.col(j) /= tip;
  }
  out.generalized_mass = (out.coefficients.transpose() * B * out.coefficients).diagonal();
  out.flap_root_slope = Eigen::VectorXd::Zero(N);
  out.lag_root_slope = Eigen::VectorXd::Zero(N);
  for (int u = Nw; u < N; ++u)
    out.lag_root_slope += basis[1].eval(fn(u), basis[1].e)[1] * out.coefficients.row(u).transpose();
  for (int u = 0; u < Nw; ++u)
    out.flap_root_slope += basis[0].eval(fn(u), basis[0].e)[1] * out.coefficients.row(u).transpose();
  return out;
}

TorsionModes torsion_modes(const BladeStructure& blade, const TorsionModeOptions& o) {
  validate(blade);
  const double R = blade.radius;
  require(o.basis_functions >= 1 && o.basis_functions <= 40, "basis_functions",
          o.basis_functions, "between 1 and 40 functions");
  require(std::isfinite(o.offset) && o.offset >= 0 && o.offset < R, "offset", o.offset,
          "a root offset >= 0 and below the rotor radius (m)");
  require(o.panels >= 1, "panels", o.panels, "must be >= 1");
  require(o.shape_points >= 2, "shape_points", o.shape_points, "must be >= 2");
  const bool spring = o.control_stiffness >= 0;
  require(std::isfinite(o.control_stiffness), "control_stiffness", o.control_stiffness,
          "finite (N m/rad; < 0 for a rigid control system)");
  const double e = o.offset, L = R - e;
  const int N = o.basis_functions + (spring ? 1 : 0);
  // theta = sum c_i f_i: the rigid pitch (with a control spring) and sin((2n - 1) pi x / 2);
  // torque Q = sum d_i f_i' over the elastic ones (Q(R) = 0 by construction).
  auto eval = [&](int j, double r) -> std::array<double, 2> {
    if (r < e) return {0.0, 0.0};
    if (spring && j == 0) return {1.0, 0.0};
    const int n = spring ? j : j + 1;
    const double k = (2 * n - 1) * pi / 2, x = (r - e) / L;
    return {std::sqrt(2.0) * std::sin(k * x), std::sqrt(2.0) * k / L * std::cos(k * x)};
  };
  const int first = spring ? 1 : 0, Ne = N - first;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(N, N), C = Eigen::MatrixXd::Zero(N, Ne);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Ne, Ne), D = Eigen::MatrixXd::Zero(N, N);
  std::vector<std::array<double, 2>> f(N);
  for (const auto& q : span_quadrature(blade, e, o.panels, {})) {
    for (int u = 0; u < N; ++u) f[u] = eval(u, q.r);
    for (int k = 0; k < N; ++k) {
      const auto& fk = f[k];
      for (int i = 0; i < N; ++i) {
        const auto& fi = f[i];
        B(k, i) += q.weight * q.s.I_theta * fk[0] * fi[0];
        if (i >= first) C(k, i - first) += q.weight * fk[1] * fi[1];
        if (k >= first && i >= first) A(k - first, i - first) += q.weight * fk[1] * fi[1] / q.s.GJ;
      }
    }
  }
  if (spring) D(0, 0) = o.control_stiffness;  // f_0(e) = 1, the others vanish at the root
  const Eigen::MatrixXd K = C * A.ldlt().solve(C.transpose()) + D;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()), B);
  require(eig.info() == Eigen::Success, "torsion modes", "eigenproblem", "a solvable problem");
  TorsionModes out;
  out.omega = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  out.coefficients = eig.eigenvectors();
  if (o.shape_radii.empty()) {
    out.r = radial_grid(e, R, o.shape_points);
  } else {
    out.r = Eigen::Map<const Eigen::VectorXd>(o.shape_radii.data(),
                                              static_cast<Eigen::Index>(o.shape_radii.size()));
  }
  const int P = static_cast<int>(out.r.size());
  out.theta.setZero(P, N);
  for (int p = 0; p < P; ++p)
    for (int u = 0; u < N; ++u) out.theta.row(p) += eval(u, out.r[p])[0] * out.coefficients.row(u);
  for (int j = 0; j < N; ++j) {
    double tip = 0;
    for (int u = 0; u < N; ++u) tip += eval(u, R)[0] * out.coefficients(u, j);
    if (tip != 0.0) {
      out.theta.col(j) /= tip;
      out.coefficients.col(j) /= tip;
    }
  }
  out.generalized_inertia = (out.coefficients.transpose() * B * out.coefficients).diagonal();
  return out;
}

}  // namespace rotorcraft::structure
