#include "core/rotor/rotor_model.hpp"

namespace rotorcraft::rotor {
namespace {

airfoil::Coefficients lerp(const airfoil::Coefficients& a, const airfoil::Coefficients& b,
                           double w) {
  return {a.cl + w * (b.cl - a.cl), a.cd + w * (b.cd - a.cd), a.cm + w * (b.cm - a.cm)};
}

}  // namespace

airfoil::Coefficients RadialAirfoil::evaluate(double alpha, double mach) const {
  const auto a = inner->evaluate(alpha, mach);
  if (outer == nullptr || w == 0.0) return a;
  return lerp(a, outer->evaluate(alpha, mach), w);
}

bool RotorModel::flap_harmonic_allowed(int n) const {
  switch (hub_type) {
    case io::HubType::gimballed:
      return n > 0 && (n % blades == 1 || n % blades == blades - 1);
    case io::HubType::teetering:
      return n % 2 == 1;
    default:
      return true;
  }
}

}  // namespace rotorcraft::rotor
