#include "core/solvers/harmonic_balance.hpp"

#include <cmath>
#include <numbers>

#include "base/error.hpp"

namespace rotorcraft::solvers {

using cd = std::complex<double>;

namespace {

// x = y_0 + 2 Re sum_{n >= 1} y_n e^{i n psi} of the rows of y, with the first and second
// derivatives when asked for. Sizes the outputs only when they differ (no allocation in loops).
template <class Rows>
void synthesize(const Rows& y, double psi, Eigen::VectorXd& x, Eigen::VectorXd* x_dot,
                Eigen::VectorXd* x_ddot) {
  const auto rows = y.rows();
  const int L = static_cast<int>(y.cols()) - 1;
  x = y.col(0).real();
  if (x_dot) x_dot->setZero(rows);
  if (x_ddot) x_ddot->setZero(rows);
  for (int n = 1; n <= L; ++n) {
    const cd e = std::polar(1.0, n * psi);
    for (Eigen::Index d = 0; d < rows; ++d) {
      const cd b = y(d, n) * e;  // x = y_0 + 2 Re sum y_n e^{i n psi}
      x[d] += 2.0 * b.real();
      if (x_dot) (*x_dot)[d] += 2.0 * (cd(0.0, n) * b).real();
      if (x_ddot) (*x_ddot)[d] -= 2.0 * n * n * b.real();
    }
  }
}

// LU inverse of a transfer matrix whose disallowed rows and columns are decoupled (identity),
// those rows and columns then zeroed (no update of a disallowed harmonic).
Eigen::MatrixXcd masked_inverse(const Eigen::MatrixXcd& T, const std::vector<bool>& allowed,
                                int n, const char* what) {
  Eigen::FullPivLU<Eigen::MatrixXcd> lu(T);
  require(lu.isInvertible(), "solution.harmonics", n, what);
  Eigen::MatrixXcd Ti = lu.inverse();
  for (std::size_t d = 0; d < allowed.size(); ++d)
    if (!allowed[d]) {
      Ti.row(static_cast<Eigen::Index>(d)).setZero();
      Ti.col(static_cast<Eigen::Index>(d)).setZero();
    }
  return Ti;
}

void decouple(Eigen::MatrixXcd& T, const std::vector<bool>& allowed) {
  for (std::size_t d = 0; d < allowed.size(); ++d)
    if (!allowed[d]) {
      const auto i = static_cast<Eigen::Index>(d);
      T.row(i).setZero();
      T.col(i).setZero();
      T(i, i) = 1.0;
    }
}

}  // namespace

int default_harmonics(int azimuth_steps) { return azimuth_steps / 3; }

double smoothing_factor(int n, int J) {
  if (n == 0) return 1.0;
  const double x = std::numbers::pi * n / J;
  const double k = std::sin(x) / x;
  return k * k;
}

HarmonicBalance::HarmonicBalance(const DynamicComponent& component,
                                 const HarmonicBalanceOptions& options)
    : component_(component), options_(options), work_(component.make_workspace()) {
  J_ = options.azimuth_steps;
  L_ = options.harmonics < 0 ? default_harmonics(J_) : options.harmonics;
  n_ = component.dof_count();
  m_ = component.state_count();
  const int N = n_ + m_;
  require(J_ >= 4, "solution.azimuth_steps", J_, "must be >= 4");
  require(L_ >= 1 && 2 * L_ < J_, "solution.harmonics", L_,
          "must be between 1 and (azimuth_steps - 1) / 2");
  const Eigen::MatrixXd& M = component.mass();
  const Eigen::MatrixXd& K = component.stiffness();
  const Eigen::MatrixXd& C = component.damping_estimate();
  const Eigen::MatrixXd* S = component.stiffness_estimate();
  const Eigen::MatrixXd KS = S ? Eigen::MatrixXd(K + *S) : K;
  Eigen::MatrixXd A;
  if (m_ > 0) {
    A = component.state_decay_estimate();
    require(A.rows() == m_ && A.cols() == m_, "state_decay_estimate", A.rows(),
            "an m x m matrix (m = " + std::to_string(m_) + " first-order states)");
  }
  K_n_.resize(L_ + 1);
  T_.resize(L_ + 1);
  H_inv_.resize(L_ + 1);
  allowed_.resize(L_ + 1);
  for (int n = 0; n <= L_; ++n) {
    K_n_[n] = smoothing_factor(n, J_);
    // H_n = K - n^2 M + i n K_n C, C multiplied by K_n for consistency with the Fourier
    // analysis of C q' inside F (seed).
    Eigen::MatrixXcd H = (KS - double(n * n) * M).cast<cd>() + cd(0.0, n * K_n_[n]) * C.cast<cd>();
    // Disallowed harmonics: decouple the row and column, then zero them in the inverse.
    std::vector<bool> allowed(n_);
    for (int d = 0; d < n_; ++d) allowed[d] = component.harmonic_allowed(d, n);
    decouple(H, allowed);
    const Eigen::MatrixXcd Hi = masked_inverse(
        H, allowed, n,
        "H_n = K - n^2 M + i n C is singular at this harmonic: the degree of freedom is "
        "undamped at resonance (add damping or change its frequency)");
    allowed_[n].resize(N);
    for (int d = 0; d < n_; ++d) allowed_[n][d] = allowed[d] ? 1.0 : 0.0;
    if (m_ == 0) {
      T_[n] = H;
      H_inv_[n] = Hi;
      continue;
    }
    // The states: P_n = i n + K_n A (A analysed with K_n inside G, as C inside F).
    Eigen::MatrixXcd P = cd(0.0, n) * Eigen::MatrixXcd::Identity(m_, m_) + K_n_[n] * A.cast<cd>();
    std::vector<bool> allowed_x(m_);
    for (int k = 0; k < m_; ++k) allowed_x[k] = component.harmonic_allowed(n_ + k, n);
    decouple(P, allowed_x);
    const Eigen::MatrixXcd Pi = masked_inverse(
        P, allowed_x, n,
        "P_n = i n + K_n A is singular at this harmonic: the state decay estimate A must be "
        "invertible");
    for (int k = 0; k < m_; ++k) allowed_[n][n_ + k] = allowed_x[k] ? 1.0 : 0.0;
    T_[n] = Eigen::MatrixXcd::Zero(N, N);
    T_[n].topLeftCorner(n_, n_) = H;
    T_[n].bottomRightCorner(m_, m_) = P;
    H_inv_[n] = Eigen::MatrixXcd::Zero(N, N);
    H_inv_[n].topLeftCorner(n_, n_) = Hi;
    H_inv_[n].bottomRightCorner(m_, m_) = Pi;
  }
  phase_.assign(J_, std::vector<cd>(L_ + 1));
  for (int j = 0; j < J_; ++j)
    for (int n = 0; n <= L_; ++n) phase_[j][n] = std::polar(1.0, -n * azimuth(j));
  beta_ = Harmonics::Zero(N, L_ + 1);
  F_last_ = Eigen::MatrixXd::Zero(N, J_);
}

double HarmonicBalance::azimuth(int j) const { return 2.0 * std::numbers::pi * j / J_; }

void HarmonicBalance::evaluate(const Harmonics& beta, double psi, Eigen::VectorXd& q,
                               Eigen::VectorXd& q_dot, Eigen::VectorXd& q_ddot) {
  synthesize(beta, psi, q, &q_dot, &q_ddot);
}

void HarmonicBalance::evaluate(double psi, Eigen::VectorXd& q, Eigen::VectorXd& q_dot,
                               Eigen::VectorXd& q_ddot) const {
  synthesize(beta_.topRows(n_), psi, q, &q_dot, &q_ddot);
}

void HarmonicBalance::evaluate_states(double psi, Eigen::VectorXd& x) const {
  synthesize(beta_.bottomRows(m_), psi, x, nullptr, nullptr);
}

void HarmonicBalance::set_state(const Harmonics& beta, const Eigen::MatrixXd& last_forcing) {
  const int N = n_ + m_;
  require(beta.rows() == N && beta.cols() == L_ + 1, "harmonics", beta.rows(),
          "shape must match the solver ((dofs + states) x (L + 1))");
  require(last_forcing.rows() == N && last_forcing.cols() == J_, "last forcing",
          last_forcing.rows(), "shape must match the solver ((dofs + states) x J)");
  beta_ = beta;
  F_last_ = last_forcing;
}

HarmonicBalanceResult HarmonicBalance::solve(const Monitor& monitor) {
  HarmonicBalanceResult result;
  const int N = n_ + m_;
  const Eigen::MatrixXd& C = component_.damping_estimate();
  const Eigen::MatrixXd* S = component_.stiffness_estimate();
  static const Eigen::MatrixXd no_states(0, 0);
  const Eigen::MatrixXd& A = m_ > 0 ? component_.state_decay_estimate() : no_states;
  dynamics::Workspace& work = *work_;
  Eigen::VectorXd q(n_), qd(n_), qdd(n_), g(n_), F(n_), dF(n_);
  Eigen::VectorXd x(m_), f(m_), G(m_), dG(m_);
  Eigen::VectorXcd dFc(N), scaled(N);
  Eigen::MatrixXd prev(N, J_), curr(N, J_);
  // The motion and states at azimuth j from the present harmonics.
  auto at = [&](double psi) {
    evaluate(psi, q, qd, qdd);
    if (m_ > 0) evaluate_states(psi, x);
  };
  // F = g + C q' (+ S q) and G = f + A x at the present motion, psi.
  auto right_hand_sides = [&](double psi) {
    component_.forcing(psi, q, qd, x, work, g);
    F.noalias() = C * qd;
    if (S) F.noalias() += *S * q;
    F += g;
    if (m_ > 0) {
      component_.state_rate(psi, q, qd, x, work, f);
      G.noalias() = A * x;
      G += f;
    }
  };
  auto sample = [&](Eigen::MatrixXd& out) {
    for (int j = 0; j < J_; ++j) {
      at(azimuth(j));
      out.col(j).head(n_) = q;
      if (m_ > 0) out.col(j).tail(m_) = x;
    }
  };
  sample(prev);
  // Cold start (no harmonics, no stored forcing): the first estimate is the linear response to
  // the forcing at zero motion, beta_n = H_n^-1 F_n (and chi_n = P_n^-1 G_n). The invariant of
  // the seed's incremental update, beta_n = H_n^-1 (K_n / J) sum_j (F_j)_last e^{-i n psi_j},
  // then holds; a warm start keeps both the harmonics and the stored forcing of its last
  // revolution, so it holds too.
  if (beta_.isZero(0.0) && F_last_.isZero(0.0)) {
    for (int j = 0; j < J_; ++j) {
      at(azimuth(j));
      component_.forcing(azimuth(j), q, qd, x, work, g);
      F_last_.col(j).head(n_) = g + C * qd;  // this association, as before the states existed
      if (S) F_last_.col(j).head(n_).noalias() += *S * q;
      if (m_ > 0) {
        component_.state_rate(azimuth(j), q, qd, x, work, f);
        F_last_.col(j).tail(m_) = f + A * x;
      }
    }
    for (int n = 0; n <= L_; ++n) {
      Eigen::VectorXcd Fn = Eigen::VectorXcd::Zero(N);
      for (int j = 0; j < J_; ++j) Fn += F_last_.col(j).cast<cd>() * phase_[j][n];
      beta_.col(n) = H_inv_[n] * (Fn * (K_n_[n] / J_));
    }
  }
  for (int rev = 1; rev <= options_.max_revolutions; ++rev) {
    for (int j = 0; j < J_; ++j) {
      const double psi = azimuth(j);
      at(psi);
      right_hand_sides(psi);
      dF = F - F_last_.col(j).head(n_);
      F_last_.col(j).head(n_) = F;
      dFc.head(n_) = dF.cast<cd>();
      if (m_ > 0) {
        dG = G - F_last_.col(j).tail(m_);
        F_last_.col(j).tail(m_) = G;
        dFc.tail(m_) = dG.cast<cd>();
      }
      for (int n = 0; n <= L_; ++n) {
        scaled = dFc * (K_n_[n] / J_ * phase_[j][n]);
        beta_.col(n).noalias() += H_inv_[n] * scaled;  // no temporaries in the azimuth loop
      }
    }
    sample(curr);
    double rms = 0.0;
    for (int d = 0; d < N; ++d) {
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

HarmonicBalance::Workspace HarmonicBalance::make_workspace() const {
  const int N = n_ + m_;
  Workspace w;
  w.component = component_.make_workspace();
  for (auto* v : {&w.q, &w.q_dot, &w.q_ddot, &w.g, &w.F}) v->setZero(n_);
  for (auto* v : {&w.x, &w.f, &w.G}) v->setZero(m_);
  w.phi.setZero(N);
  w.transform.setZero(N, L_ + 1);
  w.result.setZero(N, L_ + 1);
  return w;
}

void HarmonicBalance::residual(const Harmonics& y, Workspace& w, Eigen::VectorXd& r) const {
  const int N = n_ + m_;
  if (y.rows() != N || y.cols() != L_ + 1 || w.phi.size() != N || !w.component)
    throw InputError("harmonic balance residual", "harmonics or workspace of another shape",
                     "(dofs + states) x (L + 1) harmonics and a workspace from make_workspace()");
  static const Eigen::MatrixXd no_states(0, 0);
  const Eigen::MatrixXd& C = component_.damping_estimate();
  const Eigen::MatrixXd* S = component_.stiffness_estimate();
  const Eigen::MatrixXd& A = m_ > 0 ? component_.state_decay_estimate() : no_states;
  // Phi_n = (1/J) sum_j Phi_j e^{-i n psi_j}, Phi_j = (g + C q' + S q, f + A x) at psi_j, the same
  // right-hand sides, in the same order, as solve().
  w.transform.setZero();
  for (int j = 0; j < J_; ++j) {
    const double psi = azimuth(j);
    synthesize(y.topRows(n_), psi, w.q, &w.q_dot, &w.q_ddot);
    if (m_ > 0) synthesize(y.bottomRows(m_), psi, w.x, nullptr, nullptr);
    component_.forcing(psi, w.q, w.q_dot, w.x, *w.component, w.g);
    w.F.noalias() = C * w.q_dot;
    if (S) w.F.noalias() += *S * w.q;
    w.F += w.g;
    w.phi.head(n_) = w.F.cast<cd>();
    if (m_ > 0) {
      component_.state_rate(psi, w.q, w.q_dot, w.x, *w.component, w.f);
      w.G.noalias() = A * w.x;
      w.G += w.f;
      w.phi.tail(m_) = w.G.cast<cd>();
    }
    for (int n = 0; n <= L_; ++n) w.transform.col(n) += w.phi * phase_[j][n];
  }
  // R_n = T_n y_n - K_n Phi_n on the allowed rows; y on the disallowed ones (T_n's identity).
  for (int n = 0; n <= L_; ++n) {
    w.result.col(n).noalias() = T_[n] * y.col(n);
    w.result.col(n) -= (K_n_[n] / J_) * w.transform.col(n).cwiseProduct(allowed_[n]);
  }
  pack(w.result, r);
}

void HarmonicBalance::pack(const Harmonics& y, Eigen::VectorXd& v) const {
  const int N = n_ + m_;
  v.resize(unknown_count());
  v.head(N) = y.col(0).real();
  for (int n = 1; n <= L_; ++n) {
    v.segment((2 * n - 1) * N, N) = y.col(n).real();
    v.segment(2 * n * N, N) = y.col(n).imag();
  }
}

void HarmonicBalance::unpack(const Eigen::VectorXd& v, Harmonics& y) const {
  const int N = n_ + m_;
  require(v.size() == unknown_count(), "packed harmonics", v.size(),
          "size (dofs + states) (2 L + 1) = " + std::to_string(unknown_count()));
  y.resize(N, L_ + 1);
  y.col(0) = v.head(N).cast<cd>();
  for (int n = 1; n <= L_; ++n) {
    y.col(n).real() = v.segment((2 * n - 1) * N, N);
    y.col(n).imag() = v.segment(2 * n * N, N);
  }
}

}  // namespace rotorcraft::solvers
