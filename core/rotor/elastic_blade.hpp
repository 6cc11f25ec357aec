#pragma once
// Elastic blade (seed Part I sections 2.2 and 2.3; derivation in docs/theory/blade-modes.md and
// docs/theory/elastic-blade-pitch.md). Degrees of freedom: the hub rotation of a gimballed or
// teetering hub, the rotating coupled flap-lag bending modes q_k (tip deflection / R), the rigid
// pitch p_d of a flexible control system (p_0 = p_r + p_d) and the nonrotating torsion modes
// p_j (tip rotation, rad). The equations, with d/dpsi, seed units (rho, Omega, R):
//     M q'' + K q = g(psi, q, q')
// M and K: the modes' generalised masses and stiffnesses (diagonal for the bending modes), the
// hub rotation's couplings, the twist block (polar inertia and propeller moment, the control
// stiffness), the inertial and centrifugal couplings of the chordwise cg offset x_I, and the
// commanded pitch's acceleration through the kinematic pitch-bending couplings K_Pi. g: the
// aerodynamic forces and moments, the Coriolis force of radial shortening, the structural and
// control damping, the lag damper (linear, or force-limited), gravity, precone, the propeller
// moment of the commanded pitch and the bent blade's moment about the feathering axis.
// Section velocities to lowest order in the motion, as the rigid blade's with (r - e) beta ->
// w(r) and -(r - e) zeta -> v(r):
//     u_T = r + mu_x sin psi + v',   u_P = lambda + w' + mu_x cos psi (beta_p + dw/dr),
//     theta = theta_0 + theta_tw + theta_1c cos psi + theta_1s sin psi - sum K_Pi q_i + p_d
//             + sum theta_j p_j.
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
  // Rigid pitch p_d about the feathering axis (shape 1 outboard of the pitch bearing), present
  // when the control system is flexible: restoring moment K_theta p_d + C_theta p_d', as
  // control_stiffness = K_theta / (rho R^5 Omega^2), control_damping = C_theta / (rho R^5 Omega).
  int pitch_dof = -1;
  double control_stiffness = 0, control_damping = 0;
  double pitch_bearing = 0;        // r_FA / R
  // Kinematic pitch-bending coupling: the commanded pitch has -pitch_coupling . q (K_Pi; the
  // default tan(delta3) times each mode's flap root slope, seed p_r). One entry per dof.
  Eigen::VectorXd pitch_coupling;
  // Section properties on the structural grid: polar inertia I_theta / (rho R^4) (zero when not
  // given), cg offset x_I / R (aft of the elastic axis), built-in twist, and the twist shapes of
  // every dof there: grid_phi = theta_a - K_Pa (outboard of the pitch bearing), the pitch change
  // per unit q_a.
  Eigen::VectorXd grid_I_theta, grid_cg, grid_twist;
  Eigen::MatrixXd grid_theta, grid_phi;
  double modes_collective = 0;     // rad: the collective of the modes (the cg couplings' pitch)
  // Root geometry and loads options, set by the caller (RotorSolver from the case):
  double precone = 0;              // rad, the blade coned up from the centre of rotation
  // Root geometry (seed Part I section 2.2): torque offset x_FA / R (the elastic axis ahead of
  // the radial line through the centre, toward the rotation), gimbal undersling z_FA / R (the
  // blades below the gimbal / teeter pivot), droop and sweep of the blade outboard of the pitch
  // bearing (rad, down and aft). The undeformed elastic axis is then at (y0, z0)(r) = (x_FA -
  // sweep (r - r_FA)+, beta_p r - z_FA - droop (r - r_FA)+).
  double torque_offset = 0, undersling = 0, droop = 0, sweep = 0;
  double gravity = 0;              // g / (Omega^2 R); 0: no gravity
  // Lag damper moment limit M_max / (rho Omega^2 R^5): the damper moment is C zeta' up to it,
  // then M_max (a relief valve); infinite: linear.
  double lag_damper_limit = INFINITY;
};

// Adds the hub rotation of a gimballed or teetering hub to cantilevered modes (see ModalBlade).
void add_hub_rotation(ModalBlade& b, const RotorModel& model);

// The first `count` modes (or the listed ones, `keep`) of the blade at rotor speed Omega (the
// model's if NaN) and the options' collective, root restraint and offsets, at the model's
// radial points and on a 101-point structural grid.
ModalBlade modal_blade(const RotorModel& model, const structure::BladeStructure& blade,
                       structure::BendingModeOptions options, int count,
                       const std::vector<int>& keep = {});

// The twist degrees of freedom and couplings (elastic_twist.cpp): the rigid pitch when
// `options.control_stiffness` >= 0 (with `control_damping`, N m s/rad), then the first `count`
// torsion modes cantilevered at the pitch bearing (options.offset); `pitch_coupling`: K_Pi added
// to tan(delta3) times each bending mode's root slope (one per bending mode, or empty). Needs
// the polar inertia for any twist dof. Then assembles the full mass and stiffness matrices.
struct TwistOptions {
  structure::TorsionModeOptions torsion;  // offset, control_stiffness (< 0: rigid), basis
  int count = 0;
  double control_damping = 0;             // N m s/rad
  std::vector<double> pitch_coupling;     // K_Pi per bending mode
  bool polar_inertia_given = true;
};
void add_twist(ModalBlade& b, const RotorModel& model, const structure::BladeStructure& blade,
               const TwistOptions& options);

// The full mass and stiffness matrices with the pitch-bending couplings: the commanded pitch's
// kinematic part -K_P . q in the twist dofs' inertia and propeller moment, and the chordwise cg
// offset's inertial and centrifugal couplings of bending and twist. Fills the defaults of the
// coupling fields b leaves empty (pitch_coupling = tan(delta3) root_slope, no twist, no cg).
void assemble_couplings(ModalBlade& b, const RotorModel& model, Eigen::MatrixXd& M,
                        Eigen::MatrixXd& K);

class ElasticBladeComponent : public BladeComponent {
 public:
  ElasticBladeComponent(const RotorModel& model, ModalBlade modes);
  using BladeComponent::forcing;
  using BladeComponent::root_loads;
  using BladeComponent::sections;

  // The forcing's buffers on the structural grid (no allocation in the forcing): one per
  // concurrent caller, from make_workspace().
  struct Workspace : dynamics::Workspace {
    explicit Workspace(Eigen::Index grid_points);
    Eigen::VectorXd shortening, shortening_rate;                  // radial shortening, rate
    Eigen::VectorXd force_w, force_v, force_ws, force_vs, force_t;  // grid forces on the shapes
    Eigen::VectorXd grid_w_q, grid_v_q, grid_phi_q;                 // deflections on the grid
  };
  std::unique_ptr<dynamics::Workspace> make_workspace() const override;

  int dof_count() const override { return static_cast<int>(modes_.nu2.size()); }
  const Eigen::MatrixXd& mass() const override { return M_; }
  const Eigen::MatrixXd& stiffness() const override { return K_; }
  const Eigen::MatrixXd& damping_estimate() const override { return C_; }
  const Eigen::MatrixXd* stiffness_estimate() const override { return S_.size() ? &S_ : nullptr; }
  // Pure in (model, c, psi, q, q'); w must come from this component's make_workspace().
  void forcing(const BladeCondition& c, double psi, const Eigen::VectorXd& q,
               const Eigen::VectorXd& q_dot, dynamics::Workspace& w,
               Eigen::VectorXd& g) const override;
  bool harmonic_allowed(int dof, int n) const override;

  BladeMotion motion(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                     const Eigen::VectorXd& q_ddot) const override;
  void sections(const BladeCondition& c, double psi, const BladeMotion& m,
                std::vector<aero::SectionLoads>& loads,
                std::vector<SectionVelocity>* vel = nullptr) const override;
  // Force integration (Part II section 2.2) with the lowest-order kinematics of the deflected
  // blade in the rotating frame (e_r, e_t toward the rotation, e_z up): position (r, v, w),
  // inertial force per length m (x + 2 v' + s'', v - v'' + 2 s', -w''), x = r - s shortened by
  // the deflection, s = 1/2 int (w'^2 + v'^2) dr from the root (so that the rigid flap mode's
  // kinematics are the rigid blade's to the next order); the aerodynamic force
  // F_z n - F_x t + F_r u in the section's axes tilted by the slopes (u along (1, dv/dr, dw/dr),
  // n normal to it in the flap plane, t toward the leading edge), so that the rigid flap mode
  // gives the rigid blade's thrust; the blade inboard of the offset adds its centrifugal force.
  RootLoads root_loads(const BladeCondition& c, double psi, const BladeMotion& m,
                       const std::vector<aero::SectionLoads>& loads) const override;
  // The undeformed tip's flap angle about the flap root (precone, droop), added to c . q.
  double flap_offset() const override;

  // The moment about the feathering axis at the pitch bearing that the control system reacts
  // (pitch-link moment, nose-up positive, / (rho Omega^2 R^5)): with a flexible control system
  // the restoring moment K_theta p_d + C_theta p_d'; with a rigid one, by force integration (the
  // station torsion moment at the bearing). This and the two below: at the stored condition.
  double pitch_link_moment(double psi, const BladeMotion& m,
                           const std::vector<aero::SectionLoads>& loads) const;
  // The pitch of the section at r / R (rad): command, twist, kinematic coupling and the twist
  // dofs (the nearest structural grid point): the angle of its principal axes.
  double section_pitch(double r, double psi, const Eigen::VectorXd& q) const;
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
                             const std::vector<aero::SectionLoads>& loads,
                             double psi = 0.0) const;

  // Velocities at radial point i for modal amplitudes q and rates q_dot, at condition c (or the
  // stored one).
  SectionVelocity velocity(const BladeCondition& c, int i, double psi, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_dot) const;
  SectionVelocity velocity(int i, double psi, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_dot) const {
    return velocity(condition(), i, psi, q, q_dot);
  }
  const ModalBlade& modes() const { return modes_; }

 private:
  // Calls visit(r, position, force, aerodynamic, couple) for every force on the blade: the
  // inertial forces on the structural grid (at the sections' cg, with gravity; couple: the
  // sections' rotational inertia about their cg, nose-up about the span), then the aerodynamic
  // forces at the model's points (couple: the section pitching moment).
  template <class Visit>
  void for_each_force(const BladeCondition& c, double psi, const BladeMotion& m,
                      const std::vector<aero::SectionLoads>& loads, Visit&& visit,
                      bool weight = true) const;
  // The commanded pitch at azimuth psi outboard of the bearing without the kinematic coupling:
  // theta_0 + theta_1c cos psi + theta_1s sin psi (the twist is added per section).
  static double cyclic_pitch(const BladeCondition& c, double psi);
  // Gravity in the rotating frame (radial, lead, up) / (Omega^2 R) at azimuth psi.
  Eigen::Vector3d gravity(const BladeCondition& c, double psi) const;
  // The undeformed elastic axis at r / R: lead and vertical offsets and their slopes.
  struct Axis {
    double y = 0, z = 0, y_slope = 0, z_slope = 0;
  };
  Axis axis(double r) const;
  // The structural grid point nearest r / R.
  Eigen::Index nearest_grid_point(double r) const;
  // Radial shortening of the deflected blade on the grid and its rate (per unit psi).
  void foreshortening(const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot, Eigen::VectorXd& s,
                      Eigen::VectorXd& s_dot, const Eigen::VectorXd* q_ddot = nullptr,
                      Eigen::VectorXd* s_ddot = nullptr) const;

  const RotorModel& model_;
  ModalBlade modes_;
  bool has_lag_motion_ = false;
  aero::SectionOptions section_options_;
  Eigen::MatrixXd M_, K_, C_;
  Eigen::MatrixXd S_;  // aerodynamic spring estimate: the lift of the twist dofs on bending
};

}  // namespace rotorcraft::rotor
