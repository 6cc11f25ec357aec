#pragma once
// Lifting-surface correction of close blade-vortex encounters in the blade influence
// coefficients (seed Part I section 3.1): "for each line segment it is determined whether it
// is close enough to the blade for lifting surface effects to be important. If so, the induced
// velocity contribution of the line segment is multiplied by the ratio L_ls / L_ll". The ratio
// is lifting_surface.hpp's; how it is applied here: docs/theory/lifting-surface-correction.md.
#include <vector>

#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::wake {

struct EncounterCorrection {
  double cutoff_chords = 3.0;  // segments within this distance (in local chords) are corrected
};

// Corrects the influence matrices C (blade_influence(o, r) layout: one per azimuth, rows 3 p + d)
// of the blade points at radii r with chords c (/ R). For a tip-vortex segment at distance d
// of a point, with vortex height h and in-plane distance x from the projected vortex line (both
// in local semichords) and crossing angle A between the projected segment and the blade span,
// the segment's contribution is multiplied by 1 + w (L_ls / L_ll (x, h, A) - 1), the weight w
// going from 1 at half the cutoff to 0 at the cutoff (no step in the loads as a vortex
// approaches). Tip-vortex segments younger than one blade passage (2 pi / N of age: the
// reference blade's own young vortex) are left alone. Returns the number of corrected
// segment-point pairs.
long long correct_vortex_encounters(const LatticeOptions& o, const std::vector<double>& r,
                                    const std::vector<double>& chord,
                                    const EncounterCorrection& options,
                                    std::vector<std::vector<double>>& C);

}  // namespace rotorcraft::wake
