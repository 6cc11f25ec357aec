#pragma once
// Direct N-body Biot-Savart evaluation (issue 3): the velocities induced at many target points
// by many straight vortex segments of constant or linearly varying circulation, with a core
// model chosen once per call. The optimised counterpart of reference.hpp's segment_velocity /
// segment_linear summed over segments; same sign convention, units and degenerate cases:
//     v(p) = sum_j  Gamma_a,j f1_j(p) + Gamma_b,j f2_j(p)     (Gamma_a = Gamma_b: constant)
// A zero-length segment, or a target on the infinite line through a segment (endpoints
// included), gets exactly 0 from that segment.
//
// Implementation (nbody.cpp): targets in tiles of 128 (each tile one task, threaded with TBB
// over tiles), sources in tiles of 512 (cache); in a tile the inner loop runs over sources with
// one vector of targets (8 doubles / 16 floats with AVX-512) held in registers, software-
// pipelined in two stages; templated on the core model (kernel_detail.hpp has the formula).
// Each target sums its sources in index order, whatever the thread count, so results are
// bitwise identical for any `threads` (and any tiling).
//
// Accuracy, as |v - v_ref| / sum_j |v_j| (the scale of round-off in the sum):
// Precision::float64: double throughout; ~1e-15 (measured <= 5e-15 with targets down to 1e-8
// of a segment length from its line), plus the conditioning of the closed form itself near a
// line (~eps |r1| / h per term, h the distance to the line), which any evaluation shares.
// Precision::float32: coordinates relative to the first target of each target tile as high +
// low float parts (so differences of nearby points are accurate to ~u |r|, u = 6e-8), the
// interaction in float, partial sums over 128 sources in float added into double
// accumulators: ~1e-6, and ~u |r1| / h per term near a line (measured <= 8e-6 with targets
// 1e-2 of a length from the lines). The Lamb-Oseen factor is evaluated without the
// cancellation of 1 - exp(-x) for h << r_c (more accurate there than reference.cpp's form).
#include <cstddef>

#include "wake_kernels/core_models.hpp"
#include "wake_kernels/views.hpp"

namespace rotorcraft::wake_kernels {

enum class Precision { float64, float32 };

const char* to_string(Precision p);

struct NBodyOptions {
  CoreParameters core{};
  Precision precision = Precision::float64;
  int threads = 0;  // 0 = all cores (TBB default arena); otherwise at most this many threads
};

// Velocities induced at `targets` by `segments` (views.hpp). Checks once at entry
// (std::invalid_argument naming the argument, the value and what is allowed): out.n ==
// targets.n, non-null arrays, finite coordinates and circulations, finite core radii >= 0,
// threads >= 0, Vatistas exponent finite and >= 1. No allocation or exception in the loops.
void induced_velocity(const PointsView& targets, const SegmentsView& segments,
                      const VelocityView& out, const NBodyOptions& options = {});

// The velocity at one point: the same sum, in the same order and with the same arithmetic as
// induced_velocity for a single target (bitwise equal to it), on the calling thread and without
// allocation: for production code that needs the velocity of a few segments at one point (the
// near-wake economy of the free wake, the lifting-surface correction). Double precision; the
// same entry checks as induced_velocity.
struct Velocity {
  double x = 0.0, y = 0.0, z = 0.0;
};
Velocity induced_velocity_at(double x, double y, double z, const SegmentsView& segments,
                             const CoreParameters& core = {});

namespace detail {
// Size of the target tiles (one task each) and source tiles; exposed for the tests.
inline constexpr std::size_t kTargetTile = 128;
inline constexpr std::size_t kSourceTile = 512;
inline constexpr std::size_t kFloatBlock = 128;  // float partial sums per double accumulation
}  // namespace detail

}  // namespace rotorcraft::wake_kernels
