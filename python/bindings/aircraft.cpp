// The aircraft analysis (core/solvers/free_flight.hpp): the free-flight trim of a case and its
// solution, NumPy arrays out.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "base/error.hpp"
#include "core/aircraft/drive_train.hpp"
#include "core/solvers/free_flight.hpp"
#include "core/io/case_models.hpp"
#include "python/bindings/bindings.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {

void bind_aircraft(py::module_& m) {
  using namespace aircraft;
  using solvers::AircraftSolution;
  using solvers::FlightState;
  using solvers::RotorLoads;
  py::class_<Loads>(m, "Loads")
      .def_readonly("force", &Loads::force, "N, body axes (x forward, y right, z down)")
      .def_readonly("moment", &Loads::moment, "N m about the c.g., body axes");
  py::class_<LocalFlow>(m, "LocalFlow")
      .def_readonly("velocity", &LocalFlow::velocity, "m/s relative to the air, body axes")
      .def_readonly("alpha", &LocalFlow::alpha)
      .def_readonly("beta", &LocalFlow::beta)
      .def_readonly("q", &LocalFlow::q, "Pa, with the wake fluctuation's 1/2 rho sigma^2")
      .def_readonly("wake_mean_square", &LocalFlow::wake_mean_square,
                    "m^2/s^2: the mean square of the rotor wake's velocity fluctuation here");
  py::class_<ComponentLoads>(m, "ComponentLoads")
      .def_readonly("name", &ComponentLoads::name)
      .def_readonly("flow", &ComponentLoads::flow)
      .def_readonly("loads", &ComponentLoads::loads);
  py::class_<RotorLoads>(m, "AircraftRotorLoads")
      .def_readonly("name", &RotorLoads::name)
      .def_readonly("loads", &RotorLoads::loads)
      .def_readonly("power", &RotorLoads::power)
      .def_readonly("induced_velocity", &RotorLoads::induced_velocity)
      .def_readonly("up", &RotorLoads::up)
      .def_readonly("shaft_from_body", &RotorLoads::shaft_from_body)
      .def_readonly("mirror", &RotorLoads::mirror)
      .def_readonly("force_scale", &RotorLoads::force_scale)
      .def_readonly("radius", &RotorLoads::radius)
      .def_readonly("omega", &RotorLoads::omega)
      .def_readonly("azimuth_offset", &RotorLoads::azimuth_offset)
      .def_readonly("interference_velocity", &RotorLoads::interference_velocity)
      .def_readonly("interference_power", &RotorLoads::interference_power)
      .def_readonly("wake_interference_power", &RotorLoads::wake_interference_power,
                    "W: the part from other rotors' vortex wakes at the blades (also in the "
                    "rotor's own induced power)");
  py::class_<FlightState>(m, "FlightState")
      .def_readonly("speed", &FlightState::speed)
      .def_readonly("flight_path_angle", &FlightState::flight_path_angle)
      .def_readonly("sideslip", &FlightState::sideslip)
      .def_readonly("turn_rate", &FlightState::turn_rate);
  using solvers::VibrationResponse;
  py::class_<VibrationResponse>(m, "VibrationResponse",
                                "the airframe's N/rev vibration from one rotor's hub loads")
      .def_readonly("rotor", &VibrationResponse::rotor)
      .def_readonly("omega", &VibrationResponse::omega, "rad/s")
      .def_readonly("harmonics", &VibrationResponse::harmonics, "per rev of this rotor")
      .def_readonly("hub_loads", &VibrationResponse::hub_loads,
                    "harmonics x 6 complex: F (N), M about the hub (N m), body axes")
      .def_readonly("modal", &VibrationResponse::modal, "harmonics x modes, complex")
      .def_readonly("points", &VibrationResponse::points)
      .def_readonly("point_acceleration", &VibrationResponse::point_acceleration,
                    "per point: harmonics x 3 complex, m/s^2, body axes")
      .def_readonly("hub_motion", &VibrationResponse::hub_motion,
                    "harmonics x 6 complex: the hub motion the rotor saw (m, rad), body axes")
      .def_readonly("mast_pitch", &VibrationResponse::mast_pitch,
                    "harmonics x 2 complex: the mast-bending cyclic pitch 1c, 1s (rad)");
  py::class_<AircraftSolution>(m, "AircraftSolution")
      .def_readonly("name", &AircraftSolution::name)
      .def_readonly("trim", &AircraftSolution::trim)
      .def_readonly("rotors", &AircraftSolution::rotors)
      .def_readonly("rotor_loads", &AircraftSolution::rotor_loads)
      .def_readonly("components", &AircraftSolution::components)
      .def_readonly("pilot_controls", &AircraftSolution::pilot_controls)
      .def_readonly("controls", &AircraftSolution::controls)
      .def_readonly("pitch", &AircraftSolution::pitch)
      .def_readonly("roll", &AircraftSolution::roll)
      .def_readonly("flight", &AircraftSolution::flight)
      .def_readonly("velocity", &AircraftSolution::velocity)
      .def_readonly("angular_velocity", &AircraftSolution::angular_velocity)
      .def_readonly("gravity_force", &AircraftSolution::gravity_force)
      .def_readonly("inertial_force", &AircraftSolution::inertial_force)
      .def_readonly("inertial_moment", &AircraftSolution::inertial_moment)
      .def_readonly("residual_force", &AircraftSolution::residual_force)
      .def_readonly("residual_moment", &AircraftSolution::residual_moment)
      .def_readonly("power", &AircraftSolution::power)
      .def_readonly("engine_power", &AircraftSolution::engine_power)
      .def_readonly("weight", &AircraftSolution::weight)
      .def_readonly("load_factor", &AircraftSolution::load_factor)
      .def_readonly("vibration", &AircraftSolution::vibration)
      .def_readonly("vibration_passes", &AircraftSolution::vibration_passes)
      .def_readonly("status", &AircraftSolution::status)
      .def_readonly("message", &AircraftSolution::message);
  m.def(
      "solve_aircraft",
      [](const io::Case& c, bool trim, py::object progress) {
        AircraftSolution result;
        const Monitor monitor = python_monitor(std::move(progress));
        {
          py::gil_scoped_release release;
          result = io::solve_aircraft_case(c, trim, monitor);
        }
        if (PyErr_Occurred()) throw py::error_already_set();
        if (result.status == SolverStatus::interrupted) {
          if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
          throw py::error_already_set();
        }
        return result;
      },
      py::arg("case"), py::arg("trim") = true, py::arg("progress") = py::none(),
      "Trim an aircraft case in free flight (trim=False: one evaluation at the initial controls "
      "and level attitude). progress: None or a callable(stage, iteration, residual).");

  // Flight-dynamics derivatives (core/solvers/free_flight.hpp perturbed_loads): the aircraft's
  // aerodynamic loads at the trim variables with each perturbation, as arrays.
  m.def(
      "aircraft_perturbed_loads",
      [](const io::Case& c, const Eigen::VectorXd& x, const Eigen::MatrixXd& velocity,
         const Eigen::MatrixXd& angular_velocity, const Eigen::MatrixXd& gust,
         const Eigen::MatrixXd& controls) {
        const auto n = velocity.rows();
        for (const auto* M : {&angular_velocity, &gust})
          require(M->rows() == n && M->cols() == 3, "perturbations", static_cast<double>(M->rows()),
                  "n x 3 velocity, angular_velocity and gust arrays of the same n");
        require(velocity.cols() == 3, "velocity", static_cast<double>(velocity.cols()),
                "n x 3 (body axes, m/s)");
        require(controls.rows() == n || controls.size() == 0, "controls",
                static_cast<double>(controls.rows()), "n rows (or empty)");
        const solvers::AircraftProblem problem = io::aircraft_problem(c);
        std::vector<solvers::MotionPerturbation> list(static_cast<std::size_t>(n));
        for (Eigen::Index k = 0; k < n; ++k) {
          auto& d = list[static_cast<std::size_t>(k)];
          d.velocity = velocity.row(k).transpose();
          d.angular_velocity = angular_velocity.row(k).transpose();
          d.gust = gust.row(k).transpose();
          if (controls.size()) d.controls = controls.row(k).transpose();
        }
        std::vector<solvers::PerturbedLoads> out;
        const Monitor monitor = python_monitor(py::none());
        {
          py::gil_scoped_release release;
          out = solvers::perturbed_loads(problem, x, list, monitor);
        }
        if (PyErr_Occurred()) throw py::error_already_set();
        const Eigen::Index R = static_cast<Eigen::Index>(problem.rotors.size());
        const Eigen::Index C = out.empty() ? 0 : static_cast<Eigen::Index>(out[0].components.size());
        Eigen::MatrixXd total(n, 6), rotors(n, 6 * R), parts(n, 6 * C);
        Eigen::VectorXd power(n);
        std::vector<std::string> status, messages, components;
        for (Eigen::Index k = 0; k < n; ++k) {
          const auto& l = out[static_cast<std::size_t>(k)];
          total.row(k) << l.total.force.transpose(), l.total.moment.transpose();
          for (Eigen::Index i = 0; i < R; ++i) {
            // A failed unperturbed evaluation has no parts: NaN (its status says why).
            Loads L;
            L.force = L.moment = Eigen::Vector3d::Constant(NAN);
            if (static_cast<Eigen::Index>(l.rotors.size()) > i) L = l.rotors[static_cast<std::size_t>(i)];
            rotors.block(k, 6 * i, 1, 3) = L.force.transpose();
            rotors.block(k, 6 * i + 3, 1, 3) = L.moment.transpose();
          }
          for (Eigen::Index j = 0; j < C; ++j) {
            const bool have = static_cast<Eigen::Index>(l.components.size()) > j;
            const Loads L = have ? l.components[static_cast<std::size_t>(j)].loads : Loads{};
            parts.block(k, 6 * j, 1, 3) = L.force.transpose();
            parts.block(k, 6 * j + 3, 1, 3) = L.moment.transpose();
          }
          power[k] = l.power;
          status.push_back(to_string(l.info.status));
          messages.push_back(l.info.message);
        }
        if (!out.empty())
          for (const auto& comp : out[0].components) components.push_back(comp.name);
        py::dict d;
        d["total"] = total;
        d["rotors"] = rotors;
        d["components"] = parts;
        d["component_names"] = components;
        d["power"] = power;
        d["status"] = status;
        d["messages"] = messages;
        d["mixing"] = problem.mixing;
        return d;
      },
      py::arg("case"), py::arg("x"), py::arg("velocity"), py::arg("angular_velocity"),
      py::arg("gust"), py::arg("controls"),
      "The aircraft's aerodynamic loads (body axes about the c.g., N and N m: force x, y, z, "
      "moment x, y, z) at trim variables x with each perturbation row (velocity, angular "
      "velocity, gust: n x 3 each, body axes; controls: n x (3 rotors + 5) rad or empty). "
      "Returns a dict: total (n x 6), rotors (n x 6 R), components (n x 6 C), "
      "component_names, power (W), status, messages, mixing (T_C: individual x pilot).");

  py::class_<solvers::PerturbationEvaluator>(
      m, "PerturbationEvaluator",
      "The aircraft at fixed trim variables, kept warm between perturbed evaluations (the full "
      "transient: the quasistatic rotors re-solved at every step).")
      .def(py::init([](const io::Case& c, const Eigen::VectorXd& x) {
             return std::make_unique<solvers::PerturbationEvaluator>(io::aircraft_problem(c), x);
           }),
           py::arg("case"), py::arg("x"))
      .def(
          "evaluate",
          [](solvers::PerturbationEvaluator& e, const Eigen::Vector3d& velocity,
             const Eigen::Vector3d& angular_velocity, const Eigen::Vector3d& gust,
             const Eigen::VectorXd& controls) {
            solvers::MotionPerturbation d;
            d.velocity = velocity;
            d.angular_velocity = angular_velocity;
            d.gust = gust;
            d.controls = controls;
            solvers::PerturbedLoads l;
            const Monitor monitor = python_monitor(py::none());
            {
              py::gil_scoped_release release;
              l = e.evaluate(d, monitor);
            }
            if (PyErr_Occurred()) throw py::error_already_set();
            Eigen::VectorXd total(6);
            total << l.total.force, l.total.moment;
            return py::make_tuple(total, std::string(to_string(l.info.status)), l.info.message);
          },
          py::arg("velocity"), py::arg("angular_velocity"), py::arg("gust"), py::arg("controls"),
          "(loads (6): force N and moment N m about the c.g., body axes; status; message)");

  // Drive train (core/aircraft/drive_train.hpp): the linear model as a state space.
  // (GovernorInput is bound with the case enums, python/bindings/io.cpp.)
  py::class_<Governor>(m, "Governor")
      .def(py::init<>())
      .def_readwrite("input", &Governor::input)
      .def_readwrite("tau1", &Governor::tau1)
      .def_readwrite("tau2", &Governor::tau2)
      .def_readwrite("Kp", &Governor::Kp)
      .def_readwrite("KI", &Governor::KI);
  py::class_<DriveTrain>(m, "DriveTrain")
      .def(py::init<>())
      .def_readwrite("rotors", &DriveTrain::rotors)
      .def_readwrite("I1", &DriveTrain::I1)
      .def_readwrite("I2", &DriveTrain::I2)
      .def_readwrite("IE", &DriveTrain::IE)
      .def_readwrite("rE", &DriveTrain::rE)
      .def_readwrite("g", &DriveTrain::g)
      .def_readwrite("KL", &DriveTrain::KL)
      .def_readwrite("KE", &DriveTrain::KE)
      .def_readwrite("Q_Omega", &DriveTrain::Q_Omega)
      .def_readwrite("Q_t", &DriveTrain::Q_t)
      .def_readwrite("dQ1_dOmega", &DriveTrain::dQ1_dOmega)
      .def_readwrite("dQ2_dOmega", &DriveTrain::dQ2_dOmega)
      .def_readwrite("dQ1_dtheta", &DriveTrain::dQ1_dtheta)
      .def_readwrite("dQ2_dtheta", &DriveTrain::dQ2_dtheta)
      .def_readwrite("governor", &DriveTrain::governor);
  py::class_<StateSpace>(m, "StateSpace")
      .def_readonly("A", &StateSpace::A)
      .def_readonly("B", &StateSpace::B)
      .def_readonly("C", &StateSpace::C)
      .def_readonly("D", &StateSpace::D)
      .def_readonly("states", &StateSpace::states)
      .def_readonly("inputs", &StateSpace::inputs)
      .def_readonly("outputs", &StateSpace::outputs);
  m.def("drive_train_state_space", &drive_train_state_space, py::arg("drive_train"),
        "The drive train's linear model x' = A x + B u, y = C x + D u (InputError naming a "
        "non-physical parameter).");
}

}  // namespace rotorcraft::bindings
