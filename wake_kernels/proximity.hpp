#pragma once
// Proximity and intersection queries on straight vortex segments (issue 5: free-wake geometry
// and blade-vortex interaction), through a bounding-volume hierarchy built by Embree 3. Pure
// geometry: segments, points, radii and a plane normal; nothing about blades, azimuth or age.
//
//   SegmentBvh bvh;                        // owns one Embree device (no Embree type here)
//   bvh.build(segments, radius);           // BVH over segments a_i -> b_i inflated by r_i
//   bvh.within(points, R, hits);           // all (point, segment) with dist <= R + r_i
//   bvh.refit(moved_segments, radius);     // same count, moved: bounds refitted, topology kept
//   bvh.crossings(lines, normal, xs);      // projected crossings on the plane normal to n
//
// Exactness. The BVH (single precision, bounds rounded outwards, queries padded by a relative
// 1e-6 of the scene scale) only proposes candidates; every candidate is then decided and
// measured in double precision on the double coordinates copied at build / refit, by the
// formulas below. Results therefore do not depend on the BVH: build and refit give identical
// answers, equal to a brute-force scan with the same formulas.
//
// Determinism. Output is sorted (point, then segment; query, then segment) without duplicates,
// so it is identical for any thread count, BVH shape or Embree version. Queries are split over
// tiles of points / query lines with the project's parallel_tiles (each tile one task, its
// own output, concatenated in tile order). Embree builds with its own (TBB) threads.
//
// Checks once at entry, std::invalid_argument naming the argument, the value and what is
// allowed: null arrays, non-finite coordinates or radii, |coordinate| > 1e15 (the BVH stores
// floats), negative radii, refit with another segment count, a zero or non-finite normal,
// threads < 0. Embree failures (out of memory) throw std::runtime_error.
//
// Thread safety: within() and crossings() are const and may run concurrently on one object;
// build() and refit() may not run concurrently with anything on the same object. A moved-from
// SegmentBvh may only be destroyed or assigned to.
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "wake_kernels/views.hpp"

namespace rotorcraft::wake_kernels {

// Segments are SegmentsView (views.hpp) of which only the geometry is read (strengths and core
// radii are ignored; segments_geometry builds one from six arrays). A zero-length segment
// (a_i == b_i) is a point.

// One (point, segment) pair of SegmentBvh::within.
//   t        = clamp(((p - a).(b - a)) / |b - a|^2, 0, 1)   (0 for a zero-length segment)
//   distance = |p - (a + t (b - a))|                        (the point-segment distance)
struct Proximity {
  std::size_t point = 0;
  std::size_t segment = 0;
  double distance = 0.0;
  double t = 0.0;
};

// One crossing of SegmentBvh::crossings: query line c -> d and segment a -> b whose
// projections on the plane normal to n (unit n^) cross, at
//     c + s (d - c)  and  a + t (b - a),   s, t in [0, 1]   (projected: the same point).
//   miss  = ((a + t (b - a)) - (c + s (d - c))) . n^   signed: > 0 when the segment passes on
//           the +n side of the query line; |miss| is the 3-D distance between the two points
//           (they differ only along n^).
//   angle = the angle in the plane, about n^ (right hand), from the projected query direction
//           d - c to the projected segment direction b - a, in (-pi, pi]; 0: parallel,
//           +-pi/2: perpendicular. The acute angle between the lines is min(|angle|,
//           pi - |angle|).
struct Crossing {
  std::size_t query = 0;
  std::size_t segment = 0;
  double s = 0.0;
  double t = 0.0;
  double miss = 0.0;
  double angle = 0.0;
};

class SegmentBvh {
 public:
  SegmentBvh();  // creates the Embree device; std::runtime_error if Embree cannot
  ~SegmentBvh();
  SegmentBvh(SegmentBvh&&) noexcept;
  SegmentBvh& operator=(SegmentBvh&&) noexcept;
  SegmentBvh(const SegmentBvh&) = delete;
  SegmentBvh& operator=(const SegmentBvh&) = delete;

  // (Re)builds the BVH over `segments`, segment i inflated by radius[i] >= 0 (its own search
  // radius, added to the query radius of within(); radius == nullptr: 0 for all). The
  // coordinates are copied; the views may change or go away afterwards. Ids are the indices.
  void build(const SegmentsView& segments, const double* radius = nullptr);

  // The same segment count with moved endpoints (and/or new radii): the bounds are recomputed
  // and the BVH refitted (Embree's refit builder: topology kept, so cheaper than build() but
  // possibly looser after large motions). Answers are identical to build()'s. segments.n
  // must equal the count of the last build() (0 before any build).
  void refit(const SegmentsView& segments, const double* radius = nullptr);

  // Number of segments of the last build / refit.
  std::size_t size() const;

  // For every point p_k, every segment i with  distance(p_k, segment i) <= radius_query +
  // radius[i]  (distance and t as in Proximity), appended after clearing `out`, sorted by
  // point then segment. radius_query finite and >= 0. threads as in NBodyOptions (0: all
  // cores, 1: the calling thread). `out`'s capacity is reused between calls.
  void within(const PointsView& points, double radius_query, std::vector<Proximity>& out,
              int threads = 0) const;

  // Crossings, in the plane normal to `normal` (any non-zero length; e.g. the disk plane),
  // of the projections of the query lines c_q -> d_q (`queries`: a = c, b = d; e.g. a blade
  // span at one azimuth) and of the segments, as in Crossing; only those with |miss| <=
  // max_miss. Cleared and filled, sorted by query then segment. Inclusive: a crossing
  // exactly at an endpoint (s or t = 0 or 1) counts, so a polyline crossed exactly at a shared
  // vertex appears for both of its segments. Parallel projections (including collinear
  // overlapping ones) and projections of zero length (a segment or query along n, or of zero
  // length) have no isolated crossing and are not reported. The segments' search radii are
  // not used here. Builds a planar BVH of the projected segments for the call (O(n log n)),
  // so pass all query lines of one geometry in one call.
  void crossings(const SegmentsView& queries, const double normal[3],
                 std::vector<Crossing>& out,
                 double max_miss = std::numeric_limits<double>::infinity(), int threads = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorcraft::wake_kernels
