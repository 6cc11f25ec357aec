#include "core/solvers/harmonic_balance.hpp"

#include <cmath>
#include <numbers>

#include "base/error.hpp"

namespace rotorcraft::solvers {

using cd = std::complex<double>;

int default_harmonics(int azimuth_steps) { return azimuth_steps / 3; }

double smoothing_factor(int n, int J) {
  if (n == 0) return 1.0;
  const double x = std::numbers::pi * n / J;
  const double k = std::sin(x) / x;
  return k * k;
}

HarmonicBalance::HarmonicBalance(const DynamicComponent& component,
                                 const HarmonicBalanceOptions& options)
    : component_(component), options_(options) {
  J_ = options.azimuth_steps;
  L_ = options.harmonics < 0 ? default_harmonics(J_) : options.harmonics;
  n_ = component.dof_count();
  require(J_ >= 4, "solution.azimuth_steps", J_, "must be >= 4");
  require(L_ >= 1 && 2 * L_ < J_, "solution.harmonics", L_,
          "must be between 1 and (azimuth_steps - 1) / 2");
  const Eigen::MatrixXd& M = component.mass();
  const Eigen::MatrixXd& K = component.stiffness();
  const Eigen::MatrixXd& C = component.damping_estimate();
  const Eigen::MatrixXd* S = component.stiffness_estimate();
  const Eigen::MatrixXd KS = S ? Eigen::MatrixXd(K + *S) : K;
  K_n_.resize(L_ + 1);
  H_inv_.resize(L_ + 1);
  for (int n = 0; n <= L_; ++n) {
    K_n_[n] = smoothing_factor(n, J_);
    // H_n = K - n^2 M + i n K_n C, C multiplied by K_n for consistency with the Fourier
    // analysis of C q' inside F (seed).
    Eigen::MatrixXcd H = (KS - double(n * n) * M).cast<cd>() + cd(0.0, n * K_n_[n]) * C.cast<cd>();
    // Disallowed harmonics: decouple the row and column, then zero them in the inverse.
    std::vector<bool> allowed(n_);
    for (int d = 0; d < n_; ++d) {
      allowed[d] = component.harmonic_allowed(d, n);
      if (!allowed[d]) {
        H.row(d).setZero();
        H.col(d).setZero();
        H(d, d) = 1.0;
      }
    }
    Eigen::FullPivLU<Eigen::MatrixXcd> lu(H);
    require(lu.isInvertible(), "solution.harmonics", n,
            "H_n = K - n^2 M + i n C is singular at this harmonic: the degree of freedom is "
            "undamped at resonance (add damping or change its frequency)");
    Eigen::MatrixXcd Hi = lu.inverse();
    for (int d = 0; d < n_; ++d)
      if (!allowed[d]) {
        Hi.row(d).setZero();
        Hi.col(d).setZero();
      }
    H_inv_[n] = Hi;
  }
  phase_.assign(J_, std::vector<cd>(L_ + 1));
  for (int j = 0; j < J_; ++j)
    for (int n = 0; n <= L_; ++n) phase_[j][n] = std::polar(1.0, -n * azimuth(j));
  beta_ = Harmonics::Zero(n_, L_ + 1);
  F_last_ = Eigen::MatrixXd::Zero(n_, J_);
}

double HarmonicBalance::azimuth(int j) const { return 2.0 * std::numbers::pi * j / J_; }

void HarmonicBalance::evaluate(const Harmonics& beta, double psi, Eigen::VectorXd& q,
                               Eigen::VectorXd& q_dot, Eigen::VectorXd& q_ddot) {
  const int n_dof = static_cast<int>(beta.rows());
  const int L = static_cast<int>(beta.cols()) - 1;
  q = beta.col(0).real();
  q_dot.setZero(n_dof);
  q_ddot.setZero(n_dof);
  for (int n = 1; n <= L; ++n) {
    const cd e = std::polar(1.0, n * psi);
    for (int d = 0; d < n_dof; ++d) {
      const cd b = beta(d, n) * e;  // q = beta_0 + 2 Re sum beta_n e^{i n psi}
      q[d] += 2.0 * b.real();
      q_dot[d] += 2.0 * (cd(0.0, n) * b).real();
      q_ddot[d] -= 2.0 * n * n * b.real();
    }
  }
}

void HarmonicBalance::evaluate(double psi, Eigen::VectorXd& q, Eigen::VectorXd& q_dot,
                               Eigen::VectorXd& q_ddot) const {
  evaluate(beta_, psi, q, q_dot, q_ddot);
}

void HarmonicBalance::set_state(const Harmonics& beta, const Eigen::MatrixXd& last_forcing) {
  require(beta.rows() == n_ && beta.cols() == L_ + 1, "harmonics", beta.rows(),
          "shape must match the solver (dof x (L + 1))");
  require(last_forcing.rows() == n_ && last_forcing.cols() == J_, "last forcing",
          last_forcing.rows(), "shape must match the solver (dof x J)");
  beta_ = beta;
  F_last_ = last_forcing;
}

HarmonicBalanceResult HarmonicBalance::solve(const Monitor& monitor) {
  HarmonicBalanceResult result;
  const Eigen::MatrixXd& C = component_.damping_estimate();
  const Eigen::MatrixXd* S = component_.stiffness_estimate();
  Eigen::VectorXd q(n_), qd(n_), qdd(n_), g(n_), F(n_), dF(n_);
  Eigen::VectorXcd dFc(n_), scaled(n_);
  Eigen::MatrixXd prev(n_, J_), curr(n_, J_);
  auto sample = [&](Eigen::MatrixXd& out) {
    for (int j = 0; j < J_; ++j) {
      evaluate(azimuth(j), q, qd, qdd);
      out.col(j) = q;
    }
  };
  sample(prev);
  // Cold start (no harmonics, no stored forcing): the first estimate is the linear response to
  // the forcing at zero motion, beta_n = H_n^-1 F_n. The invariant of the seed's incremental
  // update, beta_n = H_n^-1 (K_n / J) sum_j (F_j)_last e^{-i n psi_j}, then holds; a warm start
  // keeps both the harmonics and the stored forcing of its last revolution, so it holds too.
  if (beta_.isZero(0.0) && F_last_.isZero(0.0)) {
    for (int j = 0; j < J_; ++j) {
      evaluate(azimuth(j), q, qd, qdd);
      component_.forcing(azimuth(j), q, qd, g);
      F_last_.col(j) = g + C * qd;
      if (S) F_last_.col(j).noalias() += *S * q;
    }
    for (int n = 0; n <= L_; ++n) {
      Eigen::VectorXcd Fn = Eigen::VectorXcd::Zero(n_);
      for (int j = 0; j < J_; ++j) Fn += F_last_.col(j).cast<cd>() * phase_[j][n];
      beta_.col(n) = H_inv_[n] * (Fn * (K_n_[n] / J_));
    }
  }
  for (int rev = 1; rev <= options_.max_revolutions; ++rev) {
    for (int j = 0; j < J_; ++j) {
      const double psi = azimuth(j);
      evaluate(psi, q, qd, qdd);
      component_.forcing(psi, q, qd, g);
      F.noalias() = C * qd;
      if (S) F.noalias() += *S * q;
      F += g;
      dF = F - F_last_.col(j);
      F_last_.col(j) = F;
      dFc = dF.cast<cd>();
      for (int n = 0; n <= L_; ++n) {
        scaled = dFc * (K_n_[n] / J_ * phase_[j][n]);
        beta_.col(n).noalias() += H_inv_[n] * scaled;  // no temporaries in the azimuth loop
      }
    }
    sample(curr);
    double rms = 0.0;
    for (int d = 0; d < n_; ++d) {
      const double r = std::sqrt((curr.row(d) - prev.row(d)).squaredNorm() / J_);
      rms = std::max(rms, r);
    }
    prev = curr;
    result.revolutions = rev;
    result.residual = rms;
    result.history.push_back(rms);
    if (!std::isfinite(rms) || curr.cwiseAbs().maxCoeff() > options_.divergence_limit) {
      result.status = SolverStatus::diverged;
      return result;
    }
    if (rms < options_.tolerance) {
      result.status = SolverStatus::converged;
      return result;
    }
    if (monitor.stop_requested()) {
      result.status = SolverStatus::interrupted;
      return result;
    }
  }
  result.status = SolverStatus::max_iterations;
  return result;
}

}  // namespace rotorcraft::solvers
