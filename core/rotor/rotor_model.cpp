#include "core/rotor/rotor_model.hpp"

namespace rotorcraft::rotor {

bool RotorModel::flap_harmonic_allowed(int n) const {
  switch (hub_type) {
    case rotor::HubType::gimballed:
      return n > 0 && (n % blades == 1 || n % blades == blades - 1);
    case rotor::HubType::teetering:
      return n % 2 == 1;
    default:
      return true;
  }
}

}  // namespace rotorcraft::rotor
