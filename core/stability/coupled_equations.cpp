#include "core/stability/coupled_equations.hpp"

#include <numbers>

#include <Eigen/LU>

#include "base/error.hpp"

namespace rotorcraft::stability {

void CoupledEquations::set_zero(int nx, int nz) {
  A2.setZero(nx, nx);
  A1.setZero(nx, nx);
  A0.setZero(nx, nx);
  Az.setZero(nx, nz);
  T.setZero(nz, nz);
  W2.setZero(nz, nx);
  Zx.setZero(nz, nx);
  Zv.setZero(nz, nx);
  Zz.setZero(nz, nz);
}

CoupledEquations& CoupledEquations::operator+=(const CoupledEquations& o) {
  A2 += o.A2; A1 += o.A1; A0 += o.A0; Az += o.Az;
  T += o.T; W2 += o.W2; Zx += o.Zx; Zv += o.Zv; Zz += o.Zz;
  return *this;
}

CoupledEquations& CoupledEquations::operator*=(double f) {
  A2 *= f; A1 *= f; A0 *= f; Az *= f;
  T *= f; W2 *= f; Zx *= f; Zv *= f; Zz *= f;
  return *this;
}

namespace {

// d(mu_x, mu_y, mu_z) / d(hub displacement a) and / d(hub velocity a'): the blades' own
// perturbation of the air velocity (perturbed_condition), which is linear in these inputs, so a
// unit difference is exact.
void wind_sensitivity(const CouplingModel& m, Eigen::Matrix<double, 3, 6>& d_a,
                      Eigen::Matrix<double, 3, 6>& d_adot) {
  rotor::BladeCondition trim;
  trim.flight.mu_x = m.mu_x;
  trim.flight.mu_y = m.mu_y;
  trim.inflow.mu_z = m.mu_z;
  const Eigen::VectorXd zero6 = Eigen::VectorXd::Zero(6), zero3 = Eigen::VectorXd::Zero(3);
  auto mu = [](const rotor::BladeCondition& c) {
    return Eigen::Vector3d(c.flight.mu_x, c.flight.mu_y, c.inflow.mu_z);
  };
  const Eigen::Vector3d base = mu(trim);
  for (int k = 0; k < 6; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(6, k);
    d_a.col(k) = mu(perturbed_condition(trim, e, zero6, zero6, zero3)) - base;
    d_adot.col(k) = mu(perturbed_condition(trim, zero6, e, zero6, zero3)) - base;
  }
}

}  // namespace

CoupledEquations assemble(const CouplingModel& model, double psi,
                          const std::vector<BladeTerm>& blades) {
  const RotorCoordinateSet& coords = *model.coordinates;
  const SupportModel& support = *model.support;
  const GovernorModel& gov = support.governor;
  const bool inflow = model.inflow && model.inflow->model != InflowDynamicsModel::off;
  const bool governed = gov.input != aircraft::GovernorInput::none;
  const bool collective = gov.input == aircraft::GovernorInput::collective;
  const int nR = coords.size(), nS = support.size(), nx = nR + nS;
  const int ni = inflow ? 3 : 0, ng = governed ? gov.states() : 0, nz = ni + ng;
  const int n = coords.blade_dofs();
  CoupledEquations e;
  e.set_zero(nx, nz);
  e.inflow_states = ni;
  const Eigen::MatrixXd& c = support.c;
  // The rotor's aerodynamic coefficients (C_T, -C_My, C_Mx) from one blade's (force z, moment x,
  // moment y): rotor coefficients divide the N blades' sum by pi (rotor_solver.cpp).
  Eigen::Matrix3d S;
  S << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  S /= std::numbers::pi;
  Eigen::MatrixXd Pq = Eigen::MatrixXd::Zero(3, nx), Pv = Eigen::MatrixXd::Zero(3, nx);
  Eigen::Matrix3d Pz = Eigen::Matrix3d::Zero();
  // The generalised forces of a unit governor output dtheta (on the left-hand side, x rows) and
  // its aerodynamic coefficients (for the inflow).
  Eigen::VectorXd Gx = Eigen::VectorXd::Zero(nx);
  Eigen::Vector3d Pc = Eigen::Vector3d::Zero();
  Eigen::MatrixXd T, Td, Tdd;
  for (const BladeTerm& b : blades) {
    const BladeLinearisation& L = *b.linear;
    require(L.dofs == n, "blade linearisation dofs", L.dofs, "the coordinates' blade dofs");
    coords.transform(b.blade, psi, T, Td, Tdd);
    const double w = b.weight;
    auto E = [&](Input in) { return L.block(L.E, in); };
    auto R = [&](Input in) { return L.block(L.R, in); };
    auto A = [&](Input in) { return L.block(L.A, in); };
    const Eigen::MatrixXd Mq = E(Input::q_ddot), Cq = E(Input::q_dot), Kq = E(Input::q);
    const Eigen::MatrixXd Tt = w * T.transpose();
    // Rotor rows: sum_m T_m^T E_m with q_m = T x, q' = T x' + T' x, q'' = T x'' + 2 T' x' + T'' x.
    e.A2.topLeftCorner(nR, nR) += Tt * Mq * T;
    e.A1.topLeftCorner(nR, nR) += Tt * (2.0 * Mq * Td + Cq * T);
    e.A0.topLeftCorner(nR, nR) += Tt * (Mq * Tdd + Cq * Td + Kq * T);
    if (collective) Gx.head(nR) += Tt * E(Input::collective);
    if (nS) {
      e.A2.topRightCorner(nR, nS) += Tt * E(Input::hub_ddot) * c;
      e.A1.topRightCorner(nR, nS) += Tt * E(Input::hub_dot) * c;
      e.A0.topRightCorner(nR, nS) += Tt * E(Input::hub) * c;
      // Support rows: M x'' + C x' + K x - c^T sum_m R_m = 0.
      const Eigen::MatrixXd Ct = w * c.transpose();
      const Eigen::MatrixXd D2 = R(Input::q_ddot), D1 = R(Input::q_dot), D0 = R(Input::q);
      e.A2.bottomLeftCorner(nS, nR) -= Ct * D2 * T;
      e.A1.bottomLeftCorner(nS, nR) -= Ct * (2.0 * D2 * Td + D1 * T);
      e.A0.bottomLeftCorner(nS, nR) -= Ct * (D2 * Tdd + D1 * Td + D0 * T);
      e.A2.bottomRightCorner(nS, nS) -= Ct * R(Input::hub_ddot) * c;
      e.A1.bottomRightCorner(nS, nS) -= Ct * R(Input::hub_dot) * c;
      e.A0.bottomRightCorner(nS, nS) -= Ct * R(Input::hub) * c;
      if (ni) e.Az.bottomLeftCorner(nS, ni) -= Ct * R(Input::inflow);
      if (collective) Gx.tail(nS) -= Ct * R(Input::collective);
    }
    if (ni) {
      e.Az.topLeftCorner(nR, ni) += Tt * E(Input::inflow);
      // The aerodynamic coefficients (no dependence on accelerations in quasi-steady strip
      // theory: the q'' and a'' columns of A are not used).
      const Eigen::MatrixXd Aq = A(Input::q), Av = A(Input::q_dot);
      Pq.leftCols(nR) += w * S * (Aq * T + Av * Td);
      Pv.leftCols(nR) += w * S * Av * T;
      if (nS) {
        Pq.rightCols(nS) += w * S * A(Input::hub) * c;
        Pv.rightCols(nS) += w * S * A(Input::hub_dot) * c;
      }
      Pz += w * S * A(Input::inflow);
      if (collective) Pc += w * S * A(Input::collective);
    }
  }
  e.A2.bottomRightCorner(nS, nS) += support.M;
  e.A1.bottomRightCorner(nS, nS) += support.C;
  e.A0.bottomRightCorner(nS, nS) += support.K;
  if (support.free_flight && nS) {
    // The steady hub force turns with the body: the translations' rows get -(alpha x F0), alpha
    // the body's rotation, alpha x F0 = -[F0]x alpha. Only the translations: on the rotations
    // the tilted force's moment about the c.g. and that of the hub's displacement add up to
    // alpha x (the steady moment about the c.g.), zero at trim (docs/theory/flight-dynamics.md).
    Eigen::Matrix3d F0x;
    const Eigen::Vector3d& F0 = support.steady_force;
    F0x << 0, -F0.z(), F0.y(), F0.z(), 0, -F0.x(), -F0.y(), F0.x(), 0;
    Eigen::MatrixXd cF = c.topRows(3);
    for (int i = 0; i < nS; ++i)
      if (i >= static_cast<int>(support.dofs.size()) ||
          static_cast<int>(support.dofs[static_cast<std::size_t>(i)]) >= 3)
        cF.col(i).setZero();  // a rotation's (or drive train's) row
    e.A0.bottomRightCorner(nS, nS) += cF.transpose() * F0x * c.bottomRows(3);
  }
  if (governed) {
    // dtheta = out_z z_g + out_x x_S + out_v x_S': the throttle's torque on the support's
    // degrees of freedom is on the right-hand side (-), the collective's blade terms on the left.
    if (nS) Gx.tail(nS) -= gov.throttle;
    e.A0.rightCols(nS) += Gx * gov.out_x;
    e.A1.rightCols(nS) += Gx * gov.out_v;
    if (ng) e.Az.rightCols(ng) += Gx * gov.out_z;
    if (ni) {
      Pq.rightCols(nS) += Pc * gov.out_x;
      Pv.rightCols(nS) += Pc * gov.out_v;
    }
  }
  if (ni) {
    const InflowDynamics& d = *model.inflow;
    // C~_T's hub-velocity correction and the ground effect (dynamic_inflow.hpp).
    Eigen::Matrix<double, 3, 6> dmu_a, dmu_adot;
    wind_sensitivity(model, dmu_a, dmu_adot);
    if (nS) {
      Pq.row(0).tail(nS) += d.ct_velocity.transpose() * dmu_a * c;
      Pv.row(0).tail(nS) += d.ct_velocity.transpose() * dmu_adot * c;
    }
    // T z' + z = L c + (dl_dz z_hub, 0, 0).
    e.T.topLeftCorner(3, 3) = d.T;
    e.Zx.topRows(3) = d.L * Pq;
    e.Zv.topRows(3) = d.L * Pv;
    e.Zz.topLeftCorner(3, 3) = d.L * Pz - Eigen::Matrix3d::Identity();
    if (ng) e.Zz.topRightCorner(3, ng) = d.L * Pc * gov.out_z;
    if (nS) e.Zx.row(0).tail(nS) += d.dl_dz * c.row(2);
  }
  if (ng) {
    e.T.bottomRightCorner(ng, ng) = gov.T;
    e.Zx.bottomRightCorner(ng, nS) = gov.Zx;
    e.Zv.bottomRightCorner(ng, nS) = gov.Zv;
    e.Zz.bottomRightCorner(ng, ng) = gov.Zz;
  }
  return e;
}

CoupledEquations quasistatic(const CoupledEquations& in, bool inflow, const std::vector<int>& dofs,
                             std::vector<int>& kept) {
  CoupledEquations e = in;
  const int nx = e.dofs();
  if (inflow && e.inflow_states > 0) {
    // The inflow rows 0 = W2_i x'' - Zx_i x - Zv_i x' - Zz_ii z_i - Zz_ig z_g give
    // z_i = P (W2_i x'' - Zx_i x - Zv_i x' - Zz_ig z_g), P = Zz_ii^-1, substituted into the
    // second-order rows (Az_i) and the governor's rows (Zz_gi); the governor's states z_g stay.
    const int ni = e.inflow_states, ng = e.states() - ni;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(e.Zz.topLeftCorner(ni, ni));
    require(lu.isInvertible(), "stability.quasistatic", "inflow",
            "an invertible inflow gain (the quasistatic inflow has no solution)");
    const Eigen::MatrixXd P = lu.inverse();
    const Eigen::MatrixXd W2i = e.W2.topRows(ni), Zxi = e.Zx.topRows(ni), Zvi = e.Zv.topRows(ni);
    const Eigen::MatrixXd Zig = e.Zz.topRightCorner(ni, ng);
    const Eigen::MatrixXd G = e.Az.leftCols(ni) * P;
    CoupledEquations r;
    r.set_zero(nx, ng);
    r.A2 = e.A2 + G * W2i;
    r.A1 = e.A1 - G * Zvi;
    r.A0 = e.A0 - G * Zxi;
    if (ng) {
      const Eigen::MatrixXd H = e.Zz.bottomLeftCorner(ng, ni) * P;
      r.Az = e.Az.rightCols(ng) - G * Zig;
      r.T = e.T.bottomRightCorner(ng, ng);
      r.W2 = e.W2.bottomRows(ng) - H * W2i;
      r.Zx = e.Zx.bottomRows(ng) - H * Zxi;
      r.Zv = e.Zv.bottomRows(ng) - H * Zvi;
      r.Zz = e.Zz.bottomRightCorner(ng, ng) - H * Zig;
    }
    e = r;
  }
  std::vector<bool> q(static_cast<std::size_t>(nx), false);
  for (int i : dofs) q[static_cast<std::size_t>(i)] = true;
  kept.clear();
  std::vector<int> zero;
  for (int i = 0; i < nx; ++i) (q[static_cast<std::size_t>(i)] ? zero : kept).push_back(i);
  if (zero.empty()) return e;
  const int n1 = static_cast<int>(kept.size()), n0 = static_cast<int>(zero.size());
  const int nz = e.states();
  auto sub = [](const Eigen::MatrixXd& M, const std::vector<int>& rows,
                const std::vector<int>& cols) {
    Eigen::MatrixXd out(rows.size(), cols.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < cols.size(); ++j) out(i, j) = M(rows[i], cols[j]);
    return out;
  };
  std::vector<int> all_z(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k) all_z[static_cast<std::size_t>(k)] = k;
  // x0 = -A0_00^-1 (A2_01 x1'' + A1_01 x1' + A0_01 x1 + Az_0 z) = S2 x1'' + S1 x1' + S0 x1 + Sz z.
  Eigen::FullPivLU<Eigen::MatrixXd> lu(sub(e.A0, zero, zero));
  require(lu.isInvertible(), "stability.quasistatic", "dofs",
          "quasistatic degrees of freedom with an invertible stiffness");
  const Eigen::MatrixXd inv = -lu.inverse();
  const Eigen::MatrixXd S2 = inv * sub(e.A2, zero, kept), S1 = inv * sub(e.A1, zero, kept),
                        S0 = inv * sub(e.A0, zero, kept);
  const Eigen::MatrixXd Sz = nz ? Eigen::MatrixXd(inv * e.Az(zero, Eigen::all))
                                : Eigen::MatrixXd(n0, 0);
  const Eigen::MatrixXd A0_10 = sub(e.A0, kept, zero);
  CoupledEquations r;
  r.set_zero(n1, nz);
  r.inflow_states = e.inflow_states;
  r.A2 = sub(e.A2, kept, kept) + A0_10 * S2;
  r.A1 = sub(e.A1, kept, kept) + A0_10 * S1;
  r.A0 = sub(e.A0, kept, kept) + A0_10 * S0;
  if (nz) {
    r.Az = e.Az(kept, Eigen::all) + A0_10 * Sz;
    const Eigen::MatrixXd Zx0 = e.Zx(Eigen::all, zero);
    r.T = e.T;
    r.W2 = e.W2(Eigen::all, kept) - Zx0 * S2;
    r.Zx = e.Zx(Eigen::all, kept) + Zx0 * S0;
    r.Zv = e.Zv(Eigen::all, kept) + Zx0 * S1;
    r.Zz = e.Zz + Zx0 * Sz;
  }
  return r;
}

Eigen::MatrixXd first_order_matrix(const CoupledEquations& e) {
  const int nx = e.dofs(), nz = e.states(), N = 2 * nx + nz;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(N, N), A = Eigen::MatrixXd::Zero(N, N);
  E.topLeftCorner(nx, nx).setIdentity();
  E.block(nx, nx, nx, nx) = e.A2;
  A.block(0, nx, nx, nx).setIdentity();
  A.block(nx, 0, nx, nx) = -e.A0;
  A.block(nx, nx, nx, nx) = -e.A1;
  if (nz) {
    A.block(nx, 2 * nx, nx, nz) = -e.Az;
    E.block(2 * nx, nx, nz, nx) = e.W2;
    E.block(2 * nx, 2 * nx, nz, nz) = e.T;
    A.block(2 * nx, 0, nz, nx) = e.Zx;
    A.block(2 * nx, nx, nz, nx) = e.Zv;
    A.block(2 * nx, 2 * nx, nz, nz) = e.Zz;
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(E);
  const double rcond = lu.rcond();
  require(rcond > 1e-13, "stability mass matrix", rcond,
          "a nonsingular mass matrix (a degree of freedom without inertia: make it quasistatic)");
  return lu.solve(A);
}

}  // namespace rotorcraft::stability
