#pragma once
// One binding function per C++ namespace; module.cpp calls them in dependency order.
#include <pybind11/pybind11.h>

namespace rotorcraft::bindings {
void bind_common(pybind11::module_& m);
void bind_airfoil(pybind11::module_& m);
void bind_io(pybind11::module_& m);
void bind_solvers(pybind11::module_& m);
void bind_structure(pybind11::module_& m);
void bind_wake_kernels(pybind11::module_& m);
}  // namespace rotorcraft::bindings
