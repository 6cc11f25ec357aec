#pragma once
// Free-wake geometry of the tip vortices for a rotor in steady flight (seed Part I section 3.2;
// groundwork of the free-wake issue): the periodic wake solved by relaxation in the age
// direction. With t = psi the nondimensional time, the tip-vortex node r(psi, phi) (age phi
// behind the blade at psi) obeys
//     dr/dpsi + dr/dphi = V = mu + v(r)            (along the characteristic psi - phi = const)
// with r(psi, 0) the blade tip. On the grid psi_l = l dpsi, phi_k = k dpsi the characteristic
// joins (l - 1, k - 1) to (l, k), and the trapezoidal rule gives the predictor-corrector
//     r(l, k) = r(l - 1, k - 1) + dpsi (V(l - 1, k - 1) + V(l, k)) / 2,
// marched in age from the blade for all azimuths at once; V from the previous sweep's geometry
// (all blades' wakes as the lattice sees them at psi_l, the reference blade's near wake replaced
// by its far-wake model as the seed does off the blade), then relaxed with omega. Periodicity in
// psi is built in (l wraps), so hover and forward flight are treated alike.
#include <memory>
#include <vector>

#include "core/common/interrupt.hpp"
#include "core/common/status.hpp"
#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::wake {

struct FreeWakeOptions {
  int max_iterations = 150;   // relaxation sweeps
  double relaxation = 0.5;    // omega: r <- r + omega (r_new - r)
  double tolerance = 5e-4;    // rms node change per sweep / R
  int free_turns = 0;         // m, as AgeIntegrationOptions::free_turns (0 = automatic)
  int threads = 0;            // 0 = all cores (azimuths are the parallel tasks)
  // Anderson mixing of the sweeps (detail::AndersonMixing): 0 = the plain relaxation by omega.
  int anderson_depth = 0;
};

struct FreeWakeResult {
  std::shared_ptr<const std::vector<Point3>> nodes;  // J (K + 1), as LatticeOptions::tip_nodes
  double far_K2 = 0;              // descent rate of the last stored turn (the far wake's K2)
  SolverStatus status = SolverStatus::max_iterations;
  int iterations = 0;
  std::vector<double> history;    // rms node change per sweep (iteration)
  double interactions = 0;        // segment-point Biot-Savart evaluations
  double kernel_seconds = 0;      // thread-seconds in the Biot-Savart sums (all threads)
  int free_turns = 0;             // revolutions of distorted wake (age integration: m)
};

// The seed's solver (Part I section 3.2, after Scully): the distortion integrated along the
// wake age, D(psi, delta) = D(psi, delta - dpsi) + dpsi q, all azimuths per age step, for m
// revolutions; downstream of the boundary (the age reached) each filament keeps its previous
// shape, moved with the boundary node. Economy: the first evaluation at an element sums the
// whole wake; later ones keep that far part and recompute only the tip-vortex segments that
// were within near_radius, plus the wake created since (boundary updating re-sums everything
// every boundary_update_deg of age at the front and rear of the disk and side_update_deg on
// the sides). General updating every general_update_deg recomputes the velocity at all
// elements upstream of the boundary and re-integrates them. Iterated to convergence.
struct AgeIntegrationOptions {
  int max_iterations = 20;
  double relaxation = 1.0;       // r <- r + omega (r_new - r) after each iteration
  double tolerance = 5e-4;       // rms node change per iteration / R
  int free_turns = 0;            // m; 0 = automatic (automatic_free_turns)
  double near_radius = 0.3;      // / R
  double boundary_update_deg = 90.0;
  double side_update_deg = 45.0;
  double general_update_deg = 180.0;
};

// m of AgeIntegrationOptions::free_turns = 0: every stored turn in hover and axial flight (in-
// plane mu < 0.02); in forward flight two revolutions (the seed's, for its model rotor), one
// above mu = 1 / pi (a revolution carries the wake a diameter behind); at most turns.
int automatic_free_turns(double mu, int turns);

FreeWakeResult integrate_tip_vortex_age(const LatticeOptions& o, const std::vector<double>& gamma,
                                        const AgeIntegrationOptions& options,
                                        const Monitor& monitor = {});

// Relaxes the tip-vortex geometry of `o` (its tip_nodes, or the prescribed geometry when null,
// as the start) for the far-wake strengths gamma (size J: the maximum bound circulation).
FreeWakeResult relax_tip_vortex(const LatticeOptions& o, const std::vector<double>& gamma,
                                const FreeWakeOptions& options, const Monitor& monitor = {});

}  // namespace rotorcraft::wake
