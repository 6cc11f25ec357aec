// The rotor model from the case (translation boundary): SI and degrees to the seed's
// normalisation (core/rotor/rotor_model.hpp), Gauss points on the span, the airfoil tables at
// the points, and the flap (and lag) inertia from the Lock number, the mass per length or the
// structural section table.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "base/error.hpp"
#include "core/io/case_models.hpp"
#include "base/gauss_legendre.hpp"

namespace rotorcraft::io {
namespace {

// Offset / R of the flap root: the hinge, or the centre for a gimballed or teetering hub.
double flap_root(const Hub& hub) {
  const bool at_center = hub.type == HubType::gimballed || hub.type == HubType::teetering;
  return at_center ? 0.0 : hub.flap_hinge_over_R;
}

constexpr double deg = std::numbers::pi / 180.0;

// Integrals of the mass distribution m*(r) outboard of a hinge at e, by Gauss quadrature on the
// table segments (exact for the piecewise-linear m* times polynomials of degree <= 3). A station
// given twice (a step of the structural table) is one break.
void mass_integrals(const RadialTable& m_per_length, double scale, double e, rotor::HingeDof& dof) {
  std::vector<double> breaks{e};
  for (double r : m_per_length.r_over_R)
    if (r > e && r < 1.0 && r > breaks.back()) breaks.push_back(r);
  breaks.push_back(1.0);
  dof.inertia = dof.first_moment = dof.mass = 0.0;
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const auto q = numerics::gauss_legendre(4, breaks[s], breaks[s + 1]);
    for (std::size_t i = 0; i < q.nodes.size(); ++i) {
      const double r = q.nodes[i], m = m_per_length(r) * scale, w = q.weights[i];
      dof.mass += w * m;
      dof.first_moment += w * m * (r - e);
      dof.inertia += w * m * (r - e) * (r - e);
    }
  }
}

double mean_chord_over_R(const Rotor& r) {
  // Mean chord over the whole radius (the seed's c_m, sigma = N c_m / (pi R)).
  const auto q = numerics::gauss_legendre(24, 0.0, 1.0);
  double s = 0;
  for (std::size_t i = 0; i < q.nodes.size(); ++i) s += q.weights[i] * r.blade.chord(q.nodes[i]);
  return s / r.radius;
}

// Uniform blade from the hinge to the tip with the given inertia about the hinge.
void uniform_blade(double inertia, double e, rotor::HingeDof& dof) {
  const double l = 1.0 - e;
  const double m = 3.0 * inertia / (l * l * l);
  dof.inertia = inertia;
  dof.first_moment = m * l * l / 2.0;
  dof.mass = m * l;
}

}  // namespace

rotor::RotorModel rotor_model(const Case& c) {
  const Rotor& ro = c.rotor;
  const Blade& bl = ro.blade;
  rotor::RotorModel m;
  m.name = c.name;
  m.blades = ro.blades;
  m.rotation = ro.rotation;
  m.hub_type = ro.hub.type;
  m.radius = ro.radius;
  m.density = c.environment.density;
  m.speed_of_sound = c.environment.speed_of_sound;
  m.gravity = c.environment.gravity;
  if (is_set(ro.omega)) m.omega = ro.omega;
  else if (is_set(ro.rpm)) m.omega = ro.rpm * 2.0 * std::numbers::pi / 60.0;
  else m.omega = ro.tip_speed / ro.radius;
  m.tip_speed = m.omega * m.radius;
  m.tip_mach = m.tip_speed / m.speed_of_sound;
  m.root_cutout = bl.root_cutout_over_R;
  m.tip_loss = bl.tip_loss;
  m.precone = ro.hub.precone_deg * deg;
  m.pitch_flap = std::tan(ro.hub.delta3_deg * deg);
  m.yawed_flow = bl.yawed_flow;
  m.radial_drag = bl.radial_drag;
  m.lock_lift_slope = bl.lock_lift_slope;
  m.section_model = bl.section_model;
  m.linear_lift_slope = bl.linear_lift_slope;
  m.linear_drag = bl.linear_drag;

  m.c_mean = mean_chord_over_R(c.rotor);
  m.sigma = m.blades * m.c_mean / std::numbers::pi;

  // Airfoil stations.
  for (const auto& st : bl.airfoils) {
    m.airfoils.push_back(std::make_shared<const airfoil::AirfoilTable>(st.table));
    m.airfoil_r.push_back(st.r_over_R);
  }

  // Radial points: Gauss-Legendre on the lifting span [cut-out, B] and on [B, 1].
  auto add_points = [&](int n, double a, double b, bool lifting) {
    if (n <= 0 || b <= a) return;
    const auto q = numerics::gauss_legendre(n, a, b);
    for (std::size_t i = 0; i < q.nodes.size(); ++i) {
      rotor::RadialPoint p;
      p.r = q.nodes[i];
      p.weight = q.weights[i];
      p.chord = bl.chord(p.r) / ro.radius;
      const double twist_deg = bl.twist_is_linear ? bl.twist_deg(0.0) * p.r : bl.twist_deg(p.r);
      p.twist = twist_deg * deg;
      p.zero_lift = bl.zero_lift_pitch_deg(p.r) * deg;
      p.x_A = bl.x_A_over_chord(p.r) * p.chord;
      p.tip_relief = bl.tip_relief(p.r);
      p.lifting = lifting;
      m.points.push_back(p);
    }
  };
  add_points(c.solution.radial_points, m.root_cutout, m.tip_loss, true);
  add_points(c.solution.tip_points, m.tip_loss, 1.0, false);
  // Point tables into the shared airfoil tables (none needed by the linear section model).
  for (auto& p : m.points) {
    if (m.airfoils.empty()) break;
    const auto& rs = m.airfoil_r;
    const auto it = std::upper_bound(rs.begin(), rs.end(), p.r);
    if (it == rs.begin()) {
      p.airfoil.inner = m.airfoils.front().get();
    } else if (it == rs.end()) {
      p.airfoil.inner = m.airfoils.back().get();
    } else {
      const std::size_t k = static_cast<std::size_t>(it - rs.begin());
      p.airfoil.inner = m.airfoils[k - 1].get();
      p.airfoil.outer = m.airfoils[k].get();
      p.airfoil.w = (p.r - rs[k - 1]) / (rs[k] - rs[k - 1]);
    }
  }

  // Inertia: from the mass distribution or from the Lock number (uniform blade outboard of
  // the hinge, which gives nu^2 = 1 + 1.5 e / (1 - e)).
  const double rho_R2 = m.density * ro.radius * ro.radius;   // mass per length unit
  const double rho_R5 = rho_R2 * std::pow(ro.radius, 3);     // inertia unit
  const Hub& hub = ro.hub;
  const RadialTable structure_mass{bl.structure.r_over_R, bl.structure.mass_per_length};
  m.flap.e = flap_root(hub);
  m.lag.e = hub.lag_hinge_over_R;
  if (is_set(bl.lock_number)) {
    m.lock_number = bl.lock_number;
    const double inertia = m.lock_lift_slope * m.c_mean / m.lock_number;
    uniform_blade(inertia, m.flap.e, m.flap);
    // Same uniform mass per length for the lag hinge.
    const double mpl = 3.0 * inertia / std::pow(1.0 - m.flap.e, 3);
    const double l = 1.0 - m.lag.e;
    m.lag.mass = mpl * l;
    m.lag.first_moment = mpl * l * l / 2.0;
    m.lag.inertia = mpl * l * l * l / 3.0;
  } else {
    // The mass per length given for the rigid blade, or the structural section table's.
    const RadialTable& mass = bl.structure.given() && !bl.mass_per_length.given()
                                  ? structure_mass
                                  : bl.mass_per_length;
    mass_integrals(mass, 1.0 / rho_R2, m.flap.e, m.flap);
    mass_integrals(mass, 1.0 / rho_R2, m.lag.e, m.lag);
    m.lock_number = m.lock_lift_slope * m.c_mean / m.flap.inertia;
  }

  // Flap frequency: centrifugal stiffening plus the hinge (or gimbal / teeter) spring.
  const double omega2 = m.omega * m.omega;
  const double flap_I = m.flap.inertia * rho_R5;
  const double centrifugal = 1.0 + m.flap.e * m.flap.first_moment / m.flap.inertia;
  if (is_set(hub.flap_frequency_per_rev)) {
    m.flap.nu2 = hub.flap_frequency_per_rev * hub.flap_frequency_per_rev;
    m.flap.spring = m.flap.nu2 - centrifugal;
  } else {
    double k = hub.flap_spring;
    // Gimbal: the spring acts on N I / 2 about each axis; teeter: on 2 I (seed Part II 2.1).
    if (hub.type == HubType::gimballed) k = 2.0 * k / m.blades;
    if (hub.type == HubType::teetering) k = 0.5 * k;
    m.flap.spring = k / (flap_I * omega2);
    m.flap.nu2 = centrifugal + m.flap.spring;
  }

  m.has_lag = hub.lag;
  if (m.has_lag) {
    const double lag_I = m.lag.inertia * rho_R5;
    const double lag_centrifugal = m.lag.e * m.lag.first_moment / m.lag.inertia;
    if (is_set(hub.lag_frequency_per_rev)) {
      m.lag.nu2 = hub.lag_frequency_per_rev * hub.lag_frequency_per_rev;
      m.lag.spring = m.lag.nu2 - lag_centrifugal;
    } else {
      m.lag.spring = hub.lag_spring / (lag_I * omega2);
      m.lag.nu2 = lag_centrifugal + m.lag.spring;
    }
    m.lag.damper = hub.lag_damper / (lag_I * m.omega);
    require(m.lag.nu2 > 1e-6, "rotor.hub.lag_hinge_over_R", hub.lag_hinge_over_R,
            "the lag degree of freedom needs a restoring moment: a lag hinge offset > 0, a lag "
            "spring or a lag frequency");
  }
  require(m.flap.nu2 > 0.0, "rotor.hub.flap_frequency_per_rev", std::sqrt(std::abs(m.flap.nu2)),
          "the flap frequency must be > 0");
  return m;
}

void check_blade_inertia(const Rotor& r, const Environment& environment,
                         const std::string& key) {
  const Blade& bl = r.blade;
  const bool has_lock = is_set(bl.lock_number), has_mass = bl.mass_per_length.given();
  if (!bl.structure.given() || (!has_lock && !has_mass)) return;
  const double rho_R2 = environment.density * r.radius * r.radius;
  const double e = flap_root(r.hub);
  rotor::HingeDof table, given;
  mass_integrals(RadialTable{bl.structure.r_over_R, bl.structure.mass_per_length}, 1.0 / rho_R2,
                 e, table);
  const double lock_of_table = bl.lock_lift_slope * mean_chord_over_R(r) / table.inertia;
  auto differ = [](double a, double b) { return !(std::abs(a - b) <= 1e-6 * std::abs(b)); };
  const std::string k = key + ".blade.";
  if (has_lock) {
    require(!differ(bl.lock_number, lock_of_table), k + "lock_number", bl.lock_number,
            "with " + k + "structure the blade inertia comes from its mass_per_length (Lock "
            "number " + to_text(lock_of_table) + "): leave lock_number out, or give that value");
    return;
  }
  mass_integrals(bl.mass_per_length, 1.0 / rho_R2, e, given);
  require(!differ(given.inertia, table.inertia) && !differ(given.mass, table.mass),
          k + "mass_per_length", "a different mass distribution",
          "with " + k + "structure the blade inertia comes from its mass_per_length (flap "
          "inertia " + to_text(table.inertia * rho_R2 * std::pow(r.radius, 3)) +
              " kg m^2, mass " + to_text(table.mass * rho_R2 * r.radius) +
              " kg): leave " + k + "mass_per_length out, or give the same distribution");
}

rotor::RotorModel build_rotor_model(const Case& c) {
  validate(c);
  return rotor_model(c);
}

}  // namespace rotorcraft::io
