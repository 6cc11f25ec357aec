#include "core/stability/support.hpp"

#include <cmath>

#include "base/error.hpp"

namespace rotorcraft::stability {

SupportModel support_model(const SupportOptions& o, double rho, double R, double omega) {
  SupportModel s;
  const int n = static_cast<int>(o.degrees_of_freedom.size());
  s.M.setZero(n, n);
  s.C.setZero(n, n);
  s.K.setZero(n, n);
  s.c.setZero(6, n);
  const double h = o.pivot_below_hub / R;
  bool listed[6] = {false, false, false, false, false, false};
  for (int i = 0; i < n; ++i) {
    const SupportDof d = o.degrees_of_freedom[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(d);
    const std::string name = to_string(d);
    require(!listed[k], "support.degrees_of_freedom", name, "each degree of freedom once");
    listed[k] = true;
    const bool angular = k >= 3;
    const double mass = o.mass[k];
    require(is_set(mass) && mass > 0, "support.mass." + name, mass,
            std::string("a positive ") + (angular ? "inertia (kg m^2)" : "mass (kg)") +
                " for a support degree of freedom (without it a spring has nothing to move)");
    const double K = is_set(o.stiffness[k]) ? o.stiffness[k] : 0.0;
    const double C = is_set(o.damping[k]) ? o.damping[k] : 0.0;
    const double L = angular ? R * R * R * R * R : R * R * R;  // rho R^3 or rho R^5
    s.M(i, i) = mass / (rho * L);
    s.K(i, i) = K / (rho * omega * omega * L);
    s.C(i, i) = C / (rho * omega * L);
    s.dofs.push_back(d);
    s.names.push_back(name);
    s.labels.push_back("body " + name);
    s.c(static_cast<Eigen::Index>(k), i) = 1.0;
    if (d == SupportDof::roll) s.c(1, i) = -h;
    if (d == SupportDof::pitch) s.c(0, i) = h;
  }
  constexpr const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (std::size_t k = 0; k < 6; ++k) {
    if (listed[k]) continue;
    for (const auto& [what, values] :
         {std::pair{"mass", &o.mass}, std::pair{"stiffness", &o.stiffness},
          std::pair{"damping", &o.damping}})
      require(!is_set((*values)[k]), std::string("support.") + what + "." + names[k],
              (*values)[k], "not given: " + std::string(names[k]) +
                                " is not in support.degrees_of_freedom");
  }
  s.governor.throttle.setZero(n);
  s.free_flight = o.free_flight;
  return s;
}

}  // namespace rotorcraft::stability
