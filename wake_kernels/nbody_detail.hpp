#pragma once
// Internal to wake_kernels: entry checks, per-segment constants and the core-model dispatch
// shared by nbody.cpp and influence.cpp.
#include <cstddef>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "wake_kernels/core_models.hpp"
#include "wake_kernels/kernel_detail.hpp"
#include "wake_kernels/nbody.hpp"

namespace rotorcraft::wake_kernels::detail {

std::string format_number(double v);
void require_array(const StridedArray& a, std::size_t n, const char* where, const char* name);
void require_finite(const StridedArray& a, std::size_t n, const char* where, const char* name,
                    const char* what);
void require_core_radius(const StridedArray& a, std::size_t n, const char* where);
void require_core(const CoreParameters& core, const char* where);
void require_threads(int threads, const char* where);
// Targets, segment end points and core radii (and the circulations if with_gamma).
void validate_geometry(const PointsView& t, const SegmentsView& s, const char* where,
                       bool with_gamma);

// Segments as records (kernel_detail.hpp, segment_record), kRecord doubles each; g = Gamma /
// (4 pi) at each end (gb = ga for constant strength; both 0 without circulations). Allocated
// once per call, outside the loops.
std::vector<double> make_records(const SegmentsView& s, bool with_gamma);
// Record of segment j into rec (kRecord doubles), as make_records. Inline: make_records' loop
// over every segment of every call must not pay a call per segment (5 % of a wake trim).
inline void make_record(double* rec, const SegmentsView& s, std::size_t j, bool with_gamma) {
  constexpr double inv4pi = 0.25 / std::numbers::pi;
  double ga = 0.0, gb = 0.0;
  if (with_gamma) {
    ga = s.gamma_a[j] * inv4pi;
    gb = (s.gamma_b.data != nullptr ? s.gamma_b[j] : s.gamma_a[j]) * inv4pi;
  }
  segment_record(rec, s.ax[j], s.ay[j], s.az[j], s.bx[j], s.by[j], s.bz[j], ga, gb,
                 s.core_radius[j]);
}

// Splits x into float high and low parts: x ~ hi + lo to ~2^-48 |x|. The empty asm hides hi
// from the optimiser: GCC 12 (-O2, SLP vectoriser) folds x - double(float(x)) to 0 otherwise.
inline void split_float(double x, float& hi, float& lo) {
  float h = static_cast<float>(x);
#if defined(ROTORCRAFT_WK_X86)
  asm("" : "+x"(h));
#else
  volatile float opaque = h;
  h = opaque;
#endif
  hi = h;
  lo = static_cast<float>(x - static_cast<double>(h));
}

// The float record of segment record `d`: a - o (o = the tile origin) as high and low parts in
// the a and b slots, the rest rounded; thresholds with the float tau.
inline void float_record(float* f, const double* d, double ox, double oy, double oz) {
  float v[kRecord];
  split_float(d[kAx] - ox, v[kAx], v[kBx]);
  split_float(d[kAy] - oy, v[kAy], v[kBy]);
  split_float(d[kAz] - oz, v[kAz], v[kBz]);
  for (int k = kLx; k <= kCoef; ++k) v[k] = static_cast<float>(d[k]);
  v[kCmin] = static_cast<float>(d[kL2] * double(on_line_tau_abs<float>));
  v[kCrel] = static_cast<float>(d[kL2] * double(on_line_tau_rel<float>));
  v[kL2] = static_cast<float>(d[kL2]);
  std::memcpy(f, v, sizeof v);
}

// Calls f(core_functor) with the functor of the model (chosen once, outside the loops).
// Vatistas n = 1 is the distributed core; n = 2 has a square-root form.
template <class F>
void with_core(const CoreParameters& p, F&& f) {
  switch (p.model) {
    case CoreModel::none:
      f(CoreNone{});
      return;
    case CoreModel::solid_body:
      f(CoreSolidBody{});
      return;
    case CoreModel::distributed:
      f(CoreDistributed{});
      return;
    case CoreModel::vatistas:
      if (p.vatistas_exponent == 1.0) {
        f(CoreDistributed{});
      } else if (p.vatistas_exponent == 2.0) {
        f(CoreVatistas2{});
      } else {
        f(CoreVatistas{p.vatistas_exponent});
      }
      return;
    case CoreModel::lamb_oseen:
      f(CoreLambOseen{});
      return;
  }
}

}  // namespace rotorcraft::wake_kernels::detail
