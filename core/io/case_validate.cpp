// Validation of a Case (case_input.hpp): every value is checked up front, and the first invalid
// one throws InputError naming its key path as written in the case file (docs/case-format.md),
// the value received and what is allowed. Each field's own range comes from its declaration
// (options::validate_fields); this file holds the checks that involve several keys. The checks
// are about the input, not the physics: a valid case may still fail to converge, which the
// solvers report as a status.
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "core/common/options_validate.hpp"
#include "core/io/case_input.hpp"
#include "core/io/case_models.hpp"

namespace rotorcraft::io {

namespace {

using options::at_least;
using options::fail;
using options::finite;
using options::in_range;
using options::index_key;
using options::int_range;
using options::non_negative;
using options::positive;
using options::text;

// One of a spring (N m/rad) or a rotating frequency (per rev) for a hinge; not both.
// `kh`: the hub's key path ("rotor.hub", "rotors[1].hub").
void spring_or_frequency(double spring, double frequency, const std::string& name,
                         const std::string& kh) {
  const std::string k = kh + "." + name;
  if (is_set(frequency) && spring > 0) {
    fail(k + "_frequency_per_rev", text(frequency),
         "give either " + kh + "." + name + "_spring (got " + text(spring) + ") or " + kh + "." +
             name + "_frequency_per_rev, not both");
  }
}

// `kr`: the rotor's key path ("rotor", "rotors[1]").
void validate_hub(const Hub& h, int blades, const std::string& kr) {
  const std::string kh = kr + ".hub";
  spring_or_frequency(h.flap_spring, h.flap_frequency_per_rev, "flap", kh);
  spring_or_frequency(h.lag_spring, h.lag_frequency_per_rev, "lag", kh);
  if (h.type == HubType::teetering && blades != 2) {
    fail(kr + ".blades", std::to_string(blades), "a teetering hub (" + kh + ".type) has 2 blades");
  }
  if (h.lag && h.lag_hinge_over_R == 0.0 && h.lag_spring == 0.0 &&
      !is_set(h.lag_frequency_per_rev)) {
    fail(kh + ".lag", "true",
         "a lag degree of freedom with " + kh + ".lag_hinge_over_R = 0 and no lag_spring or "
         "lag_frequency_per_rev has no restoring moment (lag frequency 0: neutrally stable, the "
         "periodic solution is not unique); give a lag hinge offset, a lag spring or "
         "lag_frequency_per_rev, or set lag: false");
  }
  if (h.undersling_over_R != 0.0 && h.type != HubType::gimballed && h.type != HubType::teetering)
    fail(kh + ".undersling_over_R", std::to_string(h.undersling_over_R),
         "0 unless " + kh + ".type is gimballed or teetering (the blades below the pivot)");
  if (h.control_damping > 0 && !is_set(h.control_stiffness))
    fail(kh + ".control_damping", std::to_string(h.control_damping),
         "a flexible control system: give " + kh + ".control_stiffness too");
}

void validate_structure(const BladeStructureInput& s, const std::string& k) {
  if (!s.given()) {
    if (!s.mass_per_length.empty() || !s.EI_flap.empty() || !s.EI_lag.empty() || !s.GJ.empty())
      fail(k + ".r_over_R", "(not given)", "required with the other structure columns");
    return;
  }
  const std::size_t n = s.r_over_R.size();
  const std::pair<const std::vector<double>*, const char*> columns[] = {
      {&s.mass_per_length, "mass_per_length"}, {&s.EI_flap, "EI_flap"}, {&s.EI_lag, "EI_lag"},
      {&s.GJ, "GJ"}, {&s.polar_inertia, "polar_inertia"}, {&s.cg_offset, "cg_offset"},
      {&s.tension_offset, "tension_offset"}};
  for (const auto& [col, name] : columns) {
    const bool optional = std::string(name) == "polar_inertia" ||
                          std::string(name) == "cg_offset" || std::string(name) == "tension_offset";
    if (optional && col->empty()) continue;
    if (col->size() != n)
      fail(k + "." + name, std::to_string(col->size()) + " values",
           "one value per station of " + k + ".r_over_R (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) {
      const std::string key = index_key(k + "." + name, i);
      finite((*col)[i], key, name);
      const bool signed_column = std::string(name) == "cg_offset" ||
                                 std::string(name) == "tension_offset";
      if (!signed_column && !((*col)[i] > 0)) fail(key, text((*col)[i]), "expected a value > 0");
    }
  }
  if (n < 2) fail(k + ".r_over_R", std::to_string(n) + " station", "at least two stations");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string key = index_key(k + ".r_over_R", i);
    in_range(s.r_over_R[i], 0.0, 1.0, key, "station r/R", false, true);
    if (i > 0 && s.r_over_R[i] < s.r_over_R[i - 1])
      fail(key, text(s.r_over_R[i]), "expected non-decreasing stations (a repeat is a step)");
    if (i > 1 && s.r_over_R[i] == s.r_over_R[i - 1] && s.r_over_R[i] == s.r_over_R[i - 2])
      fail(key, text(s.r_over_R[i]), "expected a station at most twice (a step change)");
  }
  if (s.r_over_R.back() != 1.0)
    fail(index_key(k + ".r_over_R", n - 1), text(s.r_over_R.back()),
         "expected the table to reach the tip, r/R = 1");
  non_negative(s.structural_damping, k + ".structural_damping", "structural loss factor g");
}

void validate_blade(const Blade& b, const std::string& kr) {
  const std::string k = kr + ".blade.";
  finite(b.root_cutout_over_R, k + "root_cutout_over_R", "root cut-out as a fraction of R");
  if (!(b.root_cutout_over_R >= 0.0 && b.root_cutout_over_R < b.tip_loss)) {
    fail(k + "root_cutout_over_R", text(b.root_cutout_over_R),
         "expected 0 <= value < " + k + "tip_loss (" + to_text(b.tip_loss) + ")");
  }
  if (b.twist_is_linear && !b.twist_deg.r_over_R.empty()) {
    fail(k + "twist_deg", "a table",
         "a linear twist (twist_is_linear) is given as a number, the twist at the tip");
  }
  for (const auto& v : b.twist_deg.value) {
    if (std::abs(v) >= 90.0) {
      fail(k + "twist_deg", text(v), "expected |twist| < 90 degrees");
    }
  }
  // Airfoil stations.
  if (b.airfoils.empty() && b.section_model == SectionModel::table) {
    fail(k + "airfoils", "[]",
         "required with " + k + "section_model table: at least one station {r_over_R: ..., "
         "table: <built-in name or C81 file>}");
  }
  for (std::size_t i = 0; i < b.airfoils.size(); ++i) {
    const auto& a = b.airfoils[i];
    const std::string ka = index_key(k + "airfoils", i);
    in_range(a.r_over_R, 0.0, 1.0, ka + ".r_over_R", "r/R where the airfoil starts", false, true);
    if (i > 0 && !(a.r_over_R > b.airfoils[i - 1].r_over_R)) {
      fail(ka + ".r_over_R", text(a.r_over_R),
           "expected airfoil stations in strictly increasing r_over_R (previous station " +
               text(b.airfoils[i - 1].r_over_R) + ")");
    }
    if (a.table.cl().alpha_deg.empty() || a.table.cd().alpha_deg.empty() ||
        a.table.cm().alpha_deg.empty()) {
      fail(ka + ".table", "'" + a.table_name + "' (an empty table)",
           "expected a built-in table name or a C81 file, resolved by the case loader");
    }
  }
  // Inertia: exactly one of the Lock number or the mass distribution (each checked on its own
  // by its declaration).
  const bool has_lock = is_set(b.lock_number);
  const bool has_mass = b.mass_per_length.given();
  if (has_lock && has_mass) {
    fail(k + "lock_number", text(b.lock_number) + " and a mass_per_length",
         "give at most one of " + k + "lock_number or " + k + "mass_per_length (kg/m)");
  }
  // With a structural section table the rigid-blade inertia comes from its mass column
  // (check_blade_inertia, once the whole case is valid).
  if (!b.structure.given() && !has_lock && !has_mass) {
    fail(k + "lock_number", "(not given)",
         "give exactly one of " + k + "lock_number or " + k + "mass_per_length (kg/m), or the "
         "structural section table " + k + "structure");
  }
  validate_structure(b.structure, k + "structure");
  if (b.structure.given() && b.modes.torsion > 0 && b.structure.polar_inertia.empty())
    fail(k + "structure.polar_inertia", "(not given)",
         "required for " + k + "modes.torsion = " + std::to_string(b.modes.torsion) +
             " torsion modes: give it (kg m), or set " + k + "modes.torsion: 0");
  if (!b.modes.pitch_coupling.empty()) {
    if (static_cast<int>(b.modes.pitch_coupling.size()) != b.modes.bending)
      fail(k + "modes.pitch_coupling", std::to_string(b.modes.pitch_coupling.size()) + " values",
           "one K_Pi per bending mode kept (modes.bending = " + std::to_string(b.modes.bending) +
               ")");
    for (std::size_t i = 0; i < b.modes.pitch_coupling.size(); ++i)
      if (!std::isfinite(b.modes.pitch_coupling[i]))
        fail(k + "modes.pitch_coupling[" + std::to_string(i) + "]",
             std::to_string(b.modes.pitch_coupling[i]), "a finite coupling (rad per unit q)");
  }
}

void validate_installation(const Installation& in, const std::string& kr) {
  const std::string k = kr + ".installation.position";
  if (in.position.size() != 3)
    fail(k, options::list_text(in.position),
         "expected exactly 3 numbers [x, y, z] in m (body axes: x forward, y right, z down)");
  for (std::size_t i = 0; i < in.position.size(); ++i)
    finite(in.position[i], index_key(k, i), "hub position in m");
}

void validate_rotor(const Rotor& r, const std::string& kr) {
  if (r.name.empty()) fail(kr + ".name", "''", "expected a non-empty name");
  const int speeds = int(is_set(r.tip_speed)) + int(is_set(r.rpm)) + int(is_set(r.omega));
  if (speeds != 1) {
    std::string given;
    auto add = [&given](const char* name, double v) {
      if (!is_set(v)) return;
      given += (given.empty() ? "" : ", ") + std::string(name) + " = " + text(v);
    };
    add("tip_speed", r.tip_speed);
    add("rpm", r.rpm);
    add("omega", r.omega);
    fail(kr + ".tip_speed", speeds == 0 ? "(not given)" : given,
         "give exactly one of " + kr + ".tip_speed (m/s), " + kr + ".rpm or " + kr +
             ".omega (rad/s)");
  }
  validate_hub(r.hub, r.blades, kr);
  validate_blade(r.blade, kr);
  validate_installation(r.installation, kr);
}

double tip_speed_of(const Rotor& r) {
  if (is_set(r.tip_speed)) return r.tip_speed;
  if (is_set(r.omega)) return r.omega * r.radius;
  return r.rpm * 2.0 * std::numbers::pi / 60.0 * r.radius;
}

void validate_operating(const Operating& o, const Rotor& r, const std::string& kr) {
  const std::string k = "operating.";
  const double vtip = tip_speed_of(r);
  if (is_set(o.speed)) {
    if (o.advance_ratio != 0.0) {
      fail(k + "speed", text(o.speed),
           "give either operating.advance_ratio (got " + text(o.advance_ratio) +
               ") or operating.speed, not both");
    }
    if (!(o.speed / vtip < 3.0)) {
      fail(k + "speed", text(o.speed),
           "expected speed / tip speed < 3 (tip speed " + to_text(vtip) + " m/s of " + kr + ")");
    }
  }
  if (is_set(o.climb_speed)) {
    if (o.climb_ratio != 0.0) {
      fail(k + "climb_speed", text(o.climb_speed),
           "give either operating.climb_ratio (got " + text(o.climb_ratio) +
               ") or operating.climb_speed, not both");
    }
    finite(o.climb_speed, k + "climb_speed", "climb speed in m/s");
    if (!(std::abs(o.climb_speed) / vtip < 3.0)) {
      fail(k + "climb_speed", text(o.climb_speed),
           "expected |climb speed| / tip speed < 3 (tip speed " + to_text(vtip) + " m/s of " +
               kr + ")");
    }
  }
}

void validate_two_stage(const Wake& w) {
  const std::string kw = "inflow.wake.";
  const std::pair<double, const char*> sheet[] = {
      {w.sheet_K1, "sheet_K1"}, {w.sheet_K2, "sheet_K2"}, {w.sheet_f1, "sheet_f1"},
      {w.sheet_f2, "sheet_f2"}, {w.sheet_K3, "sheet_K3"}, {w.sheet_K4, "sheet_K4"}};
  if (w.geometry != WakeGeometry::two_stage) {
    for (const auto& [v, name] : sheet)
      if (is_set(v))
        fail(kw + name, text(v), std::string("only with inflow.wake.geometry two_stage (the ") +
                                     to_string(w.geometry) + " sheet follows its tip vortex)");
    return;
  }
  const bool ks = is_set(w.K1) && is_set(w.K2), fs = is_set(w.f1) && is_set(w.f2);
  if (ks == fs) {
    fail(kw + "geometry", "two_stage",
         "give either K1 and K2 or f1 and f2 (K = f lambda_i), not both or neither");
  }
  if (ks) {
    finite(w.K1, kw + "K1", "axial convection before the first blade passage");
    finite(w.K2, kw + "K2", "axial convection after it");
  } else {
    finite(w.f1, kw + "f1", "K1 / lambda_i");
    finite(w.f2, kw + "f2", "K2 / lambda_i");
  }
  finite(w.K3, kw + "K3", "contraction rate");
  in_range(w.K4, 0.0, 1.0, kw + "K4", "contracted radius ratio", true, true);
  if (is_set(w.sheet_K1) && is_set(w.sheet_f1))
    fail(kw + "sheet_f1", text(w.sheet_f1), "give sheet_K1 or sheet_f1, not both");
  if (is_set(w.sheet_K2) && is_set(w.sheet_f2))
    fail(kw + "sheet_f2", text(w.sheet_f2), "give sheet_K2 or sheet_f2, not both");
  for (const auto& [v, name] : sheet) {
    if (!is_set(v) || std::string(name) == "sheet_K4") continue;
    finite(v, kw + name, "inboard-sheet convection or contraction constant");
  }
  if (is_set(w.sheet_K4))
    in_range(w.sheet_K4, 0.0, 1.0, kw + "sheet_K4", "inboard-sheet contracted radius ratio", true,
             true);
}

// Ranges that apply with inflow.model free_wake only.
void validate_free_wake(const Wake& w) {
  at_least(w.free_iterations, 1, "inflow.wake.free_iterations",
           "relaxation sweeps or age-integration iterations");
  if (is_set(w.free_relaxation))
    in_range(w.free_relaxation, 0.0, 1.0, "inflow.wake.free_relaxation",
             "relaxation factor omega", true, true);
  positive(w.free_tolerance, "inflow.wake.free_tolerance", "rms node change / R");
  int_range(w.free_sweeps_per_update, 0, w.free_iterations, "inflow.wake.free_sweeps_per_update",
            "relaxation sweeps before the circulation is re-solved (0: converge first), at most "
            "inflow.wake.free_iterations");
  int_range(w.free_anderson_depth, 0, 20, "inflow.wake.free_anderson_depth",
            "Anderson mixing depth of the relaxation sweeps (0: plain relaxation)");
  in_range(w.core_growth_increment_deg, 0.0, 3600.0, "inflow.wake.core_growth_increment_deg",
           "age increment after the first intersection in degrees", false, true);
  in_range(w.core_growth_rate, 0.0, 10.0, "inflow.wake.core_growth_rate",
           "propagation rate V_b of the core growth up the vortex", false, true);
  int_range(w.free_turns, 0, w.turns, "inflow.wake.free_turns",
            "revolutions of distorted wake (0: automatic), at most inflow.wake.turns");
  in_range(w.near_radius_over_R, 0.0, 100.0, "inflow.wake.near_radius_over_R",
           "near-element radius / R", false, true);
  positive(w.boundary_update_deg, "inflow.wake.boundary_update_deg", "age interval in deg");
  positive(w.side_update_deg, "inflow.wake.side_update_deg", "age interval in deg");
  positive(w.general_update_deg, "inflow.wake.general_update_deg", "age interval in deg");
}

void validate_solution(const Solution& s, const Blade& b, const std::string& kr) {
  const std::string k = "solution.";
  const int max_harmonics = (s.azimuth_steps - 1) / 2;
  if (!(s.harmonics == -1 || (s.harmonics >= 1 && s.harmonics <= max_harmonics))) {
    fail(k + "harmonics", std::to_string(s.harmonics),
         "expected -1 (J / 3) or 1 <= harmonics <= (J - 1) / 2 = " + std::to_string(max_harmonics) +
             " for azimuth_steps J = " + std::to_string(s.azimuth_steps));
  }
  if (b.tip_loss < 1.0) {
    int_range(s.tip_points, 1, 1000, k + "tip_points",
              "Gauss points from B to the tip (" + kr + ".blade.tip_loss < 1)");
  } else {
    int_range(s.tip_points, 0, 1000, k + "tip_points", "Gauss points from B to the tip");
  }
}

void validate_trim(const Trim& t) {
  const std::string k = "trim.";
  if (t.variables.size() != t.targets.size()) {
    fail(k + "variables", std::to_string(t.variables.size()) + " variable(s)",
         "expected as many trim variables as trim.targets (" + std::to_string(t.targets.size()) +
             ")");
  }
  if (t.type == TrimType::wind_tunnel && t.targets.empty()) {
    fail(k + "targets", "{}", "a wind_tunnel trim needs at least one target and variable");
  }
  for (std::size_t i = 0; i < t.targets.size(); ++i) {
    const std::string name = to_string(t.targets[i].target);
    finite(t.targets[i].value, k + "targets." + name, "trim target value");
    for (std::size_t j = 0; j < i; ++j) {
      if (t.targets[j].target == t.targets[i].target) {
        fail(k + "targets." + name, text(t.targets[i].value), "each trim target at most once");
      }
    }
  }
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (t.variables[j] == t.variables[i]) {
        fail(index_key(k + "variables", i), to_string(t.variables[i]),
             "each trim variable at most once");
      }
    }
  }
}

void validate_blade_variations(const Rotor& r, const std::string& kr) {
  const auto& vs = r.blade_variations;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string k = index_key(kr + ".blade_variations", i) + ".blade";
    if (vs[i].blade < 1 || vs[i].blade > r.blades)
      fail(k, std::to_string(vs[i].blade),
           "a blade number from 1 to " + kr + ".blades = " + std::to_string(r.blades));
    for (std::size_t j = 0; j < i; ++j)
      if (vs[j].blade == vs[i].blade)
        fail(k, std::to_string(vs[i].blade), "each blade once in " + kr + ".blade_variations");
    if (is_set(vs[i].lock_number) && !is_set(r.blade.lock_number))
      fail(index_key(kr + ".blade_variations", i) + ".lock_number", text(vs[i].lock_number),
           "not given: the blade's inertia comes from " + kr +
               ".blade.mass_per_length or its structure table, not a Lock number");
  }
}

void validate_stability(const stability::StabilityOptions& s) {
  for (std::size_t i = 0; i < s.quasistatic.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.quasistatic[j] == s.quasistatic[i])
        fail(index_key("stability.quasistatic", i), stability::to_string(s.quasistatic[i]),
             "each quasistatic set once (inflow, pitch, torsion, rotor)");
}

void validate_support(const stability::SupportOptions& s) {
  constexpr const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  bool listed[6] = {false, false, false, false, false, false};
  for (std::size_t i = 0; i < s.degrees_of_freedom.size(); ++i) {
    const auto k = static_cast<std::size_t>(s.degrees_of_freedom[i]);
    if (listed[k])
      fail(index_key("support.degrees_of_freedom", i), names[k], "each degree of freedom once");
    listed[k] = true;
    if (!(is_set(s.mass[k]) && s.mass[k] > 0))
      fail(std::string("support.mass.") + names[k], text(s.mass[k]),
           std::string("a positive ") + (k >= 3 ? "inertia in kg m^2" : "mass in kg") +
               " for a support degree of freedom (a spring without a mass is degenerate)");
  }
  for (std::size_t k = 0; k < 6; ++k) {
    if (listed[k]) continue;
    for (const auto& [what, values] : {std::pair{"mass", &s.mass},
                                       std::pair{"stiffness", &s.stiffness},
                                       std::pair{"damping", &s.damping}})
      if (is_set((*values)[k]))
        fail(std::string("support.") + what + "." + names[k], text((*values)[k]),
             std::string("not given: ") + names[k] + " is not in support.degrees_of_freedom");
  }
}

// The drive train's keys across each other and the support (docs/theory/drive-train.md).
void validate_drive_train(const Case& c) {
  const aircraft::DriveTrainOptions& d = c.drive_train;
  if (is_set(d.engine_shaft_stiffness) && !(d.engine_inertia > 0))
    fail("drive_train.engine_inertia", text(d.engine_inertia),
         "> 0 with an elastic engine shaft (drive_train.engine_shaft_stiffness): the shaft's "
         "spring has nothing to turn");
  if (d.governor.input == aircraft::GovernorInput::throttle && d.throttle_torque == 0.0)
    fail("drive_train.throttle_torque", text(d.throttle_torque),
         "a non-zero torque per unit throttle for a throttle governor (governor.input: "
         "throttle)");
  if (!d.enabled) return;
  for (std::size_t i = 0; i < c.support.degrees_of_freedom.size(); ++i)
    if (c.support.degrees_of_freedom[i] == stability::SupportDof::yaw)
      fail("drive_train.enabled", "true",
           "false with support.degrees_of_freedom yaw: the support's yaw is the rotor-speed "
           "degree of freedom of the drive train (give one or the other)");
  if (c.rotors.size() > 1)
    fail("drive_train.enabled", "true",
         "a one-rotor case: the drive train's states enter the stability analysis of one rotor (" +
             std::to_string(c.rotors.size()) + " rotors given)");
}

}  // namespace

std::vector<CaseRotor> case_rotors(const Case& c) {
  std::vector<CaseRotor> out;
  if (c.rotors.empty()) {
    out.push_back({c.rotor, "rotor"});
    return out;
  }
  for (std::size_t i = 0; i < c.rotors.size(); ++i)
    out.push_back({c.rotors[i], index_key("rotors", i)});
  return out;
}

void validate(const Case& c) {
  // `rotor` or `rotors`: the loader knows which keys the file gives; a Case built in C++ with a
  // rotor radius and a list of rotors gives both.
  if (!c.rotors.empty() && is_set(c.rotor.radius))
    fail("rotors", std::to_string(c.rotors.size()) + " rotor(s) and a rotor (rotor.radius " +
                       text(c.rotor.radius) + ")",
         "give exactly one of rotor (one rotor) or rotors (a list of rotors)");
  const auto rotors = case_rotors(c);
  // Each section: its fields on their own (from the declarations), then the checks across keys.
  // Every rotor passes the checks of `rotor`, with its own key path.
  options::validate_fields(c.environment, "environment.");
  for (const auto& [r, k] : rotors) {
    options::validate_fields(r, k + ".");
    validate_rotor(r, k);
  }
  for (std::size_t i = 1; i < c.rotors.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (c.rotors[i].name == c.rotors[j].name)
        fail(index_key("rotors", i) + ".name", "'" + c.rotors[i].name + "'",
             "each rotor's name once");
  options::validate_fields(c.operating, "operating.");
  for (const auto& [r, k] : rotors) validate_operating(c.operating, r, k);
  options::validate_fields(c.inflow, "inflow.");
  validate_two_stage(c.inflow.wake);
  options::validate_fields(c.solution, "solution.");
  for (const auto& [r, k] : rotors) validate_solution(c.solution, r.blade, k);
  options::validate_fields(c.trim, "trim.");
  validate_trim(c.trim);
  options::validate_fields(c.controls, "controls.");
  const double step = 360.0 / c.solution.azimuth_steps;
  if (is_set(c.inflow.wake.azimuth_step_deg) &&
      !(std::abs(c.inflow.wake.azimuth_step_deg - step) <= 1e-9 * step)) {
    std::ostringstream s;
    s << "the wake uses the solution's azimuth step 360 / solution.azimuth_steps = " << step
      << " deg: give that, or set solution.azimuth_steps to 360 / (the step you want)";
    fail("inflow.wake.azimuth_step_deg", text(c.inflow.wake.azimuth_step_deg), s.str());
  }
  if (c.inflow.model == InflowModel::free_wake) validate_free_wake(c.inflow.wake);
  for (const auto& [r, k] : rotors) {
    if ((c.inflow.model == InflowModel::prescribed_wake ||
         c.inflow.model == InflowModel::free_wake) &&
        c.solution.azimuth_steps % r.blades != 0) {
      fail("solution.azimuth_steps", std::to_string(c.solution.azimuth_steps),
           "the vortex wake needs a multiple of the number of blades (" + k + ".blades = " +
               std::to_string(r.blades) + ") so that every blade sits on an azimuth point");
    }
  }
  for (const auto& [r, k] : rotors) check_blade_inertia(r, c.environment, k);
  for (const auto& [r, k] : rotors) validate_blade_variations(r, k);
  // The aircraft and airframe keys' own ranges (their checks across keys: case_aircraft.cpp).
  options::validate_fields(c.aircraft, "aircraft.");
  options::validate_fields(c.airframe, "airframe.");
  options::validate_fields(c.stability, "stability.");
  validate_stability(c.stability);
  options::validate_fields(c.support, "support.");
  validate_support(c.support);
  options::validate_fields(c.drive_train, "drive_train.");
  validate_drive_train(c);
}

}  // namespace rotorcraft::io
