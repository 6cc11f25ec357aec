// Blade bending and torsion modes (core/structure/modes.hpp, seed Part I section 2.3, modified
// Galerkin method) against
//  - tests/data/validation/rotating_uniform_beam_frequencies.csv (uniform rotating beam,
//    cantilever with hub radius 0 / 0.1L / 0.2L and hinged root; five significant digits),
//  - closed forms (1/rev rigid flap, rigid articulated blade with offset, in-plane relation
//    omega_lag^2 = omega_flap^2 - Omega^2, fixed-free uniform torsion),
//  - an independent fine-mesh finite-element solution of the same equations
//    (tests/cpp/structure/beam_fe_reference.hpp; its own accuracy is checked in
//    BladeModesReference.* below),
// plus the mode-shape conventions and the input checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "core/structure/blade_properties.hpp"
#include "core/structure/modes.hpp"
#include "tests/cpp/structure/beam_fe_reference.hpp"

namespace rotorcraft::structure {
namespace {

namespace fe = fe_reference;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// A realistic full-scale blade (SI): the uniform blades below use these.
constexpr double kMass = 10.0;     // kg/m
constexpr double kEIflap = 3.0e5;  // N m^2
constexpr double kGJ = 2.0e5;      // N m^2
constexpr double kItheta = 0.05;   // kg m

// Two-station table (linear between r = 0 and R), built here rather than with uniform_blade()
// so that the blades do not depend on more of the code under test than bending_modes() itself.
BladeStructure table_blade(double R, double m, double EIf, double EIl, double GJ = kGJ,
                           double Ith = kItheta, double twist_root = 0.0,
                           double twist_tip = 0.0) {
  BladeStructure b;
  b.radius = R;
  b.sections.r = {0.0, R};
  b.sections.mass = {m, m};
  b.sections.EI_flap = {EIf, EIf};
  b.sections.EI_lag = {EIl, EIl};
  b.sections.GJ = {GJ, GJ};
  b.sections.I_theta = {Ith, Ith};
  b.sections.twist = {twist_root, twist_tip};
  return b;
}

// Rapidly varying blade: a stiff, heavy root section to 0.25 R, a stiffness step at 0.6 R and
// a tip mass band from 0.9 R (steps in mass and stiffness, the modified Galerkin method's case).
BladeStructure stepped_blade(double R) {
  BladeStructure b;
  b.radius = R;
  b.sections.r = {0, 0.25 * R, 0.25 * R, 0.6 * R, 0.6 * R, 0.9 * R, 0.9 * R, R};
  b.sections.mass = {30, 30, 10, 10, 10, 10, 40, 40};
  b.sections.EI_flap = {3e6, 3e6, 3e5, 3e5, 1.5e5, 1.5e5, 1.5e5, 1.5e5};
  b.sections.EI_lag = {3e8, 3e8, 3e7, 3e7, 1.5e7, 1.5e7, 1.5e7, 1.5e7};
  b.sections.GJ = std::vector<double>(8, kGJ);
  b.sections.I_theta = std::vector<double>(8, kItheta);
  b.sections.twist = std::vector<double>(8, 0.0);
  return b;
}

// Rotor speed for a nondimensional lambda = Omega sqrt(m L^4 / EI).
double rotor_speed(double lambda, double m, double EI, double L) {
  return lambda * std::sqrt(EI / (m * L * L * L * L));
}

// Modes whose shape is mostly flap (|w| > |v| over the shape points), ascending.
std::vector<int> flap_modes(const BendingModes& b, bool flap = true) {
  std::vector<int> k;
  for (int i = 0; i < b.omega.size(); ++i)
    if ((b.flap.col(i).squaredNorm() > b.lag.col(i).squaredNorm()) == flap) k.push_back(i);
  return k;
}

struct BeamRow {
  std::string boundary;
  double lambda;
  double mode[4];
};

std::vector<BeamRow> read_beam_table() {
  std::ifstream f(std::string(ROTORCRAFT_TEST_DATA_DIR) +
                  "/validation/rotating_uniform_beam_frequencies.csv");
  EXPECT_TRUE(f.good());
  std::vector<BeamRow> rows;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string c[6];
    for (auto& cell : c) std::getline(ss, cell, ',');
    rows.push_back({c[0], std::stod(c[1]),
                    {std::stod(c[2]), std::stod(c[3]), std::stod(c[4]), std::stod(c[5])}});
  }
  return rows;
}

double hub_radius_fraction(const std::string& boundary) {
  if (boundary == "cantilever_hubradius_0.1L") return 0.1;
  if (boundary == "cantilever_hubradius_0.2L") return 0.2;
  return 0.0;
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// =============================================================================================
// The reference itself (no code under test): closed forms, the table, mesh convergence.

// Nonrotating cantilever beta_n L (roots of cos cosh = -1), 4 modes, and the uniform-torsion
// closed form. Cubic Hermite bending converges as h^4 (measured: mode 4 1.6e-6 at 50
// elements, 1.0e-7 at 100, 6.5e-9 at 200; rounding grows as h^-4: mode 1 2e-8 at 100 elements,
// 2e-7 at 200, 4e-6 at 400, hence 100 elements throughout): bound 1e-6 at 100 elements.
// Quadratic torsion elements, also h^4 (mode 3: 4.2e-7 at 50, 2.6e-8 at 100, 1.7e-9 at 200):
// 200 elements throughout, bound 1e-8.
TEST(BladeModesReference, MatchesNonrotatingClosedForms) {
  const double bl[4] = {1.875104068711961, 4.694091132974175, 7.854757438237613,
                        10.99554073487547};
  const double L = 6.0;
  fe::BendingOptions o;
  o.radius = L;
  o.elements = 100;
  const auto b = fe::bending(fe::uniform(kMass, kEIflap, 100 * kEIflap), 0.0, o);
  const auto fl = b.modes(true);
  ASSERT_GE(fl.size(), 4u);
  for (int n = 0; n < 4; ++n) {
    const double exact = bl[n] * bl[n] / (L * L) * std::sqrt(kEIflap / kMass);
    EXPECT_LT(rel(b.omega(fl[n]), exact), 1e-6) << "flap mode " << n + 1;
  }
  fe::TorsionOptions t;
  t.radius = L;
  t.offset = 0.3;
  t.elements = 200;
  const auto q = fe::torsion(fe::uniform(kMass, 1, 1, kGJ, kItheta), t);
  for (int n = 1; n <= 3; ++n) {
    const double exact = (2 * n - 1) * pi / (2 * (L - 0.3)) * std::sqrt(kGJ / kItheta);
    EXPECT_LT(rel(q.omega(n - 1), exact), 1e-8) << "torsion mode " << n;
  }
}

// Against the validation table at lambda = 0, 12, 50 for each boundary: the table prints five
// decimals (<= 1.5e-6 relative for omega_bar >= 3.5), so the bound is 5e-6; the FE's own error
// is below 1e-6 (see above). Rigid hinged mode 1 (= lambda): 1e-6 as well.
TEST(BladeModesReference, MatchesTheValidationTable) {
  int checked = 0;
  for (const auto& row : read_beam_table()) {
    if (row.lambda != 0 && row.lambda != 12 && row.lambda != 50) continue;
    const double h = hub_radius_fraction(row.boundary), L = 1.0;
    fe::BendingOptions o;
    o.radius = h + L;
    o.flap_offset = o.lag_offset = h;
    o.hinged = row.boundary == "hinged_root_zero_offset";
    o.elements = 100;
    const auto b = fe::bending(fe::uniform(1.0, 1.0, 100.0), row.lambda, o);
    std::vector<int> fl;
    for (int k : b.modes(true))
      if (!(o.hinged && row.lambda == 0 && b.omega(k) < 1.0)) fl.push_back(k);
    const int first = o.hinged && row.lambda == 0 ? 1 : 0;
    for (int n = first; n < 4; ++n) {
      EXPECT_LT(rel(b.omega(fl[n - first]), row.mode[n]), 5e-6)
          << row.boundary << " lambda " << row.lambda << " mode " << n + 1;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12 + 8 + 3 + 8 + 8);  // rows at lambda 0, 12, 50 (hinged lambda 0: 3)
}

// Mesh convergence of the cases the FE is used for below (coupled pitch, twisted, stepped): 50
// and 100 elements agree to 2e-6 on the first four modes (h^4: 100 elements are then ~1e-7).
TEST(BladeModesReference, ConvergesWithTheMesh) {
  const double R = 6.0, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  const BladeStructure twisted =
      table_blade(R, kMass, kEIflap, 20 * kEIflap, kGJ, kItheta, 0.0, -10 * deg);
  const BladeStructure stepped = stepped_blade(R);  // of BladeModesConvergence
  for (const BladeStructure* b : {&twisted, static_cast<const BladeStructure*>(&stepped)}) {
    fe::BendingOptions o;
    o.radius = R;
    o.collective = b == &twisted ? 45 * deg : 0.0;
    o.breaks = fe::table_breaks(b->sections, 0.0, R);
    o.elements = 50;
    const auto coarse = fe::bending(fe::from_table(b->sections), Omega, o);
    o.elements = 100;
    const auto fine = fe::bending(fe::from_table(b->sections), Omega, o);
    for (int n = 0; n < 4; ++n)
      EXPECT_LT(rel(coarse.omega(n), fine.omega(n)), 2e-6)
          << (b == &twisted ? "twisted" : "stepped") << " mode " << n + 1;
  }
}

// =============================================================================================
// Properties: the implementation's table reading agrees with the reference's own (which the FE
// uses), including both sides of steps. Linear interpolation of exact data: 1e-12.
TEST(BladeModesProperties, SectionAtAgreesWithTheReferenceInterpolation) {
  SectionTable t;
  t.r = {0.0, 1.0, 2.5, 2.5, 4.0, 6.0};
  t.mass = {12, 11, 9, 30, 8, 8};
  t.EI_flap = {5e5, 4e5, 3e5, 6e5, 2e5, 1e5};
  t.EI_lag = {5e6, 4e6, 3e6, 6e6, 2e6, 1e6};
  t.GJ = {3e5, 2e5, 2e5, 2e5, 1e5, 1e5};
  t.I_theta = {0.1, 0.08, 0.06, 0.2, 0.05, 0.04};
  t.twist = {0.1, 0.05, 0.0, 0.0, -0.05, -0.1};
  const std::vector<double> rs = {0.0, 0.3, 1.0, 1.7, 2.5, 2.5000001, 2.4999999, 3.3, 4.0, 5.9,
                                  6.0};
  for (double r : rs)
    for (bool outboard : {true, false}) {
      const SectionAt a = section_at(t, r, outboard), b = fe::interpolate(t, r, outboard);
      const double got[6] = {a.mass, a.EI_flap, a.EI_lag, a.GJ, a.I_theta, a.twist};
      const double want[6] = {b.mass, b.EI_flap, b.EI_lag, b.GJ, b.I_theta, b.twist};
      for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(got[i], want[i], 1e-12 * std::max(1.0, std::abs(want[i])))
            << "r " << r << " outboard " << outboard << " field " << i;
    }
  // the step: inboard and outboard values at 2.5
  EXPECT_EQ(section_at(t, 2.5, false).mass, 9.0);
  EXPECT_EQ(section_at(t, 2.5, true).mass, 30.0);
}

// =============================================================================================
// a. Uniform rotating cantilever (hub radius 0, 0.1L, 0.2L) vs the validation table, every
// lambda: flap modes 1-3 within 0.1 % (the requirement) with the default options. The
// table is good to five digits (<= 3e-6 relative), negligible against 0.1 %. EI_lag = 100
// EI_flap keeps the lag modes apart; flap modes are picked by their shape.
TEST(BladeModesValidation, RotatingCantileverMatchesTheTable) {
  const double L = 6.0, EIl = 100 * kEIflap;
  double worst[3] = {0, 0, 0};
  int checked = 0;
  for (const auto& row : read_beam_table()) {
    if (row.boundary.rfind("cantilever", 0) != 0) continue;
    const double R0 = hub_radius_fraction(row.boundary) * L, R = R0 + L;
    BendingModeOptions opt;
    opt.flap_offset = opt.lag_offset = R0;
    const double Omega = rotor_speed(row.lambda, kMass, kEIflap, L);
    const auto b = bending_modes(table_blade(R, kMass, kEIflap, EIl), Omega, opt);
    const auto fl = flap_modes(b);
    ASSERT_GE(fl.size(), 3u) << row.boundary << " lambda " << row.lambda;
    const double scale = std::sqrt(kMass * L * L * L * L / kEIflap);
    for (int n = 0; n < 3; ++n) {
      const double e = rel(b.omega(fl[n]) * scale, row.mode[n]);
      worst[n] = std::max(worst[n], e);
      EXPECT_LT(e, 1e-3) << row.boundary << " lambda " << row.lambda << " mode " << n + 1
                         << ": omega_bar " << b.omega(fl[n]) * scale << " vs " << row.mode[n];
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * (16 + 7 + 7));
  std::printf("cantilever vs table, worst relative error: mode 1 %.2e, mode 2 %.2e, mode 3 %.2e\n",
              worst[0], worst[1], worst[2]);
}

// =============================================================================================
// b. In-plane modes: EI_lag = EI_flap, zero pitch: the lag equation is the flap one with
// -Omega^2 m v added, so with the same functions in both directions every lag eigenvalue is a
// flap eigenvalue minus Omega^2 and the shapes are the same. Only rounding separates them:
// 1e-6 relative on omega_lag^2 (the bound; the cancellation omega_flap^2 - Omega^2 costs
// at most a factor 6 here), shapes to 1e-6 of the unit tip deflection.
TEST(BladeModesInPlane, LagIsFlapLessOmegaSquared) {
  const double R = 6.0;
  for (double h : {0.0, 0.1})
    for (double lambda : {2.0, 8.0, 12.0}) {
      const double e = h * R, L = R - e, Omega = rotor_speed(lambda, kMass, kEIflap, L);
      BendingModeOptions opt;
      opt.flap_offset = opt.lag_offset = e;
      const auto b = bending_modes(table_blade(R, kMass, kEIflap, kEIflap), Omega, opt);
      const auto fl = flap_modes(b), lg = flap_modes(b, false);
      ASSERT_EQ(fl.size(), lg.size());
      ASSERT_GE(fl.size(), 4u);
      for (std::size_t n = 0; n < fl.size(); ++n) {
        const double wl2 = b.omega(lg[n]) * b.omega(lg[n]);
        const double wf2 = b.omega(fl[n]) * b.omega(fl[n]);
        EXPECT_NEAR(wl2, wf2 - Omega * Omega, 1e-6 * wl2)
            << "offset " << h << " lambda " << lambda << " mode " << n + 1;
        EXPECT_LT((b.lag.col(lg[n]) - b.flap.col(fl[n])).cwiseAbs().maxCoeff(), 1e-6)
            << "shape, offset " << h << " lambda " << lambda << " mode " << n + 1;
      }
    }
}

// =============================================================================================
// c. Hinged root.

// Zero offset, no spring: the rigid rotation (r - e) is in the basis and is an exact mode with
// omega = Omega at any Omega (the elastic functions are orthogonal to it in every matrix:
// -Omega^2 (T w')' = Omega^2 m r is exactly the inertia of the rigid mode), so 1/rev to 1e-9
// (rounding only), and its shape is exactly r / R.
TEST(BladeModesHinged, ZeroOffsetFirstFlapModeIsOnePerRev) {
  const double R = 6.0;
  for (double lambda : {0.5, 2.0, 8.0, 12.0, 50.0}) {
    BendingModeOptions opt;
    opt.root = RootRestraint::hinged;
    const double Omega = rotor_speed(lambda, kMass, kEIflap, R);
    const auto b = bending_modes(table_blade(R, kMass, kEIflap, 100 * kEIflap), Omega, opt);
    const auto fl = flap_modes(b);
    ASSERT_FALSE(fl.empty());
    EXPECT_NEAR(b.per_rev(fl[0]), 1.0, 1e-9) << "lambda " << lambda;
    EXPECT_NEAR(b.omega(fl[0]), Omega, 1e-9 * Omega) << "lambda " << lambda;
    for (int i = 0; i < b.r.size(); ++i)
      EXPECT_NEAR(b.flap(i, fl[0]), b.r(i) / R, 1e-9) << "lambda " << lambda << " r " << b.r(i);
  }
}

// Hinge offset e, uniform blade of radius 1: the rigid blade has nu_flap^2 = 1 + 1.5 e/(1 - e),
// nu_lag^2 = 1.5 e/(1 - e). The rigid function is in the basis but not an exact mode of the
// elastic blade when e > 0 (Omega^2 m r is not proportional to m (r - e)), so the elastic
// functions couple in and lower nu by ~ e lambda^2 (the FE reference: flap 5.9e-6, lag 4.1e-5 at
// e = 0.1, lambda = 1, scaling as lambda^2). A stiff blade, lambda = 0.05, is within ~1e-8
// (flap) and ~1e-7 (lag) of the rigid value: tolerance 1e-6. A realistic soft blade (lambda =
// 8, coupling 2e-4 flap / 1.3e-3 lag) is checked against the FE reference instead, to 1e-5 (the
// FE is good to ~1e-9 for this mode; 1e-5 is the modified Galerkin's truncation budget).
TEST(BladeModesHinged, OffsetRigidModesMatchTheClosedFormAndTheReference) {
  const double R = 1.0, m = 1.0, EI = 1.0;
  for (double e : {0.05, 0.1}) {
    const double nf = std::sqrt(1 + 1.5 * e / (1 - e)), nl = std::sqrt(1.5 * e / (1 - e));
    BendingModeOptions opt;
    opt.root = RootRestraint::hinged;
    opt.flap_offset = opt.lag_offset = e;
    {
      const double Omega = rotor_speed(0.05, m, EI, R - e);
      const auto b = bending_modes(table_blade(R, m, EI, EI), Omega, opt);
      const auto fl = flap_modes(b), lg = flap_modes(b, false);
      ASSERT_FALSE(fl.empty());
      ASSERT_FALSE(lg.empty());
      EXPECT_NEAR(b.per_rev(fl[0]), nf, 1e-6 * nf) << "flap, e " << e;
      EXPECT_NEAR(b.per_rev(lg[0]), nl, 1e-6 * nl) << "lag, e " << e;
      std::printf("hinged e = %.2f, lambda 0.05: nu_flap - rigid %+.2e, nu_lag - rigid %+.2e\n",
                  e, b.per_rev(fl[0]) / nf - 1, b.per_rev(lg[0]) / nl - 1);
    }
    {
      const double Omega = rotor_speed(8.0, m, EI, R - e);
      const auto b = bending_modes(table_blade(R, m, EI, EI), Omega, opt);
      fe::BendingOptions o;
      o.radius = R;
      o.flap_offset = o.lag_offset = e;
      o.hinged = true;
      o.elements = 100;
      const auto ref = fe::bending(fe::uniform(m, EI, EI), Omega, o);
      const auto fl = flap_modes(b), lg = flap_modes(b, false);
      const auto rfl = ref.modes(true), rlg = ref.modes(false);
      const double ef = rel(b.omega(fl[0]), ref.omega(rfl[0]));
      const double el = rel(b.omega(lg[0]), ref.omega(rlg[0]));
      EXPECT_LT(ef, 1e-5) << "flap, e " << e;
      EXPECT_LT(el, 1e-5) << "lag, e " << e;
      std::printf("hinged e = %.2f, lambda 8: nu_flap %.8f (FE %.8f, rigid %.8f), nu_lag %.8f "
                  "(FE %.8f, rigid %.8f)\n",
                  e, b.per_rev(fl[0]), ref.omega(rfl[0]) / Omega, nf, b.per_rev(lg[0]),
                  ref.omega(rlg[0]) / Omega, nl);
    }
  }
}

// Hinge springs (flap 2e5, lag 1e5 N m/rad, offset 0.3 m; zero and 0.5 rad pitch): the first four
// modes against the FE reference (100 elements; 50, 100 and 200 agree to 1e-6) within 0.1 %, the
// accuracy bar of the other reference comparisons, default options. (The moment functions f_i''
// of the pinned-free basis vanish at the hinge, so M(e) = K eta'(e) is reached only as n grows:
// measured error ~ 1/n, 3.4e-3 at n = 8, 1.8e-3 at 16, 9.4e-4 at 30.)
TEST(BladeModesHinged, HingeSpringsMatchTheReference) {
  const double R = 6.0, e = 0.3, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  const BladeStructure blade = table_blade(R, kMass, kEIflap, 20 * kEIflap);
  for (double pitch : {0.0, 0.5}) {
    BendingModeOptions opt;
    opt.root = RootRestraint::hinged;
    opt.flap_offset = opt.lag_offset = e;
    opt.flap_spring = 2e5;
    opt.lag_spring = 1e5;
    opt.collective = pitch;
    const auto b = bending_modes(blade, Omega, opt);
    fe::BendingOptions o;
    o.radius = R;
    o.flap_offset = o.lag_offset = e;
    o.hinged = true;
    o.flap_spring = opt.flap_spring;
    o.lag_spring = opt.lag_spring;
    o.collective = pitch;
    o.elements = 100;
    const auto ref = fe::bending(fe::from_table(blade.sections), Omega, o);
    for (int n = 0; n < 4; ++n) {
      const double err = rel(b.omega(n), ref.omega(n));
      EXPECT_LT(err, 1e-3) << "pitch " << pitch << " mode " << n + 1;
      std::printf("hinge springs, pitch %.1f rad: mode %d %.5f/rev (FE %.5f), rel %.2e\n", pitch,
                  n + 1, b.per_rev(n), ref.omega(n) / Omega, err);
    }
  }
}

// Higher (elastic) hinged flap modes, zero offset, vs the table rows hinged_root_zero_offset:
// modes 2-4 within 0.1 % (as the cantilever), every lambda, default options.
TEST(BladeModesHinged, ElasticModesMatchTheTable) {
  const double L = 6.0;
  double worst[3] = {0, 0, 0};
  int checked = 0;
  for (const auto& row : read_beam_table()) {
    if (row.boundary != "hinged_root_zero_offset") continue;
    BendingModeOptions opt;
    opt.root = RootRestraint::hinged;
    const double Omega = rotor_speed(row.lambda, kMass, kEIflap, L);
    const auto b = bending_modes(table_blade(L, kMass, kEIflap, 100 * kEIflap), Omega, opt);
    const double scale = std::sqrt(kMass * L * L * L * L / kEIflap);
    std::vector<int> elastic;  // flap modes above the rigid one (omega_bar = lambda exactly)
    for (int k : flap_modes(b))
      if (b.omega(k) * scale > row.lambda + 1.0) elastic.push_back(k);
    ASSERT_GE(elastic.size(), 3u) << "lambda " << row.lambda;
    for (int n = 0; n < 3; ++n) {
      const double e = rel(b.omega(elastic[n]) * scale, row.mode[n + 1]);
      worst[n] = std::max(worst[n], e);
      EXPECT_LT(e, 1e-3) << "lambda " << row.lambda << " mode " << n + 2;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * 16);
  std::printf("hinged vs table, worst relative error: mode 2 %.2e, mode 3 %.2e, mode 4 %.2e\n",
              worst[0], worst[1], worst[2]);
}

// =============================================================================================
// d. Torsion (nonrotating).

// Uniform blade, rigid control system: the fixed-free functions sin((2n - 1) pi x / 2L) are
// the exact modes, so only quadrature and rounding remain: 1e-9 relative, first three modes,
// with a pitch-bearing offset (L = R - offset).
TEST(BladeModesTorsion, UniformMatchesTheClosedForm) {
  const double R = 6.0;
  for (double offset : {0.0, 0.4}) {
    TorsionModeOptions opt;
    opt.offset = offset;
    const auto t = torsion_modes(table_blade(R, kMass, kEIflap, 20 * kEIflap), opt);
    ASSERT_GE(t.omega.size(), 3);
    for (int n = 1; n <= 3; ++n) {
      const double exact = (2 * n - 1) * pi / (2 * (R - offset)) * std::sqrt(kGJ / kItheta);
      EXPECT_NEAR(t.omega(n - 1), exact, 1e-9 * exact) << "offset " << offset << " mode " << n;
    }
    // unit tip rotation, zero at the root
    for (int n = 0; n < 3; ++n) {
      EXPECT_NEAR(t.theta(t.theta.rows() - 1, n), 1.0, 1e-12);
      EXPECT_NEAR(t.theta(0, n), 0.0, 1e-12);
    }
  }
}

// Linear taper (GJ 2:1, I_theta 1.5:1 root to tip) and a control-system spring: against the FE
// reference (quadratic elements, 200; good to ~2e-9) within 0.1 %, first three modes,
// default options. The spring case adds the rigid pitch function; for the uniform blade it is
// also checked against the exact root of beta L tan(beta L) = K L / GJ, to 0.1 %.
TEST(BladeModesTorsion, TaperAndControlSpringMatchTheReference) {
  const double R = 6.0, e = 0.3;
  BladeStructure taper_ = table_blade(R, kMass, kEIflap, 20 * kEIflap);
  taper_.sections.GJ = {2 * kGJ, kGJ};
  taper_.sections.I_theta = {1.5 * kItheta, kItheta};
  const BladeStructure& taper = taper_;
  const BladeStructure uniform = table_blade(R, kMass, kEIflap, 20 * kEIflap);
  const double K = 2.0 * kGJ / (R - e);  // K L / GJ = 2
  for (const BladeStructure* b : {&taper, &uniform})
    for (double spring : {-1.0, K}) {
      TorsionModeOptions opt;
      opt.offset = e;
      opt.control_stiffness = spring;
      const auto t = torsion_modes(*b, opt);
      fe::TorsionOptions o;
      o.radius = R;
      o.offset = e;
      o.control_stiffness = spring;
      o.elements = 200;
      const auto ref = fe::torsion(fe::from_table(b->sections), o);
      for (int n = 0; n < 3; ++n) {
        const double err = rel(t.omega(n), ref.omega(n));
        EXPECT_LT(err, 1e-3) << (b == &taper ? "taper" : "uniform") << " spring " << spring
                             << " mode " << n + 1;
        std::printf("torsion %s, spring %s: mode %d omega %.6f, FE %.6f, rel %.2e\n",
                    b == &taper ? "taper" : "uniform", spring < 0 ? "rigid" : "K L/GJ = 2",
                    n + 1, t.omega(n), ref.omega(n), err);
      }
      if (b == &uniform && spring > 0) {
        const double L = R - e, c = K * L / kGJ;
        for (int n = 0; n < 3; ++n) {  // root of x tan x = c in ((n) pi, (n + 1/2) pi)
          double lo = n * pi + 1e-12, hi = (n + 0.5) * pi - 1e-12;
          for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            (mid * std::tan(mid) < c ? lo : hi) = mid;
          }
          const double exact = 0.5 * (lo + hi) / L * std::sqrt(kGJ / kItheta);
          EXPECT_LT(rel(t.omega(n), exact), 1e-3) << "spring, exact, mode " << n + 1;
          EXPECT_LT(rel(ref.omega(n), exact), 1e-8) << "spring, FE vs exact, mode " << n + 1;
        }
      }
    }
}

// =============================================================================================
// e. Flap-lag coupling through the pitch.

// At 90 deg collective (no twist) the stiffness dyadic is that of the blade with EI_flap and
// EI_lag exchanged at zero pitch (the centrifugal -m v^2 term stays with v, so the comparison
// is with a swapped-stiffness calculation at the same Omega, not a relabelling). cos(pi/2) is
// 6e-17, so only rounding separates the two: 1e-8 relative, every mode.
TEST(BladeModesCoupling, NinetyDegreesExchangesTheStiffnesses) {
  const double R = 6.0, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  for (auto root : {RootRestraint::cantilever, RootRestraint::hinged}) {
    BendingModeOptions opt;
    opt.root = root;
    opt.flap_offset = opt.lag_offset = 0.3;
    opt.collective = 90 * deg;
    const auto a = bending_modes(table_blade(R, kMass, kEIflap, 20 * kEIflap), Omega, opt);
    opt.collective = 0.0;
    const auto b = bending_modes(table_blade(R, kMass, 20 * kEIflap, kEIflap), Omega, opt);
    ASSERT_EQ(a.omega.size(), b.omega.size());
    for (int k = 0; k < a.omega.size(); ++k)
      EXPECT_NEAR(a.omega(k), b.omega(k), 1e-8 * b.omega(k))
          << (root == RootRestraint::hinged ? "hinged" : "cantilever") << " mode " << k + 1;
  }
}

// Intermediate pitch (20, 45, 70 deg, uniform) and a twisted blade (-10 deg linear, collective
// 10 deg), EI_lag = 20 EI_flap, lambda = 8 on the flap stiffness: the first four coupled modes
// against the FE reference (100 elements, converged to ~1e-7) within 0.1 %, default options.
TEST(BladeModesCoupling, PitchedAndTwistedMatchTheReference) {
  const double R = 6.0, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  struct Case {
    double collective, twist_tip;
  };
  for (const Case c : {Case{20 * deg, 0.0}, Case{45 * deg, 0.0}, Case{70 * deg, 0.0},
                       Case{10 * deg, -10 * deg}}) {
    const BladeStructure blade =
        table_blade(R, kMass, kEIflap, 20 * kEIflap, kGJ, kItheta, 0.0, c.twist_tip);
    BendingModeOptions opt;
    opt.collective = c.collective;
    const auto b = bending_modes(blade, Omega, opt);
    fe::BendingOptions o;
    o.radius = R;
    o.collective = c.collective;
    o.elements = 100;
    const auto ref = fe::bending(fe::from_table(blade.sections), Omega, o);
    for (int n = 0; n < 4; ++n) {
      const double err = rel(b.omega(n), ref.omega(n));
      EXPECT_LT(err, 1e-3) << "collective " << c.collective / deg << " twist " << c.twist_tip / deg
                           << " mode " << n + 1;
      std::printf("pitch %4.1f deg, twist %5.1f deg: mode %d %.3f/rev (FE %.3f), rel %.2e\n",
                  c.collective / deg, c.twist_tip / deg, n + 1, b.per_rev(n),
                  ref.omega(n) / Omega, err);
    }
  }
}

// Different flap and lag offsets (flap 0.2 m, lag 0.6 m), cantilever and hinged (lag spring
// 1e5), zero and 0.5 rad pitch, EI_lag = 20 EI_flap, lambda = 8: first four modes against the
// FE reference within 0.1 %. Between the offsets the direction with the larger offset is held
// rigid (its deflection is zero there, so M = EI eta'' gives the other direction the stiffness
// EI_ww (or EI_vv) of the section, and a moment in the held direction that the hub reacts).
TEST(BladeModesCoupling, DistinctOffsetsMatchTheReference) {
  const double R = 6.0, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  const BladeStructure blade = table_blade(R, kMass, kEIflap, 20 * kEIflap);
  for (bool hinged : {false, true})
    for (double pitch : {0.0, 0.5}) {
      BendingModeOptions opt;
      opt.root = hinged ? RootRestraint::hinged : RootRestraint::cantilever;
      opt.flap_offset = 0.2;
      opt.lag_offset = 0.6;
      opt.lag_spring = hinged ? 1e5 : 0.0;
      opt.collective = pitch;
      const auto b = bending_modes(blade, Omega, opt);
      fe::BendingOptions o;
      o.radius = R;
      o.flap_offset = 0.2;
      o.lag_offset = 0.6;
      o.hinged = hinged;
      o.lag_spring = opt.lag_spring;
      o.collective = pitch;
      o.elements = 100;
      const auto ref = fe::bending(fe::from_table(blade.sections), Omega, o);
      for (int n = 0; n < 4; ++n) {
        const double err = rel(b.omega(n), ref.omega(n));
        EXPECT_LT(err, 1e-3) << (hinged ? "hinged" : "cantilever") << " pitch " << pitch
                             << " mode " << n + 1;
        std::printf("offsets 0.2/0.6 m, %s, pitch %.1f rad: mode %d %.4f/rev (FE %.4f), rel "
                    "%.2e\n",
                    hinged ? "hinged" : "cantilever", pitch, n + 1, b.per_rev(n),
                    ref.omega(n) / Omega, err);
      }
    }
}

// =============================================================================================
// f. Rapidly varying blade: root section 0-0.25R with 10x EI and 3x mass, EI halved outboard of
// 0.6R, tip mass band 0.9-1R with 4x mass (EI_lag = 100 EI_flap throughout: flap modes). Flap
// frequencies vs the number of functions n against the FE reference with element boundaries at
// the steps. The method converges but not monotonically per mode; asserted: n = 12 at least 10x
// better than the smallest n that has the mode (n = 2 for mode 2, n = 3 for mode 3: n
// functions give n flap modes), and the default n within 0.5 % for modes 1-3.
TEST(BladeModesConvergence, SteppedBladeConvergesWithTheBasis) {
  const double R = 6.0, Omega = rotor_speed(6.0, kMass, kEIflap, R);
  const BladeStructure b = stepped_blade(R);

  fe::BendingOptions o;
  o.radius = R;
  o.breaks = fe::table_breaks(b.sections, 0.0, R);
  o.elements = 100;
  const auto ref = fe::bending(fe::from_table(b.sections), Omega, o);
  const auto rfl = ref.modes(true);
  ASSERT_GE(rfl.size(), 3u);

  const int default_n = BendingModeOptions{}.basis_functions;
  std::vector<int> ns = {2, 3, 4, 6, 8, 10, 12};
  if (std::find(ns.begin(), ns.end(), default_n) == ns.end()) ns.push_back(default_n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::array<double, 3>> err;
  std::printf("stepped blade, Omega %.3f rad/s; FE: %.5f %.5f %.5f /rev\n", Omega,
              ref.omega(rfl[0]) / Omega, ref.omega(rfl[1]) / Omega, ref.omega(rfl[2]) / Omega);
  std::printf("   n   mode 1 rel err   mode 2 rel err   mode 3 rel err\n");
  for (int n : ns) {
    BendingModeOptions opt;
    opt.basis_functions = n;
    const auto m = bending_modes(b, Omega, opt);
    const auto fl = flap_modes(m);
    std::array<double, 3> e{nan, nan, nan};
    for (std::size_t k = 0; k < 3 && k < fl.size(); ++k)
      e[k] = rel(m.omega(fl[k]), ref.omega(rfl[k]));
    err.push_back(e);
    std::printf("%4d   %14.3e   %14.3e   %14.3e\n", n, e[0], e[1], e[2]);
  }
  auto at = [&](int n) { return err[std::find(ns.begin(), ns.end(), n) - ns.begin()]; };
  EXPECT_LE(at(12)[1], 0.1 * at(2)[1]) << "mode 2: n = 12 vs n = 2";
  EXPECT_LE(at(12)[2], 0.1 * at(3)[2]) << "mode 3: n = 12 vs n = 3";
  for (int k = 0; k < 3; ++k) EXPECT_LT(at(default_n)[k], 5e-3) << "default n, mode " << k + 1;
}

// =============================================================================================
// g. Mode shapes: the larger tip component is +1; root conditions; slope and curvature agree with
// central differences of the returned shapes to within the truncation error of the grid,
// h^2/6 |f'''| (slope) and h^2/6 |f''''| (curvature) with the higher derivatives themselves
// estimated by differences of the returned curvature, times 2, plus 1e-9 of the scale for
// rounding; tip curvature zero (free tip: every function has f''(R) = 0) to 1e-6 of the largest
// curvature; shapes of the first three modes within 1 % of the unit tip deflection of the FE
// reference's (a shape error of ~ the square root of the frequency error).
TEST(BladeModesShapes, NormalisedAndConsistentWithTheirDerivatives) {
  const double R = 6.0, Omega = rotor_speed(8.0, kMass, kEIflap, R);
  const BladeStructure blade =
      table_blade(R, kMass, kEIflap, 20 * kEIflap, kGJ, kItheta, 0.0, -10 * deg);
  for (auto root : {RootRestraint::cantilever, RootRestraint::hinged}) {
    const bool hinged = root == RootRestraint::hinged;
    const std::string tag = hinged ? "hinged" : "cantilever";
    BendingModeOptions opt;
    opt.root = root;
    opt.flap_offset = opt.lag_offset = 0.2;
    opt.collective = 30 * deg;
    const auto b = bending_modes(blade, Omega, opt);
    const int np = static_cast<int>(b.r.size()), nm = static_cast<int>(b.omega.size());
    ASSERT_EQ(np, opt.shape_points);
    EXPECT_NEAR(b.r(0), 0.2, 1e-12);
    EXPECT_NEAR(b.r(np - 1), R, 1e-12);
    for (const auto* M : {&b.flap, &b.lag, &b.flap_slope, &b.lag_slope, &b.flap_curvature,
                          &b.lag_curvature}) {
      ASSERT_EQ(M->rows(), np);
      ASSERT_EQ(M->cols(), nm);
    }
    for (int k = 0; k < nm; ++k) {
      const double tw = b.flap(np - 1, k), tv = b.lag(np - 1, k);
      EXPECT_NEAR(std::max(std::abs(tw), std::abs(tv)), 1.0, 1e-12) << tag << " mode " << k;
      EXPECT_NEAR(std::abs(tw) >= std::abs(tv) ? tw : tv, 1.0, 1e-12) << tag << " mode " << k;
      EXPECT_NEAR(b.flap(0, k), 0.0, 1e-10) << tag << " mode " << k;
      EXPECT_NEAR(b.lag(0, k), 0.0, 1e-10) << tag << " mode " << k;
    }
    for (int k = 0; k < std::min(nm, 6); ++k)
      for (int dir = 0; dir < 2; ++dir) {
        const Eigen::MatrixXd& f = dir == 0 ? b.flap : b.lag;
        const Eigen::MatrixXd& s = dir == 0 ? b.flap_slope : b.lag_slope;
        const Eigen::MatrixXd& c = dir == 0 ? b.flap_curvature : b.lag_curvature;
        const std::string what = tag + (dir == 0 ? " flap" : " lag") + " mode " + std::to_string(k);
        const double smax = s.col(k).cwiseAbs().maxCoeff(), cmax = c.col(k).cwiseAbs().maxCoeff();
        if (!hinged) {
          EXPECT_NEAR(s(0, k), 0.0, 1e-9 * std::max(smax, 1.0)) << what;
        }
        EXPECT_NEAR(c(np - 1, k), 0.0, 1e-6 * cmax) << what << " tip curvature";
        double d3 = 0.0, d4 = 0.0;  // max |f'''|, |f''''| from the curvature
        for (int i = 1; i + 1 < np; ++i) {
          d3 = std::max(d3, std::abs(c(i + 1, k) - c(i - 1, k)) / (b.r(i + 1) - b.r(i - 1)));
          const double h = 0.5 * (b.r(i + 1) - b.r(i - 1));
          d4 = std::max(d4, std::abs(c(i + 1, k) - 2 * c(i, k) + c(i - 1, k)) / (h * h));
        }
        for (int i = 1; i + 1 < np; ++i) {
          const double hm = b.r(i) - b.r(i - 1), hp = b.r(i + 1) - b.r(i);
          const double fd1 = (f(i + 1, k) - f(i - 1, k)) / (hm + hp);
          const double fd2 = (s(i + 1, k) - s(i - 1, k)) / (hm + hp);
          const double tol1 = 2 * (std::abs(hp - hm) / 2 * cmax + hm * hp / 6 * d3) + 1e-9 * smax;
          const double tol2 = 2 * (std::abs(hp - hm) / 2 * d3 + hm * hp / 6 * d4) + 1e-9 * cmax;
          EXPECT_NEAR(s(i, k), fd1, tol1) << what << " slope at r " << b.r(i);
          EXPECT_NEAR(c(i, k), fd2, tol2) << what << " curvature at r " << b.r(i);
        }
      }
    // against the FE shapes (same normalisation), first three modes
    fe::BendingOptions o;
    o.radius = R;
    o.flap_offset = o.lag_offset = 0.2;
    o.hinged = hinged;
    o.collective = 30 * deg;
    o.elements = 100;
    const auto ref = fe::bending(fe::from_table(blade.sections), Omega, o);
    for (int k = 0; k < 3; ++k) {
      double tw = ref.eval(k, R, 0), tv = ref.eval(k, R, 1);
      const double norm = std::abs(tw) >= std::abs(tv) ? tw : tv;
      double dmax = 0.0;
      for (int i = 0; i < np; ++i) {
        dmax = std::max(dmax, std::abs(b.flap(i, k) - ref.eval(k, b.r(i), 0) / norm));
        dmax = std::max(dmax, std::abs(b.lag(i, k) - ref.eval(k, b.r(i), 1) / norm));
      }
      EXPECT_LT(dmax, 1e-2) << tag << " shape of mode " << k + 1 << " vs FE";
      std::printf("%s mode %d: max |shape - FE shape| = %.2e\n", tag.c_str(), k + 1, dmax);
    }
  }
}

// =============================================================================================
// h. Bad input: InputError (a std::invalid_argument).
TEST(BladeModesInput, RejectsBadOptionsAndTables) {
  const double R = 6.0;
  const BladeStructure good = table_blade(R, kMass, kEIflap, 20 * kEIflap);
  {
    BendingModeOptions opt;
    opt.basis_functions = -1;
    EXPECT_THROW(bending_modes(good, 30.0, opt), InputError);
    TorsionModeOptions t;
    t.basis_functions = -1;
    EXPECT_THROW(torsion_modes(good, t), InputError);
  }
  for (double e : {R, R + 1.0}) {
    BendingModeOptions f;
    f.flap_offset = e;
    EXPECT_THROW(bending_modes(good, 30.0, f), InputError) << "flap offset " << e;
    BendingModeOptions l;
    l.lag_offset = e;
    EXPECT_THROW(bending_modes(good, 30.0, l), InputError) << "lag offset " << e;
    TorsionModeOptions t;
    t.offset = e;
    EXPECT_THROW(torsion_modes(good, t), InputError) << "torsion offset " << e;
  }
  for (double bad : {0.0, -1.0e5}) {
    BladeStructure b = good;
    b.sections.EI_flap[1] = bad;
    EXPECT_THROW(validate(b), InputError) << "EI_flap " << bad;
    EXPECT_THROW(bending_modes(b, 30.0), InputError) << "EI_flap " << bad;
    b = good;
    b.sections.EI_lag[0] = bad;
    EXPECT_THROW(bending_modes(b, 30.0), InputError) << "EI_lag " << bad;
    b = good;
    b.sections.GJ[0] = bad;
    EXPECT_THROW(torsion_modes(b), InputError) << "GJ " << bad;
    b = good;
    b.sections.mass[1] = bad;
    EXPECT_THROW(bending_modes(b, 30.0), InputError) << "mass " << bad;
  }
  // the type the Python bindings map to ValueError
  BendingModeOptions opt;
  opt.basis_functions = -3;
  EXPECT_THROW(bending_modes(good, 30.0, opt), std::invalid_argument);
}

}  // namespace
}  // namespace rotorcraft::structure
