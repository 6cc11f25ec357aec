// The aircraft of a free-flight case (trim.type free_flight): its checks across keys and its
// translation to solvers::AircraftProblem (SI units kept: the aircraft equations are
// dimensional; angles to radians). Part of the one translation boundary (case_models.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "core/aircraft/control_mixing.hpp"
#include "core/common/options_validate.hpp"
#include "core/io/case_models.hpp"

namespace rotorcraft::io {
namespace {
constexpr double deg = std::numbers::pi / 180.0;
using options::fail;
using options::index_key;
using options::list_text;
using options::text;

// A table's angles: increasing, finite; each value list one per angle.
aircraft::AngleTable angle_table(const std::vector<double>& angles,
                                 const std::vector<double>& values, const std::string& k_angle,
                                 const std::string& k_value) {
  if (values.empty()) return {};
  if (values.size() != angles.size())
    fail(k_value, std::to_string(values.size()) + " values",
         "one per " + k_angle + " (" + std::to_string(angles.size()) + ")");
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!std::isfinite(angles[i]) || !std::isfinite(values[i]))
      fail(index_key(std::isfinite(angles[i]) ? k_value : k_angle, i),
           text(std::isfinite(angles[i]) ? values[i] : angles[i]), "a finite number");
    if (i > 0 && !(angles[i] > angles[i - 1]))
      fail(index_key(k_angle, i), text(angles[i]),
           "angles must increase (after " + text(angles[i - 1]) + "): " + list_text(angles));
  }
  aircraft::AngleTable t;
  for (double a : angles) t.angle.push_back(a * deg);
  t.value = values;
  return t;
}

Eigen::Vector3d position(const std::vector<double>& p, const std::string& k) {
  if (p.size() != 3) fail(k, list_text(p), "expected exactly 3 numbers [x, y, z] in m");
  for (std::size_t i = 0; i < 3; ++i)
    if (!std::isfinite(p[i])) fail(index_key(k, i), text(p[i]), "a finite position in m");
  return {p[0], p[1], p[2]};
}

std::vector<double> interference(const std::vector<double>& K, std::size_t rotors,
                                 const std::string& k) {
  if (!K.empty() && K.size() != rotors)
    fail(k, list_text(K), "one K factor per rotor (" + std::to_string(rotors) + ") or none");
  return K;
}

bool any(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  return !a.empty() || !b.empty() || !c.empty();
}

template <int n>
Eigen::Matrix<double, n, 1> fixed_vector(const std::vector<double>& v, const std::string& k,
                                         const char* what) {
  if (v.size() != static_cast<std::size_t>(n))
    fail(k, list_text(v), "expected " + std::to_string(n) + " numbers " + what);
  Eigen::Matrix<double, n, 1> out;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[static_cast<std::size_t>(i)]))
      fail(index_key(k, static_cast<std::size_t>(i)), text(v[static_cast<std::size_t>(i)]),
           "a finite number");
    out[i] = v[static_cast<std::size_t>(i)];
  }
  return out;
}

// airframe.modes (seed Part II section 1.2) to aircraft::AirframeMode, the hub shapes in the
// rotors' order; rotors[].installation.vibration_feedback.
void airframe_modes(const Case& c, const std::vector<CaseRotor>& rotors,
                    solvers::AircraftProblem& p) {
  const std::size_t R = p.rotors.size();
  std::vector<std::string> names;
  for (const auto& r : p.rotors) names.push_back(r.name);
  auto names_text = [&] {
    std::string t;
    for (const auto& n : names) t += (t.empty() ? "'" : ", '") + n + "'";
    return t;
  };
  std::vector<std::string> seen_modes;
  for (std::size_t k = 0; k < c.airframe.modes.size(); ++k) {
    const auto& mo = c.airframe.modes[k];
    const std::string km = index_key("airframe.modes", k) + ".";
    if (mo.name.empty()) fail(km + "name", "''", "a non-empty name");
    if (std::find(seen_modes.begin(), seen_modes.end(), mo.name) != seen_modes.end())
      fail(km + "name", "'" + mo.name + "'", "each mode's name once");
    seen_modes.push_back(mo.name);
    if (!(is_set(mo.frequency_hz) && mo.frequency_hz > 0))
      fail(km + "frequency_hz", is_set(mo.frequency_hz) ? text(mo.frequency_hz) : "(not given)",
           "the mode's natural frequency > 0 in Hz");
    if (!(is_set(mo.generalized_mass_kg) && mo.generalized_mass_kg > 0))
      fail(km + "generalized_mass_kg",
           is_set(mo.generalized_mass_kg) ? text(mo.generalized_mass_kg) : "(not given)",
           "the mode's generalised mass > 0 in kg");
    aircraft::AirframeMode am;
    am.name = mo.name;
    am.omega = 2.0 * std::numbers::pi * mo.frequency_hz;
    am.mass = mo.generalized_mass_kg;
    am.damping_ratio = mo.damping_ratio;
    am.hub_shape.assign(R, aircraft::Vector6d::Zero());
    am.mast_pitch_cos.assign(R, 0.0);
    am.mast_pitch_sin.assign(R, 0.0);
    std::vector<bool> given(R, false);
    for (std::size_t j = 0; j < mo.hub_shapes.size(); ++j) {
      const auto& hs = mo.hub_shapes[j];
      const std::string kh = index_key(km + "hub_shapes", j) + ".";
      const auto it = std::find(names.begin(), names.end(), hs.rotor);
      if (it == names.end())
        fail(kh + "rotor", "'" + hs.rotor + "'", "the name of a rotor: " + names_text());
      const auto i = static_cast<std::size_t>(it - names.begin());
      if (given[i]) fail(kh + "rotor", "'" + hs.rotor + "'", "each rotor once per mode");
      given[i] = true;
      am.hub_shape[i] = fixed_vector<6>(hs.shape, kh + "shape",
                                        "[x, y, z (m), roll, pitch, yaw (rad)] in body axes");
      for (const auto& [key, value] : {std::pair{"K_MC", hs.K_MC}, std::pair{"K_MS", hs.K_MS}})
        if (!std::isfinite(value)) fail(kh + key, text(value), "a finite number (rad)");
      am.mast_pitch_cos[i] = hs.K_MC;
      am.mast_pitch_sin[i] = hs.K_MS;
    }
    std::vector<std::string> points;
    for (std::size_t j = 0; j < mo.point_shapes.size(); ++j) {
      const auto& ps = mo.point_shapes[j];
      const std::string kp = index_key(km + "point_shapes", j) + ".";
      if (ps.point.empty()) fail(kp + "point", "''", "a non-empty name");
      if (std::find(points.begin(), points.end(), ps.point) != points.end())
        fail(kp + "point", "'" + ps.point + "'", "each point once per mode");
      points.push_back(ps.point);
      am.point_shape.emplace_back(ps.point,
                                  fixed_vector<3>(ps.shape, kp + "shape", "[x, y, z] in m"));
    }
    p.modes.push_back(std::move(am));
  }
  for (std::size_t i = 0; i < R; ++i) {
    const auto f = rotors[i].rotor.installation.vibration_feedback;
    if (f != rotor::VibrationFeedback::none && p.modes.empty())
      fail(rotors[i].key + ".installation.vibration_feedback", to_string(f),
           "none without airframe.modes: feeding the airframe's vibration back needs its "
           "elastic modes");
    p.rotors[i].vibration_feedback = f;
    p.rotors[i].azimuth_offset = rotors[i].rotor.installation.azimuth_offset_deg * deg;
  }
}

}  // namespace

solvers::AircraftProblem aircraft_problem(const Case& c) {
  validate(c);
  const std::string ka = "aircraft.";
  if (c.trim.type != TrimType::free_flight)
    fail("trim.type", to_string(c.trim.type), "the aircraft model needs trim.type: free_flight");
  if (!is_set(c.aircraft.mass))
    fail(ka + "mass", "(not given)", "a free-flight trim needs the aircraft's gross mass in kg");
  if (!(std::isfinite(c.aircraft.mass) && c.aircraft.mass > 0))
    fail(ka + "mass", text(c.aircraft.mass), "> 0: the aircraft's gross mass in kg");
  if (!c.trim.targets.empty() || !c.trim.variables.empty())
    fail(c.trim.targets.empty() ? "trim.variables" : "trim.targets",
         std::to_string(c.trim.targets.size()) + " target(s), " +
             std::to_string(c.trim.variables.size()) + " variable(s)",
         "free_flight trims the six force and moment equations with the four pilot controls and "
         "the pitch and roll attitudes (and the flight-path angle for "
         "operating.power_available_W): give no trim targets or variables");

  // The rotors' periodic solutions converge 20 times tighter than the trim's criterion asks
  // of the forces and moments (eps W, eps 0.05 W R): at the default solution.tolerance (1e-6)
  // their unconverged remainder (1e-8 of C_Mx) left the roll-moment residual at 1.6e-5 against
  // eps = 1e-5, and the Newton stalled there (UH-60A-like at 20 m/s).
  Case inner = c;
  inner.solution.tolerance = std::min(c.solution.tolerance, 0.05 * c.trim.tolerance);
  const CaseModels models = case_models(inner);
  const auto rotors = case_rotors(c);
  solvers::AircraftProblem p;
  p.name = c.name;
  p.density = c.environment.density;
  p.gravity = c.environment.gravity;
  p.mass = c.aircraft.mass;
  const auto& I = c.aircraft.inertia;
  if (is_set(I.Ixx) && is_set(I.Iyy) && is_set(I.Izz)) {
    p.inertia << I.Ixx, 0.0, -I.Ixz, 0.0, I.Iyy, 0.0, -I.Ixz, 0.0, I.Izz;
  }
  std::vector<aircraft::RotorPlacement> placement;
  for (std::size_t i = 0; i < models.rotors.size(); ++i) {
    const auto& [r, k] = rotors[i];
    solvers::AircraftRotor ar;
    ar.name = r.name;
    ar.problem = models.rotors[i];
    ar.radius = r.radius;
    const double omega = models.rotors[i].rotor->omega;
    ar.omega = omega;
    ar.hub = position(r.installation.position, k + ".installation.position");
    double tilt = r.installation.shaft_tilt_deg;
    if (!r.installation.nacelle_pivot.empty()) {
      // Tiltrotor conversion: the nacelle turns forward by 90 - nacelle angle about the pivot
      // (the body's y axis), taking the hub and the shaft with it; helicopter mode as given.
      const Eigen::Vector3d pivot =
          position(r.installation.nacelle_pivot, k + ".installation.nacelle_pivot");
      const double turn = (90.0 - c.aircraft.nacelle_angle_deg) * deg;  // forward
      tilt -= 90.0 - c.aircraft.nacelle_angle_deg;
      if (tilt < -90.0 || tilt > 90.0)
        fail(ka + "nacelle_angle_deg", text(c.aircraft.nacelle_angle_deg),
             k + ".installation.shaft_tilt_deg " + text(r.installation.shaft_tilt_deg) +
                 " plus the conversion (nacelle - 90 deg) must stay within +-90 deg");
      // The up vector (0, 0, -1) turns toward +x: a rotation by -turn about the body's y axis.
      const Eigen::Matrix3d Ry =
          Eigen::AngleAxisd(-turn, Eigen::Vector3d::UnitY()).toRotationMatrix();
      ar.hub = pivot + Ry * (ar.hub - pivot);
    }
    ar.shaft_from_body = solvers::shaft_from_body(tilt * deg, r.installation.shaft_cant_deg * deg);
    ar.mirror = r.rotation == Rotation::clockwise ? -1.0 : 1.0;
    const auto& K = r.installation.interference;
    const std::string kk = k + ".installation.interference";
    if (!K.empty()) {
      if (K.size() != models.rotors.size())
        fail(kk, std::to_string(K.size()) + " values",
             "one K per rotor of `rotors` (" + std::to_string(models.rotors.size()) +
                 "), this rotor's own 0");
      for (std::size_t j = 0; j < K.size(); ++j) {
        if (!(std::isfinite(K[j]) && K[j] >= 0.0 && K[j] <= 2.5))
          fail(index_key(kk, j), text(K[j]), "0 <= K <= 2.5 (2: a fully developed wake)");
        if (j == i && K[j] != 0.0)
          fail(index_key(kk, j), text(K[j]), "0: a rotor's own induced velocity is its inflow");
      }
    }
    ar.interference = K;
    placement.push_back({ar.hub.x(), ar.hub.y(), r.installation.shaft_cant_deg * deg, ar.mirror,
                         ar.radius});
    p.rotors.push_back(std::move(ar));
  }
  // A hub inside another rotor's disk (within its radius in the disk plane and a tenth of it
  // along the shaft) is a configuration error, not a case to solve.
  for (std::size_t i = 0; i < p.rotors.size(); ++i)
    for (std::size_t j = 0; j < p.rotors.size(); ++j) {
      if (i == j) continue;
      const auto& a = p.rotors[i];
      const auto& b = p.rotors[j];
      const Eigen::Vector3d d = a.shaft_from_body * (b.hub - a.hub);
      if (std::hypot(d.x(), d.y()) < a.radius && std::abs(d.z()) < 0.1 * a.radius)
        fail(rotors[j].key + ".installation.position",
             list_text(rotors[j].rotor.installation.position),
             "the hub lies inside the disk of " + rotors[i].key + " ('" + a.name +
                 "', radius " + text(a.radius) + " m): move it out of that rotor's disk");
    }
  // Mixing.
  const std::size_t R = p.rotors.size();
  if (c.aircraft.mixing == aircraft::Mixing::matrix) {
    const std::size_t rows = 3 * R + 5;
    if (c.aircraft.mixing_matrix.size() != rows * 5)
      fail(ka + "mixing_matrix", std::to_string(c.aircraft.mixing_matrix.size()) + " values",
           "T_C has (3 x " + std::to_string(R) + " rotors + 5) = " + std::to_string(rows) +
               " rows x 5 columns = " + std::to_string(rows * 5) + " values, row-major");
    p.mixing.resize(static_cast<Eigen::Index>(rows), 5);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < 5; ++j) {
        const double v = c.aircraft.mixing_matrix[5 * i + j];
        if (!std::isfinite(v)) fail(index_key(ka + "mixing_matrix", 5 * i + j), text(v), "finite");
        p.mixing(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
      }
  } else {
    if (!c.aircraft.mixing_matrix.empty())
      fail(ka + "mixing_matrix", list_text(c.aircraft.mixing_matrix),
           "given only with aircraft.mixing: matrix (mixing is " +
               std::string(to_string(c.aircraft.mixing)) + ")");
    p.mixing = aircraft::mixing_matrix(c.aircraft.mixing, placement);
  }
  // Controls with the sticks centred: every rotor starts at the case's controls.
  p.controls_centred = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * R + 5));
  for (std::size_t i = 0; i < R; ++i) {
    p.controls_centred[3 * i] = c.controls.collective_deg * deg;
    p.controls_centred[3 * i + 1] = c.controls.cyclic_cos_deg * deg;
    p.controls_centred[3 * i + 2] = c.controls.cyclic_sin_deg * deg;
  }
  p.controls_centred[3 * R] = c.controls.flaperon_deg * deg;
  p.controls_centred[3 * R + 1] = c.controls.elevator_deg * deg;
  p.controls_centred[3 * R + 2] = c.controls.aileron_deg * deg;
  p.controls_centred[3 * R + 3] = c.controls.rudder_deg * deg;

  // Airframe.
  const auto& wb = c.airframe.wing_body;
  const std::string kw = "airframe.wing_body.";
  p.has_wing_body = any(wb.lift_over_q, wb.drag_over_q, wb.pitch_moment_over_q) ||
                    any(wb.side_force_over_q, wb.roll_moment_over_q, wb.yaw_moment_over_q);
  p.wing_body.position = position(wb.position, kw + "position");
  p.wing_body.lift = angle_table(wb.alpha_deg, wb.lift_over_q, kw + "alpha_deg", kw + "lift_over_q");
  p.wing_body.drag = angle_table(wb.alpha_deg, wb.drag_over_q, kw + "alpha_deg", kw + "drag_over_q");
  p.wing_body.pitch_moment = angle_table(wb.alpha_deg, wb.pitch_moment_over_q, kw + "alpha_deg",
                                         kw + "pitch_moment_over_q");
  p.wing_body.side_force = angle_table(wb.beta_deg, wb.side_force_over_q, kw + "beta_deg",
                                       kw + "side_force_over_q");
  p.wing_body.roll_moment = angle_table(wb.beta_deg, wb.roll_moment_over_q, kw + "beta_deg",
                                        kw + "roll_moment_over_q");
  p.wing_body.yaw_moment = angle_table(wb.beta_deg, wb.yaw_moment_over_q, kw + "beta_deg",
                                       kw + "yaw_moment_over_q");
  p.wing_body.lift_per_flaperon = wb.lift_over_q_per_flaperon_deg / deg;
  p.wing_body.drag_per_flaperon = wb.drag_over_q_per_flaperon_deg / deg;
  p.wing_body.pitch_per_flaperon = wb.pitch_moment_over_q_per_flaperon_deg / deg;
  p.wing_body.roll_per_aileron = wb.roll_moment_over_q_per_aileron_deg / deg;
  p.wing_body.interference = interference(wb.interference, R, kw + "interference");
  auto tail = [&](const aircraft::TailOptions& t, const std::string& k, bool vertical,
                  bool& has) {
    aircraft::Tail out;
    out.vertical = vertical;
    has = !t.lift_over_q.empty() || !t.drag_over_q.empty();
    out.position = position(t.position, k + "position");
    out.incidence = t.incidence_deg * deg;
    out.lift = angle_table(t.angle_deg, t.lift_over_q, k + "angle_deg", k + "lift_over_q");
    out.drag = angle_table(t.angle_deg, t.drag_over_q, k + "angle_deg", k + "drag_over_q");
    out.lift_per_control = t.lift_over_q_per_control_deg / deg;
    out.downwash_factor = t.downwash_factor;
    out.interference = interference(t.interference, R, k + "interference");
    return out;
  };
  p.horizontal_tail = tail(c.airframe.horizontal_tail, "airframe.horizontal_tail.", false,
                           p.has_horizontal_tail);
  p.vertical_tail =
      tail(c.airframe.vertical_tail, "airframe.vertical_tail.", true, p.has_vertical_tail);

  // The airframe's elastic modes and each rotor's vibration feedback.
  airframe_modes(c, rotors, p);

  // Flight condition: the speed along the flight path; the climb by angle or rate.
  const auto& o = c.operating;
  const double tip_speed = p.rotors.front().omega * p.rotors.front().radius;
  const double horizontal = is_set(o.speed) ? o.speed : o.advance_ratio * tip_speed;
  const double climb = is_set(o.climb_speed) ? o.climb_speed : o.climb_ratio * tip_speed;
  auto& f = p.flight;
  if (is_set(o.flight_path_angle_deg)) {
    if (climb != 0.0)
      fail("operating.flight_path_angle_deg", text(o.flight_path_angle_deg),
           "give the climb by its angle or its rate (operating.climb_speed / climb_ratio), not "
           "both");
    f.flight_path_angle = o.flight_path_angle_deg * deg;
    f.speed = horizontal;
  } else {
    f.speed = std::hypot(horizontal, climb);
    f.flight_path_angle = std::atan2(climb, horizontal);
  }
  f.sideslip = o.sideslip_deg * deg;
  if (is_set(o.bank_angle_deg)) {
    const double vh = f.speed * std::cos(f.flight_path_angle);
    if (!(vh > 0.5))
      fail("operating.bank_angle_deg", text(o.bank_angle_deg),
           "a coordinated turn by bank angle needs forward speed (turn rate g tan(bank) / V); "
           "give operating.turn_rate_deg_s for a turn in hover");
    f.turn_rate = p.gravity * std::tan(o.bank_angle_deg * deg) / vh;
  } else {
    f.turn_rate = o.turn_rate_deg_s * deg;
  }
  if (is_set(o.power_available_W)) p.power_available = o.power_available_W;
  p.transmission_efficiency = c.aircraft.transmission_efficiency;
  if (o.shaft_angle_deg != 0.0)
    fail("operating.shaft_angle_deg", text(o.shaft_angle_deg),
         "a free-flight case's shaft angles come from rotors[i].installation and the trimmed "
         "attitude: leave operating.shaft_angle_deg at 0");
  p.settings = models.trim.settings;
  return p;
}

solvers::AircraftSolution solve_aircraft_case(const Case& c, bool trim, const Monitor& monitor) {
  return solvers::solve_aircraft(aircraft_problem(c), trim, monitor);
}

}  // namespace rotorcraft::io
