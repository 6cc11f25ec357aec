// rotorcraft (wake_kernels): the direct N-body Biot-Savart kernel and the influence-matrix
// assembly, as the submodule _core.wake_kernels. Thin layer: shapes are checked here (the
// Python wrapper rotorcraft.wake checks them first, with the user's argument names), values
// (finite coordinates, core radii >= 0, indices in range) in C++ at kernel entry; both raise
// ValueError. Arrays come in zero-copy when they are C-contiguous float64 (and int64 for the
// indices); the kernels run without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "wake_kernels/core_models.hpp"
#include "wake_kernels/influence.hpp"
#include "wake_kernels/nbody.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {

namespace {

namespace wk = rotorcraft::wake_kernels;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void require_vectors(const DoubleArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(name) + ": expected an array of shape (n, 3), got shape " +
                          shape_text(a));
  }
}

wk::CoreParameters core_parameters(const std::string& core, double vatistas_n) {
  wk::CoreParameters p;
  p.vatistas_exponent = vatistas_n;
  if (core == "none") {
    p.model = wk::CoreModel::none;
  } else if (core == "solid_body") {
    p.model = wk::CoreModel::solid_body;
  } else if (core == "distributed") {
    p.model = wk::CoreModel::distributed;
  } else if (core == "vatistas") {
    p.model = wk::CoreModel::vatistas;
  } else if (core == "lamb_oseen") {
    p.model = wk::CoreModel::lamb_oseen;
  } else {
    throw py::value_error("core: unknown core model '" + core +
                          "'; choose one of none, solid_body, distributed, vatistas, lamb_oseen");
  }
  return p;
}

// Column k of a C-contiguous (n, 3) array.
wk::StridedArray column(const DoubleArray& a, int k) { return {a.data() + k, 3}; }

// The segments seg_start -> seg_end ((S, 3) each, checked) as zero-copy strided columns.
wk::SegmentsView segment_geometry(const DoubleArray& seg_start, const DoubleArray& seg_end,
                                  py::ssize_t n_seg) {
  return wk::segments_geometry(column(seg_start, 0), column(seg_start, 1), column(seg_start, 2),
                               column(seg_end, 0), column(seg_end, 1), column(seg_end, 2),
                               static_cast<std::size_t>(n_seg));
}

// Core radius: a 0-d array (one radius, stride 0) or (S,).
wk::StridedArray radius_view(const DoubleArray& rc, py::ssize_t n_seg) {
  if (rc.ndim() == 0 || (rc.ndim() == 1 && rc.shape(0) == 1 && n_seg != 1)) return {rc.data(), 0};
  if (rc.ndim() == 1 && rc.shape(0) == n_seg) return {rc.data(), 1};
  throw py::value_error("core_radius: expected a number or shape (" + std::to_string(n_seg) +
                        ",), got shape " + shape_text(rc));
}

// Shapes shared by both kernels: (n, 3) points, and as many segment ends as starts.
py::ssize_t require_points_and_segments(const DoubleArray& points, const DoubleArray& seg_start,
                                        const DoubleArray& seg_end) {
  require_vectors(points, "points");
  require_vectors(seg_start, "seg_start");
  require_vectors(seg_end, "seg_end");
  const py::ssize_t n_seg = seg_start.shape(0);
  if (seg_end.shape(0) != n_seg) {
    throw py::value_error("seg_end: " + std::to_string(seg_end.shape(0)) + " end points for " +
                          std::to_string(n_seg) + " start points; they must be equal");
  }
  return n_seg;
}

py::array_t<double> induced_velocity(const DoubleArray& points, const DoubleArray& seg_start,
                                     const DoubleArray& seg_end, const DoubleArray& gamma,
                                     const DoubleArray& core_radius, const std::string& core,
                                     double vatistas_n, int threads, const std::string& precision) {
  const py::ssize_t n_seg = require_points_and_segments(points, seg_start, seg_end);
  wk::SegmentsView s = segment_geometry(seg_start, seg_end, n_seg);
  if (gamma.ndim() == 1 && gamma.shape(0) == n_seg) {
    s.gamma_a = {gamma.data(), 1};
  } else if (gamma.ndim() == 2 && gamma.shape(0) == n_seg && gamma.shape(1) == 2) {
    s.gamma_a = {gamma.data(), 2};
    s.gamma_b = {gamma.data() + 1, 2};
  } else {
    throw py::value_error("gamma: expected shape (" + std::to_string(n_seg) + ",) or (" +
                          std::to_string(n_seg) + ", 2), got shape " + shape_text(gamma));
  }
  s.core_radius = radius_view(core_radius, n_seg);
  wk::NBodyOptions opt;
  opt.core = core_parameters(core, vatistas_n);
  opt.threads = threads;
  if (precision == "double" || precision == "float64") {
    opt.precision = wk::Precision::float64;
  } else if (precision == "float" || precision == "float32") {
    opt.precision = wk::Precision::float32;
  } else {
    throw py::value_error("precision: unknown precision '" + precision +
                          "'; choose one of double, float");
  }
  const py::ssize_t n = points.shape(0);
  py::array_t<double> out({n, py::ssize_t{3}});
  double* o = out.mutable_data();
  const wk::PointsView t{column(points, 0), column(points, 1), column(points, 2),
                         static_cast<std::size_t>(n)};
  // Rows of the C-contiguous (n, 3) result: stride 3, zero-copy.
  const wk::VelocityView v{{o, 3}, {o + 1, 3}, {o + 2, 3}, static_cast<std::size_t>(n)};
  {
    py::gil_scoped_release release;
    wk::induced_velocity(t, s, v, opt);
  }
  return out;
}

py::array_t<double> influence_matrix(const DoubleArray& points, const DoubleArray& seg_start,
                                     const DoubleArray& seg_end, const DoubleArray& core_radius,
                                     const IndexArray& start_index, const IndexArray& end_index,
                                     std::int64_t n_unknowns,
                                     const std::optional<DoubleArray>& start_weight,
                                     const std::optional<DoubleArray>& end_weight,
                                     const std::string& core, double vatistas_n, int threads) {
  const py::ssize_t n_seg = require_points_and_segments(points, seg_start, seg_end);
  if (n_unknowns < 0) {
    throw py::value_error("n_unknowns: " + std::to_string(n_unknowns) + "; allowed: >= 0");
  }
  auto require_per_segment = [&](const py::array& a, const char* name) {
    if (a.ndim() != 1 || a.shape(0) != n_seg) {
      throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n_seg) +
                            ",), got shape " + shape_text(a));
    }
  };
  require_per_segment(start_index, "start_index");
  require_per_segment(end_index, "end_index");
  wk::SegmentsView s = segment_geometry(seg_start, seg_end, n_seg);
  wk::SegmentUnknowns u;
  s.core_radius = radius_view(core_radius, n_seg);
  u.start_index = start_index.data();
  u.end_index = end_index.data();
  if (start_weight) {
    require_per_segment(*start_weight, "start_weight");
    u.start_weight = {start_weight->data(), 1};
  }
  if (end_weight) {
    require_per_segment(*end_weight, "end_weight");
    u.end_weight = {end_weight->data(), 1};
  }
  wk::InfluenceOptions opt;
  opt.core = core_parameters(core, vatistas_n);
  opt.threads = threads;
  const py::ssize_t n = points.shape(0);
  py::array_t<double> out({n, py::ssize_t{3}, static_cast<py::ssize_t>(n_unknowns)});
  const wk::PointsView t{column(points, 0), column(points, 1), column(points, 2),
                         static_cast<std::size_t>(n)};
  double* c = out.mutable_data();
  {
    py::gil_scoped_release release;
    wk::influence_matrix(t, s, u, static_cast<std::size_t>(n_unknowns), c, opt);
  }
  return out;
}

}  // namespace

void bind_wake_kernels(py::module_& m) {
  py::module_ w = m.def_submodule(
      "wake_kernels", "Biot-Savart kernels of vortex segments (use rotorcraft.wake instead)");
  w.def("induced_velocity", &induced_velocity, py::arg("points"), py::arg("seg_start"),
        py::arg("seg_end"), py::arg("gamma"), py::arg("core_radius"), py::arg("core"),
        py::arg("vatistas_n"), py::arg("threads"), py::arg("precision"),
        "Velocities (P, 3) induced at points (P, 3) by segments seg_start -> seg_end (S, 3) of "
        "circulation gamma (S,) or linear (S, 2); the GIL is released.");
  w.def("influence_matrix", &influence_matrix, py::arg("points"), py::arg("seg_start"),
        py::arg("seg_end"), py::arg("core_radius"), py::arg("start_index"), py::arg("end_index"),
        py::arg("n_unknowns"), py::arg("start_weight"), py::arg("end_weight"), py::arg("core"),
        py::arg("vatistas_n"), py::arg("threads"),
        "Influence matrix (P, 3, U) with v = C Gamma; the GIL is released.");
}

}  // namespace rotorcraft::bindings
