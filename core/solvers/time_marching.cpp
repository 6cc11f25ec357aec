#include "core/solvers/time_marching.hpp"

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include <Eigen/LU>

#include "base/error.hpp"

namespace rotorcraft::solvers {

TimeMarchingResult march_to_periodic(const DynamicComponent& c, const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& q_dot0, int max_harmonic,
                                     const TimeMarchingOptions& o) {
  return march_to_periodic(c, q0, q_dot0, Eigen::VectorXd(), max_harmonic, o);
}

TimeMarchingResult march_to_periodic(const DynamicComponent& c, const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& q_dot0, const Eigen::VectorXd& x0,
                                     int max_harmonic, const TimeMarchingOptions& o) {
  const int n = c.dof_count();
  const int m = c.state_count();
  require(x0.size() == m, "initial states", x0.size(),
          "one per first-order state (" + std::to_string(m) + ")");
  const int S = o.steps_per_revolution;
  const double h = 2.0 * std::numbers::pi / S;
  const Eigen::MatrixXd Minv = c.mass().inverse();
  const Eigen::MatrixXd& K = c.stiffness();
  const std::unique_ptr<dynamics::Workspace> work = c.make_workspace();
  Eigen::VectorXd g(n);
  // State y = (q, q', x); y' = (q', M^-1 (g - K q), f).
  auto rhs = [&](double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                 const Eigen::VectorXd& x, Eigen::VectorXd& dq, Eigen::VectorXd& dv,
                 Eigen::VectorXd& dx) {
    c.forcing(psi, q, v, x, *work, g);
    dq = v;
    dv = Minv * (g - K * q);
    if (m > 0) c.state_rate(psi, q, v, x, *work, dx);
  };
  Eigen::VectorXd q = q0, v = q_dot0, x = x0;
  Eigen::VectorXd k1q(n), k1v(n), k2q(n), k2v(n), k3q(n), k3v(n), k4q(n), k4v(n);
  Eigen::VectorXd k1x(m), k2x(m), k3x(m), k4x(m);
  TimeMarchingResult r;
  r.history.resize(n + m, S);
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    const Eigen::VectorXd q_start = q, v_start = v, x_start = x;
    for (int k = 0; k < S; ++k) {
      const double psi = k * h;
      r.history.col(k).head(n) = q;
      if (m > 0) r.history.col(k).tail(m) = x;
      rhs(psi, q, v, x, k1q, k1v, k1x);
      rhs(psi + h / 2, q + h / 2 * k1q, v + h / 2 * k1v, x + h / 2 * k1x, k2q, k2v, k2x);
      rhs(psi + h / 2, q + h / 2 * k2q, v + h / 2 * k2v, x + h / 2 * k2x, k3q, k3v, k3x);
      rhs(psi + h, q + h * k3q, v + h * k3v, x + h * k3x, k4q, k4v, k4x);
      q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (m > 0) x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    }
    r.revolutions = rev;
    if (!q.allFinite() || !x.allFinite()) {
      r.status = SolverStatus::diverged;
      return r;
    }
    double change = std::max((q - q_start).cwiseAbs().maxCoeff(),
                             (v - v_start).cwiseAbs().maxCoeff());
    if (m > 0) change = std::max(change, (x - x_start).cwiseAbs().maxCoeff());
    if (change < o.tolerance) {
      r.status = SolverStatus::converged;
      break;
    }
  }
  // Harmonics of the last revolution by the trapezoidal rule (spectrally exact for periodic
  // band-limited data), beta_n = (1/S) sum q_k e^{-i n psi_k}.
  r.harmonics = Eigen::MatrixXcd::Zero(n + m, max_harmonic + 1);
  for (int k = 0; k < S; ++k)
    for (int mh = 0; mh <= max_harmonic; ++mh)
      r.harmonics.col(mh) += r.history.col(k).cast<std::complex<double>>() *
                             std::polar(1.0 / S, -mh * k * h);
  return r;
}

}  // namespace rotorcraft::solvers
