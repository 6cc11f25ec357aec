#include "core/aero/section_aero.hpp"

#include <algorithm>
#include <cmath>

namespace rotorcraft::aero {

SectionLoads section_loads(const RadialPoint& p, const SectionOptions& o, double theta,
                           double u_T, double u_P, double u_R) {
  SectionLoads s;
  if (o.linear) {
    const double th = theta + p.zero_lift;
    const double q = 0.5 * p.chord;
    s.lift = p.lifting ? q * o.linear_lift_slope * (u_T * u_T * th - u_P * u_T) : 0.0;
    s.drag = q * o.linear_drag * u_T * u_T;
    s.fz = s.lift;
    s.fx = (u_T != 0.0 ? s.lift * u_P / u_T : 0.0) + s.drag;
    s.fr = o.radial_drag ? q * o.linear_drag * u_T * u_R : 0.0;
    s.moment = -p.x_A * s.lift;
    const double u2 = u_T * u_T;
    s.alpha = u_T != 0.0 ? th - u_P / u_T : 0.0;
    s.mach = o.tip_mach * std::sqrt(u2 + u_P * u_P) * p.tip_relief;
    s.cl = u2 > 0 ? s.lift / (q * u2) : 0.0;
    s.cd = o.linear_drag;
    return s;
  }
  const double U2 = u_T * u_T + u_P * u_P;
  const double U = std::sqrt(U2);
  if (U <= 1e-12) return s;  // no air speed in the section plane: no loads
  const double phi = std::atan2(u_P, u_T);
  double alpha = theta + p.zero_lift - phi;
  alpha = std::remainder(alpha, 2.0 * M_PI);  // into [-pi, pi]
  s.alpha = alpha;
  s.mach = o.tip_mach * U * p.tip_relief;
  double cos2 = 1.0, cosL = 1.0;
  if (o.yawed_flow) {
    cos2 = std::max(U2 / (U2 + u_R * u_R), o.min_cos2_yaw);
    cosL = std::sqrt(cos2);
  }
  if (o.yawed_flow && cos2 < 1.0) {
    const auto a2 = p.airfoil.evaluate(alpha * cos2, s.mach);
    const auto a1 = p.airfoil.evaluate(alpha * cosL, s.mach);
    s.cl = a2.cl / cos2;
    s.cm = a2.cm;
    s.cd = a1.cd / cosL;
  } else {
    const auto a = p.airfoil.evaluate(alpha, s.mach);
    s.cl = a.cl;
    s.cd = a.cd;
    s.cm = a.cm;
  }
  if (!p.lifting) {
    s.cl = 0.0;  // tip loss: drag but no lift outboard of B R
    s.cm = 0.0;
  }
  const double q = 0.5 * U2 * p.chord;
  s.lift = q * s.cl;
  s.drag = q * s.cd;
  s.moment = -p.x_A * s.lift + q * p.chord * s.cm;
  s.fz = (s.lift * u_T - s.drag * u_P) / U;
  s.fx = (s.lift * u_P + s.drag * u_T) / U;
  s.fr = o.radial_drag ? (u_R / U) * s.drag : 0.0;
  return s;
}

}  // namespace rotorcraft::aero
