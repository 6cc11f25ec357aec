#include "core/io/case_modes.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "base/error.hpp"

namespace rotorcraft::io {

constexpr double deg = std::numbers::pi / 180.0;

double case_rotor_speed(const Case& c) {
  const auto& r = c.rotor;
  if (is_set(r.omega)) return r.omega;
  if (is_set(r.rpm)) return r.rpm * 2.0 * std::numbers::pi / 60.0;
  return r.tip_speed / r.radius;
}

structure::BladeStructure blade_structure(const Case& c) {
  const auto& s = c.rotor.blade.structure;
  require(s.given(), "rotor.blade.structure", "(not given)",
          "a structural section table {r_over_R, mass_per_length, EI_flap, EI_lag, GJ, ...} "
          "for the elastic blade");
  const double R = c.rotor.radius;
  const auto& bl = c.rotor.blade;
  structure::BladeStructure b;
  b.radius = R;
  b.structural_damping = s.structural_damping;
  const std::size_t n = s.r_over_R.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = s.r_over_R[i];
    b.sections.r.push_back(x * R);
    b.sections.mass.push_back(s.mass_per_length[i]);
    b.sections.EI_flap.push_back(s.EI_flap[i]);
    b.sections.EI_lag.push_back(s.EI_lag[i]);
    b.sections.GJ.push_back(s.GJ[i]);
    // Without polar inertia the torsion modes are not available; a placeholder keeps the table
    // valid for bending (case_modes does not compute torsion then).
    const double cg = s.cg_offset.empty() ? 0.0 : s.cg_offset[i];
    b.sections.I_theta.push_back(s.polar_inertia.empty() ? 1.0 + s.mass_per_length[i] * cg * cg
                                                         : s.polar_inertia[i]);
    if (!s.cg_offset.empty()) b.sections.cg.push_back(cg);
    const double twist_deg = bl.twist_is_linear ? bl.twist_deg(0.0) * x : bl.twist_deg(x);
    b.sections.twist.push_back(twist_deg * deg);
  }
  return b;
}

structure::BendingModeOptions bending_options(const Case& c, double collective) {
  const auto& h = c.rotor.hub;
  const double R = c.rotor.radius;
  structure::BendingModeOptions o;
  o.collective = collective;
  o.basis_functions = c.rotor.blade.modes.basis_functions;
  switch (h.type) {
    case HubType::articulated:
      // Hinged in flap; in lag only with the lag degree of freedom (rotor.hub.lag), as the
      // rigid blade: without it the blade is held in lag at the lag-hinge offset.
      o.root = structure::RootRestraint::hinged;
      if (!h.lag) o.lag_root = structure::RootRestraint::cantilever;
      o.flap_offset = h.flap_hinge_over_R * R;
      o.lag_offset = h.lag_hinge_over_R * R;
      o.flap_spring = h.flap_spring;
      o.lag_spring = h.lag_spring;
      break;
    case HubType::hingeless:
      o.root = structure::RootRestraint::cantilever;
      o.flap_offset = o.lag_offset = h.flap_hinge_over_R * R;
      break;
    case HubType::gimballed:
    case HubType::teetering:
      o.root = structure::RootRestraint::cantilever;
      o.flap_offset = o.lag_offset = 0.0;
      break;
  }
  return o;
}

structure::TorsionModeOptions torsion_options(const Case& c) {
  const auto& h = c.rotor.hub;
  structure::TorsionModeOptions o;
  o.offset = (is_set(h.pitch_bearing_over_R) ? h.pitch_bearing_over_R : h.flap_hinge_over_R) *
             c.rotor.radius;
  o.control_stiffness = is_set(h.control_stiffness) ? h.control_stiffness : -1.0;
  o.basis_functions = c.rotor.blade.modes.basis_functions;
  return o;
}

CaseModes case_modes(const Case& c, double rotor_speed, double collective) {
  require(c.rotors.empty(), "rotors", std::to_string(c.rotors.size()) + " rotors",
          "the blade modes are those of the case's one rotor: give it under `rotor`");
  CaseModes out;
  out.rotor_speed = std::isnan(rotor_speed) ? case_rotor_speed(c) : rotor_speed;
  const auto& mi = c.rotor.blade.modes;
  out.collective = !std::isnan(collective) ? collective
                   : is_set(mi.collective_deg) ? mi.collective_deg * deg
                                                   : c.controls.collective_deg * deg;
  const structure::BladeStructure b = blade_structure(c);
  const auto& m = c.rotor.blade.modes;
  structure::BendingModes all = structure::bending_modes(b, out.rotor_speed, bending_options(c, out.collective));
  const int nb = std::min<int>(m.bending, static_cast<int>(all.omega.size()));
  auto keep = [](Eigen::MatrixXd& x, int n) { x = x.leftCols(n).eval(); };
  all.omega = all.omega.head(nb).eval();
  all.per_rev = all.per_rev.head(nb).eval();
  for (auto* x : {&all.flap, &all.lag, &all.flap_slope, &all.lag_slope, &all.flap_curvature,
                  &all.lag_curvature, &all.coefficients})
    keep(*x, nb);
  out.bending = std::move(all);
  if (m.torsion > 0 && !c.rotor.blade.structure.polar_inertia.empty()) {
    structure::TorsionModes t = structure::torsion_modes(b, torsion_options(c));
    const int nt = std::min<int>(m.torsion, static_cast<int>(t.omega.size()));
    t.omega = t.omega.head(nt).eval();
    keep(t.theta, nt);
    keep(t.coefficients, nt);
    out.torsion = std::move(t);
  }
  return out;
}

}  // namespace rotorcraft::io
