#include "core/aircraft/airframe.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace rotorcraft::aircraft {

double AngleTable::operator()(double a) const {
  if (angle.empty()) return 0.0;
  if (angle.size() == 1 || a <= angle.front()) return value.front();
  if (a >= angle.back()) return value.back();
  const auto hi = std::upper_bound(angle.begin(), angle.end(), a);
  const std::size_t i = static_cast<std::size_t>(hi - angle.begin()) - 1;
  const double t = (a - angle[i]) / (angle[i + 1] - angle[i]);
  return value[i] + t * (value[i + 1] - value[i]);
}

LocalFlow local_flow(const Eigen::Vector3d& velocity, double density, double wake_mean_square) {
  LocalFlow f;
  f.wake_mean_square = wake_mean_square;
  f.velocity = velocity;
  const double u = velocity.x(), v = velocity.y(), w = velocity.z();
  // alpha = atan(w / u) and beta = asin(v / |V|) (the seed's atan(v / u) is singular in hover,
  // where the wake gives u ~ 0): the same angles for small sideslip.
  f.alpha = std::atan2(w, u);
  const double speed = velocity.norm();
  f.beta = speed > 0 ? std::asin(std::clamp(v / speed, -1.0, 1.0)) : 0.0;
  f.q = 0.5 * density * (speed * speed + wake_mean_square);
  return f;
}

Eigen::Vector3d wind_to_body(double alpha, double beta, double drag, double side, double lift) {
  // Wind axes: x along the velocity relative to the air, z in the plane of symmetry; the force
  // (-D, Y, -L) there, turned to body axes by beta then alpha.
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta),
               sb = std::sin(beta);
  const Eigen::Vector3d fw(-drag, side, -lift);
  Eigen::Matrix3d C;
  C << ca * cb, -ca * sb, -sa,
       sb, cb, 0.0,
       sa * cb, -sa * sb, ca;
  return C * fw;
}

ComponentLoads wing_body_loads(const WingBody& wb, const LocalFlow& flow,
                               const AirframeControls& c) {
  ComponentLoads out;
  out.name = "wing_body";
  out.flow = flow;
  const double q = flow.q, a = flow.alpha, b = flow.beta;
  const double lift = q * (wb.lift(a) + wb.lift_per_flaperon * c.flaperon);
  const double drag = q * (wb.drag(a) + wb.drag_per_flaperon * c.flaperon);
  const double side = q * wb.side_force(b);
  const Eigen::Vector3d F = wind_to_body(a, b, drag, side, lift);
  const Eigen::Vector3d M(q * (wb.roll_moment(b) + wb.roll_per_aileron * c.aileron),
                          q * (wb.pitch_moment(a) + wb.pitch_per_flaperon * c.flaperon),
                          q * wb.yaw_moment(b));
  out.loads.force = F;
  out.loads.moment = M + wb.position.cross(F);
  return out;
}

ComponentLoads tail_loads(const Tail& t, const LocalFlow& flow, const LocalFlow& wing_body_flow,
                          const AirframeControls& c) {
  ComponentLoads out;
  out.name = t.vertical ? "vertical_tail" : "horizontal_tail";
  out.flow = flow;
  const double q = flow.q;
  Eigen::Vector3d F;
  if (t.vertical) {
    // Angle of attack positive with the air from the left; the lift to the right.
    const double sidewash = t.downwash_factor * wing_body_flow.beta;
    const double angle = -(flow.beta - sidewash) + t.incidence;
    const double lift = q * (t.lift(angle) + t.lift_per_control * c.rudder);
    F = wind_to_body(flow.alpha, flow.beta, q * t.drag(angle), lift, 0.0);
  } else {
    const double downwash = t.downwash_factor * wing_body_flow.alpha;
    const double angle = flow.alpha - downwash + t.incidence;
    const double lift = q * (t.lift(angle) + t.lift_per_control * c.elevator);
    F = wind_to_body(flow.alpha, flow.beta, q * t.drag(angle), 0.0, lift);
  }
  out.loads.force = F;
  out.loads.moment = t.position.cross(F);
  return out;
}

}  // namespace rotorcraft::aircraft
