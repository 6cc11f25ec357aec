#pragma once
// The case as the user gave it: SI units, angles in degrees, key names of docs/case-format.md
// (the contract in shared/CASE_FORMAT.md). Each section is an options struct owned by its module
// and declared once there (visit_fields: key, unit, default, range, doc); this file aggregates
// them. The Python case loader starts from a default-constructed Case and sets only the keys the
// file contains. validate() (case_validate.cpp) checks every value and names its key path.
// The nondimensional analysis model is built from this at one boundary (rotor::RotorModel).
#include <string>
#include <vector>

#include "core/aero/environment_options.hpp"
#include "core/aircraft/aircraft_options.hpp"
#include "core/aircraft/drive_train_options.hpp"
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"
#include "core/inflow/inflow_options.hpp"
#include "core/rotor/operating_options.hpp"
#include "core/rotor/rotor_options.hpp"
#include "core/solvers/solution_options.hpp"
#include "core/solvers/trim_options.hpp"
#include "core/stability/stability_options.hpp"
#include "core/structure/structure_options.hpp"
#include "core/wake/wake_options.hpp"

namespace rotorcraft::io {

// The names the case code has always used (solver code relies on them).
using rotorcraft::is_set;
using rotorcraft::RadialTable;
using rotorcraft::unset;

using Environment = aero::EnvironmentOptions;
using rotor::AirfoilStation;
using rotor::HubType;
using rotor::Rotation;
using rotor::SectionModel;
using Hub = rotor::HubOptions;
using Blade = rotor::BladeOptions;
using Rotor = rotor::RotorOptions;
using Installation = rotor::InstallationOptions;
using Operating = rotor::OperatingOptions;
using Controls = rotor::ControlsOptions;
using BladeStructureInput = structure::BladeStructureOptions;
using ModesInput = structure::ModesOptions;
using InflowModel = inflow::InflowModelKind;
using Inflow = inflow::InflowOptions;
using wake::FarWake;
using wake::InboardSheet;
using wake::FreeWakeSolver;
using wake::WakeGeometry;
using Wake = wake::WakeOptions;
using Solution = solvers::SolutionOptions;
using solvers::TrimTarget;
using solvers::TrimTargetValue;
using solvers::TrimType;
using solvers::TrimVariable;
using Trim = solvers::TrimOptions;

using inflow::to_string;
using rotor::to_string;
using solvers::to_string;
using wake::to_string;

struct Case {
  std::string name = "rotor case";
  Environment environment;
  Rotor rotor;                // the one-rotor case (ignored when `rotors` is given)
  std::vector<Rotor> rotors;  // an aircraft case: several rotors, each with its name
  Operating operating;
  Inflow inflow;
  Solution solution;
  Trim trim;
  Controls controls;
  aircraft::AircraftOptions aircraft;
  aircraft::AirframeOptions airframe;
  stability::StabilityOptions stability;
  stability::SupportOptions support;
  aircraft::DriveTrainOptions drive_train;
};

template <class V>
void visit_fields(Case& c, V& v) {
  v.text("name", c.name, {.contract = true, .doc = "case name, used in output"});
  v.section("environment", c.environment, {.contract = true, .doc = "atmosphere"});
  // `rotor` is required unless `rotors` is given (a required key of a group: required when no
  // other key of its group is given).
  v.at_most_one_of({"rotor", "rotors"});
  v.section("rotor", c.rotor,
            {.required = true, .contract = true, .doc = "the rotor",
             .note = "or `rotors`, not both"});
  v.section_list("rotors", c.rotors,
                 {.contract = true, .doc = "the rotors of an aircraft, a list of rotor sections",
                  .note = "each element has the keys of `rotor` and its own `name`, each name "
                          "once; the first rotor's radius is the aircraft's reference length; "
                          "several rotors are solved together by the free-flight trim",
                  .unique = "name"});
  v.section("operating", c.operating, {.contract = true, .doc = "flight condition"});
  v.section("inflow", c.inflow, {.contract = true, .doc = "inflow model"});
  v.section("solution", c.solution, {.contract = true, .doc = "discretisation and convergence"});
  v.section("trim", c.trim, {.contract = true, .doc = "trim type, targets and variables"});
  v.section("controls", c.controls,
            {.contract = true, .doc = "initial (trim) or fixed (no trim) controls"});
  v.section("aircraft", c.aircraft,
            {.doc = "the aircraft: mass, inertia, pilot control mixing (free flight)"});
  v.section("airframe", c.airframe,
            {.doc = "the airframe's aerodynamic components (free flight)",
             .note = "none given: no airframe loads"});
  v.section("stability", c.stability,
            {.doc = "aeroelastic stability analysis (rc.stability, `rotorcraft stability`)"});
  v.section("support", c.support,
            {.doc = "the rotor's flexible support: degrees of freedom, masses, springs, dampers",
             .note = "none given: the hub is fixed"});
  v.section("drive_train", c.drive_train,
            {.doc = "drive train, engine and rotor-speed governor (seed Part II section 1.3)",
             .note = "docs/theory/drive-train.md; `enabled`: its states in the stability analysis"});
}

// Throws InputError (key path, value, what is allowed) for the first invalid value.
void validate(const Case& c);

// The rotors of a case and their key paths: {c.rotor, "rotor"} when `rotors` is empty, else
// each element of `rotors` with "rotors[i]".
struct CaseRotor {
  const Rotor& rotor;
  std::string key;
};
std::vector<CaseRotor> case_rotors(const Case& c);

}  // namespace rotorcraft::io
