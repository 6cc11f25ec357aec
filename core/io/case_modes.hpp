#pragma once
// The blade modes of a case (rotor.blade.structure, rotor.blade.modes, rotor.hub): the section
// table in SI, the root restraint of the hub type, and the modes at a rotor speed and collective.
#include "core/io/case_input.hpp"
#include "core/structure/modes.hpp"

namespace rotorcraft::io {

// The structural blade of the case. Throws InputError naming rotor.blade.structure when the
// case has none. The twist column is the blade's twist table at the structural stations.
structure::BladeStructure blade_structure(const Case& c);

// Root restraint and offsets from rotor.hub: articulated -> hinged at the flap and lag hinge
// offsets with the hinge springs; hingeless -> cantilevered at the flap-hinge offset (the stiff
// hub); gimballed and teetering -> cantilevered at the axis (the hub motion is its own degree of
// freedom). collective in rad.
structure::BendingModeOptions bending_options(const Case& c, double collective);
structure::TorsionModeOptions torsion_options(const Case& c);

struct CaseModes {
  double rotor_speed = 0;    // rad/s
  double collective = 0;     // rad
  structure::BendingModes bending;  // the first rotor.blade.modes.bending
  structure::TorsionModes torsion;  // the first rotor.blade.modes.torsion (none without
                                    // polar_inertia)
};

// rotor_speed (rad/s) and collective (rad): NaN for the case's own (rotor speed, and
// controls.collective_deg).
CaseModes case_modes(const Case& c, double rotor_speed, double collective);

// The case's rotor speed in rad/s (omega, rpm or tip speed / radius).
double case_rotor_speed(const Case& c);

}  // namespace rotorcraft::io
