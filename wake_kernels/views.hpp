#pragma once
// The one view vocabulary of wake_kernels: every kernel (nbody, influence, proximity, and the
// reference sums) takes its points, segments and outputs as these views. Views do not own
// memory. Each array is strided, so the same view covers plain structure-of-arrays storage
// (stride 1), a column of a C-contiguous (n, 3) NumPy array (stride 3: zero-copy from
// Python) and one value shared by every element (stride 0, e.g. one core radius). Sizes and
// values are checked once, at kernel entry (std::invalid_argument naming the argument).
#include <cstddef>

namespace rotorcraft::wake_kernels {

// Element i at data[i * stride]. Converts implicitly from a pointer (stride 1), so that
// PointsView{x, y, z, n} reads as plain SoA.
template <class T>
struct Strided {
  T* data = nullptr;
  std::ptrdiff_t stride = 1;
  constexpr Strided() = default;
  constexpr Strided(T* d, std::ptrdiff_t s = 1) : data(d), stride(s) {}  // NOLINT: implicit
  T& operator[](std::size_t i) const { return data[static_cast<std::ptrdiff_t>(i) * stride]; }
};
using StridedArray = Strided<const double>;  // inputs
using StridedOutput = Strided<double>;       // outputs

// Points (targets of a velocity, field points of an influence matrix, proximity queries).
struct PointsView {
  StridedArray x, y, z;
  std::size_t n = 0;
};

// Straight segments a -> b with circulation gamma_a at a and gamma_b at b (linear variation;
// gamma_b.data == nullptr: constant strength gamma_a) and a core radius per segment (stride 0:
// one radius). Kernels that need only the geometry (proximity, the influence matrix, whose
// strengths are the unknowns) ignore the strengths, and proximity the core radii too. A
// zero-length segment (a == b) is a point.
struct SegmentsView {
  StridedArray ax, ay, az, bx, by, bz;
  StridedArray gamma_a, gamma_b;
  StridedArray core_radius;
  std::size_t n = 0;
};

// The geometry of n segments (no strengths, no cores): what proximity needs.
inline SegmentsView segments_geometry(StridedArray ax, StridedArray ay, StridedArray az,
                                      StridedArray bx, StridedArray by, StridedArray bz,
                                      std::size_t n) {
  SegmentsView s;
  s.ax = ax;
  s.ay = ay;
  s.az = az;
  s.bx = bx;
  s.by = by;
  s.bz = bz;
  s.n = n;
  return s;
}

// Output velocities, overwritten (not accumulated): component k of target i at x/y/z[i].
struct VelocityView {
  StridedOutput x, y, z;
  std::size_t n = 0;
};

}  // namespace rotorcraft::wake_kernels
