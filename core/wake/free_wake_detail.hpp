#pragma once
// Pieces shared by the two free-wake solvers (free_wake.cpp, free_wake_age.cpp).
#include <atomic>
#include <chrono>
#include <vector>

#include <Eigen/Core>

#include "core/wake/vortex_lattice.hpp"

namespace rotorcraft::wake::detail {

// Node (l, k) of the J (K + 1) tip-vortex node array (LatticeOptions::tip_nodes layout).
inline std::size_t node_at(int J, int K, int l, int k) {
  return static_cast<std::size_t>(((l % J) + J) % J) * (static_cast<std::size_t>(K) + 1) + k;
}

inline Point3 add(const Point3& a, const Point3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

// The field the tip-vortex nodes move in: every blade's far-wake model (no near-wake unknowns;
// the seed replaces the reference blade's near wake by its far model off the blade), with the
// reference blade's bound vortex, since the nodes are off the blade.
LatticeOptions node_field(const LatticeOptions& o);

// Local induction (self-induced velocity of the curved filament within one segment length of
// interior node (l, k), which the two straight segments next to it do not give): the binormal
// velocity Gamma kappa / (4 pi) ln(l / a), kappa b from the circle through the node and its
// neighbours, l the mean segment length, a the core (Saffman, Vortex Dynamics, section 11.2).
// Returns 0 at the ends of the stored filament.
Point3 local_induction(const LatticeOptions& o, const std::vector<Point3>& nodes,
                       const std::vector<double>& gamma, int l, int k);

// Checks the options both solvers share (naming the case keys) and returns m, the free
// revolutions (free_turns, or automatic_free_turns when 0).
int checked_free_turns(const LatticeOptions& o, const std::vector<double>& gamma,
                       int max_iterations, double relaxation, int free_turns);

// Descent rate of the last stored turn (the far wake's K2): node (l, K) and (l, K - J) were
// created at the same azimuth, one revolution of age apart.
double far_descent(const LatticeOptions& o, const std::vector<Point3>& nodes);

// Anderson mixing (Anderson 1965; Walker & Ni, SIAM J. Numer. Anal. 49, 2011) of the fixed
// point x = G(x) that a relaxation sweep applies: with f_k = G(x_k) - x_k and the differences of
// the last m residuals and images, dF and dG, the next iterate is
//   x_{k+1} = x_k + beta f_k - (dX + beta dF) theta,  theta = argmin |f_k - dF theta|,
// (dX = dG - dF) which is the plain relaxation x + beta f for m = 0. The sweep's node change
// |f_k| stays the convergence measure, so the converged geometry meets the same tolerance.
// When the residual grows (a step that left the region where the secant model holds) the
// history restarts. Storage is allocated once, at construction (no allocation per sweep).
class AndersonMixing {
 public:
  AndersonMixing(Eigen::Index n, int depth);
  // x: present iterate, g: its image G(x), out: next iterate (may alias neither).
  void step(const double* x, const double* g, double beta, double* out);

 private:
  int depth_, stored_ = 0, next_ = 0;
  Eigen::MatrixXd dF_, dG_;
  Eigen::VectorXd f_, f_last_, g_last_;
  double norm_last_ = 0.0;
  bool have_last_ = false;
};

// Adds the seconds since construction to `total` on destruction (the Biot-Savart share the
// benchmarks print; two clock reads per kernel call).
class KernelTimer {
 public:
  explicit KernelTimer(std::atomic<double>& total)
      : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~KernelTimer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  KernelTimer(const KernelTimer&) = delete;
  KernelTimer& operator=(const KernelTimer&) = delete;

 private:
  std::atomic<double>& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rotorcraft::wake::detail
