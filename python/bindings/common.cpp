// rotorcraft (common): solver status and the thread-count setting.
#include "bindings.hpp"
#include "base/parallel.hpp"
#include "core/common/status.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {

void bind_common(py::module_& m) {
  py::enum_<SolverStatus>(m, "SolverStatus")
      .value("converged", SolverStatus::converged)
      .value("max_iterations", SolverStatus::max_iterations)
      .value("diverged", SolverStatus::diverged)
      .value("singular", SolverStatus::singular)
      .value("interrupted", SolverStatus::interrupted);
  m.def("set_threads", &set_thread_count, py::arg("threads"),
        "Limit the threads used by the C++ core (0 = all cores).");
  m.def("get_threads", &thread_count, "Threads the C++ core uses.");
}

}  // namespace rotorcraft::bindings
