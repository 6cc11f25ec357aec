#pragma once
// Options of the vortex wake (case key inflow.wake; seed Part I section 3.1), used by
// inflow.model prescribed_wake and free_wake. Declared once in visit_fields (core/common/
// options.hpp); ranges that depend on other keys are checked in core/io/case_validate.cpp.
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"

namespace rotorcraft::wake {

// Free-wake solver (inflow.model = free_wake, core/wake/free_wake): relaxation of the periodic
// wake, or the seed's integration of the distortion along the wake age.
enum class FreeWakeSolver { relaxation, age_integration };
enum class WakeGeometry { rigid, two_stage, landgrebe, kocurek_tangler };
// Far wake past inflow.wake.turns: automatic = cylinder in hover and axial flight (mu < 0.01),
// helix otherwise; helix = the seed's extrapolation of the helices with K2; cylinder = the
// seed's hover far wake (Fig. 8): vorticity spread into a cylindrical sheet plus an axial root
// vortex; none = no far wake.
enum class FarWake { automatic, helix, cylinder, none };
// Circulation of the far wake's inboard sheet (seed Fig. 6): linear = the seed's, 0 at the root
// to Gamma_max at the tip; loading = the bound circulation of the creation azimuth inboard of
// its peak (root vortex and trailed sheet as the blade sheds them), Gamma_max outboard, where
// the trailed vorticity has rolled up into the tip vortex (docs/theory/wake-fidelity.md);
// automatic = linear in axial flight (the seed's hover wake, with its cylinder far wake and
// the hover geometry laws fitted with it), loading in edgewise flight.
enum class InboardSheet { automatic, linear, loading };

constexpr auto enum_names(FreeWakeSolver) {
  using enum FreeWakeSolver;
  return options::EnumNames<FreeWakeSolver, 2>{
      "FreeWakeSolver", {{{"relaxation", relaxation}, {"age_integration", age_integration}}}};
}
constexpr auto enum_names(WakeGeometry) {
  using enum WakeGeometry;
  return options::EnumNames<WakeGeometry, 4>{"WakeGeometry",
                                             {{{"rigid", rigid},
                                               {"two_stage", two_stage},
                                               {"landgrebe", landgrebe},
                                               {"kocurek_tangler", kocurek_tangler}}}};
}
// The case file spells FarWake::automatic `auto` (a C++ keyword).
constexpr auto enum_names(FarWake) {
  using enum FarWake;
  return options::EnumNames<FarWake, 4>{
      "FarWake", {{{"auto", automatic}, {"helix", helix}, {"cylinder", cylinder}, {"none", none}}}};
}
constexpr auto enum_names(InboardSheet) {
  using enum InboardSheet;
  return options::EnumNames<InboardSheet, 3>{
      "InboardSheet", {{{"auto", automatic}, {"linear", linear}, {"loading", loading}}}};
}
inline const char* to_string(FreeWakeSolver s) { return options::name_of(s); }
inline const char* to_string(WakeGeometry g) { return options::name_of(g); }
inline const char* to_string(FarWake w) { return options::name_of(w); }

struct WakeOptions {
  WakeGeometry geometry = WakeGeometry::rigid;
  double azimuth_step_deg = unset;  // the wake's step: must equal 360 / solution.azimuth_steps
  int turns = 4;                    // revolutions of detailed wake behind each blade
  FarWake far_wake = FarWake::automatic;
  int far_turns = 30;               // L: further revolutions of far wake (seed: 30)
  double core_radius_over_R = 0.05; // tip vortex core
  double inboard_core_over_R = 0.2; // large core of the inboard and shed lines
  int inboard_strips = 4;           // lines representing the inboard sheet (Fig. 6)
  InboardSheet inboard_sheet = InboardSheet::automatic;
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
  // relaxation: sweeps per geometry update before the circulation is re-solved on the partly
  // relaxed geometry (0: relax each geometry to free_tolerance first), and the depth of the
  // Anderson mixing of the sweeps (0: the seed's plain relaxation by omega).
  int free_sweeps_per_update = 6;
  int free_anderson_depth = 5;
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

template <class V>
void visit_fields(WakeOptions& o, V& v) {
  v.choice("geometry", o.geometry,
           {.contract = true,
            .doc = "prescribed wake geometry",
            .note = "`rigid`: K1 = K2 = lambda_i, no contraction; `two_stage`: K1 .. K4 given; "
                    "`landgrebe`: Landgrebe 1972 hover constants from C_T, sigma and twist; "
                    "`kocurek_tangler`: Kocurek & Tangler 1977, from C_T, N and twist"});
  v.integer("turns", o.turns,
            {.min = 1, .max = 100, .contract = true,
             .doc = "revolutions of detailed wake"});
  v.choice("far_wake", o.far_wake,
           {.doc = "far-wake model past the detailed turns",
            .note = "`auto`: `cylinder` when mu < 0.01, else `helix`; `helix`: the helices "
                    "extrapolated with K2; `cylinder`: the seed's hover far wake (Fig. 8), a "
                    "cylindrical sheet and an axial root vortex; `none`"});
  v.integer("far_turns", o.far_turns,
            {.min = 0, .max = 1000, .doc = "further revolutions of far wake"});
  v.number("core_radius_over_R", o.core_radius_over_R,
           {.min = 0, .min_open = true, .contract = true, .doc = "tip vortex core radius / R"});
  v.number("inboard_core_over_R", o.inboard_core_over_R,
           {.min = 0, .min_open = true, .doc = "inboard wake core radius / R"});
  v.integer("inboard_strips", o.inboard_strips,
            {.min = 1, .max = 50, .doc = "lines of the inboard sheet"});
  v.choice("inboard_sheet", o.inboard_sheet,
           {.doc = "circulation of the far wake's inboard sheet",
            .note = "`linear`: the seed's, 0 at the root to Gamma_max at the tip; `loading`: the "
                    "bound circulation of the creation azimuth inboard of its peak, Gamma_max "
                    "outboard (rolled up into the tip vortex); `auto`: linear in axial flight "
                    "(the seed's hover wake), loading in edgewise flight"});
  v.number("near_wake_deg", o.near_wake_deg,
           {.unit = "deg", .min = 0, .max = 360, .contract = true,
            .doc = "near-wake extent in degrees",
            .note = "the reference blade's detailed near wake (rounded to azimuth steps)"});
  v.number("near_core_over_R", o.near_core_over_R,
           {.min = 0, .min_open = true, .doc = "near-wake trailed line core / R",
            .note = "small: the lines lie midway between the circulation points"});
  v.number("f_nw", o.f_nw, {.min = 0, .max = 1, .doc = "near-wake tip line fraction",
                            .note = "a fraction of the outermost circulation"});
  v.number("rollup_deg", o.rollup_deg,
           {.unit = "deg", .min = 0, .max = 3600, .doc = "rolling-up wake extent in degrees",
            .note = "phi_ru, the end of the rolling-up wake (0: none)"});
  v.number("r_ru", o.r_ru, {.min = 0, .max = 1, .min_open = true, .max_open = true,
                            .doc = "radius of the maximum circulation at rollup start"});
  v.number("f_ru", o.f_ru, {.min = 0, .max = 1, .doc = "tip-vortex fraction at rollup start",
                            .note = "a fraction of Gamma_max"});
  v.number("K1", o.K1, {.nullable = true,
                        .doc = "axial convection before the first blade passage",
                        .cross = "`two_stage`: finite; K1, K2 or f1, f2",
                        .note = "D_z = -K1 phi before the first blade passage"});
  v.number("K2", o.K2, {.nullable = true, .doc = "axial convection after it",
                        .cross = "`two_stage`: finite; K1, K2 or f1, f2",
                        .note = "then -K2 per radian"});
  v.number("f1", o.f1, {.nullable = true, .doc = "K1 / lambda_i",
                        .cross = "`two_stage`: finite; exactly one of the pairs K1, K2 or f1, f2",
                        .note = "K1 = f1 lambda_i, following the inflow"});
  v.number("f2", o.f2, {.nullable = true, .doc = "K2 / lambda_i",
                        .cross = "`two_stage`: finite; exactly one of the pairs K1, K2 or f1, f2",
                        .note = "K2 = f2 lambda_i"});
  v.number("K3", o.K3, {.doc = "contraction rate", .cross = "`two_stage`: finite",
                        .note = "D_r = -(1 - exp(-K3 phi)) (1 - K4) r"});
  v.number("K4", o.K4, {.doc = "contracted radius ratio", .cross = "`two_stage`: 0 < K4 <= 1",
                        .note = "1: no contraction"});
  constexpr const char* sheet_note =
      "separate constants for the inboard sheet edges of the rolling-up and far wake (seed "
      "section 3.1); not given: the tip vortex's";
  v.number("sheet_K1", o.sheet_K1,
           {.nullable = true, .doc = "inboard-sheet convection or contraction constant",
            .cross = "`two_stage` only: finite; not with sheet_f1", .note = sheet_note});
  v.number("sheet_K2", o.sheet_K2,
           {.nullable = true, .doc = "inboard-sheet convection or contraction constant",
            .cross = "`two_stage` only: finite; not with sheet_f2", .note = sheet_note});
  v.number("sheet_f1", o.sheet_f1,
           {.nullable = true, .doc = "inboard-sheet convection or contraction constant",
            .cross = "`two_stage` only: finite", .note = sheet_note});
  v.number("sheet_f2", o.sheet_f2,
           {.nullable = true, .doc = "inboard-sheet convection or contraction constant",
            .cross = "`two_stage` only: finite", .note = sheet_note});
  v.number("sheet_K3", o.sheet_K3,
           {.nullable = true, .doc = "inboard-sheet convection or contraction constant",
            .cross = "`two_stage` only: finite", .note = sheet_note});
  v.number("sheet_K4", o.sheet_K4,
           {.nullable = true, .doc = "inboard-sheet contracted radius ratio",
            .cross = "`two_stage` only: 0 < value <= 1", .note = sheet_note});
  v.number("circulation_lag", o.circulation_lag,
           {.min = 0, .max = 1, .min_open = true, .doc = "circulation relaxation factor f",
            .note = "fraction of the (Newton) circulation step taken"});
  v.integer("max_iterations", o.max_iterations,
            {.min = 1, .doc = "circulation iterations per solution"});
  v.integer("geometry_iterations", o.geometry_iterations,
            {.min = 1, .doc = "wake geometry updates per solution",
             .note = "with the thrust and inflow (a `two_stage` wake with K1, K2 given is not "
                     "updated)"});
  v.number("azimuth_step_deg", o.azimuth_step_deg,
           {.unit = "deg", .nullable = true, .contract = true, .doc = "wake azimuth step",
            .cross = "360 / `solution.azimuth_steps`",
            .note = "the wake's azimuth and age step; it is the solution's, so when given it must "
                    "equal 360 / `solution.azimuth_steps`"});
  v.choice("solver", o.solver,
           {.contract = true, .doc = "free_wake: tip-vortex geometry solver",
            .note = "`relaxation`: periodic wake relaxed along the characteristics, works in "
                    "hover; `age_integration`: the seed's integration of the distortion along the "
                    "wake age, with the near / far economy and boundary and general updating, "
                    "forward flight (`docs/theory/free-wake.md`)"});
  v.number("core_growth_deg", o.core_growth_deg,
           {.unit = "deg", .min = 0, .max = 36000, .nullable = true,
            .doc = "age of the core growth in degrees (0: none)",
            .note = "tip-vortex segments older than this have the grown core (seed section 3.1); "
                    "not given: from the intersection ages for `free_wake`, none for "
                    "`prescribed_wake`"});
  v.number("grown_core_over_R", o.grown_core_over_R,
           {.min = 0, .min_open = true, .doc = "grown tip-vortex core / R"});
  v.number("core_growth_increment_deg", o.core_growth_increment_deg,
           {.unit = "deg", .doc = "age increment after the first intersection in degrees",
            .cross = "`free_wake`: 0 <= value <= 3600",
            .note = "Delta phi_b: the growth starts this age after the first blade-vortex "
                    "intersection"});
  v.number("core_growth_rate", o.core_growth_rate,
           {.doc = "propagation rate V_b of the core growth up the vortex",
            .cross = "`free_wake`: 0 <= value <= 10",
            .note = "age per unit time; 0: it stays with the vortex element"});
  v.integer("free_iterations", o.free_iterations,
            {.doc = "relaxation sweeps or age-integration iterations",
             .cross = "`free_wake`: >= 1", .note = "per geometry update"});
  v.number("free_relaxation", o.free_relaxation,
           {.nullable = true, .doc = "relaxation factor omega",
            .cross = "`free_wake`: 0 < omega <= 1",
            .note = "of the node positions; not given: 0.5 for `relaxation`, 1 for "
                    "`age_integration`"});
  v.number("free_tolerance", o.free_tolerance,
           {.doc = "rms node change / R", .cross = "`free_wake`: > 0",
            .note = "per sweep; successive geometry updates must agree to 5 times this"});
  v.integer("free_sweeps_per_update", o.free_sweeps_per_update,
            {.doc = "relaxation sweeps before the circulation is re-solved (0: converge first)",
             .cross = "`free_wake`: 0 to `free_iterations`",
             .note = "`relaxation`: the geometry and the circulation converge together; the "
                     "sweeps of one geometry still stop at `free_iterations`"});
  v.integer("free_anderson_depth", o.free_anderson_depth,
            {.doc = "Anderson mixing depth of the relaxation sweeps (0: plain relaxation)",
             .cross = "`free_wake`: 0 to 20",
             .note = "`relaxation`: the next geometry from the last depth + 1 sweeps; the "
                     "tolerance still applies to the plain sweep's node change"});
  v.integer("free_turns", o.free_turns,
            {.doc = "revolutions of distorted wake (0: automatic), at most inflow.wake.turns",
             .cross = "`free_wake`: 0 to `turns`",
             .note = "older wake keeps its starting shape, moved with the last free node; 0: "
                     "every turn in hover (in-plane mu < 0.02), 2 in forward flight, 1 above "
                     "mu = 1 / pi"});
  v.number("near_radius_over_R", o.near_radius_over_R,
           {.doc = "near-element radius / R", .cross = "`free_wake`: 0 <= value <= 100",
            .note = "`age_integration`: tip-vortex segments within this distance of an element "
                    "are recomputed at every step, the rest only at the updates"});
  v.number("boundary_update_deg", o.boundary_update_deg,
           {.unit = "deg", .doc = "age interval in deg", .cross = "`free_wake`: > 0",
            .note = "`age_integration`: boundary updating interval at the front and rear of the "
                    "disk"});
  v.number("side_update_deg", o.side_update_deg,
           {.unit = "deg", .doc = "age interval in deg", .cross = "`free_wake`: > 0",
            .note = "`age_integration`: boundary updating interval on the sides of the disk"});
  v.number("general_update_deg", o.general_update_deg,
           {.unit = "deg", .doc = "age interval in deg", .cross = "`free_wake`: > 0",
            .note = "`age_integration`: general updating interval (all elements upstream of the "
                    "boundary recomputed and re-integrated)"});
  v.number("tip_vortex_radius", o.tip_vortex_radius,
           {.min = 0, .max = 1.2, .min_open = true, .nullable = true,
            .doc = "release radius / R of the tip vortex",
            .note = "e.g. its measured position at the trailing edge; not given: the tip-loss "
                    "factor B"});
  v.boolean("freeze_geometry", o.freeze_geometry,
            {.doc = "free_wake: compute the free geometry once and hold it",
             .note = "in the first solution of the free-wake trim stage (at the prescribed-wake "
                     "trim's controls), for the rest of the trim"});
  v.boolean("lifting_surface", o.lifting_surface,
            {.doc = "lifting-surface correction of close blade-vortex encounters",
             .note = "seed section 3.1: each tip-vortex segment within the cutoff has its induced "
                     "velocity at the blade point multiplied by L_ls / L_ll "
                     "(`docs/theory/lifting-surface-correction.md`)"});
  v.number("lifting_surface_cutoff_chords", o.lifting_surface_cutoff_chords,
           {.min = 0, .max = 100, .min_open = true,
            .doc = "distance of the corrected encounters in local chords",
            .note = "blended to none between half of it and it"});
}

}  // namespace rotorcraft::wake
