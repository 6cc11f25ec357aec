#pragma once
// The drive train in the stability analysis (seed Part II section 1.3; docs/theory/drive-train.md,
// "In the stability analysis"): degrees of freedom of the fixed system appended to the support,
//   psi_s  the rotor azimuth perturbation: the hub's rotation about the shaft (hub motion
//          component 5), which the blades feel as a rotor-speed change psi_s' (their speed
//          through the air, centrifugal and Coriolis forces) and its acceleration;
//   psi_e  the engine shaft's twist referred to the rotor (when it is elastic),
// with T = 1/2 J_r psi_s'^2 + 1/2 J_E (psi_s' + psi_e')^2, V = 1/2 K_E psi_e^2, J_E = r_E^2 I_E,
// the engine's speed damping r_E^2 Q_Omega on psi_s' + psi_e', and the governor's states
// (GovernorModel) with its throttle torque r_E Q_t dtheta on (psi_s, psi_e) or its collective
// on the blades. The blades' own polar inertia and their aerodynamic torque come through the
// hub reactions of the blade linearisation. Nondimensional in the rotor's units (support.hpp):
// inertias / (rho R^5), stiffness and torques / (rho Omega^2 R^5), dampers / (rho Omega R^5),
// time constants tau_1 Omega, tau_2 Omega^2, gains K_p Omega (per rev of speed) and K_I.
#include "core/aircraft/drive_train_options.hpp"
#include "core/stability/support.hpp"

namespace rotorcraft::stability {

// Appends the drive train of `options` (rotor radius R m, speed Omega rad/s, density rho
// kg/m^3, engine gear ratio r_E) to `support`. Throws InputError naming the drive_train key for
// an elastic shaft without engine inertia or a throttle governor without throttle torque.
void add_drive_train(SupportModel& support, const aircraft::DriveTrainOptions& options,
                     double engine_gear_ratio, double density, double radius, double omega);

}  // namespace rotorcraft::stability
