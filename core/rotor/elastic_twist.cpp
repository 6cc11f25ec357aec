// The elastic blade's twist degrees of freedom (rigid pitch with control-system flexibility,
// elastic torsion) and the couplings of pitch with bending (seed Part I section 2.2; derivation
// in docs/theory/elastic-blade-pitch.md).
#include <cmath>

#include "base/error.hpp"
#include "core/rotor/elastic_blade.hpp"

namespace rotorcraft::rotor {

namespace {

void widen(Eigen::MatrixXd& x, Eigen::Index extra) {
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), x.cols() + extra);
  y.leftCols(x.cols()) = x;
  x = std::move(y);
}

void lengthen(Eigen::VectorXd& x, const Eigen::VectorXd& tail) {
  Eigen::VectorXd y(x.size() + tail.size());
  y.head(x.size()) = x;
  y.tail(tail.size()) = tail;
  x = std::move(y);
}

// The mass and stiffness matrices of the dofs so far (diagonal unless a hub rotation made them
// full).
void full_matrices(const ModalBlade& b, Eigen::MatrixXd& M, Eigen::MatrixXd& K) {
  if (b.mass_matrix.size() > 0) {
    M = b.mass_matrix;
    K = b.stiffness_matrix;
  } else {
    M = b.mass.asDiagonal();
    K = b.nu2.cwiseProduct(b.mass).asDiagonal();
  }
}

}  // namespace

void add_twist(ModalBlade& b, const RotorModel& model, const structure::BladeStructure& blade,
               const TwistOptions& o) {
  const double R = model.radius, Omega = model.omega;
  const bool pitch = o.torsion.control_stiffness >= 0;
  const Eigen::Index n0 = b.nu2.size(), G = b.grid_r.size(), P = b.w.rows();
  const int bending_first = b.hub_dof >= 0 ? 1 : 0;
  // Kinematic pitch-bending coupling of the bending dofs: tan(delta3) times the flap rotation at
  // the root, plus K_Pi as given.
  b.pitch_coupling = model.pitch_flap * b.root_slope;
  if (!o.pitch_coupling.empty()) {
    require(static_cast<Eigen::Index>(o.pitch_coupling.size()) == n0 - bending_first,
            "rotor.blade.modes.pitch_coupling", o.pitch_coupling.size(),
            "one value per bending mode (" + std::to_string(n0 - bending_first) + ")");
    for (std::size_t k = 0; k < o.pitch_coupling.size(); ++k)
      b.pitch_coupling[bending_first + static_cast<Eigen::Index>(k)] += o.pitch_coupling[k];
  }
  b.pitch_bearing = o.torsion.offset / R;
  const double rho_R4 = model.density * std::pow(R, 4);
  b.grid_I_theta = Eigen::VectorXd::Zero(G);
  if (o.polar_inertia_given)
    for (Eigen::Index i = 0; i < G; ++i)
      b.grid_I_theta[i] = structure::section_at(blade.sections, b.grid_r[i] * R).I_theta / rho_R4;
  const Eigen::Index T = (pitch ? 1 : 0) + o.count;
  if (T == 0) return;
  require(o.polar_inertia_given, "rotor.blade.structure.polar_inertia", "(not given)",
          "the polar inertia per length (kg m), needed by the torsion modes and the rigid pitch");
  // Shapes: the rigid pitch (1 outboard of the pitch bearing), then the torsion modes
  // cantilevered at the bearing (the rigid pitch carries the control-system flexibility).
  Eigen::MatrixXd shape_points = Eigen::MatrixXd::Zero(P, T), shape_grid = Eigen::MatrixXd::Zero(G, T);
  Eigen::VectorXd elastic_nu2 = Eigen::VectorXd::Zero(T);
  Eigen::Index col = 0;
  if (pitch) {
    for (Eigen::Index i = 0; i < P; ++i)
      shape_points(i, 0) = model.points[static_cast<std::size_t>(i)].r >= b.pitch_bearing ? 1.0 : 0.0;
    for (Eigen::Index i = 0; i < G; ++i)
      shape_grid(i, 0) = b.grid_r[i] >= b.pitch_bearing - 1e-12 ? 1.0 : 0.0;
    col = 1;
  }
  if (o.count > 0) {
    structure::TorsionModeOptions t = o.torsion;
    t.control_stiffness = -1.0;
    t.shape_radii.clear();
    for (const auto& p : model.points) t.shape_radii.push_back(p.r * R);
    const structure::TorsionModes at_points = structure::torsion_modes(blade, t);
    require(o.count <= at_points.omega.size(), "rotor.blade.modes.torsion", o.count,
            "at most " + std::to_string(at_points.omega.size()) + " torsion modes");
    t.shape_radii.clear();
    for (Eigen::Index i = 0; i < G; ++i) t.shape_radii.push_back(b.grid_r[i] * R);
    const structure::TorsionModes on_grid = structure::torsion_modes(blade, t);
    shape_points.rightCols(o.count) = at_points.theta.leftCols(o.count);
    shape_grid.rightCols(o.count) = on_grid.theta.leftCols(o.count);
    elastic_nu2.tail(o.count) = (at_points.omega.head(o.count) / Omega).array().square();
  }
  // The twist block on the structural grid: inertia M_ab = int I_theta theta_a theta_b, the
  // propeller moment's stiffness the same, plus the elastic stiffness (omega_j / Omega)^2 M_jj
  // (so an uncoupled mode keeps its frequency) and the control stiffness.
  Eigen::MatrixXd Mt = Eigen::MatrixXd::Zero(T, T);
  for (Eigen::Index i = 0; i < G; ++i)
    Mt.noalias() += (b.grid_weight[i] * b.grid_I_theta[i]) * shape_grid.row(i).transpose() *
                    shape_grid.row(i);
  Eigen::MatrixXd Kt = Mt;
  for (Eigen::Index j = 0; j < T; ++j) Kt(j, j) += elastic_nu2[j] * Mt(j, j);
  const double rho_R5 = rho_R4 * R;
  if (pitch) {
    b.control_stiffness = o.torsion.control_stiffness / (rho_R5 * Omega * Omega);
    b.control_damping = o.control_damping / (rho_R5 * Omega);
    Kt(0, 0) += b.control_stiffness;
  }
  for (auto* x : {&b.w, &b.w_slope, &b.v, &b.v_slope, &b.grid_w, &b.grid_v, &b.grid_w_slope,
                  &b.grid_v_slope})
    widen(*x, T);
  // Block diagonal: the twist dofs couple to the others only through assemble_couplings.
  Eigen::MatrixXd M0, K0;
  full_matrices(b, M0, K0);
  b.mass_matrix = Eigen::MatrixXd::Zero(n0 + T, n0 + T);
  b.stiffness_matrix = Eigen::MatrixXd::Zero(n0 + T, n0 + T);
  b.mass_matrix.topLeftCorner(n0, n0) = M0;
  b.stiffness_matrix.topLeftCorner(n0, n0) = K0;
  b.mass_matrix.bottomRightCorner(T, T) = Mt;
  b.stiffness_matrix.bottomRightCorner(T, T) = Kt;
  lengthen(b.nu2, Kt.diagonal().cwiseQuotient(Mt.diagonal()));
  lengthen(b.mass, Mt.diagonal());
  lengthen(b.root_slope, Eigen::VectorXd::Zero(T));
  lengthen(b.lag_root_slope, Eigen::VectorXd::Zero(T));
  lengthen(b.flap_tip, Eigen::VectorXd::Zero(T));
  lengthen(b.pitch_coupling, Eigen::VectorXd::Zero(T));
  // Structural damping of the elastic torsion: c_j = g (omega_j / Omega) M_jj; the rigid pitch
  // has the control damping instead (in the forcing, with the damping estimate).
  Eigen::VectorXd damping = (blade.structural_damping * elastic_nu2.cwiseSqrt()).cwiseProduct(Mt.diagonal());
  lengthen(b.structural_damping, damping);
  b.theta = Eigen::MatrixXd::Zero(P, n0 + T);
  b.theta.rightCols(T) = shape_points;
  b.grid_theta = Eigen::MatrixXd::Zero(G, n0 + T);
  b.grid_theta.rightCols(T) = shape_grid;
  if (pitch) b.pitch_dof = static_cast<int>(n0);
  if (o.count > 0) b.torsion_first = static_cast<int>(n0 + (pitch ? 1 : 0));
}

void assemble_couplings(ModalBlade& b, const RotorModel& model, Eigen::MatrixXd& M,
                        Eigen::MatrixXd& K) {
  const Eigen::Index n = b.nu2.size(), G = b.grid_r.size();
  if (b.pitch_coupling.size() != n) b.pitch_coupling = model.pitch_flap * b.root_slope;
  if (b.grid_theta.rows() != G || b.grid_theta.cols() != n) b.grid_theta = Eigen::MatrixXd::Zero(G, n);
  if (b.theta.cols() != n) b.theta = Eigen::MatrixXd::Zero(b.w.rows(), n);
  if (b.grid_I_theta.size() != G) b.grid_I_theta = Eigen::VectorXd::Zero(G);
  if (b.grid_cg.size() != G) b.grid_cg = Eigen::VectorXd::Zero(G);
  if (b.grid_twist.size() != G) b.grid_twist = Eigen::VectorXd::Zero(G);
  // phi_a: the pitch change per unit q_a (twist shapes, and -K_Pa outboard of the bearing).
  b.grid_phi = b.grid_theta;
  for (Eigen::Index i = 0; i < G; ++i)
    if (b.grid_r[i] >= b.pitch_bearing - 1e-12) b.grid_phi.row(i) -= b.pitch_coupling.transpose();
  full_matrices(b, M, K);
  const bool twist = b.pitch_dof >= 0 || b.torsion_first >= 0;
  for (Eigen::Index i = 0; i < G; ++i) {
    const double wgt = b.grid_weight[i], r = b.grid_r[i];
    const Eigen::VectorXd phi = b.grid_phi.row(i).transpose();
    const Eigen::VectorXd th = b.grid_theta.row(i).transpose();
    // The twist dofs see the commanded pitch's kinematic part: its inertia and propeller moment
    // (the twist-twist block is already in M and K).
    if (twist && b.grid_I_theta[i] > 0) {
      const Eigen::VectorXd kin = phi - th;  // -K_P outboard of the bearing, bending dofs only
      M.noalias() += (wgt * b.grid_I_theta[i]) * th * kin.transpose();
      K.noalias() += (wgt * b.grid_I_theta[i]) * th * kin.transpose();
    }
    const double xI = b.grid_cg[i];
    if (xI == 0.0) continue;
    // Chordwise cg offset: the cg's flap and lag displacements per unit pitch are
    // -x_I cos(theta) and +x_I sin(theta) (theta the modes' pitch). Inertial coupling
    // -int m x_I (cos w_k - sin v_k) phi_a, centrifugal -int m x_I (cos r w_k' + sin (v_k - r v_k'))
    // phi_a, and the twist rows' symmetric counterparts (bending columns).
    const double th0 = b.modes_collective + b.grid_twist[i];
    const double c = std::cos(th0), s = std::sin(th0), m = wgt * b.grid_mass[i] * xI;
    const Eigen::VectorXd wk = b.grid_w.row(i).transpose(), vk = b.grid_v.row(i).transpose();
    const Eigen::VectorXd ws = b.grid_w_slope.row(i).transpose(), vs = b.grid_v_slope.row(i).transpose();
    const Eigen::VectorXd inertial = c * wk - s * vk;
    const Eigen::VectorXd centrifugal = c * r * ws + s * (vk - r * vs);
    M.noalias() -= m * inertial * phi.transpose();
    K.noalias() -= m * centrifugal * phi.transpose();
    if (twist) {
      M.noalias() -= m * th * inertial.transpose();
      K.noalias() -= m * th * centrifugal.transpose();
    }
  }
}

}  // namespace rotorcraft::rotor
