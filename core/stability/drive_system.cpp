#include "core/stability/drive_system.hpp"

#include <cmath>

#include "base/error.hpp"

namespace rotorcraft::stability {
namespace {

// Grows the n x n matrix M to (n + k) x (n + k), the new rows and columns zero.
void grow(Eigen::MatrixXd& M, int rows, int cols) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(rows, cols);
  out.topLeftCorner(M.rows(), M.cols()) = M;
  M = out;
}

}  // namespace

void add_drive_train(SupportModel& s, const aircraft::DriveTrainOptions& o, double rE, double rho,
                     double R, double omega) {
  const bool elastic = is_set(o.engine_shaft_stiffness);
  const double R5 = rho * std::pow(R, 5);
  const double JE = rE * rE * o.engine_inertia / R5;  // engine inertia at rotor speed
  const double Jr = o.rotor_inertia / R5;
  const double CE = rE * rE * o.engine_damping / (R5 * omega);
  const double tau1 = o.governor.tau1 * omega, tau2 = o.governor.tau2 * omega * omega;
  const double Kp = o.governor.Kp * omega, KI = o.governor.KI;
  require(!elastic || JE > 0, "drive_train.engine_inertia", o.engine_inertia,
          "> 0 with an elastic engine shaft");
  require(o.governor.input != aircraft::GovernorInput::throttle || o.throttle_torque != 0.0,
          "drive_train.throttle_torque", o.throttle_torque, "non-zero for a throttle governor");
  const int n0 = s.size(), nd = elastic ? 2 : 1, n = n0 + nd;
  const int ps = n0, pe = n0 + 1;  // psi_s, psi_e
  for (Eigen::MatrixXd* M : {&s.M, &s.C, &s.K}) grow(*M, n, n);
  grow(s.c, 6, n);
  s.c(5, ps) = 1.0;  // the hub turns about the shaft with the rotor azimuth
  s.labels.push_back("rotor azimuth");
  // Rigid shaft: the engine turns with the rotor (psi_e = 0).
  s.M(ps, ps) += Jr + JE;
  s.C(ps, ps) += CE;
  if (elastic) {
    s.labels.push_back("engine shaft");
    s.M(ps, pe) += JE;
    s.M(pe, ps) += JE;
    s.M(pe, pe) += JE;
    s.C(ps, pe) += CE;
    s.C(pe, ps) += CE;
    s.C(pe, pe) += CE;
    s.K(pe, pe) += o.engine_shaft_stiffness / (R5 * omega * omega);
  }
  // The governor: tau2 dtheta'' + tau1 dtheta' + dtheta = sign (Kp psi_s' + KI psi_s).
  GovernorModel& g = s.governor;
  g = GovernorModel{};
  g.input = o.governor.input;
  g.throttle.setZero(n);
  const int ng = g.input == aircraft::GovernorInput::none ? 0 : tau2 > 0 ? 2 : tau1 > 0 ? 1 : 0;
  g.T.setZero(ng, ng);
  g.Zx.setZero(ng, n);
  g.Zv.setZero(ng, n);
  g.Zz.setZero(ng, ng);
  g.out_z.setZero(ng);
  g.out_x.setZero(n);
  g.out_v.setZero(n);
  if (g.input == aircraft::GovernorInput::none) return;
  const double sign = g.input == aircraft::GovernorInput::throttle ? -1.0 : 1.0;
  if (g.input == aircraft::GovernorInput::throttle) {
    // The engine's torque r_E Q_t dtheta on its own shaft: psi_s + psi_e (psi_s when rigid).
    const double Qt = rE * o.throttle_torque / (R5 * omega * omega);
    g.throttle(ps) = Qt;
    if (elastic) g.throttle(pe) = Qt;
  }
  if (ng == 0) {
    // Algebraic: dtheta = sign (Kp psi_s' + KI psi_s).
    g.out_v(ps) = sign * Kp;
    g.out_x(ps) = sign * KI;
    return;
  }
  if (ng == 1) {
    g.names = {"governor"};
    g.T(0, 0) = tau1;
    g.Zz(0, 0) = -1.0;
    g.Zv(0, ps) = sign * Kp;
    g.Zx(0, ps) = sign * KI;
  } else {
    // z_g = (dtheta, dtheta'): dtheta' = w, tau2 w' = -tau1 w - dtheta + sign (Kp psi_s' + ...).
    g.names = {"governor", "governor rate"};
    g.T(0, 0) = 1.0;
    g.Zz(0, 1) = 1.0;
    g.T(1, 1) = tau2;
    g.Zz(1, 0) = -1.0;
    g.Zz(1, 1) = -tau1;
    g.Zv(1, ps) = sign * Kp;
    g.Zx(1, ps) = sign * KI;
  }
  g.out_z(0) = 1.0;
}

}  // namespace rotorcraft::stability
