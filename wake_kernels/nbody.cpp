// Direct N-body Biot-Savart evaluation: tiled, threaded over target tiles, vectorised over
// targets, templated on the core model (nbody.hpp; the interaction is in kernel_detail.hpp).
#include "wake_kernels/nbody.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "wake_kernels/kernel_detail.hpp"
#include "wake_kernels/nbody_detail.hpp"

namespace rotorcraft::wake_kernels {

const char* to_string(Precision p) {
  switch (p) {
    case Precision::float64:
      return "float64";
    case Precision::float32:
      return "float32";
  }
  return "unknown";
}

namespace detail {

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Every entry check throws the project's InputError (base/error.hpp): "<where>: <argument>:
// got <value>; allowed ...", a std::invalid_argument (ValueError in Python).
void require_array(const StridedArray& a, std::size_t n, const char* where, const char* name) {
  if (n > 0 && a.data == nullptr) {
    throw InputError(std::string(where) + ": " + name,
                     "null for " + std::to_string(n) + " elements", "a non-null array is required");
  }
}

void require_finite(const StridedArray& a, std::size_t n, const char* where, const char* name,
                    const char* what) {
  // One pass without branches on the common path (a NaN or infinity makes the sum non-finite);
  // the element is looked up only on failure.
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += a[i] * 0.0;
  if (std::isfinite(sum)) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = a[i];
    if (!std::isfinite(v)) {
      throw InputError(std::string(where) + ": " + name + "[" + std::to_string(i) + "]",
                       format_number(v), std::string(what) + " must be finite");
    }
  }
}

void require_core_radius(const StridedArray& a, std::size_t n, const char* where) {
  for (std::size_t i = 0; i < n; ++i) {
    const double v = a[i];
    if (!std::isfinite(v) || v < 0.0) {
      throw InputError(std::string(where) + ": core_radius[" + std::to_string(i) + "]",
                       format_number(v), "core radii must be finite and >= 0");
    }
  }
}

void require_core(const CoreParameters& core, const char* where) {
  if (core.model == CoreModel::vatistas &&
      !(std::isfinite(core.vatistas_exponent) && core.vatistas_exponent >= 1.0)) {
    throw InputError(std::string(where) + ": vatistas_exponent",
                     format_number(core.vatistas_exponent), "allowed: finite and >= 1");
  }
  switch (core.model) {
    case CoreModel::none:
    case CoreModel::solid_body:
    case CoreModel::distributed:
    case CoreModel::vatistas:
    case CoreModel::lamb_oseen:
      return;
  }
  throw InputError(std::string(where) + ": core model",
                   std::to_string(static_cast<int>(core.model)),
                   "allowed: none, solid_body, distributed, vatistas, lamb_oseen");
}

void require_threads(int threads, const char* where) {
  if (threads < 0) {
    throw InputError(std::string(where) + ": threads", std::to_string(threads),
                     "allowed: >= 0 (0 = all cores)");
  }
}

void validate_geometry(const PointsView& t, const SegmentsView& s, const char* where,
                       bool with_gamma) {
  require_array(t.x, t.n, where, "targets.x");
  require_array(t.y, t.n, where, "targets.y");
  require_array(t.z, t.n, where, "targets.z");
  require_array(s.ax, s.n, where, "segments.ax (start points)");
  require_array(s.ay, s.n, where, "segments.ay (start points)");
  require_array(s.az, s.n, where, "segments.az (start points)");
  require_array(s.bx, s.n, where, "segments.bx (end points)");
  require_array(s.by, s.n, where, "segments.by (end points)");
  require_array(s.bz, s.n, where, "segments.bz (end points)");
  require_array(s.core_radius, s.n, where, "segments.core_radius");
  require_finite(t.x, t.n, where, "targets.x", "coordinates");
  require_finite(t.y, t.n, where, "targets.y", "coordinates");
  require_finite(t.z, t.n, where, "targets.z", "coordinates");
  require_finite(s.ax, s.n, where, "segments.ax (start points)", "coordinates");
  require_finite(s.ay, s.n, where, "segments.ay (start points)", "coordinates");
  require_finite(s.az, s.n, where, "segments.az (start points)", "coordinates");
  require_finite(s.bx, s.n, where, "segments.bx (end points)", "coordinates");
  require_finite(s.by, s.n, where, "segments.by (end points)", "coordinates");
  require_finite(s.bz, s.n, where, "segments.bz (end points)", "coordinates");
  require_core_radius(s.core_radius, s.n, where);
  if (with_gamma) {
    require_array(s.gamma_a, s.n, where, "segments.gamma_a");
    require_finite(s.gamma_a, s.n, where, "segments.gamma_a", "circulations");
    if (s.gamma_b.data != nullptr) {
      require_finite(s.gamma_b, s.n, where, "segments.gamma_b", "circulations");
    }
  }
}

std::vector<double> make_records(const SegmentsView& s, bool with_gamma) {
  std::vector<double> rec(s.n * kRecord);
  for (std::size_t j = 0; j < s.n; ++j) make_record(rec.data() + j * kRecord, s, j, with_gamma);
  return rec;
}

namespace {

// Target vectors per source sweep. One: the loop is bound by the issue ports and the length
// of the dependency chain, which the two-stage pipeline below overlaps; interleaving more
// target vectors measured no faster (register pressure).
constexpr std::size_t kUnroll = 1;

// ---------------------------------------------------------------------------------------------
// U vectors of targets against the sources [s0, s1): the inner loop of both precisions. Each
// target vector keeps its own accumulators and adds the sources in index order (U only
// interleaves independent targets). Software-pipelined in two stages: the geometry and the
// reciprocal-square-root seeds of source j + 1 are issued with the refinement, division and
// accumulation of source j (the chain of one interaction is ~90 cycles long, its share of the
// issue ports ~30); +10% measured over the plain loop.
template <class T, int U, class Core>
inline void sweep(const TargetVector<T> (&q)[U], VecOf<T> (&ux)[U], VecOf<T> (&uy)[U],
                  VecOf<T> (&uz)[U], const T* s0, const T* s1, const Core& core) {
  using V = VecOf<T>;
  if (s0 == s1) return;
  SegmentStage<T> a[U];
#pragma GCC unroll 4
  for (int u = 0; u < U; ++u) a[u] = segment_stage1<T>(q[u], s0);
  for (const T* s = s0; s != s1; s += kRecord) {
    const T* next = s + kRecord != s1 ? s + kRecord : s;  // the last look-ahead is discarded
#pragma GCC unroll 4
    for (int u = 0; u < U; ++u) {
      const SegmentStage<T> b = segment_stage1<T>(q[u], next);
      const SegmentTerms<T> t = segment_stage2<T>(a[u], s, core);
      const V g = t.keep ? (t.q1 * s[kGa] + t.q2 * s[kGb]) * t.w : V{};
      ux[u] += g * t.cx;
      uy[u] += g * t.cy;
      uz[u] += g * t.cz;
      a[u] = b;
    }
  }
}

template <int U, class Core>
inline void sweep_float64(const double* px, const double* py, const double* pz, double* vx,
                          double* vy, double* vz, const double* s0, const double* s1,
                          const Core& core) {
  using V = VecOf<double>;
  constexpr std::size_t W = Simd<double>::lanes;
  TargetVector<double> q[U];
  V ux[U], uy[U], uz[U];
  for (int u = 0; u < U; ++u) {
    q[u] = {load(px + u * W), load(py + u * W), load(pz + u * W)};
    ux[u] = load(vx + u * W);
    uy[u] = load(vy + u * W);
    uz[u] = load(vz + u * W);
  }
  sweep<double, U>(q, ux, uy, uz, s0, s1, core);
  for (int u = 0; u < U; ++u) {
    store(vx + u * W, ux[u]);
    store(vy + u * W, uy[u]);
    store(vz + u * W, uz[u]);
  }
}

// Double precision: one tile of targets against all sources.
// Writes a tile's accumulated velocities (targets i0 .. i0 + n - 1) to the strided output.
inline void store_tile(const VelocityView& out, std::size_t i0, std::size_t n, const double* vx,
                       const double* vy, const double* vz) {
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i0 + i] = vx[i];
    out.y[i0 + i] = vy[i];
    out.z[i0 + i] = vz[i];
  }
}

template <class Core>
void tile_float64(std::size_t tile, const PointsView& tg, const double* src, std::size_t n_src,
                  const VelocityView& out, const Core& core) {
  constexpr std::size_t W = Simd<double>::lanes;
  alignas(64) double px[kTargetTile], py[kTargetTile], pz[kTargetTile];
  alignas(64) double vx[kTargetTile], vy[kTargetTile], vz[kTargetTile];
  const std::size_t i0 = tile * kTargetTile;
  const std::size_t n = std::min(kTargetTile, tg.n - i0);
  const std::size_t nv = (n + W - 1) / W;
  for (std::size_t i = 0; i < nv * W; ++i) {
    const bool in = i < n;
    px[i] = in ? tg.x[i0 + i] : 0.0;  // padding lanes: computed, discarded
    py[i] = in ? tg.y[i0 + i] : 0.0;
    pz[i] = in ? tg.z[i0 + i] : 0.0;
    vx[i] = vy[i] = vz[i] = 0.0;
  }
  for (std::size_t j0 = 0; j0 < n_src; j0 += kSourceTile) {
    const double* s0 = src + j0 * kRecord;
    const double* s1 = src + std::min(n_src, j0 + kSourceTile) * kRecord;
    std::size_t k = 0;
    for (; k + kUnroll <= nv; k += kUnroll) {
      const std::size_t o = k * W;
      sweep_float64<kUnroll>(px + o, py + o, pz + o, vx + o, vy + o, vz + o, s0, s1, core);
    }
    for (; k < nv; ++k) {
      const std::size_t o = k * W;
      sweep_float64<1>(px + o, py + o, pz + o, vx + o, vy + o, vz + o, s0, s1, core);
    }
  }
  store_tile(out, i0, n, vx, vy, vz);
}

// ---------------------------------------------------------------------------------------------
// Single precision arithmetic, double accumulation: coordinates relative to the tile's first
// target o, as high + low float parts (kernel_detail.hpp, TargetVector<float>); float partial
// sums over blocks of kFloatBlock sources (aligned to the source index, so independent of the
// tiling), added to double accumulators.
template <class Core>
void tile_float32(std::size_t tile, const PointsView& tg, const double* src, std::size_t n_src,
                  const VelocityView& out, const Core& core) {
  using V = VecOf<float>;
  constexpr std::size_t W = Simd<float>::lanes;
  static_assert(kSourceTile % kFloatBlock == 0);
  alignas(64) float px[kTargetTile], py[kTargetTile], pz[kTargetTile];
  alignas(64) float pxl[kTargetTile], pyl[kTargetTile], pzl[kTargetTile];
  alignas(64) double vx[kTargetTile], vy[kTargetTile], vz[kTargetTile];
  alignas(64) float rec[kSourceTile * kRecord];  // 32 KiB
  const std::size_t i0 = tile * kTargetTile;
  const std::size_t n = std::min(kTargetTile, tg.n - i0);
  const std::size_t nv = (n + W - 1) / W;
  const double ox = tg.x[i0], oy = tg.y[i0], oz = tg.z[i0];
  for (std::size_t i = 0; i < nv * W; ++i) {
    const bool in = i < n;
    split_float(in ? tg.x[i0 + i] - ox : 0.0, px[i], pxl[i]);
    split_float(in ? tg.y[i0 + i] - oy : 0.0, py[i], pyl[i]);
    split_float(in ? tg.z[i0 + i] - oz : 0.0, pz[i], pzl[i]);
    vx[i] = vy[i] = vz[i] = 0.0;
  }
  for (std::size_t j0 = 0; j0 < n_src; j0 += kSourceTile) {
    const std::size_t m = std::min(n_src, j0 + kSourceTile) - j0;
    for (std::size_t j = 0; j < m; ++j) {
      float_record(rec + j * kRecord, src + (j0 + j) * kRecord, ox, oy, oz);
    }
    for (std::size_t k = 0; k < nv; ++k) {
      const TargetVector<float> q[1] = {{load(px + k * W), load(py + k * W), load(pz + k * W),
                                         load(pxl + k * W), load(pyl + k * W), load(pzl + k * W)}};
      for (std::size_t b0 = 0; b0 < m; b0 += kFloatBlock) {
        const float* s0 = rec + b0 * kRecord;
        const float* s1 = rec + std::min(m, b0 + kFloatBlock) * kRecord;
        V ux[1] = {V{}}, uy[1] = {V{}}, uz[1] = {V{}};
        sweep<float, 1>(q, ux, uy, uz, s0, s1, core);
        for (std::size_t l = 0; l < W; ++l) {
          vx[k * W + l] += static_cast<double>(ux[0][l]);
          vy[k * W + l] += static_cast<double>(uy[0][l]);
          vz[k * W + l] += static_cast<double>(uz[0][l]);
        }
      }
    }
  }
  store_tile(out, i0, n, vx, vy, vz);
}

template <class Core>
void run_nbody(const PointsView& tg, const double* src, std::size_t n_src,
               const VelocityView& out, const NBodyOptions& opt, const Core& core) {
  const std::size_t n_tiles = (tg.n + kTargetTile - 1) / kTargetTile;
  if (opt.precision == Precision::float32) {
    rotorcraft::parallel_tiles(n_tiles, opt.threads, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t) tile_float32(t, tg, src, n_src, out, core);
    });
  } else {
    rotorcraft::parallel_tiles(n_tiles, opt.threads, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t) tile_float64(t, tg, src, n_src, out, core);
    });
  }
}

}  // namespace
}  // namespace detail

namespace {

constexpr const char* kWhere = "induced_velocity";

void check_options(const CoreParameters& core, int threads, Precision precision,
                   const char* where) {
  detail::require_threads(threads, where);
  detail::require_core(core, where);
  if (precision != Precision::float64 && precision != Precision::float32) {
    throw InputError(std::string(where) + ": precision",
                     std::to_string(static_cast<int>(precision)), "allowed: float64, float32");
  }
}

}  // namespace

void induced_velocity(const PointsView& targets, const SegmentsView& segments,
                      const VelocityView& out, const NBodyOptions& options) {
  const char* where = kWhere;
  if (out.n != targets.n) {
    throw InputError(std::string(where) + ": output length", std::to_string(out.n),
                     "must equal the number of targets, " + std::to_string(targets.n));
  }
  if (targets.n > 0 &&
      (out.x.data == nullptr || out.y.data == nullptr || out.z.data == nullptr)) {
    throw InputError(std::string(where) + ": output arrays", "null",
                     "non-null arrays are required");
  }
  check_options(options.core, options.threads, options.precision, where);
  detail::validate_geometry(targets, segments, where, true);
  if (targets.n == 0) return;
  if (segments.n == 0) {
    for (std::size_t i = 0; i < targets.n; ++i) out.x[i] = out.y[i] = out.z[i] = 0.0;
    return;
  }
  const std::vector<double> records = detail::make_records(segments, true);
  detail::with_core(options.core, [&](const auto& core) {
    detail::run_nbody(targets, records.data(), segments.n, out, options, core);
  });
}

Velocity induced_velocity_at(double x, double y, double z, const SegmentsView& segments,
                             const CoreParameters& core_parameters) {
  const char* where = "induced_velocity_at";
  check_options(core_parameters, 1, Precision::float64, where);
  const PointsView target{&x, &y, &z, 1};
  detail::validate_geometry(target, segments, where, true);
  // The tile of induced_velocity reduced to its first vector of targets: lane 0 the point, the
  // padding lanes at the origin (computed, discarded), the sources swept in index order in
  // chunks whose records live on the stack (the accumulators carry over between chunks, so the
  // sum is the one of induced_velocity, bitwise).
  using detail::kRecord;
  constexpr std::size_t W = detail::Simd<double>::lanes;
  constexpr std::size_t kChunk = 64;
  alignas(64) double px[W] = {x}, py[W] = {y}, pz[W] = {z};
  alignas(64) double vx[W] = {}, vy[W] = {}, vz[W] = {};
  alignas(64) double rec[kChunk * kRecord];
  detail::with_core(core_parameters, [&](const auto& core) {
    for (std::size_t j0 = 0; j0 < segments.n; j0 += kChunk) {
      const std::size_t m = std::min(kChunk, segments.n - j0);
      for (std::size_t j = 0; j < m; ++j) {
        detail::make_record(rec + j * kRecord, segments, j0 + j, true);
      }
      detail::sweep_float64<1>(px, py, pz, vx, vy, vz, rec, rec + m * kRecord, core);
    }
  });
  return {vx[0], vy[0], vz[0]};
}

}  // namespace rotorcraft::wake_kernels
