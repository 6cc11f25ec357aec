#pragma once
// Influence-coefficient assembly (issue 3): for field points P and straight segments whose end
// strengths are linear in a vector of U circulation unknowns,
//     Gamma_a,j = w_a,j Gamma[i_a,j],   Gamma_b,j = w_b,j Gamma[i_b,j],
// the dense matrix C (3P x U, row-major, row 3 p + k = velocity component k at point p) with
//     v = C Gamma,   C[3p+k][i_a,j] += w_a,j f1_j(p)_k,   C[3p+k][i_b,j] += w_b,j f2_j(p)_k,
// f1, f2 the linear-strength coefficients of reference.hpp's segment_linear (same sign
// convention, core models and degenerate cases). A segment of constant strength Gamma[i] is
// i_a = i_b = i with unit weights.
//
// Implementation (influence.cpp): the interaction of nbody (kernel_detail.hpp), vectorised over
// field points (one vector of 8 points with AVX-512 is one task, threaded with TBB), the
// columns of a task's rows accumulated in a task-local SoA block and written to C once.
// Each row sums its segments in index order, so C is bitwise identical for any thread count.
// Double precision; agrees with the reference to ~1e-15 relative to sum_j |terms|.
#include <cstddef>
#include <cstdint>

#include "wake_kernels/core_models.hpp"
#include "wake_kernels/views.hpp"

namespace rotorcraft::wake_kernels {

// How the end strengths of each segment of a SegmentsView map onto the unknowns (the view's own
// strengths are not used): Gamma_a,j = start_weight[j] Gamma[start_index[j]], likewise at b.
struct SegmentUnknowns {
  const std::int64_t* start_index = nullptr;  // i_a per segment, 0 <= i_a < U
  const std::int64_t* end_index = nullptr;    // i_b per segment
  StridedArray start_weight, end_weight;      // data == nullptr: weight 1
};

struct InfluenceOptions {
  CoreParameters core{};
  int threads = 0;  // 0 = all cores
};

// Fills c (3 * points.n rows of n_unknowns, row-major; overwritten) for the geometry and core
// radii of `segments` (views.hpp) and the map `unknowns` (one entry per segment). Checks once
// at entry (std::invalid_argument naming the argument, the value and what is allowed): indices
// in [0, n_unknowns), finite weights, coordinates and core radii >= 0, threads >= 0.
void influence_matrix(const PointsView& points, const SegmentsView& segments,
                      const SegmentUnknowns& unknowns, std::size_t n_unknowns, double* c,
                      const InfluenceOptions& options = {});

}  // namespace rotorcraft::wake_kernels
