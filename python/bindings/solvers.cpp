// rotorcraft::solvers: the rotor solution (fixed controls or trimmed) and its result structs.
// Solves run with the GIL released; the monitor re-acquires it only on the calling thread to
// poll for Ctrl-C, and an interrupted solve raises KeyboardInterrupt.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <thread>

#include "bindings.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/io/case_models.hpp"
#include "core/solvers/trim.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {
namespace {

// Set by request_stop(): every running solve stops at its next poll (a sweep's Ctrl-C stops
// the solves running in its worker threads, which never see the signal themselves).
std::atomic<bool> stop_flag{false};
// The thread that imported the module (Python's main thread, where signals are handled).
std::thread::id main_thread;

}  // namespace

Monitor python_monitor(py::object progress) {
  Monitor m;
  if (!progress.is_none()) {
    // Called on the solving (calling) thread with the GIL released: take it for the call. The
    // callable is shared, not copied, so copies of the Monitor touch no Python reference counts
    // without the GIL. An exception from the callback stops the solve at its next poll and is
    // raised when the solve returns.
    auto callable = std::make_shared<py::object>(std::move(progress));
    m.on_progress = [callable](const char* stage, int iteration, double residual) {
      py::gil_scoped_acquire gil;
      try {
        (*callable)(stage, iteration, residual);
      } catch (py::error_already_set& e) {
        e.restore();
      }
    };
  }
  m.should_stop = [] {
    if (stop_flag.load(std::memory_order_relaxed)) return true;
    // Signal handlers run on the main thread only: elsewhere taking the GIL to check them
    // would only serialise the threads of a parallel sweep.
    if (std::this_thread::get_id() != main_thread) return false;
    py::gil_scoped_acquire gil;
    return PyErr_Occurred() != nullptr || PyErr_CheckSignals() != 0;
  };
  return m;
}

void bind_solvers(py::module_& m) {
  using namespace solvers;
  main_thread = std::this_thread::get_id();
  m.def("request_stop", [] { stop_flag = true; },
        "Asks every running solve (any thread) to stop at its next poll; it then raises "
        "KeyboardInterrupt. Cleared by clear_stop().");
  m.def("clear_stop", [] { stop_flag = false; }, "Clears request_stop().");
  py::class_<HubLoads>(m, "HubLoads")
      .def_readonly("CT", &HubLoads::CT).def_readonly("CH", &HubLoads::CH)
      .def_readonly("CY", &HubLoads::CY).def_readonly("CQ", &HubLoads::CQ)
      .def_readonly("CMx", &HubLoads::CMx).def_readonly("CMy", &HubLoads::CMy)
      .def_readonly("CT_tpp", &HubLoads::CT_tpp).def_readonly("CH_tpp", &HubLoads::CH_tpp)
      .def_readonly("CY_tpp", &HubLoads::CY_tpp).def_readonly("CMx_tpp", &HubLoads::CMx_tpp)
      .def_readonly("CMy_tpp", &HubLoads::CMy_tpp)
      .def_readonly("history", &HubLoads::history)
      .def_readonly("harmonic_numbers", &HubLoads::harmonic_numbers)
      .def_readonly("harmonics_cos", &HubLoads::harmonics_cos)
      .def_readonly("harmonics_sin", &HubLoads::harmonics_sin);
  py::class_<Power>(m, "Power")
      .def_readonly("total", &Power::total).def_readonly("induced", &Power::induced)
      .def_readonly("profile", &Power::profile).def_readonly("parasite", &Power::parasite)
      .def_readonly("climb", &Power::climb);
  py::class_<SolveInfo>(m, "SolveInfo")
      .def_readonly("status", &SolveInfo::status)
      .def_readonly("inflow_iterations", &SolveInfo::inflow_iterations)
      .def_readonly("revolutions", &SolveInfo::revolutions)
      .def_readonly("motion_residual", &SolveInfo::motion_residual)
      .def_readonly("inflow_residual", &SolveInfo::inflow_residual)
      .def_readonly("motion_history", &SolveInfo::motion_history)
      .def_readonly("inflow_history", &SolveInfo::inflow_history)
      .def_readonly("free_wake_iterations", &SolveInfo::free_wake_iterations)
      .def_readonly("geometry_history", &SolveInfo::geometry_history)
      .def_readonly("free_wake_history", &SolveInfo::free_wake_history)
      .def_readonly("free_wake_interactions", &SolveInfo::free_wake_interactions)
      .def_readonly("message", &SolveInfo::message);
  py::class_<TrimInfo>(m, "TrimInfo")
      .def_readonly("status", &TrimInfo::status)
      .def_readonly("iterations", &TrimInfo::iterations)
      .def_readonly("targets", &TrimInfo::targets)
      .def_readonly("variables", &TrimInfo::variables)
      .def_readonly("target_values", &TrimInfo::target_values)
      .def_readonly("achieved", &TrimInfo::achieved)
      .def_readonly("residuals", &TrimInfo::residuals)
      .def_readonly("jacobian", &TrimInfo::jacobian)
      .def_readonly("residual_history", &TrimInfo::residual_history)
      .def_readonly("stages", &TrimInfo::stages)
      .def_readonly("message", &TrimInfo::message);
  // The lattice (WakeSolution::lattice) stays in C++: wake_induced_velocity is its only user.
  py::class_<WakeSolution>(m, "WakeSolution")
      .def_readonly("present", &WakeSolution::present)
      .def_readonly("geometry", &WakeSolution::geometry)
      .def_readonly("far_wake", &WakeSolution::far_wake)
      .def_readonly("K1", &WakeSolution::K1).def_readonly("K2", &WakeSolution::K2)
      .def_readonly("K3", &WakeSolution::K3).def_readonly("K4", &WakeSolution::K4)
      .def_readonly("age", &WakeSolution::age)
      .def_readonly("tip_vortex", &WakeSolution::tip_vortex)
      .def_readonly("gamma_max", &WakeSolution::gamma_max)
      .def_readonly("flap", &WakeSolution::flap)
      .def_readonly("flap_hinge", &WakeSolution::flap_hinge)
      .def_readonly("intersection_age", &WakeSolution::intersection_age)
      .def_readonly("passages", &WakeSolution::passages)
      .def_readonly("circulation_iterations", &WakeSolution::circulation_iterations)
      .def_readonly("geometry_updates", &WakeSolution::geometry_updates)
      .def_readonly("unknowns", &WakeSolution::unknowns);
  py::class_<BladeLoads>(m, "BladeLoads")
      .def_readonly("present", &BladeLoads::present)
      .def_readonly("r", &BladeLoads::r)
      .def_readonly("shear_radial", &BladeLoads::shear_radial)
      .def_readonly("shear_inplane", &BladeLoads::shear_inplane)
      .def_readonly("shear_vertical", &BladeLoads::shear_vertical)
      .def_readonly("flap_moment", &BladeLoads::flap_moment)
      .def_readonly("lag_moment", &BladeLoads::lag_moment)
      .def_readonly("torsion_moment", &BladeLoads::torsion_moment)
      .def_readonly("pitch_link_moment", &BladeLoads::pitch_link_moment)
      .def_readonly("beamwise_moment", &BladeLoads::beamwise_moment)
      .def_readonly("chordwise_moment", &BladeLoads::chordwise_moment);
  py::class_<RotorSolution> s(m, "RotorSolution");
#define RC_FIELD(name) s.def_readonly(#name, &RotorSolution::name)
  RC_FIELD(r); RC_FIELD(psi); RC_FIELD(blades); RC_FIELD(sigma); RC_FIELD(lock_number);
  RC_FIELD(tip_mach); RC_FIELD(mu); RC_FIELD(mu_z); RC_FIELD(collective); RC_FIELD(cyclic_cos);
  RC_FIELD(cyclic_sin); RC_FIELD(shaft_angle); RC_FIELD(dof_names); RC_FIELD(dof_harmonics);
  RC_FIELD(dof_history); RC_FIELD(beta0); RC_FIELD(beta1c); RC_FIELD(beta1s); RC_FIELD(zeta0);
  RC_FIELD(zeta1c); RC_FIELD(zeta1s); RC_FIELD(lambda_i_mean); RC_FIELD(lambda_mean);
  RC_FIELD(kappa_x); RC_FIELD(kappa_y); RC_FIELD(inflow_induced); RC_FIELD(inflow_total);
  RC_FIELD(inflow_interference);
  RC_FIELD(alpha); RC_FIELD(mach); RC_FIELD(cl); RC_FIELD(cd); RC_FIELD(cm); RC_FIELD(lift);
  RC_FIELD(drag); RC_FIELD(moment); RC_FIELD(fz); RC_FIELD(fx); RC_FIELD(fr); RC_FIELD(u_T);
  RC_FIELD(u_P); RC_FIELD(u_R); RC_FIELD(circulation); RC_FIELD(hub); RC_FIELD(blade_loads); RC_FIELD(power); RC_FIELD(CP);
  RC_FIELD(figure_of_merit); RC_FIELD(CX); RC_FIELD(wake); RC_FIELD(info);
  RC_FIELD(trim);
#undef RC_FIELD

  m.def(
      "solve_rotor",
      [](const io::Case& c, bool trim, py::object progress) {
        RotorSolution result;
        const Monitor monitor = python_monitor(std::move(progress));  // destroyed with the GIL
        {
          py::gil_scoped_release release;
          result = io::solve_case(c, trim, monitor);
        }
        if (PyErr_Occurred()) throw py::error_already_set();  // from the progress callback
        if (result.info.status == SolverStatus::interrupted ||
            result.trim.status == SolverStatus::interrupted) {
          if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
          throw py::error_already_set();
        }
        return result;
      },
      py::arg("case"), py::arg("trim") = true, py::arg("progress") = py::none(),
      "Solve one rotor case: trimmed as the case says (trim=True) or with fixed controls. "
      "progress: None or a callable(stage, iteration, residual), called on this thread after "
      "each trim and wake-circulation iteration.");

  // The field-point sum can be long (all wake unknowns for every point): run it without the GIL.
  m.def(
      "wake_induced_velocity",
      [](const RotorSolution& solution, const Eigen::MatrixXd& points, int azimuth_index) {
        py::gil_scoped_release release;
        return wake_induced_velocity(solution, points, azimuth_index);
      },
      py::arg("solution"), py::arg("points"), py::arg("azimuth_index"),
      "Velocity / (Omega R) induced by a prescribed-wake solution's wake at points (P x 3, / R, "
      "hub frame) with the reference blade at azimuth index l; P x 3. ValueError without a "
      "wake or for a bad index.");
}

}  // namespace rotorcraft::bindings
