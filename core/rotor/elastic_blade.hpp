#pragma once
// Elastic blade: coupled flap-lag bending in the rotating modes of core/structure/modes.hpp
// (seed Part I sections 2.2 and 2.3; issue 6 groundwork: bending only, no torsion, pitch or
// hub degrees of freedom yet). Degrees of freedom: the modal amplitudes q_k (tip deflection / R
// of mode k). With the rotating modes the structural and centrifugal terms are diagonal:
//     M_k (q_k'' + nu_k^2 q_k) = int (w_k F_z - v_k F_x + 2 m s' v_k) dr - C v_k'(e) zeta'
// (d/dpsi, seed units; the last term the linear lag damper of a lag hinge, zeta = -v'(e))
// nu_k = omega_k / Omega, M_k = int m (w_k^2 + v_k^2) dr / (rho R^3) (the generalised mass in
// the rigid blade's inertia unit rho R^5 / R^2), w_k, v_k the mode's flap (up) and lag (lead)
// deflections per unit q_k, F_z the section lift-direction force and F_x the drag-direction one
// of aero::section_loads. Section velocities to lowest order in the motion, as the rigid blade's
// with (r - e) beta -> w(r) and -(r - e) zeta -> v(r):
//     u_T = r + mu_x sin psi + v',   u_P = lambda + w' + mu_x cos psi dw/dr,
//     theta = theta_0 + theta_tw + theta_1c cos psi + theta_1s sin psi - tan(delta3) dw/dr(e).
// s' = int_e^r (w' w_dot' + v' v_dot') dr is the rate of radial shortening; 2 m s' the Coriolis
// force it produces in the lead direction (the rigid blade's -2 beta beta' in its lag equation).
// Not yet (docs/theory/blade-modes.md): torsion, the pitch and gimbal / teeter degrees of
// freedom, the other second-order terms of the seed's equations, gravity and the lag damper.
#include <Eigen/Core>
#include <vector>

#include "core/rotor/rigid_blade.hpp"
#include "core/structure/modes.hpp"

namespace rotorcraft::rotor {

// The modes at the model's radial points and on a structural grid, in the seed's units.
struct ModalBlade {
  Eigen::VectorXd nu2;       // (omega_k / Omega)^2
  Eigen::VectorXd mass;      // M_k
  Eigen::MatrixXd w, w_slope, v, v_slope;  // (points, modes) at the aerodynamic points, per
                                           // unit q_k; slopes d / d(r / R)
  Eigen::VectorXd root_slope;     // d w_k / d(r / R) at the flap root (pitch-flap coupling)
  Eigen::VectorXd lag_root_slope; // d v_k / d(r / R) at the lag root (the lag damper)
  double lag_damper = 0;          // C / (rho R^5 Omega): linear lag damper at a lag hinge
  // Structural damping of the elastic modes, loss factor g as an equivalent viscous damping at
  // each mode's frequency: c_k = g nu_k M_k (the hub rotation and rigid modes: none).
  Eigen::VectorXd structural_damping;
  Eigen::VectorXd flap_tip;       // w_k at the tip
  double flap_root = 0;           // e_flap / R
  // Structural grid for the inertial loads: radii r / R from the root offset to the tip,
  // trapezoidal weights, mass per length m / (rho R^2), and the shapes there; plus the
  // centrifugal force of the blade inboard of the offset (rigid), int_0^e m r dr.
  Eigen::VectorXd grid_r, grid_weight, grid_mass;
  Eigen::MatrixXd grid_w, grid_v, grid_w_slope, grid_v_slope;  // slopes d / d(r / R)
  double inboard_centrifugal = 0;
  // Gimballed and teetering hubs: degree of freedom hub_dof (0) is the rigid rotation of the
  // blade with the hub, w = r, carrying only the harmonics the hub can (pN +- 1, or odd); it is
  // not orthogonal to the cantilevered modes, so the mass and stiffness are full matrices:
  // M_hh = int m r^2, M_hk = int m r w_k, K_hh = M_hh (centrifugal, 1 / rev), K_hk = M_hk (from
  // int T w_k' dr by parts), K_kk = nu_k^2 M_k. Empty: diagonal from nu2 and mass.
  int hub_dof = -1;
  Eigen::MatrixXd mass_matrix, stiffness_matrix;
  // Torsion (nonrotating modes, structure::torsion_modes) as the last degrees of freedom: the
  // elastic twist theta(r) = sum theta_j(r) p_j (p_j: tip rotation, rad) adds to the pitch; its
  // equation I_j (p_j'' + nu_j^2 p_j) = int theta_j M_a dr with I_j = int I_theta theta_j^2 dr /
  // (rho R^4) and nu_j^2 = (omega_j / Omega)^2 + 1 (the propeller moment of a thin section, all
  // its polar inertia chordwise). theta: (points, all degrees of freedom), zero for the others.
  int torsion_first = -1;
  Eigen::MatrixXd theta;
};

// Adds the hub rotation of a gimballed or teetering hub to cantilevered modes (see ModalBlade).
void add_hub_rotation(ModalBlade& b, const RotorModel& model);

// The first `count` modes (or the listed ones, `keep`) of the blade at rotor speed Omega (the
// model's if NaN) and the options' collective, root restraint and offsets, at the model's
// radial points and on a 101-point structural grid.
ModalBlade modal_blade(const RotorModel& model, const structure::BladeStructure& blade,
                       structure::BendingModeOptions options, int count,
                       const std::vector<int>& keep = {});

// Appends the first `count` torsion modes (TorsionModeOptions; needs the polar inertia).
void add_torsion(ModalBlade& b, const RotorModel& model, const structure::BladeStructure& blade,
                 structure::TorsionModeOptions options, int count);

class ElasticBladeComponent : public BladeComponent {
 public:
  ElasticBladeComponent(const RotorModel& model, ModalBlade modes);

  void set_condition(const FlightCondition& flight, const ControlAngles& controls,
                     const InflowField& inflow) override;
  const InflowField& inflow() const override { return inflow_; }
  const FlightCondition& flight() const override { return flight_; }
  const ControlAngles& controls() const override { return controls_; }

  int dof_count() const override { return static_cast<int>(modes_.nu2.size()); }
  const Eigen::MatrixXd& mass() const override { return M_; }
  const Eigen::MatrixXd& stiffness() const override { return K_; }
  const Eigen::MatrixXd& damping_estimate() const override { return C_; }
  void forcing(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
               Eigen::VectorXd& g) const override;
  bool harmonic_allowed(int dof, int n) const override;

  BladeMotion motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                     const Eigen::VectorXd& q_ddot) const override;
  void sections(double psi, const BladeMotion& m, std::vector<aero::SectionLoads>& loads,
                std::vector<SectionVelocity>* vel = nullptr) const override;
  // Force integration (Part II section 2.2) with the lowest-order kinematics of the deflected
  // blade in the rotating frame (e_r, e_t toward the rotation, e_z up): position (r, v, w),
  // inertial force per length m (x + 2 v' + s'', v - v'' + 2 s', -w''), x = r - s shortened by
  // the deflection, s = 1/2 int (w'^2 + v'^2) dr from the root (so that the rigid flap mode's
  // kinematics are the rigid blade's to the next order); the aerodynamic force
  // F_z n - F_x t + F_r u in the section's axes tilted by the slopes (u along (1, dv/dr, dw/dr),
  // n normal to it in the flap plane, t toward the leading edge), so that the rigid flap mode
  // gives the rigid blade's thrust; the blade inboard of the offset adds its centrifugal force.
  RootLoads root_loads(double psi, const BladeMotion& m,
                       const std::vector<aero::SectionLoads>& loads) const override;
  Eigen::VectorXd flap_combination() const override;

  // Loads at the blade section at r / R (>= the root offset) by force integration: the
  // aerodynamic and inertial forces outboard of it (the same forces as root_loads), rotating
  // frame. force: (radial, toward the rotation, up) that the outboard part exerts on the inboard;
  // moments about the deflected section: flap (tip-up bending positive, = EI w'' for a pure flap
  // deflection), lag (lead bending positive, = EI v''), and the torsion about the span (nose-up
  // positive: the forces' moments and the sections' aerodynamic pitching moments; the torsional
  // inertia is not included yet).
  struct StationLoads {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    double flap_moment = 0, lag_moment = 0, torsion_moment = 0;
  };
  StationLoads station_loads(double r, const BladeMotion& m,
                             const std::vector<aero::SectionLoads>& loads) const;

  // Velocities at radial point i for modal amplitudes q and rates q_dot.
  SectionVelocity velocity(int i, double psi, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_dot) const;
  const ModalBlade& modes() const { return modes_; }

 private:
  // Calls visit(r, position, force, aerodynamic) for every force on the blade: the inertial
  // forces on the structural grid, then the aerodynamic forces at the model's points.
  template <class Visit>
  void for_each_force(const BladeMotion& m, const std::vector<aero::SectionLoads>& loads,
                      Visit&& visit) const;
  // Radial shortening of the deflected blade on the grid and its rate (per unit psi).
  void foreshortening(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot, Eigen::VectorXd& s,
                      Eigen::VectorXd& s_dot, const Eigen::VectorXd* q_ddot = nullptr,
                      Eigen::VectorXd* s_ddot = nullptr) const;

  const RotorModel& model_;
  ModalBlade modes_;
  bool has_lag_motion_ = false;
  mutable Eigen::VectorXd shortening_, shortening_rate_;  // forcing workspace (no allocation)
  aero::SectionOptions section_options_;
  FlightCondition flight_;
  ControlAngles controls_;
  InflowField inflow_;
  Eigen::MatrixXd M_, K_, C_;
};

}  // namespace rotorcraft::rotor
