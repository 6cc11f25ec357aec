#pragma once
// The dynamic interface lives one layer below the rotor (core/dynamics/dynamic_component.hpp);
// this alias keeps solver code written against solvers::DynamicComponent compiling.
#include "core/dynamics/dynamic_component.hpp"

namespace rotorcraft::solvers {

using DynamicComponent = dynamics::DynamicComponent;

}  // namespace rotorcraft::solvers
