// Vortex-lattice wake (groundwork for the nonuniform-inflow issue): the hover momentum limit of a
// rigid wake with constant circulation, the under-prediction without the far wake, and the
// structure of the influence coefficients (azimuthal symmetry in hover, linearity in Gamma).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/wake/vortex_lattice.hpp"
#include "wake_kernels/reference.hpp"

namespace rotorcraft::wake {
namespace {

constexpr double pi = std::numbers::pi;

// Axial induced velocity (positive down) at points along the reference blade at psi_l for a
// constant Gamma_j = Gamma.
std::vector<double> hover_inflow(const LatticeOptions& o, int l, const std::vector<double>& r,
                                 double gamma) {
  const double psi = 2 * pi * l / o.azimuth_steps;
  std::vector<double> x, y, z(r.size(), 0.0);
  for (double ri : r) {
    x.push_back(ri * std::cos(psi));
    y.push_back(ri * std::sin(psi));
  }
  const auto c = lattice_influence(o, l, x, y, z, 1);
  const int J = o.azimuth_steps;
  std::vector<double> lambda(r.size(), 0.0);
  for (std::size_t p = 0; p < r.size(); ++p) {
    double vz = 0;
    for (int j = 0; j < J; ++j) vz += c[(3 * p + 2) * J + j] * gamma;
    lambda[p] = -vz;
  }
  return lambda;
}

LatticeOptions hover_options(int turns, double lambda) {
  LatticeOptions o;
  o.blades = 4;
  o.azimuth_steps = 24;
  o.turns = turns;
  o.inboard_radii = {0.0};  // root vortex on the axis (constant circulation along the blade)
  o.inboard_weights = {1.0};
  o.tip_core = 0.02;
  o.inboard_core = 0.02;
  o.tip = rigid(lambda);
  return o;
}

TEST(VortexLattice, HoverRigidWakeReachesTheMomentumLimit) {
  // Constant circulation Gamma on N blades = uniform disk loading, C_T = N Gamma / (2 pi).
  // The tip helices descending at lambda form a cylinder of ring vorticity N Gamma / (2 pi
  // lambda) per unit length; at its start plane the axial velocity inside is half the far
  // value: lambda_disk = N Gamma / (4 pi lambda). With lambda = sqrt(C_T / 2) (momentum) the
  // two agree: the lattice must reproduce momentum theory.
  const double CT = 0.006, N = 4;
  const double gamma = 2 * pi * CT / N;
  const double lambda = std::sqrt(CT / 2);
  const std::vector<double> r{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  const auto far = hover_inflow(hover_options(200, lambda), 0, r, gamma);
  double mean = 0;
  for (double v : far) mean += v / far.size();
  // 2 %: the discrete blades and steps make the inflow at the blade slightly nonuniform.
  EXPECT_NEAR(mean / lambda, 1.0, 0.02) << "mean inflow ratio " << mean / lambda;
  for (double v : far) EXPECT_NEAR(v / lambda, 1.0, 0.05);
  // Without the far wake (4 turns only) the inflow is under-predicted, as the seed says.
  const auto near = hover_inflow(hover_options(4, lambda), 0, r, gamma);
  double mean4 = 0;
  for (double v : near) mean4 += v / near.size();
  EXPECT_LT(mean4 / lambda, 0.97) << "4 turns: " << mean4 / lambda;
  std::printf("hover rigid wake: lambda / lambda_momentum = %.4f (200 turns), %.4f (4 turns)\n",
              mean / lambda, mean4 / lambda);
}

TEST(VortexLattice, HoverInfluenceIsTheSameAtEveryAzimuthUpToAShift) {
  // Seed section 3.1: in hover C_j(psi_l) is C_{j - l}(psi_0) rotated by psi_l. The axial
  // component does not rotate, so it is a plain cyclic shift of the columns.
  const LatticeOptions o = hover_options(3, 0.05);
  const int J = o.azimuth_steps;
  const double r = 0.7;
  for (int l : {1, 5, 11}) {
    const double psi = 2 * pi * l / J;
    const auto c0 = lattice_influence(o, 0, {r}, {0.0}, {0.0}, 1);
    const auto cl = lattice_influence(o, l, {r * std::cos(psi)}, {r * std::sin(psi)}, {0.0}, 2);
    for (int j = 0; j < J; ++j)
      EXPECT_NEAR(cl[2 * J + (j + l) % J], c0[2 * J + j], 1e-12) << "l " << l << " j " << j;
  }
}

TEST(VortexLattice, RingsConserveVorticity) {
  // Every ring is closed, except that the reference blade's own bound vortex (the front side of
  // its first ring) is left out. Adding that one segment back must leave a system of closed
  // rings, whose far field decays as a dipole's, 1/d^3 (a free vortex end would give 1/d^2).
  const LatticeOptions o = hover_options(2, 0.05);
  const int J = o.azimuth_steps;
  const wake_kernels::CoreParameters none{wake_kernels::CoreModel::none, 2.0};
  auto field = [&](double d) {
    const Point3 p{d, 0.3 * d, 0.2 * d};
    const auto c = lattice_influence(o, 0, {p[0]}, {p[1]}, {p[2]}, 1);
    // Gamma_j = 1 for all j; the missing bound vortex runs from r_in to the tip at psi = 0.
    const auto bound = wake_kernels::segment_velocity(p, {o.inboard_radii[0], 0, 0},
                                                      {o.tip_radius, 0, 0}, 1.0, 0.0, none);
    double v[3] = {bound[0], bound[1], bound[2]};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < J; ++j) v[k] += c[k * J + j];
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  EXPECT_NEAR(field(100.0) / field(200.0), 8.0, 0.2);  // 1/d^3 (0.2: higher multipoles)
}

TEST(VortexLattice, CylinderFarWakeRecoversTheMomentumLimit) {
  // The seed's hover far wake (Fig. 8): 4 detailed turns, then L = 30 turns of the tip vorticity
  // spread into a cylinder (spacing h = 2 pi lambda) with the root vortex on the axis. It must
  // give what 200 detailed turns give, and the momentum value. 30 turns reach 30 h = 6.7 R
  // below the disk; the truncated cylinder's missing part is worth 1 - H / sqrt(H^2 + 1) = 1 %
  // at the centre, so 2 % is the test.
  const double CT = 0.006, N = 4;
  const double gamma = 2 * pi * CT / N;
  const double lambda = std::sqrt(CT / 2);
  const std::vector<double> r{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  LatticeOptions o = hover_options(4, lambda);
  o.far_model = FarModel::cylinder;
  o.far_turns = 30;
  const auto cyl = hover_inflow(o, 0, r, gamma);
  const auto helix = hover_inflow(hover_options(200, lambda), 0, r, gamma);
  double mean = 0;
  for (std::size_t p = 0; p < r.size(); ++p) {
    mean += cyl[p] / r.size();
    EXPECT_NEAR(cyl[p] / helix[p], 1.0, 0.03) << "r " << r[p];
  }
  EXPECT_NEAR(mean / lambda, 1.0, 0.02) << "cylinder far wake: " << mean / lambda;
  o.far_model = FarModel::none;
  double mean_none = 0;
  for (double v : hover_inflow(o, 0, r, gamma)) mean_none += v / r.size();
  EXPECT_LT(mean_none / lambda, 0.97);
  std::printf("hover rigid wake, 4 turns + 30-turn cylinder: lambda / lambda_momentum = %.4f "
              "(no far wake: %.4f)\n", mean / lambda, mean_none / lambda);
}

LatticeOptions near_wake_options() {
  LatticeOptions o = hover_options(2, 0.05);
  inboard_sheet(o, 0.2, 4);
  o.near_steps = 2;
  o.near_edges = {0.2, 0.5, 0.8, 0.95, 1.0};
  o.near_outer_point = 0.975;
  o.f_nw = 0.6;
  o.rollup_age = pi;
  o.r_root = 0.2;
  o.far_model = FarModel::cylinder;
  o.far_turns = 3;
  return o;
}

TEST(VortexLattice, HoverShortcutEqualsTheDirectInfluence) {
  // rotate_influence(C_0, l) against lattice_influence at psi_l, every component and unknown,
  // with the near wake (its unknowns shift too), the rolling-up wake and the cylinder.
  const LatticeOptions o = near_wake_options();
  const int J = o.azimuth_steps;
  const std::vector<double> r{0.35, 0.9, 1.3};
  const std::vector<double> h{0.0, 0.05, -0.4};
  const auto c0 = lattice_influence(o, 0, r, {0.0, 0.0, 0.0}, h, 1);
  for (int l : {1, 7, 13}) {
    const double psi = 2 * pi * l / J;
    std::vector<double> x, y;
    for (double ri : r) {
      x.push_back(ri * std::cos(psi));
      y.push_back(ri * std::sin(psi));
    }
    const auto direct = lattice_influence(o, l, x, y, h, 1);
    const auto rotated = rotate_influence(o, c0, l);
    ASSERT_EQ(direct.size(), rotated.size());
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < direct.size(); ++k) {
      worst = std::max(worst, std::abs(direct[k] - rotated[k]));
      scale = std::max(scale, std::abs(direct[k]));
    }
    EXPECT_LT(worst, 1e-12 * scale) << "l " << l;  // the same sums in another order
  }
}

TEST(VortexLattice, NearWakeRollupAndTipFractionConserveVorticity) {
  // Rolling-up rings with age-dependent weights, the split near-wake tip line (f_nw) and the
  // near-wake strip rings are still closed rings: with every unknown = 1 and the missing bound
  // vortex of the reference blade added back (near-wake strips from each edge to the next with
  // unit strength each, i.e. one line from the root to the tip carrying 1), the far field of
  // the detailed wake decays as a dipole's. The cylinder is left out (its ends are open).
  LatticeOptions o = near_wake_options();
  o.far_model = FarModel::none;
  const int U = o.unknowns();
  const wake_kernels::CoreParameters none{wake_kernels::CoreModel::none, 2.0};
  auto field = [&](double d) {
    const Point3 p{d, 0.3 * d, 0.2 * d};
    const auto c = lattice_influence(o, 0, {p[0]}, {p[1]}, {p[2]}, 1);
    const auto bound = wake_kernels::segment_velocity(p, {o.near_edges.front(), 0, 0},
                                                      {o.near_edges.back(), 0, 0}, 1.0, 0.0,
                                                      none);
    double v[3] = {bound[0], bound[1], bound[2]};
    for (int k = 0; k < 3; ++k)
      for (int u = 0; u < U; ++u) v[k] += c[k * U + u];
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  EXPECT_NEAR(field(100.0) / field(200.0), 8.0, 0.2);
}

// The loading sheet (InboardSheet::loading): ring weights from the bound circulation of the
// creation azimuth. Its limits are exact: a circulation linear from 0 at the root to its peak at
// the release radius is the seed's linear sheet, a constant circulation is a root vortex.
LatticeOptions sheet_options(int strips) {
  LatticeOptions o = hover_options(2, 0.05);
  o.tip_radius = 0.97;
  o.r_root = 0.2;
  inboard_sheet(o, o.r_root, strips);
  return o;
}

TEST(LoadingSheet, LinearCirculationIsTheSeedsLinearSheet) {
  const LatticeOptions o = sheet_options(5);
  std::vector<double> r, gamma, shape;
  for (int i = 0; i <= 20; ++i) {
    r.push_back(0.2 + 0.77 * i / 20.0);
    gamma.push_back(0.013 * (r.back() - 0.2) / 0.77);
  }
  append_loading_sheet_shape(o, r, gamma, shape);
  ASSERT_EQ(shape.size(), 5u);
  for (std::size_t s = 0; s < shape.size(); ++s) EXPECT_NEAR(shape[s], o.inboard_weights[s], 1e-12);
}

TEST(LoadingSheet, ConstantCirculationIsARootVortexAndOutboardOfThePeakRollsUp) {
  const LatticeOptions o = sheet_options(4);
  std::vector<double> shape;
  append_loading_sheet_shape(o, {0.3, 0.6, 0.9}, {0.01, 0.01, 0.01}, shape);
  EXPECT_NEAR(shape[0], 1.0, 1e-12);  // all the inboard trailing at the root
  for (int s = 1; s < 4; ++s) EXPECT_NEAR(shape[s], 0.0, 1e-12);
  // A peak at 0.6 with a fall-off outboard: nothing trails outboard of the peak (rolled up into
  // the tip vortex), and the weights still sum to 1 (the tip vortex carries Gamma_max).
  shape.clear();
  append_loading_sheet_shape(o, {0.3, 0.6, 0.9}, {-0.005, -0.01, -0.004}, shape);
  double sum = 0.0;
  for (double w : shape) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(shape[0], 0.5 + 0.5 * (0.3925 - 0.3) / 0.3, 1e-12);  // root jump + ramp to e_1
  EXPECT_NEAR(shape[3], 0.0, 1e-12);
  // No circulation: the seed's linear sheet.
  shape.clear();
  append_loading_sheet_shape(o, {0.3, 0.6, 0.9}, {0.0, 0.0, 0.0}, shape);
  for (double w : shape) EXPECT_NEAR(w, 0.25, 1e-12);
}

TEST(LoadingSheet, UniformShapeIsTheLinearSheetInTheLattice) {
  // sheet_shape rows equal to the linear weights give the linear sheet's lattice exactly; a
  // different shape at one creation azimuth changes only what that azimuth's wake induces.
  LatticeOptions o = sheet_options(4);
  o.convection = {0.15, 0.0, 0.01};
  const std::vector<double> x{0.3, -0.5, 0.8}, y{0.1, 0.4, -0.6}, z{0.05, 0.0, -0.02};
  const auto linear = lattice_influence(o, 3, x, y, z, 1);
  for (int j = 0; j < o.azimuth_steps; ++j)
    o.sheet_shape.insert(o.sheet_shape.end(), o.inboard_weights.begin(), o.inboard_weights.end());
  const auto same = lattice_influence(o, 3, x, y, z, 1);
  ASSERT_EQ(linear.size(), same.size());
  for (std::size_t i = 0; i < linear.size(); ++i) EXPECT_NEAR(same[i], linear[i], 1e-14);
  o.sheet_shape.resize(3);
  EXPECT_THROW(build_lattice(o, 0), std::invalid_argument);
}

TEST(VortexLattice, RejectsAzimuthStepsNotAMultipleOfTheBlades) {
  LatticeOptions o = hover_options(2, 0.05);
  o.blades = 5;
  EXPECT_THROW(build_lattice(o, 0), std::invalid_argument);
}

}  // namespace
}  // namespace rotorcraft::wake
