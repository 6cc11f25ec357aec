#pragma once
// The aircraft and its free-flight trim (seed Part II sections 1.1, 1.2 and 2.3): rotors at their
// hubs with their shaft orientations, the airframe's aerodynamic components with the rotors'
// interference, the pilot's control mixing v = T_C v_p + v_0, and the six equilibrium
// equations of steady flight (level, climb or descent, sideslip, coordinated turn) solved for
// the four pilot controls and the pitch and roll attitudes by the modified Newton-Raphson of
// the generic trim (core/solvers/trim_problem.hpp); a power-limited condition adds the
// flight-path angle as a variable. The equations are dimensional (N, N m) in body axes F at the
// c.g. (x forward, y right, z down); residuals are scaled by the seed's criteria, C_F/sigma <
// eps C_W/sigma and C_M/sigma < eps 0.05 C_W/sigma, i.e. F / W and M / (0.05 W R).
// Derivations: docs/theory/aircraft.md.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/aircraft/airframe.hpp"
#include "core/aircraft/airframe_modes.hpp"
#include "core/aircraft/control_mixing.hpp"
#include "core/common/interrupt.hpp"
#include "core/solvers/rotor_problem.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/solvers/trim_problem.hpp"

namespace rotorcraft::solvers {

using aircraft::AirframeControls;
using aircraft::ComponentLoads;
using aircraft::Loads;
using aircraft::Tail;
using aircraft::WingBody;

// Rotation from body axes F to a rotor's shaft axes S (x aft, y right, z up along the shaft at
// zero tilt and cant): rows are the shaft axes in body components. tilt > 0 leans the shaft's
// top aft, cant > 0 to the right (cant 90 deg: the thrust to the right, a tail rotor).
Eigen::Matrix3d shaft_from_body(double tilt, double cant);

// Earth-to-body rotation with zero yaw (seed: the trim Euler angles, pitch then roll).
Eigen::Matrix3d body_from_earth(double pitch, double roll);

struct AircraftRotor {
  std::string name;
  RotorProblem problem;
  Eigen::Vector3d hub = Eigen::Vector3d::Zero();  // m from the c.g., body axes
  Eigen::Matrix3d shaft_from_body = Eigen::Matrix3d::Identity();
  double radius = 1, omega = 1;  // m, rad/s
  double mirror = 1;             // -1 for a clockwise rotor (its analysis frame is mirrored)
  // K_ij of each rotor j's mean induced velocity at this hub (empty: no interference).
  std::vector<double> interference;
  // The airframe's vibratory hub motion fed back into this rotor (seed section 2.1, Fig. 1).
  rotor::VibrationFeedback vibration_feedback = rotor::VibrationFeedback::none;
  double azimuth_offset = 0;  // rad: the reference blade's azimuth at t = 0 (psi = Omega t + it)
};

struct FlightState {
  double speed = 0;              // m/s along the flight path
  double flight_path_angle = 0;  // rad, climb positive
  double sideslip = 0;           // rad, the flight path's yaw from the heading (seed psi_FP)
  double turn_rate = 0;          // rad/s, the Euler yaw rate, right positive
};

struct AircraftProblem {
  std::string name = "aircraft";
  std::vector<AircraftRotor> rotors;
  bool has_wing_body = false, has_horizontal_tail = false, has_vertical_tail = false;
  WingBody wing_body;
  Tail horizontal_tail, vertical_tail;
  double mass = 0, density = 1.225, gravity = 9.80665;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 (zero: no gyroscopic term)
  // v = T_C v_p + v_0: rows (theta_0, theta_1c, theta_1s) per rotor, then flaperon, elevator,
  // aileron, rudder, throttle; columns collective stick, lateral stick, longitudinal stick,
  // pedal, throttle. Radians (deg per deg).
  Eigen::MatrixXd mixing;
  Eigen::VectorXd controls_centred;
  FlightState flight;
  double power_available = 0;  // W of engine power; > 0: the flight-path angle uses it
  double transmission_efficiency = 1.0;  // rotor shaft power / engine power
  // The airframe's elastic modes (empty: a rigid airframe, no vibration computed).
  std::vector<aircraft::AirframeMode> modes;
  double vibration_tolerance = 1e-6;  // relative change of the modal amplitudes per pass
  int vibration_passes = 50;
  TrimSettings settings;
  double reference_length() const { return rotors.empty() ? 1.0 : rotors.front().radius; }
  double weight() const { return mass * gravity; }
};

// The seed's interference factor C = 1 / max(1, 1 + l), l the distance of `point` from the
// wake's boundary in rotor radii (< 0 inside), the wake a cylinder of the rotor's radius from
// the hub along `wake_direction`; 0 upstream of the disk.
double wake_interference_factor(const Eigen::Vector3d& point, const Eigen::Vector3d& hub,
                                const Eigen::Vector3d& wake_direction, double radius);

struct RotorLoads {
  std::string name;
  Loads loads;                 // on the aircraft, body axes, about the c.g.
  double power = 0;            // W
  double induced_velocity = 0; // m/s, the disk-mean induced velocity (down the shaft)
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // the shaft's thrust direction, body axes
  Eigen::Matrix3d shaft_from_body = Eigen::Matrix3d::Identity();  // R_SF (x aft, y right, z up)
  double mirror = 1;                   // -1: clockwise (its analysis frame has y to the left)
  double force_scale = 0;              // rho pi R^2 (Omega R)^2, N: hub coefficients to SI
  double radius = 0;                   // m
  double omega = 0;                    // rotor speed, rad/s
  double azimuth_offset = 0;           // rad: its azimuth is omega t + this
  // Rotor-rotor interference: the other rotors' induced velocity at this hub (body axes, the
  // air's velocity, m/s), and the induced power it costs at this thrust, T (-v_int . up) (W).
  Eigen::Vector3d interference_velocity = Eigen::Vector3d::Zero();
  double interference_power = 0;
  // Of which the other rotors' vortex wakes at this rotor's blades (W): counted in the rotor
  // solution's own induced power too (its inflow includes them).
  double wake_interference_power = 0;
};

// The airframe's N/rev vibration from one rotor's hub loads (seed section 2.1): at the harmonics
// n of that rotor (multiples of its blade number, > 0; frequency n omega), Re(a e^{i n omega t})
// in the aircraft's time (the rotor's azimuth is omega t + its azimuth offset).
struct VibrationResponse {
  std::string rotor;
  double omega = 0;                 // rad/s
  Eigen::VectorXi harmonics;
  Eigen::MatrixXcd hub_loads;       // harmonics x 6: [F (N), M about the hub (N m)], body axes
  Eigen::MatrixXcd modal;           // harmonics x modes: the modal coordinates from these loads
  std::vector<std::string> points;  // the points of every mode's point_shape, first seen first
  std::vector<Eigen::MatrixXcd> point_acceleration;  // per point: harmonics x 3, m/s^2, body
  // The vibratory hub motion this rotor's solution saw (harmonics x 6, body axes, m and rad;
  // zero with feedback none) and its mast-bending cyclic pitch (harmonics x 2: 1c, 1s, rad).
  Eigen::MatrixXcd hub_motion, mast_pitch;
};

struct AircraftSolution {
  std::string name;
  TrimInfo trim;
  std::vector<RotorSolution> rotors;
  std::vector<RotorLoads> rotor_loads;
  std::vector<ComponentLoads> components;
  Eigen::VectorXd pilot_controls;       // rad: collective, lateral, longitudinal stick, pedal
  Eigen::VectorXd controls;             // rad: v = T_C v_p + v_0
  double pitch = 0, roll = 0;           // rad, the trim Euler angles
  FlightState flight;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // body axes, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // body axes, rad/s
  Eigen::Vector3d gravity_force = Eigen::Vector3d::Zero();     // N, body axes
  Eigen::Vector3d inertial_force = Eigen::Vector3d::Zero();    // -m omega x V
  Eigen::Vector3d inertial_moment = Eigen::Vector3d::Zero();   // -omega x I omega
  Eigen::Vector3d residual_force = Eigen::Vector3d::Zero();    // sum of all: zero at trim
  Eigen::Vector3d residual_moment = Eigen::Vector3d::Zero();
  double power = 0;     // W, sum over the rotors
  double engine_power = 0;  // W: power / the transmission efficiency
  double weight = 0;    // N
  double load_factor = 0;  // |applied non-gravity force| / W
  // With airframe modes: the vibration from each rotor's loads, and the passes of the coupled
  // rotor-airframe iteration of the last evaluation (1 without feedback).
  std::vector<VibrationResponse> vibration;
  int vibration_passes = 0;
  SolverStatus status = SolverStatus::max_iterations;
  std::string message;
};

// A perturbation of the aircraft's motion and inputs about a trim (seed Part II section 2.3: the
// stability and control derivatives by finite perturbations): increments of the aircraft's
// velocity (m/s) and angular velocity (rad/s) in body axes, a uniform gust (the air's velocity,
// body axes, m/s: the aircraft's velocity relative to the air is V - gust), and increments of
// the individual controls v (rad: (theta_0, theta_1c, theta_1s) per rotor, then flaperon,
// elevator, aileron, rudder, throttle; empty: none).
struct MotionPerturbation {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
  Eigen::VectorXd controls;
};

// The aerodynamic loads of one perturbed evaluation, body axes about the c.g. (N, N m): the sum
// of the rotors and the airframe components (no gravity, no inertial terms), each part, and the
// rotors' power (W).
struct PerturbedLoads {
  SolveInfo info;
  Loads total;
  std::vector<Loads> rotors;
  std::vector<ComponentLoads> components;
  double power = 0;
};

// The aircraft at the trim variables x (pilot controls, pitch, roll [, flight-path angle]: a
// converged trim's) with each perturbation: the quasistatic rotors re-solved and their inflow
// iterated (seed section 2.3), warm-started from the unperturbed evaluation, vortex-wake
// geometry held at the unperturbed one's. Perturbations run in parallel (one model per worker).
// A failed unperturbed evaluation gives its status to every result.
std::vector<PerturbedLoads> perturbed_loads(const AircraftProblem& problem,
                                            const Eigen::VectorXd& x,
                                            const std::vector<MotionPerturbation>& perturbations,
                                            const Monitor& monitor = {});

// One aircraft kept warm for a sequence of perturbed evaluations at the trim variables x (the
// full transient of seed section 2.3: the quasistatic rotors re-solved at every step of a
// slowly varying motion, each from the last solution). Not thread-safe: one per thread.
class PerturbationEvaluator {
 public:
  PerturbationEvaluator(const AircraftProblem& problem, const Eigen::VectorXd& x);
  ~PerturbationEvaluator();
  PerturbationEvaluator(const PerturbationEvaluator&) = delete;
  PerturbationEvaluator& operator=(const PerturbationEvaluator&) = delete;
  PerturbedLoads evaluate(const MotionPerturbation& d, const Monitor& monitor = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Trims the aircraft (trimmed = false: one evaluation at the initial controls and attitudes).
// With vortex-wake inflow on any rotor the trim runs in stages as the wind-tunnel trim does
// (uniform, then prescribed, then free), each from the last stage's variables and Jacobian.
AircraftSolution solve_aircraft(const AircraftProblem& problem, bool trimmed,
                                const Monitor& monitor = {});

}  // namespace rotorcraft::solvers
