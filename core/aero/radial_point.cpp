#include "core/aero/radial_point.hpp"

namespace rotorcraft::aero {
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

}  // namespace rotorcraft::aero
