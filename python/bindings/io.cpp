// rotorcraft::io: the Case and its sections (each module's options struct), validate() and
// schema(). Mechanical and derived: the properties, enums and schema come from each struct's
// visit_fields declaration (options_binder.hpp), so no key, default or range is restated here —
// the Python case loader starts from a default-constructed _core.Case and sets only the keys the
// case file gives. Vectors convert to and from Python lists (a read returns a copy: assign the
// whole list to change it). AirfoilStation.table is the _core.AirfoilTable of bind_airfoil.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "core/io/case_input.hpp"
#include "options_binder.hpp"

namespace py = pybind11;

namespace rotorcraft::bindings {

void bind_io(py::module_& m) {
  using namespace rotorcraft::io;

  m.attr("unset") = unset;

  py::class_<RadialTable>(m, "RadialTable",
                          "A quantity vs r/R: a constant (r_over_R empty, one value) or a "
                          "piecewise-linear table held constant outside its range.")
      .def(py::init<>())
      .def(py::init([](std::vector<double> r_over_R, std::vector<double> value) {
             return RadialTable{std::move(r_over_R), std::move(value)};
           }),
           py::arg("r_over_R"), py::arg("value"))
      .def_static("constant", &RadialTable::constant, py::arg("value"))
      .def_readwrite("r_over_R", &RadialTable::r_over_R)
      .def_readwrite("value", &RadialTable::value)
      .def("__call__", &RadialTable::operator(), py::arg("r_over_R"))
      .def("__repr__", [](const RadialTable& t) {
        return "RadialTable(r_over_R=" + py::repr(py::cast(t.r_over_R)).cast<std::string>() +
               ", value=" + py::repr(py::cast(t.value)).cast<std::string>() + ")";
      });

  bind_enum<HubType>(m);
  bind_enum<Rotation>(m);
  bind_enum<SectionModel>(m);
  bind_enum<InflowModel>(m);
  bind_enum<inflow::VortexRing>(m);
  bind_enum<WakeGeometry>(m);
  bind_enum<FreeWakeSolver>(m);
  bind_enum<FarWake>(m);
  bind_enum<InboardSheet>(m);
  bind_enum<TrimType>(m);
  bind_enum<aircraft::Mixing>(m);
  bind_enum<aircraft::GovernorInput>(m);
  bind_enum<rotor::VibrationFeedback>(m);
  bind_enum<TrimTarget>(m);
  bind_enum<TrimVariable>(m);
  bind_enum<stability::StabilityMethod>(m);
  bind_enum<stability::RotorCoordinates>(m);
  bind_enum<stability::InflowDynamicsModel>(m);
  bind_enum<stability::QuasistaticSet>(m);
  bind_enum<stability::SupportDof>(m);

  // The two element types of special keys: the loader resolves an airfoil station's `table`
  // name into the AirfoilTable, and builds trim targets from the mapping {target: value}.
  py::class_<AirfoilStation>(m, "AirfoilStation")
      .def(py::init<>())
      .def_readwrite("r_over_R", &AirfoilStation::r_over_R)
      .def_readwrite("table_name", &AirfoilStation::table_name)
      .def_readwrite("table", &AirfoilStation::table);
  py::class_<TrimTargetValue>(m, "TrimTargetValue")
      .def(py::init<>())
      .def(py::init([](TrimTarget target, double value) {
             return TrimTargetValue{target, value};
           }),
           py::arg("target"), py::arg("value"))
      .def_readwrite("target", &TrimTargetValue::target)
      .def_readwrite("value", &TrimTargetValue::value);

  // Sections before the structs that hold them.
  bind_options<Environment>(m, "Environment", "Atmosphere (case 'environment').");
  bind_options<Hub>(m, "Hub", "Rotor hub (case 'rotor.hub').");
  bind_options<BladeStructureInput>(m, "BladeStructureInput",
                                    "Elastic blade section table (case 'rotor.blade.structure').");
  bind_options<ModesInput>(m, "ModesInput", "Elastic blade modes (case 'rotor.blade.modes').");
  bind_options<Blade>(m, "Blade", "Blade (case 'rotor.blade').");
  bind_options<Installation>(m, "Installation",
                             "Where a rotor sits on the aircraft (case 'rotor.installation').");
  bind_options<rotor::BladeVariationOptions>(
      m, "BladeVariationOptions",
      "One blade that differs from the others (an element of 'rotor.blade_variations').");
  bind_options<Rotor>(m, "Rotor", "Rotor (case 'rotor', or an element of 'rotors').");
  bind_options<Operating>(m, "Operating", "Flight condition (case 'operating').");
  bind_options<Wake>(m, "Wake", "Vortex wake (case 'inflow.wake').");
  bind_options<Inflow>(m, "Inflow", "Inflow model (case 'inflow').");
  bind_options<Solution>(m, "SolutionOptions",
                         "Discretisation and convergence options (case 'solution'); the results "
                         "class is rotorcraft.Solution.");
  bind_options<Trim>(m, "Trim", "Trim (case 'trim').");
  bind_options<Controls>(m, "Controls", "Controls (case 'controls').");
  bind_options<aircraft::InertiaOptions>(m, "Inertia", "Aircraft inertia (case 'aircraft.inertia').");
  bind_options<aircraft::AircraftOptions>(m, "Aircraft", "Aircraft (case 'aircraft').");
  bind_options<aircraft::WingBodyOptions>(m, "WingBody", "Wing-body (case 'airframe.wing_body').");
  bind_options<aircraft::TailOptions>(m, "Tail",
                                      "Tail surface (case 'airframe.horizontal_tail', "
                                      "'airframe.vertical_tail').");
  bind_options<aircraft::ModeHubShapeOptions>(
      m, "ModeHubShape", "A mode's shape at a hub (case 'airframe.modes[].hub_shapes[]').");
  bind_options<aircraft::ModePointShapeOptions>(
      m, "ModePointShape", "A mode's shape at a point (case 'airframe.modes[].point_shapes[]').");
  bind_options<aircraft::AirframeModeOptions>(
      m, "AirframeMode", "An airframe elastic mode (case 'airframe.modes[]').");
  bind_options<aircraft::AirframeOptions>(m, "Airframe", "Airframe (case 'airframe').");
  bind_options<stability::StabilityOptions>(
      m, "StabilityOptions", "Stability analysis options (case 'stability').");
  bind_options<stability::SupportOptions>(
      m, "SupportOptions",
      "The rotor's flexible support (case 'support'); the per-dof masses, springs and dampers "
      "are the attributes mass_x ... damping_yaw.");
  bind_options<aircraft::GovernorOptions>(
      m, "GovernorOptions", "Rotor-speed governor (case 'drive_train.governor').");
  bind_options<aircraft::DriveTrainOptions>(m, "DriveTrainOptions",
                                            "Drive train (case 'drive_train').");
  bind_options<Case>(m, "Case", "A case as the user gave it (SI units, angles in degrees).");

  m.def("validate", &validate, py::arg("case"),
        "Check every value of a Case; raises ValueError naming the key path, the value and what "
        "is allowed.");
  m.def(
      "schema", [] { return schema_of<Case>("a rotor case"); },
      "Every case key as declared in C++ (nested dicts: key, kind, attr, unit, default, min, "
      "max, min_open, max_open, nullable, required, contract, doc, cross, note; choices; fields "
      "and groups of sections). rotorcraft.case builds its SCHEMA and docs/case-format.md from "
      "it.");
}

}  // namespace rotorcraft::bindings
