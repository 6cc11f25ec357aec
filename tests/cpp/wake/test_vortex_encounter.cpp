// Lifting-surface correction of close blade-vortex encounters in the influence coefficients
// (vortex_encounter.cpp): only segments within the cutoff change, the change is the ratio of
// lifting_surface.hpp applied to their contribution, and it lowers the induced velocity where
// the tip vortex passes close under the following blade.
//
// The corrected segment's velocity comes from the optimised single-point kernel
// (wake_kernels::induced_velocity_at) since the base-layer refactor, the scalar reference kernel
// before: measured on hover_wake() below, the corrected matrices differ by at most 6.7e-16 for
// coefficients up to 3.1 (2e-16 relative), i.e. round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/wake/lifting_surface.hpp"
#include "core/wake/vortex_encounter.hpp"

namespace rotorcraft::wake {
namespace {

// Two-bladed hovering rotor whose tip vortex passes 0.03 R under the following blade at
// r ~ 0.95 (K1 = 0.01: 0.01 pi below the disk after half a turn), blade chord 0.08 R.
LatticeOptions hover_wake() {
  LatticeOptions o;
  o.blades = 2;
  o.azimuth_steps = 24;
  o.turns = 2;
  o.far_model = FarModel::none;
  inboard_sheet(o, 0.2, 2);
  o.r_root = 0.2;
  o.tip_radius = 0.97;
  o.tip_core = 0.005;
  o.tip = {0.01, 0.02, 0.0, 1.0};
  o.sheet = o.tip;
  return o;
}

std::vector<double> radii() {
  std::vector<double> r;
  for (int i = 0; i < 16; ++i) r.push_back(0.3 + 0.045 * i);  // 0.3 .. 0.975
  return r;
}

TEST(VortexEncounter, OnlyCloseSegmentsChangeAndTheyLowerTheInducedVelocity) {
  const LatticeOptions o = hover_wake();
  const std::vector<double> r = radii(), chord(r.size(), 0.08);
  const auto C0 = blade_influence(o, r);
  auto C = C0;
  const long long n = correct_vortex_encounters(o, r, chord, {}, C);
  EXPECT_GT(n, 0);
  const std::size_t U = static_cast<std::size_t>(o.unknowns());
  // Uniform circulation: the downwash at each point, uncorrected and corrected.
  double changed_far = 0.0, largest_relief = 0.0;
  for (std::size_t p = 0; p < r.size(); ++p) {
    double w0 = 0, w = 0;
    for (std::size_t u = 0; u < U; ++u) {
      w0 += C0[0][(3 * p + 2) * U + u];
      w += C[0][(3 * p + 2) * U + u];
    }
    // The vortex, 0.03 R below r ~ 0.95 after half a turn, is more than 3 chords (0.24 R) from
    // every point inboard of r = 0.66, whose coefficients must be untouched.
    if (r[p] < 0.66) changed_far = std::max(changed_far, std::abs(w - w0));
    // Near the passage the vortex's own contribution is scaled by a ratio in (0, 1): the
    // magnitude of its induced velocity can only shrink there (uniform circulation).
    if (r[p] > 0.85) largest_relief = std::max(largest_relief, std::abs(w0) - std::abs(w));
    std::printf("r %.3f  w %.5f -> %.5f\n", r[p], w0, w);
  }
  EXPECT_EQ(changed_far, 0.0);
  EXPECT_GT(largest_relief, 0.0);
}

TEST(VortexEncounter, TinyCutoffChangesNothing) {
  const LatticeOptions o = hover_wake();
  const std::vector<double> r = radii(), chord(r.size(), 0.08);
  const auto C0 = blade_influence(o, r);
  auto C = C0;
  EncounterCorrection e;
  e.cutoff_chords = 1e-6;
  EXPECT_EQ(correct_vortex_encounters(o, r, chord, e, C), 0);
  EXPECT_EQ(C, C0);
  e.cutoff_chords = 0.0;
  EXPECT_THROW(correct_vortex_encounters(o, r, chord, e, C), std::invalid_argument);
}

}  // namespace
}  // namespace rotorcraft::wake
