#pragma once
// Blade-vortex passages of a rotor wake (seed Part I section 3.1, core growth; the free-wake
// issue): where the tip vortices cross the blades in projection on the shaft (disk) plane, from
// the Embree BVH of wake_kernels/proximity.hpp. At each time psi_l the N blades (lines from
// the root cut-out to the tip at psi_l + m 2 pi / N, flapped) are crossed with the tip vortex of
// the reference blade (ages 0 .. K); the first crossing after the blade itself gives the
// intersection age phi_inter(psi_l), and every crossing within max_miss is a close passage.
#include <vector>

#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::wake {

struct Passage {
  int azimuth_index = 0;   // l: the reference blade at psi_l
  int blade = 0;           // m: the blade crossed, at psi_l + m 2 pi / N
  double age = 0;          // age of the vortex at the crossing (rad)
  double radius = 0;       // radial station of the crossing on the blade (/ R)
  double miss = 0;         // vortex height above the blade at the crossing (/ R), signed
  double angle = 0;        // crossing angle in the disk plane, blade to vortex (rad)
};

struct BladeVortexPassages {
  std::vector<double> intersection_age;  // J: phi_inter(psi_l) (rad); NaN: no crossing
  std::vector<Passage> passages;         // |miss| <= max_miss, sorted by l, then age
};

// r_root: inner end of the blade lines; min_age: crossings younger than this are the blade's
// own trailing edge, not an intersection (default: half an azimuth step).
BladeVortexPassages blade_vortex_passages(const LatticeOptions& o, double r_root,
                                          double max_miss, double min_age = -1.0);

// Core-growth ages phi_b(psi_l) (seed section 3.1) from the intersection ages: the growth starts
// `increment` (rad) after the first intersection and then propagates up the tip vortex at
// V_b = `rate` (age per unit time), so a front started at time psi_l - s is at age
// phi_inter(psi_l - s) + increment + (1 - V_b) s at psi_l; phi_b is the youngest such front
// over the last `turns` revolutions, and not younger than the youngest intersection (a front
// propagating faster than the vortex ages would otherwise reach the blade). Empty when no
// azimuth has an intersection (no growth).
std::vector<double> growth_ages_from_intersections(const std::vector<double>& intersection_age,
                                                   double increment, double rate, int turns);

}  // namespace rotorcraft::wake
