// Proximity and intersection queries on straight segments through Embree 3 (proximity.hpp).
// The only translation unit of the project that includes Embree headers (ARCHITECTURE.md).
//
// Both queries use Embree user geometries: one primitive per segment, whose bounds callback
// returns a float box precomputed here, rounded outwards.
//  - within(): a 3-D BVH of the boxes of the segments inflated by their radii, built in
//    Embree's two-level mode (scene quality LOW, geometry quality REFIT) so that refit() runs
//    Embree's refit builder. A sphere point query (rtcPointQuery) of radius R padded for the
//    float arithmetic proposes every segment whose box meets the sphere; the callback decides
//    in double.
//  - crossings(): a planar BVH of the projected segments (coordinates u, v in the plane, a
//    dummy third coordinate in [-1, 1]); each query line is a ray in that plane (origin c',
//    direction d' - c', t in [0, 1], padded) with rtcIntersect1. The intersect callback
//    decides in double and never accepts a hit, so traversal visits every candidate.
// Padding: the float boxes and query radii / rays are padded by kPad = 1e-6 (~8 float ulps)
// of the magnitude of the coordinates involved, far more than the float rounding of the
// coordinates (0.5 ulp) and of Embree's traversal arithmetic (a few ulps), so no candidate is
// lost; the exact decision is the double test.
#include "wake_kernels/proximity.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "wake_kernels/nbody.hpp"
#include "wake_kernels/nbody_detail.hpp"

namespace rotorcraft::wake_kernels {

namespace {

constexpr double kPad = 1e-6;            // relative padding of float boxes and queries
constexpr double kMaxCoordinate = 1e15;  // |coordinate| and radii; the BVH stores floats
constexpr std::size_t kPointTile = 64;   // points per task in within()
constexpr std::size_t kQueryTile = 8;    // query lines per task in crossings()
// Embree primitive ids are unsigned int; RTC_INVALID_GEOMETRY_ID is reserved.
constexpr std::size_t kMaxSegments = std::numeric_limits<unsigned int>::max() - 1;

// ---------------------------------------------------------------------------------------------
// Input checks (once, at entry).

using detail::format_number;

void require_ptr(const StridedArray& p, std::size_t n, const char* where, const char* name) {
  detail::require_array(p, n, where, name);
}

void require_coordinates(const StridedArray& p, std::size_t n, const char* where,
                         const char* name) {
  for (std::size_t i = 0; i < n; ++i) {
    const double v = p[i];
    if (!std::isfinite(v) || std::fabs(v) > kMaxCoordinate) {
      throw InputError(std::string(where) + ": " + name + "[" + std::to_string(i) + "]",
                       format_number(v), "coordinates must be finite with magnitude <= 1e15");
    }
  }
}

void require_segments(const SegmentsView& s, const char* where, const char* name) {
  const std::string n(name);
  const std::pair<StridedArray, std::string> arrays[] = {{s.ax, n + ".ax"}, {s.ay, n + ".ay"},
                                                         {s.az, n + ".az"}, {s.bx, n + ".bx"},
                                                         {s.by, n + ".by"}, {s.bz, n + ".bz"}};
  for (const auto& [p, label] : arrays) require_ptr(p, s.n, where, label.c_str());
  for (const auto& [p, label] : arrays) require_coordinates(p, s.n, where, label.c_str());
}

void require_radii(const double* r, std::size_t n, const char* where) {
  if (r == nullptr) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = r[i];
    if (!std::isfinite(v) || v < 0.0 || v > kMaxCoordinate) {
      throw InputError(std::string(where) + ": radius[" + std::to_string(i) + "]",
                       format_number(v), "radii must be finite, >= 0 and <= 1e15");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry (double precision: the exact decisions).

struct Segment {
  double a[3];
  double b[3];
  double r;
};

inline double dot3(const double* u, const double* v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

// Point-segment distance and parameter (proximity.hpp, Proximity).
inline void point_segment(const double p[3], const Segment& s, double& distance, double& t) {
  const double d[3] = {s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]};
  const double w[3] = {p[0] - s.a[0], p[1] - s.a[1], p[2] - s.a[2]};
  const double l2 = dot3(d, d);
  t = l2 > 0.0 ? std::clamp(dot3(w, d) / l2, 0.0, 1.0) : 0.0;
  const double e[3] = {w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]};
  distance = std::sqrt(dot3(e, e));
}

// Float bounds rounded outwards.
inline float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
inline float round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// ---------------------------------------------------------------------------------------------
// Embree callbacks.

void bounds_callback(const RTCBoundsFunctionArguments* args) {
  const auto* boxes = static_cast<const RTCBounds*>(args->geometryUserPtr);
  *args->bounds_o = boxes[args->primID];
}

// The BVH of within() is only point-queried; rays never reach these.
void no_intersect(const RTCIntersectFunctionNArguments*) {}
void no_occluded(const RTCOccludedFunctionNArguments*) {}

struct WithinQuery {
  const Segment* segments;
  double p[3];
  double radius;
  std::size_t point;
  std::vector<Proximity>* out;
};

bool within_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<WithinQuery*>(args->userPtr);
  const std::size_t i = args->primID;
  const Segment& s = q->segments[i];
  double distance, t;
  point_segment(q->p, s, distance, t);
  if (distance <= q->radius + s.r) q->out->push_back({q->point, i, distance, t});
  return false;  // the query radius is not changed
}

// Projected segment (crossings): plane coordinates u, v and height h along n^.
struct Projected {
  double u0, v0, h0, u1, v1, h1;
};

struct CrossingContext {
  RTCIntersectContext base;  // first member: Embree passes &base back to the callback
  const Projected* segments;
  Projected query;
  std::size_t query_index;
  double max_miss;
  std::vector<Crossing>* out;
};

// The crossing of the projected query c -> d and segment a -> b (proximity.hpp, Crossing).
inline bool crossing(const Projected& q, const Projected& g, double& s, double& t, double& miss,
                     double& angle) {
  const double eu = q.u1 - q.u0, ev = q.v1 - q.v0;  // query direction
  const double fu = g.u1 - g.u0, fv = g.v1 - g.v0;  // segment direction
  const double wu = g.u0 - q.u0, wv = g.v0 - q.v0;
  const double den = eu * fv - ev * fu;
  if (den == 0.0) return false;  // parallel, or a zero-length projection
  s = (wu * fv - wv * fu) / den;
  t = (wu * ev - wv * eu) / den;
  if (!(s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0)) return false;
  miss = (g.h0 + t * (g.h1 - g.h0)) - (q.h0 + s * (q.h1 - q.h0));
  angle = std::atan2(den, eu * fu + ev * fv);
  return true;
}

void crossing_callback(const RTCIntersectFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto* c = reinterpret_cast<CrossingContext*>(args->context);
  const std::size_t j = args->primID;
  double s, t, miss, angle;
  if (crossing(c->query, c->segments[j], s, t, miss, angle) && std::fabs(miss) <= c->max_miss) {
    c->out->push_back({c->query_index, j, s, t, miss, angle});
  }
  // No hit is recorded in the ray: traversal goes on to every candidate.
}

// ---------------------------------------------------------------------------------------------
// Embree handles (RAII).

struct SceneHandle {
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;  // one user geometry (absent for 0 primitives)
  SceneHandle() = default;
  SceneHandle(const SceneHandle&) = delete;
  SceneHandle& operator=(const SceneHandle&) = delete;
  ~SceneHandle() { reset(); }
  void reset() {
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
    if (scene != nullptr) rtcReleaseScene(scene);
    geometry = nullptr;
    scene = nullptr;
  }
};

void throw_if_error(RTCDevice device, const char* where) {
  const RTCError e = rtcGetDeviceError(device);
  if (e == RTC_ERROR_NONE) return;
  std::string what;
  switch (e) {
    case RTC_ERROR_OUT_OF_MEMORY:
      what = "out of memory";
      break;
    case RTC_ERROR_INVALID_ARGUMENT:
      what = "invalid argument";
      break;
    case RTC_ERROR_INVALID_OPERATION:
      what = "invalid operation";
      break;
    case RTC_ERROR_UNSUPPORTED_CPU:
      what = "unsupported CPU";
      break;
    case RTC_ERROR_CANCELLED:
      what = "cancelled";
      break;
    default:
      what = "error " + std::to_string(static_cast<int>(e));
  }
  throw std::runtime_error(std::string(where) + ": Embree failed (" + what + ")");
}

// A scene of one user geometry over `boxes` (which must outlive it and not move).
// two_level: scene quality LOW and geometry quality REFIT (refittable); else a static scene
// with the default (medium) quality.
void make_scene(RTCDevice device, SceneHandle& h, const std::vector<RTCBounds>& boxes,
                bool two_level, bool robust, RTCIntersectFunctionN intersect, const char* where) {
  h.reset();
  h.scene = rtcNewScene(device);
  throw_if_error(device, where);
  if (two_level) {
    rtcSetSceneFlags(h.scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(h.scene, RTC_BUILD_QUALITY_LOW);
  } else if (robust) {
    rtcSetSceneFlags(h.scene, RTC_SCENE_FLAG_ROBUST);
  }
  if (!boxes.empty()) {
    h.geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    throw_if_error(device, where);
    rtcSetGeometryUserPrimitiveCount(h.geometry, static_cast<unsigned int>(boxes.size()));
    void* user = const_cast<RTCBounds*>(boxes.data());
    rtcSetGeometryUserData(h.geometry, user);
    rtcSetGeometryBoundsFunction(h.geometry, bounds_callback, user);
    rtcSetGeometryIntersectFunction(h.geometry, intersect);
    rtcSetGeometryOccludedFunction(h.geometry, no_occluded);
    if (two_level) rtcSetGeometryBuildQuality(h.geometry, RTC_BUILD_QUALITY_REFIT);
    rtcCommitGeometry(h.geometry);
    rtcAttachGeometry(h.scene, h.geometry);
  }
  rtcCommitScene(h.scene);
  throw_if_error(device, where);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct SegmentBvh::Impl {
  RTCDevice device = nullptr;
  SceneHandle bvh;                // within(): refittable two-level BVH
  std::vector<Segment> segments;  // double copies: the exact decisions
  std::vector<RTCBounds> boxes;   // float boxes read by the bounds callback
  double scale = 0.0;             // max |box coordinate| (padding of the point queries)

  Impl() {
    device = rtcNewDevice(nullptr);
    if (device == nullptr) {
      throw std::runtime_error("SegmentBvh: Embree device creation failed (" +
                               std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
    }
  }
  ~Impl() {
    bvh.reset();
    rtcReleaseDevice(device);
  }

  // Copies the segments, computes the float boxes. Inputs already checked.
  void load(const SegmentsView& s, const double* radius) {
    segments.resize(s.n);
    boxes.resize(s.n);
    double m = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
      Segment& g = segments[i];
      g = {{s.ax[i], s.ay[i], s.az[i]}, {s.bx[i], s.by[i], s.bz[i]}, radius ? radius[i] : 0.0};
      const double lo[3] = {std::min(g.a[0], g.b[0]) - g.r, std::min(g.a[1], g.b[1]) - g.r,
                            std::min(g.a[2], g.b[2]) - g.r};
      const double hi[3] = {std::max(g.a[0], g.b[0]) + g.r, std::max(g.a[1], g.b[1]) + g.r,
                            std::max(g.a[2], g.b[2]) + g.r};
      RTCBounds& b = boxes[i];
      b.lower_x = round_down(lo[0]);
      b.lower_y = round_down(lo[1]);
      b.lower_z = round_down(lo[2]);
      b.upper_x = round_up(hi[0]);
      b.upper_y = round_up(hi[1]);
      b.upper_z = round_up(hi[2]);
      b.align0 = b.align1 = 0.0f;
      for (int k = 0; k < 3; ++k) m = std::max({m, std::fabs(lo[k]), std::fabs(hi[k])});
    }
    scale = m;
  }
};

SegmentBvh::SegmentBvh() : impl_(std::make_unique<Impl>()) {
  make_scene(impl_->device, impl_->bvh, impl_->boxes, true, false, no_intersect, "SegmentBvh");
}
SegmentBvh::~SegmentBvh() = default;
SegmentBvh::SegmentBvh(SegmentBvh&&) noexcept = default;
SegmentBvh& SegmentBvh::operator=(SegmentBvh&&) noexcept = default;

std::size_t SegmentBvh::size() const { return impl_->segments.size(); }

void SegmentBvh::build(const SegmentsView& segments, const double* radius) {
  constexpr const char* where = "SegmentBvh::build";
  if (segments.n > kMaxSegments) {
    throw InputError(std::string(where) + ": segments.n", std::to_string(segments.n),
                     "allowed: < 2^32 - 1");
  }
  require_segments(segments, where, "segments");
  require_radii(radius, segments.n, where);
  Impl& m = *impl_;
  m.bvh.reset();  // the scene reads m.boxes, which load() may reallocate
  m.load(segments, radius);
  try {
    make_scene(m.device, m.bvh, m.boxes, true, false, no_intersect, where);
  } catch (...) {  // Embree failed (memory): leave an empty, usable object
    m.bvh.reset();
    m.segments.clear();
    m.boxes.clear();
    throw;
  }
}

void SegmentBvh::refit(const SegmentsView& segments, const double* radius) {
  constexpr const char* where = "SegmentBvh::refit";
  Impl& m = *impl_;
  if (segments.n != m.segments.size()) {
    throw InputError(std::string(where) + ": segments.n", std::to_string(segments.n),
                     "refit needs the count of the last build, " +
                         std::to_string(m.segments.size()) + " (call build for another count)");
  }
  require_segments(segments, where, "segments");
  require_radii(radius, segments.n, where);
  m.load(segments, radius);  // same size: the boxes stay where the geometry reads them
  if (m.bvh.geometry != nullptr) {
    rtcCommitGeometry(m.bvh.geometry);  // same primitive count: Embree refits
    rtcCommitScene(m.bvh.scene);
    throw_if_error(m.device, where);
  }
}

void SegmentBvh::within(const PointsView& points, double radius_query, std::vector<Proximity>& out,
                        int threads) const {
  constexpr const char* where = "SegmentBvh::within";
  require_ptr(points.x, points.n, where, "points.x");
  require_ptr(points.y, points.n, where, "points.y");
  require_ptr(points.z, points.n, where, "points.z");
  require_coordinates(points.x, points.n, where, "points.x");
  require_coordinates(points.y, points.n, where, "points.y");
  require_coordinates(points.z, points.n, where, "points.z");
  if (!std::isfinite(radius_query) || radius_query < 0.0 || radius_query > kMaxCoordinate) {
    throw InputError(std::string(where) + ": radius_query", format_number(radius_query),
                     "allowed: finite, >= 0 and <= 1e15");
  }
  detail::require_threads(threads, where);
  out.clear();
  const Impl& m = *impl_;
  if (points.n == 0 || m.segments.empty()) return;

  const std::size_t n_tiles = (points.n + kPointTile - 1) / kPointTile;
  std::vector<std::vector<Proximity>> tiles(n_tiles);
  auto run_tiles = [&](std::size_t t0, std::size_t t1) {
    RTCPointQueryContext context;
    for (std::size_t tile = t0; tile < t1; ++tile) {
      std::vector<Proximity>& buf = tile == 0 ? out : tiles[tile];  // tile 0 writes in place
      const std::size_t i1 = std::min(points.n, (tile + 1) * kPointTile);
      for (std::size_t i = tile * kPointTile; i < i1; ++i) {
        WithinQuery q{
            m.segments.data(), {points.x[i], points.y[i], points.z[i]}, radius_query, i, &buf};
        const double pmax = std::max({std::fabs(q.p[0]), std::fabs(q.p[1]), std::fabs(q.p[2])});
        RTCPointQuery query;
        query.x = static_cast<float>(q.p[0]);
        query.y = static_cast<float>(q.p[1]);
        query.z = static_cast<float>(q.p[2]);
        query.time = 0.0f;
        query.radius = round_up(radius_query + kPad * (m.scale + pmax + radius_query));
        rtcInitPointQueryContext(&context);
        const std::size_t first = buf.size();
        rtcPointQuery(m.bvh.scene, &query, &context, within_callback, &q);
        auto by_segment = [](const Proximity& x, const Proximity& y) {
          return x.segment < y.segment;
        };
        std::sort(buf.begin() + first, buf.end(), by_segment);
        buf.erase(std::unique(buf.begin() + first, buf.end(),
                              [](const Proximity& x, const Proximity& y) {
                                return x.segment == y.segment;
                              }),
                  buf.end());
      }
    }
  };
  parallel_tiles(n_tiles, threads, run_tiles);
  std::size_t total = out.size();
  for (std::size_t t = 1; t < n_tiles; ++t) total += tiles[t].size();
  out.reserve(total);
  for (std::size_t t = 1; t < n_tiles; ++t) out.insert(out.end(), tiles[t].begin(), tiles[t].end());
}

void SegmentBvh::crossings(const SegmentsView& queries, const double normal[3],
                           std::vector<Crossing>& out, double max_miss, int threads) const {
  constexpr const char* where = "SegmentBvh::crossings";
  require_segments(queries, where, "queries");
  if (normal == nullptr) {
    throw InputError(std::string(where) + ": normal", "null", "a 3-vector is required");
  }
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(normal[k])) {
      throw InputError(std::string(where) + ": normal[" + std::to_string(k) + "]",
                       format_number(normal[k]), "must be finite");
    }
  }
  const double len = std::sqrt(dot3(normal, normal));
  if (!(len > 0.0) || !std::isfinite(len)) {
    throw InputError(std::string(where) + ": normal",
                     "(" + format_number(normal[0]) + ", " + format_number(normal[1]) + ", " +
                         format_number(normal[2]) + ")",
                     "a non-zero vector is required");
  }
  if (std::isnan(max_miss) || max_miss < 0.0) {
    throw InputError(std::string(where) + ": max_miss", format_number(max_miss),
                     "allowed: >= 0 (infinity: no limit)");
  }
  detail::require_threads(threads, where);
  out.clear();
  const Impl& m = *impl_;
  if (queries.n == 0 || m.segments.empty()) return;

  // Right-handed orthonormal frame (e1, e2, n^): e1 = unit(x_k x n^), k the axis of the
  // smallest |n^_k| (for n along z, (u, v) = (-y, x): exact).
  const double n[3] = {normal[0] / len, normal[1] / len, normal[2] / len};
  int k = 0;
  for (int j = 1; j < 3; ++j) {
    if (std::fabs(n[j]) < std::fabs(n[k])) k = j;
  }
  double axis[3] = {0.0, 0.0, 0.0};
  axis[k] = 1.0;
  double e1[3] = {axis[1] * n[2] - axis[2] * n[1], axis[2] * n[0] - axis[0] * n[2],
                  axis[0] * n[1] - axis[1] * n[0]};
  const double l1 = std::sqrt(dot3(e1, e1));
  for (double& c : e1) c /= l1;
  const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                        n[0] * e1[1] - n[1] * e1[0]};
  auto project = [&](const double* p, const double* q) {
    return Projected{dot3(p, e1), dot3(p, e2), dot3(p, n), dot3(q, e1), dot3(q, e2), dot3(q, n)};
  };

  // Planar BVH of the projected segments.
  std::vector<Projected> proj(m.segments.size());
  double scale = 0.0;
  for (std::size_t j = 0; j < m.segments.size(); ++j) {
    proj[j] = project(m.segments[j].a, m.segments[j].b);
    scale = std::max({scale, std::fabs(proj[j].u0), std::fabs(proj[j].v0), std::fabs(proj[j].u1),
                      std::fabs(proj[j].v1)});
  }
  std::vector<Projected> qproj(queries.n);
  for (std::size_t i = 0; i < queries.n; ++i) {
    const double c[3] = {queries.ax[i], queries.ay[i], queries.az[i]};
    const double d[3] = {queries.bx[i], queries.by[i], queries.bz[i]};
    qproj[i] = project(c, d);
    scale = std::max({scale, std::fabs(qproj[i].u0), std::fabs(qproj[i].v0), std::fabs(qproj[i].u1),
                      std::fabs(qproj[i].v1)});
  }
  const double pad = kPad * scale + std::numeric_limits<float>::min();
  std::vector<RTCBounds> boxes(proj.size());
  for (std::size_t j = 0; j < proj.size(); ++j) {
    const Projected& g = proj[j];
    RTCBounds& b = boxes[j];
    b.lower_x = round_down(std::min(g.u0, g.u1) - pad);
    b.lower_y = round_down(std::min(g.v0, g.v1) - pad);
    b.upper_x = round_up(std::max(g.u0, g.u1) + pad);
    b.upper_y = round_up(std::max(g.v0, g.v1) + pad);
    b.lower_z = -1.0f;
    b.upper_z = 1.0f;
    b.align0 = b.align1 = 0.0f;
  }
  SceneHandle plane;
  make_scene(m.device, plane, boxes, false, true, crossing_callback, where);

  const std::size_t n_tiles = (queries.n + kQueryTile - 1) / kQueryTile;
  std::vector<std::vector<Crossing>> tiles(n_tiles);
  auto run_tiles = [&](std::size_t t0, std::size_t t1) {
    CrossingContext c;
    c.segments = proj.data();
    c.max_miss = max_miss;
    for (std::size_t tile = t0; tile < t1; ++tile) {
      std::vector<Crossing>& buf = tile == 0 ? out : tiles[tile];
      c.out = &buf;
      const std::size_t i1 = std::min(queries.n, (tile + 1) * kQueryTile);
      for (std::size_t i = tile * kQueryTile; i < i1; ++i) {
        const Projected& q = qproj[i];
        const double eu = q.u1 - q.u0, ev = q.v1 - q.v0;
        const double el = std::hypot(eu, ev);
        if (el == 0.0) continue;  // a query along n, or of zero length
        c.query = q;
        c.query_index = i;
        rtcInitIntersectContext(&c.base);
        // The ray c' - eps e -> d' + eps e, eps = pad / |e| (padding at both ends).
        const double eps = pad / el;
        RTCRayHit rh;
        rh.ray.org_x = static_cast<float>(q.u0 - eps * eu);
        rh.ray.org_y = static_cast<float>(q.v0 - eps * ev);
        rh.ray.org_z = 0.0f;
        rh.ray.dir_x = static_cast<float>(eu);
        rh.ray.dir_y = static_cast<float>(ev);
        rh.ray.dir_z = 0.0f;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = round_up(1.0 + 2.0 * eps);
        rh.ray.time = 0.0f;
        rh.ray.mask = std::numeric_limits<unsigned int>::max();
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        const std::size_t first = buf.size();
        rtcIntersect1(plane.scene, &c.base, &rh);
        std::sort(buf.begin() + first, buf.end(),
                  [](const Crossing& x, const Crossing& y) { return x.segment < y.segment; });
        buf.erase(std::unique(
                      buf.begin() + first, buf.end(),
                      [](const Crossing& x, const Crossing& y) { return x.segment == y.segment; }),
                  buf.end());
      }
    }
  };
  parallel_tiles(n_tiles, threads, run_tiles);
  std::size_t total = out.size();
  for (std::size_t t = 1; t < n_tiles; ++t) total += tiles[t].size();
  out.reserve(total);
  for (std::size_t t = 1; t < n_tiles; ++t) out.insert(out.end(), tiles[t].begin(), tiles[t].end());
}

}  // namespace rotorcraft::wake_kernels
