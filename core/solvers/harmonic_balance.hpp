#pragma once
// Harmonic analysis method for the periodic motion, exactly as seed Part II section 2.1
// describes: J azimuth points psi_j = j 2 pi / J; harmonics n = 0..L of a complex Fourier series
// (q = sum_{n=-L}^{L} beta_n e^{i n psi}, beta_{-n} = conj(beta_n)); the forcing F = g + C q'
// analysed with the factors K_n = (J / (pi n) sin(pi n / J))^2; H_n = K - n^2 M + i n K_n C;
// the harmonics updated at every azimuth step from the change of F_j since the last revolution,
//     Delta beta_n = H_n^-1 [F_j - (F_j)_last rev] (1/J) K_n e^{-i n psi_j};
// and the rms change of the motion from one revolution to the next tested once a revolution.
//
// First-order states x' = f(psi, q, q', x) (dynamic_component.hpp; the seed iterates on its
// inflow and other states, Part II section 2.1) are solved by the same harmonic analysis, with
// x = sum chi_n e^{i n psi}: the decay estimate A is added to both sides, x' + A x = f + A x = G,
// and G is analysed with the same K_n, so
//     P_n = i n + K_n A,    Delta chi_n = P_n^-1 [G_j - (G_j)_last rev] (1/J) K_n e^{-i n psi_j},
// updated at the same azimuth steps as the motion (f and g evaluated at the same motion). At the
// fixed point i n chi_n = K_n f_n (A cancels exactly, since x sampled from L < J / 2 harmonics
// has the discrete transform chi_n): x' is, like M q'' + K q, the Fourier series of the linear
// interpolation of its J right-hand sides, the seed's representation, O((pi n / J)^2) from the
// continuous solution. The unknowns are stacked: rows 0..n-1 the dofs' harmonics beta, rows
// n..n+m-1 the states' chi; with m = 0 everything is as before.
//
// The residual of the periodic equations at given harmonics (for Newton, linearisation and the
// Jacobian checks), with T_n = diag(H_n, P_n) and Phi = (F, G):
//     R_n = T_n y_n - K_n Phi_n,  Phi_n = (1/J) sum_j Phi(psi_j; y) e^{-i n psi_j},  n = 0..L,
// whose root is exactly the fixed point of the iteration above (C and A cancel; S contributes
// its (1 - K_n) share, as in solve()). Disallowed harmonics have R = y (decoupled identity rows).
// It is a const function of the solver with the caller's Workspace: several threads may evaluate
// it on one solver and one component at once, each with its own workspace, bitwise as serially.
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/common/interrupt.hpp"
#include "core/common/status.hpp"
#include "core/dynamics/dynamic_component.hpp"
#include "core/solvers/dynamic_component.hpp"

namespace rotorcraft::solvers {

struct HarmonicBalanceOptions {
  int azimuth_steps = 24;     // J
  int harmonics = -1;         // L; -1 = J / 3
  double tolerance = 1e-6;    // epsilon on the rms motion change (rad)
  int max_revolutions = 200;
  double divergence_limit = 1e3;  // |q| beyond this (rad) = diverged
};

struct HarmonicBalanceResult {
  SolverStatus status = SolverStatus::converged;
  int revolutions = 0;
  double residual = 0;                 // last rms motion change, max over dof
  std::vector<double> history;         // per revolution
};

class HarmonicBalance {
 public:
  using Harmonics = Eigen::MatrixXcd;  // (dofs + states) x (L + 1), dofs first

  HarmonicBalance(const DynamicComponent& component, const HarmonicBalanceOptions& options);

  int azimuth_steps() const { return J_; }
  int harmonics() const { return L_; }
  int dof_count() const { return n_; }
  int state_count() const { return m_; }
  double azimuth(int j) const;

  // Iterates from the current harmonics (warm start) until converged. The stored forcing of the
  // last revolution is reset, so the first revolution rebuilds it (seed procedure).
  HarmonicBalanceResult solve(const Monitor& monitor = {});

  const Harmonics& coefficients() const { return beta_; }
  const Eigen::MatrixXd& last_forcing() const { return F_last_; }  // (dofs + states) x J
  // Warm start from another solution of the same component shape: harmonics together with the
  // forcing of their last revolution (the pair keeps the update's invariant).
  void set_state(const Harmonics& beta, const Eigen::MatrixXd& last_forcing);
  void reset() {
    beta_.setZero();
    F_last_.setZero();
  }

  // Motion from harmonics at any azimuth: q, q', q'' (the dofs); the states x.
  void evaluate(double psi, Eigen::VectorXd& q, Eigen::VectorXd& q_dot,
                Eigen::VectorXd& q_ddot) const;
  void evaluate_states(double psi, Eigen::VectorXd& x) const;
  // Every row of beta as a second-order motion.
  static void evaluate(const Harmonics& beta, double psi, Eigen::VectorXd& q,
                       Eigen::VectorXd& q_dot, Eigen::VectorXd& q_ddot);

  // Buffers of one residual evaluation (the component's workspace among them).
  struct Workspace {
    std::unique_ptr<dynamics::Workspace> component;
    Eigen::VectorXd q, q_dot, q_ddot, x, g, F, f, G;
    Eigen::VectorXcd phi;
    Eigen::MatrixXcd transform, result;  // Phi_n and R_n, (dofs + states) x (L + 1)
  };
  Workspace make_workspace() const;
  // R(y) (see the header comment) at harmonics y, packed as real numbers into r (size
  // unknown_count()). Const, allocation-free with a workspace from make_workspace().
  void residual(const Harmonics& y, Workspace& w, Eigen::VectorXd& r) const;
  // Real packing of harmonics: Re y_0, then (Re y_n, Im y_n) for n = 1..L, each a column of
  // dofs + states (Im y_0 is not an unknown: q and x are real).
  int unknown_count() const { return (n_ + m_) * (2 * L_ + 1); }
  void pack(const Harmonics& y, Eigen::VectorXd& v) const;
  void unpack(const Eigen::VectorXd& v, Harmonics& y) const;

 private:
  const DynamicComponent& component_;
  HarmonicBalanceOptions options_;
  int J_ = 0, L_ = 0, n_ = 0, m_ = 0;
  std::vector<double> K_n_;                      // smoothing factors
  std::vector<Eigen::MatrixXcd> T_;              // diag(H_n, P_n), masked (residual)
  std::vector<Eigen::MatrixXcd> H_inv_;          // diag(H_n, P_n)^-1, n = 0..L (masked)
  std::vector<Eigen::VectorXcd> allowed_;        // 1 / 0 per unknown row and harmonic
  std::vector<std::vector<std::complex<double>>> phase_;  // e^{-i n psi_j} [j][n]
  Harmonics beta_;
  Eigen::MatrixXd F_last_;                       // (dofs + states) x J
  std::unique_ptr<dynamics::Workspace> work_;    // the component's buffers for solve()
};

// Largest harmonic kept by default, L = J / 3 (seed), and the factor K_n.
int default_harmonics(int azimuth_steps);
double smoothing_factor(int n, int azimuth_steps);

}  // namespace rotorcraft::solvers
