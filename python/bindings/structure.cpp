// rotorcraft::structure: blade bending and torsion modes (thin; the physics is in C++).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "core/io/case_modes.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {

void bind_structure(py::module_& m) {
  using namespace rotorcraft::structure;
  py::class_<BendingModes>(m, "BendingModes")
      .def_readonly("omega", &BendingModes::omega)
      .def_readonly("per_rev", &BendingModes::per_rev)
      .def_readonly("r", &BendingModes::r)
      .def_readonly("flap", &BendingModes::flap)
      .def_readonly("lag", &BendingModes::lag)
      .def_readonly("flap_slope", &BendingModes::flap_slope)
      .def_readonly("lag_slope", &BendingModes::lag_slope)
      .def_readonly("flap_curvature", &BendingModes::flap_curvature)
      .def_readonly("lag_curvature", &BendingModes::lag_curvature);
  py::class_<TorsionModes>(m, "TorsionModes")
      .def_readonly("omega", &TorsionModes::omega)
      .def_readonly("r", &TorsionModes::r)
      .def_readonly("theta", &TorsionModes::theta);
  py::class_<io::CaseModes>(m, "CaseModes")
      .def_readonly("rotor_speed", &io::CaseModes::rotor_speed)
      .def_readonly("collective", &io::CaseModes::collective)
      .def_readonly("bending", &io::CaseModes::bending)
      .def_readonly("torsion", &io::CaseModes::torsion);
  m.def("case_modes", &io::case_modes, py::arg("case"), py::arg("rotor_speed") = NAN,
        py::arg("collective") = NAN, py::call_guard<py::gil_scoped_release>(),
        "Blade modes of a case (rotor speed rad/s, collective rad; NaN: the case's own).");
  m.def("case_rotor_speed", &io::case_rotor_speed, py::arg("case"));
}

}  // namespace rotorcraft::bindings
