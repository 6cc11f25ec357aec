// Influence-coefficient assembly (influence.hpp): one vector of field points per task, the
// interaction of kernel_detail.hpp, columns accumulated in a task-local block.
#include "wake_kernels/influence.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "wake_kernels/kernel_detail.hpp"
#include "wake_kernels/nbody_detail.hpp"

namespace rotorcraft::wake_kernels {
namespace detail {
namespace {

// Field points [i0, i0 + W) against all segments, accumulated in acc (n_unknowns * 3 * W,
// task-local; layout acc[(u * 3 + k) * W + lane]) and then written to their rows of c.
template <class Core>
void influence_tile(std::size_t tile, const PointsView& pts, const double* rec,
                    const std::int64_t* ia, const std::int64_t* ib, std::size_t n_seg,
                    std::size_t n_unknowns, double* c, double* acc, const Core& core) {
  using V = VecOf<double>;
  constexpr std::size_t W = Simd<double>::lanes;
  const std::size_t i0 = tile * W;
  const std::size_t n = std::min(W, pts.n - i0);
  alignas(64) double px[W], py[W], pz[W];
  for (std::size_t l = 0; l < W; ++l) {
    const bool in = l < n;
    px[l] = in ? pts.x[i0 + l] : 0.0;  // padding lanes: computed, discarded
    py[l] = in ? pts.y[i0 + l] : 0.0;
    pz[l] = in ? pts.z[i0 + l] : 0.0;
  }
  std::fill(acc, acc + n_unknowns * 3 * W, 0.0);
  const TargetVector<double> q{load(px), load(py), load(pz)};
  for (std::size_t j = 0; j < n_seg; ++j) {
    const double* s = rec + j * kRecord;
    const SegmentTerms<double> t = segment_terms<double>(q, s, core);
    // kGa / kGb hold w_a / (4 pi), w_b / (4 pi).
    const V f1 = t.keep ? t.q1 * s[kGa] * t.w : V{};
    const V f2 = t.keep ? t.q2 * s[kGb] * t.w : V{};
    double* a = acc + static_cast<std::size_t>(ia[j]) * 3 * W;
    store(a, load(a) + f1 * t.cx);
    store(a + W, load(a + W) + f1 * t.cy);
    store(a + 2 * W, load(a + 2 * W) + f1 * t.cz);
    double* b = acc + static_cast<std::size_t>(ib[j]) * 3 * W;
    store(b, load(b) + f2 * t.cx);
    store(b + W, load(b + W) + f2 * t.cy);
    store(b + 2 * W, load(b + 2 * W) + f2 * t.cz);
  }
  for (std::size_t l = 0; l < n; ++l) {
    for (std::size_t k = 0; k < 3; ++k) {
      double* row = c + ((i0 + l) * 3 + k) * n_unknowns;
      for (std::size_t u = 0; u < n_unknowns; ++u) row[u] = acc[(u * 3 + k) * W + l];
    }
  }
}

}  // namespace
}  // namespace detail

void influence_matrix(const PointsView& points, const SegmentsView& segments,
                      const SegmentUnknowns& unknowns, std::size_t n_unknowns, double* c,
                      const InfluenceOptions& options) {
  constexpr const char* where = "influence_matrix";
  detail::require_threads(options.threads, where);
  detail::require_core(options.core, where);
  detail::validate_geometry(points, segments, where, false);
  if (points.n > 0 && n_unknowns > 0 && c == nullptr) {
    throw InputError(std::string(where) + ": output matrix", "null",
                     "a non-null array is required");
  }
  if (segments.n > 0 && (unknowns.start_index == nullptr || unknowns.end_index == nullptr)) {
    throw InputError(std::string(where) + ": start_index / end_index", "null",
                     "index arrays are required");
  }
  for (std::size_t j = 0; j < segments.n; ++j) {
    for (const auto& [idx, name] : {std::pair{unknowns.start_index, "start_index"},
                                    std::pair{unknowns.end_index, "end_index"}}) {
      if (idx[j] < 0 || static_cast<std::uint64_t>(idx[j]) >= n_unknowns) {
        throw InputError(std::string(where) + ": " + name + "[" + std::to_string(j) + "]",
                         std::to_string(idx[j]),
                         "allowed: 0 <= index < n_unknowns = " + std::to_string(n_unknowns));
      }
    }
  }
  if (unknowns.start_weight.data != nullptr) {
    detail::require_finite(unknowns.start_weight, segments.n, where, "start_weight", "weights");
  }
  if (unknowns.end_weight.data != nullptr) {
    detail::require_finite(unknowns.end_weight, segments.n, where, "end_weight", "weights");
  }
  if (points.n == 0 || n_unknowns == 0) return;

  // Records with g_a = w_a / (4 pi), g_b = w_b / (4 pi).
  SegmentsView weighted = segments;
  std::vector<double> wa(segments.n, 1.0), wb(segments.n, 1.0);
  for (std::size_t j = 0; j < segments.n; ++j) {
    if (unknowns.start_weight.data != nullptr) wa[j] = unknowns.start_weight[j];
    if (unknowns.end_weight.data != nullptr) wb[j] = unknowns.end_weight[j];
  }
  weighted.gamma_a = {wa.data(), 1};
  weighted.gamma_b = {wb.data(), 1};
  const std::vector<double> records = detail::make_records(weighted, true);

  constexpr std::size_t W = detail::Simd<double>::lanes;
  const std::size_t n_tiles = (points.n + W - 1) / W;
  detail::with_core(options.core, [&](const auto& core) {
    rotorcraft::parallel_tiles(n_tiles, options.threads, [&](std::size_t t0, std::size_t t1) {
      std::vector<double> block(n_unknowns * 3 * W);  // once per task, outside the loops
      for (std::size_t t = t0; t < t1; ++t) {
        detail::influence_tile(t, points, records.data(), unknowns.start_index,
                               unknowns.end_index, segments.n, n_unknowns, c, block.data(),
                               core);
      }
    });
  });
}

}  // namespace rotorcraft::wake_kernels
