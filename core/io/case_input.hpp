#pragma once
// The case as the user gave it: SI units, angles in degrees, key names of docs/case-format.md
// (the contract in shared/CASE_FORMAT.md). Defaults are defined here, once; the Python case
// loader starts from a default-constructed Case and sets only the keys the file contains.
// validate() (case_validate.cpp) checks every value and names its key path on error.
// The nondimensional analysis model is built from this at one boundary (rotor::RotorModel).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/airfoil/airfoil_table.hpp"

namespace rotorcraft::io {

inline constexpr double unset = std::numeric_limits<double>::quiet_NaN();
inline bool is_set(double v) { return !std::isnan(v); }

// A quantity given vs r/R: a constant (r_over_R empty, value = {c}) or a piecewise-linear table.
struct RadialTable {
  std::vector<double> r_over_R;
  std::vector<double> value;
  static RadialTable constant(double c) { return {{}, {c}}; }
  double operator()(double r) const;  // linear interpolation, held constant outside the table
};

struct Environment {
  double density = 1.225;          // kg/m^3
  double speed_of_sound = 340.3;   // m/s
  double gravity = 9.80665;        // m/s^2
};

enum class HubType { articulated, hingeless, gimballed, teetering };
enum class Rotation { counterclockwise, clockwise };

struct Hub {
  HubType type = HubType::articulated;
  double flap_hinge_over_R = 0.0;
  double lag_hinge_over_R = 0.0;
  double flap_spring = 0.0;         // N m/rad
  double lag_spring = 0.0;          // N m/rad
  double lag_damper = 0.0;          // N m s/rad (linear)
  double precone_deg = 0.0;
  double delta3_deg = 0.0;          // pitch-flap coupling, theta = theta_con - tan(delta3) beta
  bool lag = false;                 // include the rigid lag degree of freedom
  // Hingeless rotors: the equivalent hinge spring may instead be given as a rotating flap/lag
  // frequency (per rev) at the nominal rotor speed; exactly one of spring or frequency.
  double flap_frequency_per_rev = unset;
  double lag_frequency_per_rev = unset;
  // Pitch bearing (the root of the torsion modes) and the control-system stiffness (N m/rad;
  // not given: rigid control system).
  double pitch_bearing_over_R = unset;  // not given: the flap hinge offset
  double control_stiffness = unset;
  double control_damping = 0.0;     // N m s/rad, with control_stiffness (elastic blade)
  // Root geometry of the elastic blade (seed Part I section 2.2): torque offset (elastic axis
  // ahead of the radial line, toward the rotation), gimbal / teeter undersling (blades below the
  // pivot), droop and sweep outboard of the pitch bearing (down, aft).
  double torque_offset_over_R = 0.0;
  double undersling_over_R = 0.0;
  double droop_deg = 0.0;
  double sweep_deg = 0.0;
  // Lag damper relief: the damper moment is lag_damper * zeta' up to this moment (N m), then
  // constant (elastic blade; not given: linear).
  double lag_damper_limit = unset;
};

struct AirfoilStation {
  double r_over_R = 0.0;
  std::string table_name;           // built-in name or path, as given (for messages and output)
  airfoil::AirfoilTable table;      // resolved by the loader
};

// Section aerodynamics: airfoil tables (section 2.4), or the classical linear small-angle model
// (L = 1/2 a c (u_T^2 theta - u_P u_T), D = 1/2 c c_d0 u_T^2, no stall, compressibility or
// reverse-flow treatment) used for closed-form checks and teaching.
enum class SectionModel { table, linear };

// Structural section table of an elastic blade (rotor.blade.structure; seed Part I section 2.1):
// columns at the stations r_over_R (a repeated station is a step change). Empty r_over_R: not
// given (rigid blade). SI units: kg/m, N m^2, kg m (polar mass inertia per length), m (offsets
// aft of the elastic axis).
struct BladeStructureInput {
  std::vector<double> r_over_R, mass_per_length, EI_flap, EI_lag, GJ;
  std::vector<double> polar_inertia, cg_offset, tension_offset;  // optional columns
  double structural_damping = 0.0;  // loss factor g
  bool given() const { return !r_over_R.empty(); }
};

// Modes of the elastic blade (rotor.blade.modes): how many bending and torsion modes the
// analysis keeps, and the modified-Galerkin basis size per direction.
struct ModesInput {
  int bending = 3;
  int torsion = 1;
  int basis_functions = 16;
  // Collective pitch (deg) at which the modes are computed (the stiffness dyadic turns with the
  // pitch); not given: controls.collective_deg. The modes are not recomputed during the trim.
  double collective_deg = unset;
  // Kinematic pitch-bending couplings K_Pi, one per bending mode kept (added to tan(delta3)
  // times each mode's flap root slope); empty: delta3 only.
  std::vector<double> pitch_coupling;
  bool gravity = true;              // the blades' weight in the equations and loads
  // Recompute the modes at the trimmed collective and trim again (until it moves by less than
  // 0.1 deg, at most 3 times): the stiffness dyadic turns with the pitch.
  bool follow_trim = false;
};

struct Blade {
  double root_cutout_over_R = 0.2;
  SectionModel section_model = SectionModel::table;
  double linear_lift_slope = 5.73;  // a (1/rad) of the linear model
  double linear_drag = 0.0;         // c_d0 of the linear model
  RadialTable chord = RadialTable::constant(unset);   // m
  RadialTable twist_deg = RadialTable::constant(0.0); // a constant = linear twist root to tip
  bool twist_is_linear = true;      // true when twist_deg was given as a number
  std::vector<AirfoilStation> airfoils;
  double tip_loss = 0.97;           // B: drag but no lift outboard of r = B R
  double lock_number = unset;       // rigid-blade inertia from the Lock number ...
  RadialTable mass_per_length = RadialTable::constant(unset);  // ... or from kg/m
  double lock_lift_slope = 5.73;    // the lift slope a (1/rad) in the Lock number definition
  RadialTable zero_lift_pitch_deg = RadialTable::constant(0.0); // theta_ZL (section 2.4)
  RadialTable x_A_over_chord = RadialTable::constant(0.0);      // aerodynamic centre aft of EA
  RadialTable tip_relief = RadialTable::constant(1.0);          // f_M = M_eff / M
  bool yawed_flow = true;           // swept-wing equivalence correction (section 2.4)
  bool radial_drag = true;          // F_r = (u_R / U) D
  BladeStructureInput structure;
  ModesInput modes;
};

struct Rotor {
  std::string name = "rotor";
  int blades = 4;
  double radius = unset;            // m
  Rotation rotation = Rotation::counterclockwise;
  double tip_speed = unset;         // m/s; exactly one of tip_speed, rpm, omega
  double rpm = unset;
  double omega = unset;             // rad/s
  Hub hub;
  Blade blade;
};

struct Operating {
  double advance_ratio = 0.0;       // V / (Omega R), V the horizontal wind speed
  double speed = unset;             // m/s, alternative to advance_ratio
  double shaft_angle_deg = 0.0;     // positive aft tilt of the shaft
  double climb_ratio = 0.0;         // V_climb / (Omega R), adds to mu_z
  double climb_speed = unset;       // m/s, alternative to climb_ratio
  double height_over_R = unset;     // rotor hub height above ground; ground effect when set
  // Steady angular rates of the shaft (a steady manoeuvre, seed Part I section 2.2 shaft
  // motion): pitch nose-up and roll right-side-down positive, deg/s.
  double pitch_rate_deg_s = 0.0;
  double roll_rate_deg_s = 0.0;
};

enum class InflowModel { uniform, linear, prescribed_wake, free_wake };
// Free-wake solver (inflow.model = free_wake, core/wake/free_wake): relaxation of the periodic
// wake, or the seed's integration of the distortion along the wake age.
enum class FreeWakeSolver { relaxation, age_integration };
enum class WakeGeometry { rigid, two_stage, landgrebe, kocurek_tangler };
// Far wake past inflow.wake.turns: automatic = cylinder in hover and axial flight (mu < 0.01),
// helix otherwise; helix = the seed's extrapolation of the helices with K2; cylinder = the
// seed's hover far wake (Fig. 8): vorticity spread into a cylindrical sheet plus an axial root
// vortex; none = no far wake.
enum class FarWake { automatic, helix, cylinder, none };

// Vortex wake for inflow.model = prescribed_wake (seed Part I section 3.1; core/wake).
struct Wake {
  WakeGeometry geometry = WakeGeometry::rigid;
  double azimuth_step_deg = unset;  // the wake's step: must equal 360 / solution.azimuth_steps
  int turns = 4;                    // revolutions of detailed wake behind each blade
  FarWake far_wake = FarWake::automatic;
  int far_turns = 30;               // L: further revolutions of far wake (seed: 30)
  double core_radius_over_R = 0.05; // tip vortex core
  double inboard_core_over_R = 0.2; // large core of the inboard and shed lines
  int inboard_strips = 4;           // lines representing the linear inboard sheet (Fig. 6)
  double near_wake_deg = 30.0;      // extent of the reference blade's detailed near wake
  double near_core_over_R = 0.005;  // core of the near-wake trailed lines (small: the lines lie
                                    // midway between the circulation points)
  double f_nw = 1.0;                // near-wake tip line: fraction of the outermost circulation
  double rollup_deg = 0.0;          // phi_ru, end of the rolling-up wake (0 = none)
  double r_ru = 0.8;                // radius of the maximum circulation at the start of rollup
  double f_ru = 0.5;                // tip-vortex fraction of Gamma_max at the start of rollup
  double K1 = unset, K2 = unset;    // two_stage: convection constants, or f1, f2 times lambda_i
  double f1 = unset, f2 = unset;
  double K3 = 0.0, K4 = 1.0;        // two_stage: contraction (none by default)
  // two_stage: separate constants for the inboard sheet edges (seed: "may be different for the
  // tip vortex and inboard sheet"); each not given follows the tip vortex's.
  double sheet_K1 = unset, sheet_K2 = unset, sheet_f1 = unset, sheet_f2 = unset;
  double sheet_K3 = unset, sheet_K4 = unset;
  double circulation_lag = 1.0;     // f: fraction of the (Newton) circulation step taken
  int max_iterations = 100;         // circulation iterations per solution
  int geometry_iterations = 10;     // wake geometry updates with thrust / inflow per solution
  // free_wake: the tip-vortex geometry solver, its sweeps per geometry update, relaxation factor
  // omega and tolerance (rms node change / R per sweep, and between geometry updates x 5).
  FreeWakeSolver solver = FreeWakeSolver::relaxation;
  // Core growth (seed section 3.1): tip-vortex segments older than core_growth_deg have the
  // larger core grown_core_over_R. Not given: 360 / N + 90 deg (a quarter turn after the first
  // blade passage) for free_wake, none for prescribed_wake; 0: none.
  double core_growth_deg = unset;
  double grown_core_over_R = 0.25;
  // ... or, for free_wake when core_growth_deg is not given, from the intersection ages (seed
  // section 3.1): phi_b starts core_growth_increment_deg after the first blade-vortex
  // intersection and propagates up the vortex at core_growth_rate (V_b, age per unit time).
  double core_growth_increment_deg = 90.0;
  double core_growth_rate = 0.0;
  // Free-wake iterations (relaxation sweeps, or age-integration iterations) per geometry update;
  // relaxation factor omega (not given: 0.5 for relaxation, 1 for age integration).
  int free_iterations = 150;
  double free_relaxation = unset;
  double free_tolerance = 5e-4;
  // age_integration: m revolutions of distorted wake (0: until the wake is 2 R behind), the
  // near-element radius of the near / far economy, boundary updating (front and rear, sides)
  // and general updating intervals in wake age.
  int free_turns = 0;
  double near_radius_over_R = 0.3;
  double boundary_update_deg = 90.0;
  double side_update_deg = 45.0;
  double general_update_deg = 180.0;
  // Lifting-surface correction of close blade-vortex encounters (seed section 3.1): tip-vortex
  // segments within lifting_surface_cutoff_chords local chords of a blade point have their
  // induced velocity there multiplied by L_ls / L_ll (core/wake/vortex_encounter.hpp).
  bool lifting_surface = false;
  // free_wake: compute the free geometry once, in the first solution of the free-wake trim
  // stage (at the prescribed-wake trim's controls), and hold it for the rest of the trim.
  bool freeze_geometry = false;
  // Release radius / R of the rolled-up tip vortex (e.g. measured at the trailing edge); not
  // given: the tip-loss factor B.
  double tip_vortex_radius = unset;
  double lifting_surface_cutoff_chords = 3.0;
};

struct Inflow {
  InflowModel model = InflowModel::uniform;
  double kappa_hover = 1.15;
  double kappa_forward = 1.0;
  double f_x = 1.5;                 // linear inflow (section 2.4)
  double f_y = 1.0;
  double f_m = 1.0;
  double thrust_lag = unset;        // f in C_T = f C_T,new + (1 - f) C_T,old; default: lift
                                    // deficiency estimate (Part II section 2.1)
  int max_iterations = 100;         // circulation (inflow) iterations per solution
  Wake wake;
};

struct Solution {
  int azimuth_steps = 24;           // J
  int harmonics = -1;               // L; -1 = J / 3
  double tolerance = 1.0e-6;        // epsilon of the motion and inflow convergence tests
  int max_revolutions = 200;        // harmonic-balance revolutions per inflow iteration
  int radial_points = 16;           // Gauss points on the lifting span (root cut-out to B)
  int tip_points = 2;               // Gauss points from B to the tip (drag only)
};

enum class TrimType { none, wind_tunnel };
enum class TrimTarget { CT, CT_over_sigma, CP, CP_over_sigma, CQ, beta1c_deg, beta1s_deg,
                        beta0_deg, CX_over_sigma, CMx_over_sigma, CMy_over_sigma };
enum class TrimVariable { collective, cyclic_cos, cyclic_sin, shaft_angle };

struct TrimTargetValue {
  TrimTarget target;
  double value;
};

struct Trim {
  TrimType type = TrimType::none;
  std::vector<TrimTargetValue> targets;
  std::vector<TrimVariable> variables;
  double relaxation = 1.0;          // f of the modified Newton-Raphson step
  double tolerance = 1.0e-5;        // on coefficients over sigma, and on angles in radians
  int max_iterations = 40;
  double jacobian_step_deg = 0.1;
  // Largest change of any trim variable in one Newton step (deg): a larger step is scaled down
  // as a whole (damped Newton), so a far start does not jump past stall.
  double max_step_deg = 3.0;
  int jacobian_update_every = 0;    // recompute D every n iterations (0 = only at the start)
};

struct Controls {
  double collective_deg = 8.0;
  double cyclic_cos_deg = 0.0;      // theta_1c
  double cyclic_sin_deg = 0.0;      // theta_1s
};

struct Case {
  std::string name = "rotor case";
  Environment environment;
  Rotor rotor;
  Operating operating;
  Inflow inflow;
  Solution solution;
  Trim trim;
  Controls controls;
};

// Throws InputError (key path, value, what is allowed) for the first invalid value.
void validate(const Case& c);

const char* to_string(SectionModel);
const char* to_string(HubType);
const char* to_string(Rotation);
const char* to_string(InflowModel);
const char* to_string(WakeGeometry);
const char* to_string(FarWake);
const char* to_string(FreeWakeSolver);
const char* to_string(TrimType);
const char* to_string(TrimTarget);
const char* to_string(TrimVariable);

}  // namespace rotorcraft::io
