// Validation of a Case (case_input.hpp): every value is checked up front, and the first invalid
// one throws InputError naming its key path as written in the case file (docs/case-format.md),
// the value received and what is allowed. The checks are about the input, not the physics: a
// valid case may still fail to converge, which the solvers report as a status.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "core/io/case_input.hpp"

namespace rotorcraft::io {

// RadialTable ------------------------------------------------------------------------------------

double RadialTable::operator()(double r) const {
  if (value.empty()) return unset;
  if (r_over_R.empty() || value.size() == 1) return value.front();
  if (std::isnan(r)) return unset;
  const std::size_t n = std::min(r_over_R.size(), value.size());
  if (r <= r_over_R.front()) return value.front();
  if (r >= r_over_R[n - 1]) return value[n - 1];
  // First entry strictly greater than r: in 1..n-1 for a validated (increasing) table; clamped
  // so that an unvalidated table cannot read outside the vectors.
  const auto it = std::upper_bound(r_over_R.begin(), r_over_R.begin() + n, r);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - r_over_R.begin()), 1, n - 1);
  const double r0 = r_over_R[i - 1], r1 = r_over_R[i];
  const double t = (r - r0) / (r1 - r0);
  return value[i - 1] + t * (value[i] - value[i - 1]);
}

// Enum names (the spelling of the case file) ------------------------------------------------------

const char* to_string(SectionModel m) {
  switch (m) {
    case SectionModel::table:
      return "table";
    case SectionModel::linear:
      return "linear";
  }
  return "unknown";
}

const char* to_string(HubType t) {
  switch (t) {
    case HubType::articulated:
      return "articulated";
    case HubType::hingeless:
      return "hingeless";
    case HubType::gimballed:
      return "gimballed";
    case HubType::teetering:
      return "teetering";
  }
  return "unknown";
}

const char* to_string(Rotation r) {
  switch (r) {
    case Rotation::counterclockwise:
      return "counterclockwise";
    case Rotation::clockwise:
      return "clockwise";
  }
  return "unknown";
}

const char* to_string(InflowModel m) {
  switch (m) {
    case InflowModel::uniform:
      return "uniform";
    case InflowModel::linear:
      return "linear";
    case InflowModel::prescribed_wake:
      return "prescribed_wake";
    case InflowModel::free_wake:
      return "free_wake";
  }
  return "unknown";
}

const char* to_string(WakeGeometry g) {
  switch (g) {
    case WakeGeometry::rigid:
      return "rigid";
    case WakeGeometry::two_stage:
      return "two_stage";
    case WakeGeometry::landgrebe:
      return "landgrebe";
    case WakeGeometry::kocurek_tangler:
      return "kocurek_tangler";
  }
  return "unknown";
}

const char* to_string(FreeWakeSolver s) {
  switch (s) {
    case FreeWakeSolver::relaxation:
      return "relaxation";
    case FreeWakeSolver::age_integration:
      return "age_integration";
  }
  return "unknown";
}

const char* to_string(FarWake w) {
  switch (w) {
    case FarWake::automatic:
      return "auto";
    case FarWake::helix:
      return "helix";
    case FarWake::cylinder:
      return "cylinder";
    case FarWake::none:
      return "none";
  }
  return "unknown";
}

const char* to_string(TrimType t) {
  switch (t) {
    case TrimType::none:
      return "none";
    case TrimType::wind_tunnel:
      return "wind_tunnel";
  }
  return "unknown";
}

const char* to_string(TrimTarget t) {
  switch (t) {
    case TrimTarget::CT:
      return "CT";
    case TrimTarget::CT_over_sigma:
      return "CT_over_sigma";
    case TrimTarget::CP:
      return "CP";
    case TrimTarget::CP_over_sigma:
      return "CP_over_sigma";
    case TrimTarget::CQ:
      return "CQ";
    case TrimTarget::beta1c_deg:
      return "beta1c_deg";
    case TrimTarget::beta1s_deg:
      return "beta1s_deg";
    case TrimTarget::beta0_deg:
      return "beta0_deg";
    case TrimTarget::CX_over_sigma:
      return "CX_over_sigma";
    case TrimTarget::CMx_over_sigma:
      return "CMx_over_sigma";
    case TrimTarget::CMy_over_sigma:
      return "CMy_over_sigma";
  }
  return "unknown";
}

const char* to_string(TrimVariable v) {
  switch (v) {
    case TrimVariable::collective:
      return "collective";
    case TrimVariable::cyclic_cos:
      return "cyclic_cos";
    case TrimVariable::cyclic_sin:
      return "cyclic_sin";
    case TrimVariable::shaft_angle:
      return "shaft_angle";
  }
  return "unknown";
}

namespace {

// Value text for messages: "(not given)" for an unset double, else the number.
std::string text(double v) { return is_set(v) ? to_text(v) : std::string("(not given)"); }

std::string list_text(const std::vector<double>& v) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << text(v[i]);
  s << ']';
  return s.str();
}

std::string index_key(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

void fail(const std::string& key, const std::string& value, const std::string& allowed) {
  throw InputError(key, value, allowed);
}

// A double that must be given and finite.
void finite(double v, const std::string& key, const std::string& what) {
  if (!is_set(v)) fail(key, text(v), "required: " + what);
  if (!std::isfinite(v)) fail(key, text(v), "expected a finite number: " + what);
}

void positive(double v, const std::string& key, const std::string& what) {
  finite(v, key, what);
  if (!(v > 0)) fail(key, text(v), "expected a number > 0: " + what);
}

void non_negative(double v, const std::string& key, const std::string& what) {
  finite(v, key, what);
  if (!(v >= 0)) fail(key, text(v), "expected a number >= 0: " + what);
}

// lo <= v < hi (closed_hi: v <= hi; open_lo: lo < v).
void in_range(double v, double lo, double hi, const std::string& key, const std::string& what,
              bool open_lo = false, bool closed_hi = false) {
  finite(v, key, what);
  const bool ok_lo = open_lo ? v > lo : v >= lo;
  const bool ok_hi = closed_hi ? v <= hi : v < hi;
  if (!(ok_lo && ok_hi)) {
    std::ostringstream s;
    s << "expected " << to_text(lo) << (open_lo ? " < " : " <= ") << "value"
      << (closed_hi ? " <= " : " < ") << to_text(hi) << ": " << what;
    fail(key, text(v), s.str());
  }
}

void int_range(int v, int lo, int hi, const std::string& key, const std::string& what) {
  if (v < lo || v > hi) {
    fail(key, std::to_string(v),
         "expected an integer " + std::to_string(lo) + " <= value <= " + std::to_string(hi) + ": " +
             what);
  }
}

// Counts of iterations: no upper bound (a solve can always be interrupted).
void at_least(int v, int lo, const std::string& key, const std::string& what) {
  if (v < lo) {
    fail(key, std::to_string(v), "expected an integer >= " + std::to_string(lo) + ": " + what);
  }
}

bool table_is_set(const RadialTable& t) {
  return !(t.r_over_R.empty() && t.value.size() == 1 && !is_set(t.value.front()));
}

enum class Sign { any, positive, non_negative };

// A radial table: a constant (r_over_R empty, one value) or r_over_R strictly increasing in
// [0, 1] with as many values; every value finite and of the required sign.
void radial_table(const RadialTable& t, const std::string& key, const std::string& what,
                  Sign sign = Sign::any, double max_value = unset) {
  if (!table_is_set(t)) {
    fail(key, "(not given)", "required: " + what + ", a number or {r_over_R: [...], value: [...]}");
  }
  if (t.r_over_R.empty()) {
    if (t.value.size() != 1) {
      fail(key + ".value", list_text(t.value),
           "a constant has exactly one value (give r_over_R for a table)");
    }
  } else {
    if (t.value.size() != t.r_over_R.size()) {
      fail(key + ".value", list_text(t.value),
           "expected as many values as r_over_R entries (" + std::to_string(t.r_over_R.size()) +
               ")");
    }
    for (std::size_t i = 0; i < t.r_over_R.size(); ++i) {
      const double r = t.r_over_R[i];
      const std::string k = index_key(key + ".r_over_R", i);
      in_range(r, 0.0, 1.0, k, "r/R of a table entry", false, true);
      if (i > 0 && !(r > t.r_over_R[i - 1])) {
        fail(key + ".r_over_R", list_text(t.r_over_R), "expected strictly increasing r/R values");
      }
    }
  }
  for (std::size_t i = 0; i < t.value.size(); ++i) {
    const double v = t.value[i];
    const std::string k = t.r_over_R.empty() ? key : index_key(key + ".value", i);
    switch (sign) {
      case Sign::any:
        finite(v, k, what);
        break;
      case Sign::positive:
        positive(v, k, what);
        break;
      case Sign::non_negative:
        non_negative(v, k, what);
        break;
    }
    if (is_set(max_value) && v > max_value) {
      fail(k, text(v), "expected a value <= " + to_text(max_value) + ": " + what);
    }
  }
}

void validate_environment(const Environment& e) {
  positive(e.density, "environment.density", "air density in kg/m^3");
  positive(e.speed_of_sound, "environment.speed_of_sound", "speed of sound in m/s");
  positive(e.gravity, "environment.gravity", "gravitational acceleration in m/s^2");
}

// One of a spring (N m/rad) or a rotating frequency (per rev) for a hinge; not both.
void spring_or_frequency(double spring, double frequency, const std::string& name) {
  const std::string k = "rotor.hub." + name;
  non_negative(spring, k + "_spring", name + " hinge spring in N m/rad");
  if (is_set(frequency)) {
    positive(frequency, k + "_frequency_per_rev", "rotating " + name + " frequency per rev");
    if (spring > 0) {
      fail(k + "_frequency_per_rev", text(frequency),
           "give either rotor.hub." + name + "_spring (got " + text(spring) + ") or rotor.hub." +
               name + "_frequency_per_rev, not both");
    }
  }
}

void validate_hub(const Hub& h, int blades) {
  in_range(h.flap_hinge_over_R, 0.0, 0.5, "rotor.hub.flap_hinge_over_R",
           "flap hinge offset as a fraction of the radius");
  in_range(h.lag_hinge_over_R, 0.0, 0.5, "rotor.hub.lag_hinge_over_R",
           "lag hinge offset as a fraction of the radius");
  spring_or_frequency(h.flap_spring, h.flap_frequency_per_rev, "flap");
  spring_or_frequency(h.lag_spring, h.lag_frequency_per_rev, "lag");
  non_negative(h.lag_damper, "rotor.hub.lag_damper", "linear lag damper in N m s/rad");
  in_range(h.precone_deg, -90.0, 90.0, "rotor.hub.precone_deg", "precone angle in degrees", true);
  in_range(h.delta3_deg, -90.0, 90.0, "rotor.hub.delta3_deg",
           "pitch-flap coupling angle in degrees (tan(delta3) must exist)", true);
  if (h.type == HubType::teetering && blades != 2) {
    fail("rotor.blades", std::to_string(blades), "a teetering hub (rotor.hub.type) has 2 blades");
  }
  if (h.lag && h.lag_hinge_over_R == 0.0 && h.lag_spring == 0.0 &&
      !is_set(h.lag_frequency_per_rev)) {
    fail("rotor.hub.lag", "true",
         "a lag degree of freedom with rotor.hub.lag_hinge_over_R = 0 and no lag_spring or "
         "lag_frequency_per_rev has no restoring moment (lag frequency 0: neutrally stable, the "
         "periodic solution is not unique); give a lag hinge offset, a lag spring or "
         "lag_frequency_per_rev, or set lag: false");
  }
  if (is_set(h.pitch_bearing_over_R))
    in_range(h.pitch_bearing_over_R, 0.0, 1.0, "rotor.hub.pitch_bearing_over_R",
             "pitch bearing offset / R");
  if (is_set(h.control_stiffness))
    non_negative(h.control_stiffness, "rotor.hub.control_stiffness",
                 "control-system torsional stiffness in N m/rad");
  non_negative(h.control_damping, "rotor.hub.control_damping",
               "control-system damping in N m s/rad");
  in_range(h.torque_offset_over_R, -0.2, 0.2, "rotor.hub.torque_offset_over_R",
           "torque offset / R (small)");
  in_range(h.undersling_over_R, -0.2, 0.2, "rotor.hub.undersling_over_R",
           "gimbal undersling / R (small)");
  in_range(h.droop_deg, -20.0, 20.0, "rotor.hub.droop_deg", "droop in degrees (small angle)");
  in_range(h.sweep_deg, -20.0, 20.0, "rotor.hub.sweep_deg", "sweep in degrees (small angle)");
  if (h.undersling_over_R != 0.0 && h.type != HubType::gimballed && h.type != HubType::teetering)
    fail("rotor.hub.undersling_over_R", std::to_string(h.undersling_over_R),
         "0 unless rotor.hub.type is gimballed or teetering (the blades below the pivot)");
  if (h.control_damping > 0 && !is_set(h.control_stiffness))
    fail("rotor.hub.control_damping", std::to_string(h.control_damping),
         "a flexible control system: give rotor.hub.control_stiffness too");
  if (is_set(h.lag_damper_limit))
    positive(h.lag_damper_limit, "rotor.hub.lag_damper_limit",
             "the lag damper's moment limit in N m");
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

void validate_blade(const Blade& b) {
  const std::string k = "rotor.blade.";
  in_range(b.tip_loss, 0.0, 1.0, k + "tip_loss", "tip-loss factor B (lift inboard of r = B R)",
           true, true);
  finite(b.root_cutout_over_R, k + "root_cutout_over_R", "root cut-out as a fraction of R");
  if (!(b.root_cutout_over_R >= 0.0 && b.root_cutout_over_R < b.tip_loss)) {
    fail(k + "root_cutout_over_R", text(b.root_cutout_over_R),
         "expected 0 <= value < rotor.blade.tip_loss (" + to_text(b.tip_loss) + ")");
  }
  positive(b.linear_lift_slope, k + "linear_lift_slope",
           "lift-curve slope a (1/rad) of the linear section model");
  non_negative(b.linear_drag, k + "linear_drag",
               "drag coefficient c_d0 of the linear section model");
  radial_table(b.chord, k + "chord", "blade chord in m", Sign::positive);
  radial_table(b.twist_deg, k + "twist_deg", "blade twist in degrees");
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
         "required with rotor.blade.section_model table: at least one station {r_over_R: ..., "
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
  // Inertia: exactly one of the Lock number or the mass distribution.
  const bool has_lock = is_set(b.lock_number);
  const bool has_mass = table_is_set(b.mass_per_length);
  if (has_lock == has_mass) {
    fail(k + "lock_number",
         has_lock ? text(b.lock_number) + " and a mass_per_length" : "(not given)",
         "give exactly one of rotor.blade.lock_number or rotor.blade.mass_per_length (kg/m)");
  }
  if (has_lock) {
    positive(b.lock_number, k + "lock_number", "blade Lock number gamma = rho a c R^4 / I_b");
  } else {
    radial_table(b.mass_per_length, k + "mass_per_length", "blade mass per length in kg/m",
                 Sign::positive);
  }
  positive(b.lock_lift_slope, k + "lock_lift_slope",
           "lift-curve slope a (1/rad) in the Lock number definition");
  radial_table(b.zero_lift_pitch_deg, k + "zero_lift_pitch_deg",
               "zero-lift pitch angle in degrees");
  radial_table(b.x_A_over_chord, k + "x_A_over_chord",
               "aerodynamic centre aft of the elastic axis, as a fraction of the chord");
  radial_table(b.tip_relief, k + "tip_relief", "tip-relief factor f_M = M_eff / M, 0 < f_M <= 1",
               Sign::positive, 1.0);
  validate_structure(b.structure, k + "structure");
  if (b.structure.given() && b.modes.torsion > 0 && b.structure.polar_inertia.empty())
    fail(k + "structure.polar_inertia", "(not given)",
         "required for rotor.blade.modes.torsion = " + std::to_string(b.modes.torsion) +
             " torsion modes: give it (kg m), or set rotor.blade.modes.torsion: 0");
  int_range(b.modes.bending, 1, 30, k + "modes.bending", "coupled flap-lag bending modes");
  int_range(b.modes.torsion, 0, 20, k + "modes.torsion", "torsion modes");
  int_range(b.modes.basis_functions, 1, 30, k + "modes.basis_functions",
            "modified-Galerkin functions per direction");
  if (is_set(b.modes.collective_deg))
    in_range(b.modes.collective_deg, -90.0, 90.0, k + "modes.collective_deg",
             "collective pitch of the modes in degrees", false, true);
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

void validate_rotor(const Rotor& r) {
  if (r.name.empty()) fail("rotor.name", "''", "expected a non-empty name");
  int_range(r.blades, 1, 64, "rotor.blades", "number of blades");
  positive(r.radius, "rotor.radius", "rotor radius in m");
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
    fail("rotor.tip_speed", speeds == 0 ? "(not given)" : given,
         "give exactly one of rotor.tip_speed (m/s), rotor.rpm or rotor.omega (rad/s)");
  }
  if (is_set(r.tip_speed)) positive(r.tip_speed, "rotor.tip_speed", "tip speed Omega R in m/s");
  if (is_set(r.rpm)) positive(r.rpm, "rotor.rpm", "rotor speed in revolutions per minute");
  if (is_set(r.omega)) positive(r.omega, "rotor.omega", "rotor speed in rad/s");
  validate_hub(r.hub, r.blades);
  validate_blade(r.blade);
}

double tip_speed_of(const Rotor& r) {
  if (is_set(r.tip_speed)) return r.tip_speed;
  if (is_set(r.omega)) return r.omega * r.radius;
  return r.rpm * 2.0 * std::numbers::pi / 60.0 * r.radius;
}

void validate_operating(const Operating& o, const Rotor& r) {
  const std::string k = "operating.";
  const double vtip = tip_speed_of(r);
  in_range(o.advance_ratio, 0.0, 3.0, k + "advance_ratio", "advance ratio V / (Omega R)");
  if (is_set(o.speed)) {
    if (o.advance_ratio != 0.0) {
      fail(k + "speed", text(o.speed),
           "give either operating.advance_ratio (got " + text(o.advance_ratio) +
               ") or operating.speed, not both");
    }
    non_negative(o.speed, k + "speed", "horizontal wind speed in m/s");
    if (!(o.speed / vtip < 3.0)) {
      fail(k + "speed", text(o.speed),
           "expected speed / tip speed < 3 (tip speed " + to_text(vtip) + " m/s)");
    }
  }
  in_range(o.shaft_angle_deg, -90.0, 90.0, k + "shaft_angle_deg",
           "shaft angle in degrees, positive aft", false, true);
  in_range(o.climb_ratio, -3.0, 3.0, k + "climb_ratio", "climb ratio V_climb / (Omega R)", true);
  in_range(o.pitch_rate_deg_s, -360.0, 360.0, k + "pitch_rate_deg_s",
           "shaft pitch rate in deg/s (nose-up positive)", true);
  in_range(o.roll_rate_deg_s, -360.0, 360.0, k + "roll_rate_deg_s",
           "shaft roll rate in deg/s (right side down positive)", true);
  if (is_set(o.climb_speed)) {
    if (o.climb_ratio != 0.0) {
      fail(k + "climb_speed", text(o.climb_speed),
           "give either operating.climb_ratio (got " + text(o.climb_ratio) +
               ") or operating.climb_speed, not both");
    }
    finite(o.climb_speed, k + "climb_speed", "climb speed in m/s");
    if (!(std::abs(o.climb_speed) / vtip < 3.0)) {
      fail(k + "climb_speed", text(o.climb_speed),
           "expected |climb speed| / tip speed < 3 (tip speed " + to_text(vtip) + " m/s)");
    }
  }
  if (is_set(o.height_over_R)) {
    positive(o.height_over_R, k + "height_over_R",
             "hub height above the ground as a fraction of R (omit or null: no ground effect)");
  }
}

void validate_inflow(const Inflow& f) {
  const std::string k = "inflow.";
  positive(f.kappa_hover, k + "kappa_hover", "induced power factor in hover");
  positive(f.kappa_forward, k + "kappa_forward", "induced power factor in forward flight");
  finite(f.f_x, k + "linear.f_x", "linear inflow longitudinal factor");
  finite(f.f_y, k + "linear.f_y", "linear inflow lateral factor");
  finite(f.f_m, k + "linear.f_m", "linear inflow moment factor");
  if (is_set(f.thrust_lag)) {
    in_range(f.thrust_lag, 0.0, 1.0, k + "thrust_lag",
             "thrust relaxation factor f (omit for the lift-deficiency estimate)", true, true);
  }
  at_least(f.max_iterations, 1, k + "max_iterations", "inflow iterations per solution");
  const Wake& w = f.wake;
  const std::string kw = k + "wake.";
  int_range(w.turns, 1, 100, kw + "turns", "revolutions of detailed wake");
  int_range(w.far_turns, 0, 1000, kw + "far_turns", "further revolutions of far wake");
  positive(w.core_radius_over_R, kw + "core_radius_over_R", "tip vortex core radius / R");
  positive(w.inboard_core_over_R, kw + "inboard_core_over_R", "inboard wake core radius / R");
  int_range(w.inboard_strips, 1, 50, kw + "inboard_strips", "lines of the inboard sheet");
  in_range(w.near_wake_deg, 0.0, 360.0, kw + "near_wake_deg", "near-wake extent in degrees",
           false, true);
  positive(w.near_core_over_R, kw + "near_core_over_R", "near-wake trailed line core / R");
  if (is_set(w.core_growth_deg))
    in_range(w.core_growth_deg, 0.0, 36000.0, kw + "core_growth_deg",
             "age of the core growth in degrees (0: none)", false, true);
  positive(w.grown_core_over_R, kw + "grown_core_over_R", "grown tip-vortex core / R");
  if (is_set(w.tip_vortex_radius))
    in_range(w.tip_vortex_radius, 0.0, 1.2, kw + "tip_vortex_radius",
             "release radius / R of the tip vortex", true, true);
  in_range(w.lifting_surface_cutoff_chords, 0.0, 100.0, kw + "lifting_surface_cutoff_chords",
           "distance of the corrected encounters in local chords", true, true);
  in_range(w.f_nw, 0.0, 1.0, kw + "f_nw", "near-wake tip line fraction", false, true);
  in_range(w.rollup_deg, 0.0, 3600.0, kw + "rollup_deg", "rolling-up wake extent in degrees",
           false, true);
  in_range(w.r_ru, 0.0, 1.0, kw + "r_ru", "radius of the maximum circulation at rollup start",
           true, false);
  in_range(w.f_ru, 0.0, 1.0, kw + "f_ru", "tip-vortex fraction at rollup start", false, true);
  in_range(w.circulation_lag, 0.0, 1.0, kw + "circulation_lag",
           "circulation relaxation factor f", true, true);
  at_least(w.max_iterations, 1, kw + "max_iterations", "circulation iterations per solution");
  at_least(w.geometry_iterations, 1, kw + "geometry_iterations",
           "wake geometry updates per solution");
  if (w.geometry == WakeGeometry::two_stage) {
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
    for (const auto& [v, name] : {std::pair{w.sheet_K1, "sheet_K1"}, std::pair{w.sheet_K2, "sheet_K2"},
                                  std::pair{w.sheet_f1, "sheet_f1"}, std::pair{w.sheet_f2, "sheet_f2"},
                                  std::pair{w.sheet_K3, "sheet_K3"}})
      if (is_set(v)) finite(v, kw + name, "inboard-sheet convection or contraction constant");
    if (is_set(w.sheet_K4))
      in_range(w.sheet_K4, 0.0, 1.0, kw + "sheet_K4", "inboard-sheet contracted radius ratio",
               true, true);
  } else {
    for (const auto& [v, name] : {std::pair{w.sheet_K1, "sheet_K1"}, std::pair{w.sheet_K2, "sheet_K2"},
                                  std::pair{w.sheet_f1, "sheet_f1"}, std::pair{w.sheet_f2, "sheet_f2"},
                                  std::pair{w.sheet_K3, "sheet_K3"}, std::pair{w.sheet_K4, "sheet_K4"}})
      if (is_set(v))
        fail(kw + name, text(v), std::string("only with inflow.wake.geometry two_stage (the ") +
                                     to_string(w.geometry) + " sheet follows its tip vortex)");
  }
}

void validate_solution(const Solution& s, const Blade& b) {
  const std::string k = "solution.";
  int_range(s.azimuth_steps, 4, 3600, k + "azimuth_steps", "azimuth steps J per revolution");
  const int max_harmonics = (s.azimuth_steps - 1) / 2;
  if (!(s.harmonics == -1 || (s.harmonics >= 1 && s.harmonics <= max_harmonics))) {
    fail(k + "harmonics", std::to_string(s.harmonics),
         "expected -1 (J / 3) or 1 <= harmonics <= (J - 1) / 2 = " + std::to_string(max_harmonics) +
             " for azimuth_steps J = " + std::to_string(s.azimuth_steps));
  }
  positive(s.tolerance, k + "tolerance", "convergence tolerance of the motion and inflow");
  at_least(s.max_revolutions, 1, k + "max_revolutions",
           "harmonic-balance revolutions per inflow iteration");
  int_range(s.radial_points, 2, 1000, k + "radial_points",
            "Gauss points from the root cut-out to the tip-loss radius B");
  if (b.tip_loss < 1.0) {
    int_range(s.tip_points, 1, 1000, k + "tip_points",
              "Gauss points from B to the tip (rotor.blade.tip_loss < 1)");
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
  in_range(t.relaxation, 0.0, 1.0, k + "relaxation", "Newton-Raphson step factor", true, true);
  positive(t.tolerance, k + "tolerance", "trim tolerance on coefficients / sigma and angles (rad)");
  at_least(t.max_iterations, 1, k + "max_iterations", "trim iterations");
  in_range(t.jacobian_step_deg, 0.0, 10.0, k + "jacobian_step_deg",
           "finite-difference control step in degrees", true, true);
  in_range(t.max_step_deg, 0.0, 60.0, k + "max_step_deg",
           "largest trim-variable change per Newton step in degrees", true, true);
  at_least(t.jacobian_update_every, 0, k + "jacobian_update_every",
           "recompute the trim Jacobian every n iterations (0 = only at the start)");
}

void validate_controls(const Controls& c) {
  in_range(c.collective_deg, -90.0, 90.0, "controls.collective_deg", "collective pitch in degrees",
           true);
  in_range(c.cyclic_cos_deg, -90.0, 90.0, "controls.cyclic_cos_deg",
           "lateral cyclic theta_1c in degrees", true);
  in_range(c.cyclic_sin_deg, -90.0, 90.0, "controls.cyclic_sin_deg",
           "longitudinal cyclic theta_1s in degrees", true);
}

}  // namespace

void validate(const Case& c) {
  validate_environment(c.environment);
  validate_rotor(c.rotor);
  validate_operating(c.operating, c.rotor);
  validate_inflow(c.inflow);
  validate_solution(c.solution, c.rotor.blade);
  validate_trim(c.trim);
  validate_controls(c.controls);
  const double step = 360.0 / c.solution.azimuth_steps;
  if (is_set(c.inflow.wake.azimuth_step_deg) &&
      !(std::abs(c.inflow.wake.azimuth_step_deg - step) <= 1e-9 * step)) {
    std::ostringstream s;
    s << "the wake uses the solution's azimuth step 360 / solution.azimuth_steps = " << step
      << " deg: give that, or set solution.azimuth_steps to 360 / (the step you want)";
    fail("inflow.wake.azimuth_step_deg", text(c.inflow.wake.azimuth_step_deg), s.str());
  }
  if (c.inflow.model == InflowModel::free_wake) {
    const Wake& w = c.inflow.wake;
    at_least(w.free_iterations, 1, "inflow.wake.free_iterations",
             "relaxation sweeps or age-integration iterations");
    if (is_set(w.free_relaxation))
      in_range(w.free_relaxation, 0.0, 1.0, "inflow.wake.free_relaxation",
               "relaxation factor omega", true, true);
    positive(w.free_tolerance, "inflow.wake.free_tolerance", "rms node change / R");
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
  if ((c.inflow.model == InflowModel::prescribed_wake ||
       c.inflow.model == InflowModel::free_wake) &&
      c.solution.azimuth_steps % c.rotor.blades != 0) {
    fail("solution.azimuth_steps", std::to_string(c.solution.azimuth_steps),
         "the vortex wake needs a multiple of the number of blades (" +
             std::to_string(c.rotor.blades) + ") so that every blade sits on an azimuth point");
  }
}

}  // namespace rotorcraft::io
