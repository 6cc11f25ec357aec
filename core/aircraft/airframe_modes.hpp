#pragma once
// The airframe's elastic modes (seed Part II section 1.2) and their response to the rotors'
// N/rev hub loads (section 2.1 and Fig. 1): modal data (frequency, generalised mass, damping
// ratio) with the mode shapes at the hubs (six components: the hub's linear displacement in m
// and rotation in rad, body axes) and at points of interest, and the mast-bending pitch feedback
// K_MC, K_MS of each hub (Delta theta_mast = -sum q_s (K_MC cos psi_m + K_MS sin psi_m)).
// The modal equation is M (q'' + 2 zeta w_k q' + w_k^2 q) = phi_hub . F_hub, solved per harmonic
// (docs/theory/airframe-vibration.md).
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace rotorcraft::aircraft {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

struct AirframeMode {
  std::string name;
  double omega = 1;          // rad/s, the mode's natural frequency
  double mass = 1;           // kg, generalised mass
  double damping_ratio = 0;  // of critical
  // Per rotor in the aircraft's order: the hub's modal displacement [x, y, z (m), roll, pitch,
  // yaw (rad)] in body axes per unit modal coordinate (zero: the mode does not move the hub),
  // and the mast-bending pitch feedback (rad of cyclic per unit modal coordinate).
  std::vector<Vector6d> hub_shape;
  std::vector<double> mast_pitch_cos, mast_pitch_sin;  // K_MC, K_MS
  std::vector<std::pair<std::string, Eigen::Vector3d>> point_shape;  // m per unit q, body axes
};

// The modal coordinate's complex amplitude at the frequency w (rad/s) under the generalised force
// Q = phi . F (N m of work per unit q), time dependence Re(q e^{i w t}).
inline std::complex<double> modal_response(const AirframeMode& m, double w,
                                           std::complex<double> Q) {
  const double wk = m.omega;
  return Q / (m.mass * std::complex<double>(wk * wk - w * w, 2.0 * m.damping_ratio * wk * w));
}

}  // namespace rotorcraft::aircraft
