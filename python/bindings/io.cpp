// rotorcraft::io: the Case structs (case_input.hpp) and validate(). Mechanical: every field is
// def_readwrite, every struct default-constructible, and no default is restated here — the
// Python case loader starts from a default-constructed _core.Case and sets only the keys the
// case file gives. Vectors convert to and from Python lists (a read returns a copy: assign the
// whole list to change it). AirfoilStation.table is the _core.AirfoilTable of bind_airfoil.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "core/io/case_input.hpp"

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

  py::class_<Environment>(m, "Environment")
      .def(py::init<>())
      .def_readwrite("density", &Environment::density)
      .def_readwrite("speed_of_sound", &Environment::speed_of_sound)
      .def_readwrite("gravity", &Environment::gravity);

  py::enum_<HubType> hub_type(m, "HubType");
  hub_type.value("articulated", HubType::articulated)
      .value("hingeless", HubType::hingeless)
      .value("gimballed", HubType::gimballed)
      .value("teetering", HubType::teetering);

  py::enum_<Rotation> rotation(m, "Rotation");
  rotation.value("counterclockwise", Rotation::counterclockwise)
      .value("clockwise", Rotation::clockwise);

  py::class_<Hub>(m, "Hub")
      .def(py::init<>())
      .def_readwrite("type", &Hub::type)
      .def_readwrite("flap_hinge_over_R", &Hub::flap_hinge_over_R)
      .def_readwrite("lag_hinge_over_R", &Hub::lag_hinge_over_R)
      .def_readwrite("flap_spring", &Hub::flap_spring)
      .def_readwrite("lag_spring", &Hub::lag_spring)
      .def_readwrite("lag_damper", &Hub::lag_damper)
      .def_readwrite("precone_deg", &Hub::precone_deg)
      .def_readwrite("delta3_deg", &Hub::delta3_deg)
      .def_readwrite("lag", &Hub::lag)
      .def_readwrite("flap_frequency_per_rev", &Hub::flap_frequency_per_rev)
      .def_readwrite("lag_frequency_per_rev", &Hub::lag_frequency_per_rev)
      .def_readwrite("pitch_bearing_over_R", &Hub::pitch_bearing_over_R)
      .def_readwrite("control_stiffness", &Hub::control_stiffness)
      .def_readwrite("control_damping", &Hub::control_damping)
      .def_readwrite("torque_offset_over_R", &Hub::torque_offset_over_R)
      .def_readwrite("undersling_over_R", &Hub::undersling_over_R)
      .def_readwrite("droop_deg", &Hub::droop_deg)
      .def_readwrite("sweep_deg", &Hub::sweep_deg)
      .def_readwrite("lag_damper_limit", &Hub::lag_damper_limit);

  py::class_<BladeStructureInput>(m, "BladeStructureInput")
      .def(py::init<>())
      .def_readwrite("r_over_R", &BladeStructureInput::r_over_R)
      .def_readwrite("mass_per_length", &BladeStructureInput::mass_per_length)
      .def_readwrite("EI_flap", &BladeStructureInput::EI_flap)
      .def_readwrite("EI_lag", &BladeStructureInput::EI_lag)
      .def_readwrite("GJ", &BladeStructureInput::GJ)
      .def_readwrite("polar_inertia", &BladeStructureInput::polar_inertia)
      .def_readwrite("cg_offset", &BladeStructureInput::cg_offset)
      .def_readwrite("tension_offset", &BladeStructureInput::tension_offset)
      .def_readwrite("structural_damping", &BladeStructureInput::structural_damping);

  py::class_<ModesInput>(m, "ModesInput")
      .def(py::init<>())
      .def_readwrite("bending", &ModesInput::bending)
      .def_readwrite("torsion", &ModesInput::torsion)
      .def_readwrite("basis_functions", &ModesInput::basis_functions)
      .def_readwrite("collective_deg", &ModesInput::collective_deg)
      .def_readwrite("pitch_coupling", &ModesInput::pitch_coupling)
      .def_readwrite("gravity", &ModesInput::gravity)
      .def_readwrite("follow_trim", &ModesInput::follow_trim);

  py::class_<AirfoilStation>(m, "AirfoilStation")
      .def(py::init<>())
      .def_readwrite("r_over_R", &AirfoilStation::r_over_R)
      .def_readwrite("table_name", &AirfoilStation::table_name)
      .def_readwrite("table", &AirfoilStation::table);

  py::enum_<SectionModel>(m, "SectionModel")
      .value("table", SectionModel::table)
      .value("linear", SectionModel::linear);

  py::class_<Blade>(m, "Blade")
      .def(py::init<>())
      .def_readwrite("root_cutout_over_R", &Blade::root_cutout_over_R)
      .def_readwrite("section_model", &Blade::section_model)
      .def_readwrite("linear_lift_slope", &Blade::linear_lift_slope)
      .def_readwrite("linear_drag", &Blade::linear_drag)
      .def_readwrite("chord", &Blade::chord)
      .def_readwrite("twist_deg", &Blade::twist_deg)
      .def_readwrite("twist_is_linear", &Blade::twist_is_linear)
      .def_readwrite("airfoils", &Blade::airfoils)
      .def_readwrite("tip_loss", &Blade::tip_loss)
      .def_readwrite("lock_number", &Blade::lock_number)
      .def_readwrite("mass_per_length", &Blade::mass_per_length)
      .def_readwrite("lock_lift_slope", &Blade::lock_lift_slope)
      .def_readwrite("zero_lift_pitch_deg", &Blade::zero_lift_pitch_deg)
      .def_readwrite("x_A_over_chord", &Blade::x_A_over_chord)
      .def_readwrite("tip_relief", &Blade::tip_relief)
      .def_readwrite("yawed_flow", &Blade::yawed_flow)
      .def_readwrite("radial_drag", &Blade::radial_drag)
      .def_readwrite("structure", &Blade::structure)
      .def_readwrite("modes", &Blade::modes);

  py::class_<Rotor>(m, "Rotor")
      .def(py::init<>())
      .def_readwrite("name", &Rotor::name)
      .def_readwrite("blades", &Rotor::blades)
      .def_readwrite("radius", &Rotor::radius)
      .def_readwrite("rotation", &Rotor::rotation)
      .def_readwrite("tip_speed", &Rotor::tip_speed)
      .def_readwrite("rpm", &Rotor::rpm)
      .def_readwrite("omega", &Rotor::omega)
      .def_readwrite("hub", &Rotor::hub)
      .def_readwrite("blade", &Rotor::blade);

  py::class_<Operating>(m, "Operating")
      .def(py::init<>())
      .def_readwrite("advance_ratio", &Operating::advance_ratio)
      .def_readwrite("speed", &Operating::speed)
      .def_readwrite("shaft_angle_deg", &Operating::shaft_angle_deg)
      .def_readwrite("climb_ratio", &Operating::climb_ratio)
      .def_readwrite("pitch_rate_deg_s", &Operating::pitch_rate_deg_s)
      .def_readwrite("roll_rate_deg_s", &Operating::roll_rate_deg_s)
      .def_readwrite("climb_speed", &Operating::climb_speed)
      .def_readwrite("height_over_R", &Operating::height_over_R);

  py::enum_<InflowModel> inflow_model(m, "InflowModel");
  inflow_model.value("uniform", InflowModel::uniform)
      .value("linear", InflowModel::linear)
      .value("prescribed_wake", InflowModel::prescribed_wake)
      .value("free_wake", InflowModel::free_wake);

  py::enum_<WakeGeometry>(m, "WakeGeometry")
      .value("rigid", WakeGeometry::rigid)
      .value("two_stage", WakeGeometry::two_stage)
      .value("landgrebe", WakeGeometry::landgrebe)
      .value("kocurek_tangler", WakeGeometry::kocurek_tangler);

  // Python names are the case-file spellings (to_string): FarWake::automatic is `auto`, so the
  // case loader can map names to values as for every other enum.
  py::enum_<FreeWakeSolver>(m, "FreeWakeSolver")
      .value("relaxation", FreeWakeSolver::relaxation)
      .value("age_integration", FreeWakeSolver::age_integration);

  py::enum_<FarWake>(m, "FarWake")
      .value("auto", FarWake::automatic)
      .value("helix", FarWake::helix)
      .value("cylinder", FarWake::cylinder)
      .value("none", FarWake::none);

  py::class_<Wake>(m, "Wake")
      .def(py::init<>())
      .def_readwrite("geometry", &Wake::geometry)
      .def_readwrite("turns", &Wake::turns)
      .def_readwrite("far_wake", &Wake::far_wake)
      .def_readwrite("far_turns", &Wake::far_turns)
      .def_readwrite("core_radius_over_R", &Wake::core_radius_over_R)
      .def_readwrite("inboard_core_over_R", &Wake::inboard_core_over_R)
      .def_readwrite("inboard_strips", &Wake::inboard_strips)
      .def_readwrite("near_wake_deg", &Wake::near_wake_deg)
      .def_readwrite("near_core_over_R", &Wake::near_core_over_R)
      .def_readwrite("f_nw", &Wake::f_nw)
      .def_readwrite("rollup_deg", &Wake::rollup_deg)
      .def_readwrite("r_ru", &Wake::r_ru)
      .def_readwrite("f_ru", &Wake::f_ru)
      .def_readwrite("K1", &Wake::K1)
      .def_readwrite("K2", &Wake::K2)
      .def_readwrite("f1", &Wake::f1)
      .def_readwrite("f2", &Wake::f2)
      .def_readwrite("K3", &Wake::K3)
      .def_readwrite("K4", &Wake::K4)
      .def_readwrite("circulation_lag", &Wake::circulation_lag)
      .def_readwrite("max_iterations", &Wake::max_iterations)
      .def_readwrite("geometry_iterations", &Wake::geometry_iterations)
      .def_readwrite("azimuth_step_deg", &Wake::azimuth_step_deg)
      .def_readwrite("solver", &Wake::solver)
      .def_readwrite("core_growth_deg", &Wake::core_growth_deg)
      .def_readwrite("grown_core_over_R", &Wake::grown_core_over_R)
      .def_readwrite("free_iterations", &Wake::free_iterations)
      .def_readwrite("free_relaxation", &Wake::free_relaxation)
      .def_readwrite("free_tolerance", &Wake::free_tolerance)
      .def_readwrite("core_growth_increment_deg", &Wake::core_growth_increment_deg)
      .def_readwrite("core_growth_rate", &Wake::core_growth_rate)
      .def_readwrite("free_turns", &Wake::free_turns)
      .def_readwrite("near_radius_over_R", &Wake::near_radius_over_R)
      .def_readwrite("boundary_update_deg", &Wake::boundary_update_deg)
      .def_readwrite("side_update_deg", &Wake::side_update_deg)
      .def_readwrite("general_update_deg", &Wake::general_update_deg)
      .def_readwrite("lifting_surface", &Wake::lifting_surface)
      .def_readwrite("freeze_geometry", &Wake::freeze_geometry)
      .def_readwrite("tip_vortex_radius", &Wake::tip_vortex_radius)
      .def_readwrite("lifting_surface_cutoff_chords", &Wake::lifting_surface_cutoff_chords)
      .def_readwrite("sheet_K1", &Wake::sheet_K1)
      .def_readwrite("sheet_K2", &Wake::sheet_K2)
      .def_readwrite("sheet_f1", &Wake::sheet_f1)
      .def_readwrite("sheet_f2", &Wake::sheet_f2)
      .def_readwrite("sheet_K3", &Wake::sheet_K3)
      .def_readwrite("sheet_K4", &Wake::sheet_K4);

  py::class_<Inflow>(m, "Inflow")
      .def(py::init<>())
      .def_readwrite("model", &Inflow::model)
      .def_readwrite("kappa_hover", &Inflow::kappa_hover)
      .def_readwrite("kappa_forward", &Inflow::kappa_forward)
      .def_readwrite("f_x", &Inflow::f_x)
      .def_readwrite("f_y", &Inflow::f_y)
      .def_readwrite("f_m", &Inflow::f_m)
      .def_readwrite("thrust_lag", &Inflow::thrust_lag)
      .def_readwrite("max_iterations", &Inflow::max_iterations)
      .def_readwrite("wake", &Inflow::wake);

  py::class_<Solution>(m, "Solution", "Discretisation and convergence options (case 'solution').")
      .def(py::init<>())
      .def_readwrite("azimuth_steps", &Solution::azimuth_steps)
      .def_readwrite("harmonics", &Solution::harmonics)
      .def_readwrite("tolerance", &Solution::tolerance)
      .def_readwrite("max_revolutions", &Solution::max_revolutions)
      .def_readwrite("radial_points", &Solution::radial_points)
      .def_readwrite("tip_points", &Solution::tip_points);

  py::enum_<TrimType> trim_type(m, "TrimType");
  trim_type.value("none", TrimType::none).value("wind_tunnel", TrimType::wind_tunnel);

  py::enum_<TrimTarget> trim_target(m, "TrimTarget");
  trim_target.value("CT", TrimTarget::CT)
      .value("CT_over_sigma", TrimTarget::CT_over_sigma)
      .value("CP", TrimTarget::CP)
      .value("CP_over_sigma", TrimTarget::CP_over_sigma)
      .value("CQ", TrimTarget::CQ)
      .value("beta1c_deg", TrimTarget::beta1c_deg)
      .value("beta1s_deg", TrimTarget::beta1s_deg)
      .value("beta0_deg", TrimTarget::beta0_deg)
      .value("CX_over_sigma", TrimTarget::CX_over_sigma)
      .value("CMx_over_sigma", TrimTarget::CMx_over_sigma)
      .value("CMy_over_sigma", TrimTarget::CMy_over_sigma);

  py::enum_<TrimVariable> trim_variable(m, "TrimVariable");
  trim_variable.value("collective", TrimVariable::collective)
      .value("cyclic_cos", TrimVariable::cyclic_cos)
      .value("cyclic_sin", TrimVariable::cyclic_sin)
      .value("shaft_angle", TrimVariable::shaft_angle);

  py::class_<TrimTargetValue>(m, "TrimTargetValue")
      .def(py::init<>())
      .def(py::init([](TrimTarget target, double value) {
             return TrimTargetValue{target, value};
           }),
           py::arg("target"), py::arg("value"))
      .def_readwrite("target", &TrimTargetValue::target)
      .def_readwrite("value", &TrimTargetValue::value);

  py::class_<Trim>(m, "Trim")
      .def(py::init<>())
      .def_readwrite("type", &Trim::type)
      .def_readwrite("targets", &Trim::targets)
      .def_readwrite("variables", &Trim::variables)
      .def_readwrite("relaxation", &Trim::relaxation)
      .def_readwrite("tolerance", &Trim::tolerance)
      .def_readwrite("max_iterations", &Trim::max_iterations)
      .def_readwrite("jacobian_step_deg", &Trim::jacobian_step_deg)
      .def_readwrite("max_step_deg", &Trim::max_step_deg)
      .def_readwrite("jacobian_update_every", &Trim::jacobian_update_every);

  py::class_<Controls>(m, "Controls")
      .def(py::init<>())
      .def_readwrite("collective_deg", &Controls::collective_deg)
      .def_readwrite("cyclic_cos_deg", &Controls::cyclic_cos_deg)
      .def_readwrite("cyclic_sin_deg", &Controls::cyclic_sin_deg);

  py::class_<Case>(m, "Case", "A case as the user gave it (SI units, angles in degrees).")
      .def(py::init<>())
      .def_readwrite("name", &Case::name)
      .def_readwrite("environment", &Case::environment)
      .def_readwrite("rotor", &Case::rotor)
      .def_readwrite("operating", &Case::operating)
      .def_readwrite("inflow", &Case::inflow)
      .def_readwrite("solution", &Case::solution)
      .def_readwrite("trim", &Case::trim)
      .def_readwrite("controls", &Case::controls);

  m.def("validate", &validate, py::arg("case"),
        "Check every value of a Case; raises ValueError naming the key path, the value and what "
        "is allowed.");
}

}  // namespace rotorcraft::bindings
