#pragma once
// What the rotor solution needs from a blade, rigid (rigid_blade.hpp) or elastic
// (elastic_blade.hpp): a dynamic component for the periodic solvers, plus the flight condition,
// the motion at an azimuth, the section loads and the root loads.
//
// Model and state are separate: the blade component is the immutable model; the flight
// condition, controls and inflow it is flown at are a BladeCondition value, and the forcing,
// section and root loads are pure functions of (model, condition, psi, motion) with a caller's
// workspace. set_condition() stores one condition for the dynamic interface's forcing (the
// periodic solvers see a DynamicComponent with no inputs): a thin convenience, the only
// mutation, not to be called while another thread evaluates the same component.
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "core/aero/section_aero.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/dynamics/dynamic_component.hpp"

namespace rotorcraft::rotor {

// Periodic hub motion from the airframe's elastic vibration (seed Part II section 2.1 and Fig. 1):
// harmonics n at multiples of the blade number, so that every blade sees the same motion at its
// own azimuth, Re(X_n e^{i n psi}). Components in the rotor's analysis shaft axes (x aft, y toward
// psi = 90 deg, z up): the linear displacement / R, the angular displacement (rad) about x, y, z,
// and the mast-bending cyclic pitch increments Delta theta_1c, Delta theta_1s (rad: the seed's
// Delta theta_mast = -sum q_s (K_MC cos psi_m + K_MS sin psi_m), section 1.2). The rotor sees the
// velocities and accelerations (d/dpsi); as the seed says (section 2.1), the linear displacement
// itself does not enter the rotor analysis.
struct HubVibration {
  static constexpr int components = 8;
  using Amplitude = Eigen::Matrix<std::complex<double>, components, 1>;
  using Real = Eigen::Matrix<double, components, 1>;
  std::vector<int> harmonics;
  std::vector<Amplitude> amplitude;  // one per harmonic
  struct At {
    Real x = Real::Zero(), x_dot = Real::Zero(), x_ddot = Real::Zero();
  };
  At at(double psi) const {
    At a;
    for (std::size_t h = 0; h < harmonics.size(); ++h) {
      const double n = harmonics[h];
      const std::complex<double> e = std::polar(1.0, n * psi), ie(0.0, n);
      for (int k = 0; k < components; ++k) {
        const std::complex<double> z = amplitude[h][k] * e;
        a.x[k] += z.real();
        a.x_dot[k] += (ie * z).real();
        a.x_ddot[k] -= n * n * z.real();
      }
    }
    return a;
  }
};

struct FlightCondition {
  double mu_x = 0;   // in-plane wind component along shaft x (aft), / Omega R
  double mu_y = 0;   // lateral (kept zero in wind-tunnel cases)
  double mu_z = 0;   // axial component, positive down through the disk (climb)
  double shaft_angle = 0;  // rad, positive aft tilt (gravity's direction in shaft axes)
  // Steady angular velocity of the shaft / Omega, rotor-frame shaft axes (x aft, y toward
  // psi = 90 deg): the gyroscopic acceleration 2 Omega r (w_x cos psi + w_y sin psi) up of a
  // blade point and its velocity r (w_x sin psi - w_y cos psi) up.
  double hub_rate_x = 0, hub_rate_y = 0;
  // The shaft's angular velocity about itself / Omega: a rotor-speed change (the drive train's
  // degree of freedom, seed Part II section 1.3; a support's yaw in the stability analysis).
  // The blades then turn at Omega (1 + hub_rate_z): their speed through the air, their
  // centrifugal forces (1 + 2 hub_rate_z) and Coriolis forces (1 + hub_rate_z) change.
  double hub_rate_z = 0;
  // Hub acceleration (the linearisation's hub-motion inputs, seed Part II section 3.3; zero in a
  // steady solution): linear acceleration / (Omega^2 R) in shaft axes, and angular acceleration
  // / Omega^2 about the shaft axes. In the blade's frame they are inertial body forces, -a per
  // unit mass for the linear part (like gravity) and -alpha'' x r for the angular part.
  double hub_accel_x = 0, hub_accel_y = 0, hub_accel_z = 0;
  double hub_angular_accel_x = 0, hub_angular_accel_y = 0, hub_angular_accel_z = 0;
  // The airframe's vibratory hub motion (null: none), added to the steady terms above.
  std::shared_ptr<const HubVibration> vibration;
  HubVibration::At vibration_at(double psi) const {
    return vibration ? vibration->at(psi) : HubVibration::At{};
  }
  double gyroscopic(double psi) const {
    double wx = hub_rate_x, wy = hub_rate_y;
    if (vibration) {
      const auto v = vibration->at(psi);
      wx += v.x_dot[3];
      wy += v.x_dot[4];
    }
    return 2.0 * (wx * std::cos(psi) + wy * std::sin(psi));
  }
  double hub_velocity(double psi) const {
    double wx = hub_rate_x, wy = hub_rate_y;
    if (vibration) {
      const auto v = vibration->at(psi);
      wx += v.x_dot[3];
      wy += v.x_dot[4];
    }
    return wx * std::sin(psi) - wy * std::cos(psi);
  }
  // The upward acceleration per unit radius of a blade point r e_r from the shaft's angular
  // motion: the gyroscopic 2 alpha' x (Omega x r) plus alpha'' x r (its z component).
  double out_of_plane_acceleration(double psi) const {
    double ax = hub_angular_accel_x, ay = hub_angular_accel_y;
    if (vibration) {
      const auto v = vibration->at(psi);
      ax += v.x_ddot[3];
      ay += v.x_ddot[4];
    }
    return gyroscopic(psi) + ax * std::sin(psi) - ay * std::cos(psi);
  }
  // The rotor-speed change / Omega: hub_rate_z and the airframe vibration's yaw rate.
  double spin_rate(double psi) const {
    return hub_rate_z + (vibration ? vibration->at(psi).x_dot[5] : 0.0);
  }
  // The shaft's angular acceleration about itself / Omega^2.
  double yaw_acceleration(double psi) const {
    return hub_angular_accel_z + (vibration ? vibration->at(psi).x_ddot[5] : 0.0);
  }
  // The hub's linear acceleration in the rotating frame (e_r, e_t toward the rotation, e_z up).
  Eigen::Vector3d hub_acceleration(double psi) const {
    double ax = hub_accel_x, ay = hub_accel_y, az = hub_accel_z;
    if (vibration) {
      const auto v = vibration->at(psi);
      ax += v.x_ddot[0];
      ay += v.x_ddot[1];
      az += v.x_ddot[2];
    }
    const double c = std::cos(psi), s = std::sin(psi);
    return {ax * c + ay * s, -ax * s + ay * c, az};
  }
  // The vibratory change of the air's velocity relative to the hub, as the stability
  // linearisation's hub motion (core/stability/blade_linearisation.cpp): W = (mu_x, -mu_y,
  // -mu_z) turned by the shaft's rotation alpha (W - alpha x W) less the hub's velocity. Returns
  // the increments of mu_x, mu_y and of the inflow ratio (down through the disk); zero without
  // vibration. mu_z: the axial flow of the inflow field.
  Eigen::Vector3d vibratory_air(double psi, double mu_z) const {
    if (!vibration) return Eigen::Vector3d::Zero();
    const auto v = vibration->at(psi);
    const Eigen::Vector3d W(mu_x, -mu_y, -mu_z);
    const Eigen::Vector3d alpha(v.x[3], v.x[4], v.x[5]);
    const Eigen::Vector3d d = -alpha.cross(W) - Eigen::Vector3d(v.x_dot[0], v.x_dot[1], v.x_dot[2]);
    return {d.x(), -d.y(), -d.z()};
  }
  // The mast-bending pitch increment of a blade at azimuth psi (rad).
  double mast_pitch(double psi) const {
    if (!vibration) return 0.0;
    const auto v = vibration->at(psi);
    return v.x[6] * std::cos(psi) + v.x[7] * std::sin(psi);
  }
};

struct ControlAngles {
  double theta0 = 0, theta1c = 0, theta1s = 0;  // rad
};

// Inflow field: lambda = mu_z + lambda_i(r, psi), with either the momentum-type linear variation
// lambda_i (1 + kappa_x r cos psi + kappa_y r sin psi) or, when `table` is set, a nonuniform
// distribution tabulated at the model's radial points (rows) and the J solution azimuths
// (columns), interpolated linearly and periodically in psi (wake-induced inflow).
//
// A perturbation delta_u + delta_x r cos psi + delta_y r sin psi is added to either: the
// dynamic-inflow states of the stability analysis (seed Part II section 3.1), zero otherwise.
struct InflowField {
  double mu_z = 0, lambda_i = 0, kappa_x = 0, kappa_y = 0;
  double delta_u = 0, delta_x = 0, delta_y = 0;
  std::shared_ptr<const Eigen::MatrixXd> table;
  double induced(int point, double r, double psi) const {
    const double steady = steady_induced(point, r, psi);
    // The periodic solution's hot loop: no trigonometry for an absent perturbation.
    if (delta_x == 0.0 && delta_y == 0.0) return steady + delta_u;
    return steady + delta_u + r * (delta_x * std::cos(psi) + delta_y * std::sin(psi));
  }
  double steady_induced(int point, double r, double psi) const {
    if (!table) return lambda_i * (1.0 + kappa_x * r * std::cos(psi) + kappa_y * r * std::sin(psi));
    const int J = static_cast<int>(table->cols());
    const double x = psi / (2.0 * std::numbers::pi) * J;
    const double f = std::floor(x);
    const double w = x - f;
    const int j0 = ((static_cast<int>(f) % J) + J) % J, j1 = (j0 + 1) % J;
    return (1.0 - w) * (*table)(point, j0) + w * (*table)(point, j1);
  }
};

// Blade motion at one azimuth (total flap angle, including a gimbal's precone).
struct BladeMotion {
  double beta = 0, beta_dot = 0, beta_ddot = 0;
  double zeta = 0, zeta_dot = 0, zeta_ddot = 0;
  // Elastic blade: the modal amplitudes and their rates (empty for the rigid blade); beta is
  // then the equivalent flap angle, the tip deflection over the arm from the flap root.
  Eigen::VectorXd q, q_dot, q_ddot;
};

// Force and moment the blade exerts on the hub, in shaft axes (coefficient units before the
// 1/pi of rotor coefficients): force / (rho (Omega R)^2 R^2), moment / (rho (Omega R)^2 R^3).
struct RootLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_moment = Eigen::Vector3d::Zero();  // aerodynamic part only
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero();   // aerodynamic part only
};

struct SectionVelocity {
  double u_T = 0, u_P = 0, u_R = 0, theta = 0, lambda = 0, lambda_i = 0;
};

// The section-aerodynamics options of a rotor model (both blade models use them).
inline aero::SectionOptions section_options(const RotorModel& m) {
  aero::SectionOptions o;
  o.tip_mach = m.tip_mach;
  o.yawed_flow = m.yawed_flow;
  o.radial_drag = m.radial_drag;
  o.linear = m.section_model == rotor::SectionModel::linear;
  o.linear_lift_slope = m.linear_lift_slope;
  o.linear_drag = m.linear_drag;
  return o;
}

// Root loads of one blade from rotating-hub components (e_r, e_t, e_z at azimuth psi) to shaft
// axes.
inline RootLoads to_shaft_axes(double psi, const Eigen::Vector3d& force,
                               const Eigen::Vector3d& moment,
                               const Eigen::Vector3d& aero_moment,
                               const Eigen::Vector3d& aero_force) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  RootLoads out;
  out.force = R * force;
  out.moment = R * moment;
  out.aero_moment = R * aero_moment;
  out.aero_force = R * aero_force;
  return out;
}

// The inputs a blade is flown at: what BladeComponent::set_condition used to mutate.
struct BladeCondition {
  FlightCondition flight;
  ControlAngles controls;
  InflowField inflow;
};

class BladeComponent : public dynamics::DynamicComponent {
 public:
  using DynamicComponent::forcing;

  // The stored condition the dynamic interface's forcing reads (convenience; see above).
  void set_condition(const FlightCondition& flight, const ControlAngles& controls,
                     const InflowField& inflow) {
    condition_ = {flight, controls, inflow};
  }
  void set_condition(const BladeCondition& condition) { condition_ = condition; }
  const BladeCondition& condition() const { return condition_; }
  const InflowField& inflow() const { return condition_.inflow; }
  const FlightCondition& flight() const { return condition_.flight; }
  const ControlAngles& controls() const { return condition_.controls; }

  // The generalised forces g(psi, q, q') at condition c: a pure function of the model, c and the
  // motion, with the caller's workspace (from make_workspace()). Must not allocate.
  virtual void forcing(const BladeCondition& c, double psi, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& q_dot, dynamics::Workspace& w,
                       Eigen::VectorXd& g) const = 0;
  // The dynamic interface: the forcing at the stored condition (blades have no states, x empty).
  void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
               const Eigen::VectorXd& /*x*/, dynamics::Workspace& w,
               Eigen::VectorXd& g) const final {
    forcing(condition_, psi, q, q_dot, w, g);
  }

  // Motion from the degrees of freedom.
  virtual BladeMotion motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                             const Eigen::VectorXd& q_ddot) const = 0;
  // Section loads at every radial point of the model (vel: the velocities, when wanted), at
  // condition c; the overload without c reads the stored condition.
  virtual void sections(const BladeCondition& c, double psi, const BladeMotion& m,
                        std::vector<aero::SectionLoads>& loads,
                        std::vector<SectionVelocity>* vel = nullptr) const = 0;
  void sections(double psi, const BladeMotion& m, std::vector<aero::SectionLoads>& loads,
                std::vector<SectionVelocity>* vel = nullptr) const {
    sections(condition_, psi, m, loads, vel);
  }
  virtual RootLoads root_loads(const BladeCondition& c, double psi, const BladeMotion& m,
                               const std::vector<aero::SectionLoads>& loads) const = 0;
  RootLoads root_loads(double psi, const BladeMotion& m,
                       const std::vector<aero::SectionLoads>& loads) const {
    return root_loads(condition_, psi, m, loads);
  }
  // The flap angle (tip-path plane) as a combination of the degrees of freedom: beta = c . q
  // (plus the precone a gimbal or teeter hub carries).
  virtual Eigen::VectorXd flap_combination() const = 0;
  // The flap angle the degrees of freedom do not carry (precone), added to c . q.
  virtual double flap_offset() const = 0;

 private:
  BladeCondition condition_;
};

}  // namespace rotorcraft::rotor
