#pragma once
// The airframe's aerodynamic components as analysis data (seed Part II section 1.2): tables of
// force or moment over dynamic pressure against the component's angle of attack or sideslip,
// turned into body-axes loads at the c.g. from the air's velocity at the component. Body axes F:
// x forward, y right, z down, origin at the c.g. (SI units here: the aircraft equations are
// dimensional, docs/theory/aircraft.md).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rotorcraft::aircraft {

// Linear interpolation in a table against an increasing angle (rad), the end values held
// beyond the ends (documented: a table should cover the angles the flight reaches).
struct AngleTable {
  std::vector<double> angle;  // rad, increasing
  std::vector<double> value;
  bool empty() const { return angle.empty(); }
  double operator()(double a) const;
};

struct Loads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, body axes
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m, body axes, about the c.g.
  Loads& operator+=(const Loads& o) {
    force += o.force;
    moment += o.moment;
    return *this;
  }
};

// The air's state at a component: its velocity relative to the air in body axes (m/s), and the
// angles and dynamic pressure derived from it.
struct LocalFlow {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double alpha = 0, beta = 0, q = 0;  // rad, rad, Pa
  double wake_mean_square = 0;        // m^2/s^2: the wake's velocity fluctuation sigma^2
};
// The flow at a component from its mean velocity relative to the air and the mean square of the
// rotor wake's time-varying velocity there, which raises the mean dynamic pressure (seed Part
// II section 1.2): q = 1/2 rho (u^2 + v^2 + w^2 + sigma^2).
LocalFlow local_flow(const Eigen::Vector3d& velocity, double density,
                     double wake_mean_square = 0.0);

// Body-axes force of wind-axes drag D, side force Y (right) and lift L (up) at (alpha, beta).
Eigen::Vector3d wind_to_body(double alpha, double beta, double drag, double side, double lift);

struct WingBody {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m from the c.g.
  AngleTable lift, drag, pitch_moment;                 // over alpha
  AngleTable side_force, roll_moment, yaw_moment;      // over beta
  double lift_per_flaperon = 0, drag_per_flaperon = 0, pitch_per_flaperon = 0;  // per rad
  double roll_per_aileron = 0;
  std::vector<double> interference;  // K per rotor
};

// A horizontal (lift up) or vertical (lift to the right) tail surface.
struct Tail {
  bool vertical = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double incidence = 0;        // rad
  AngleTable lift, drag;       // over the surface's angle
  double lift_per_control = 0; // per rad of elevator / rudder
  double downwash_factor = 0;  // epsilon = factor x alpha_WB (sigma = factor x beta_WB)
  std::vector<double> interference;
};

struct AirframeControls {
  double flaperon = 0, elevator = 0, aileron = 0, rudder = 0;  // rad
};

struct ComponentLoads {
  std::string name;
  LocalFlow flow;
  Loads loads;
};

// The loads of the wing-body and of a tail from their local flows (the flow at the tail also
// needs the wing-body's angles for the downwash and sidewash).
ComponentLoads wing_body_loads(const WingBody& wb, const LocalFlow& flow,
                               const AirframeControls& c);
ComponentLoads tail_loads(const Tail& t, const LocalFlow& flow, const LocalFlow& wing_body_flow,
                          const AirframeControls& c);

}  // namespace rotorcraft::aircraft
