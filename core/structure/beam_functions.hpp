#pragma once
// Mode shapes of a nonrotating uniform beam on x in [0, 1] (the basis of the modified Galerkin
// method, seed Part I section 2.3), evaluated without the cancellation of cosh - cos for high
// modes (the growing exponentials are written as exp(beta (x - 1))), with two derivatives.
#include <array>

namespace rotorcraft::structure {

enum class BeamEnd { clamped_free, pinned_free };

// beta_n, n = 1, 2, ...: roots of 1 + cos b cosh b = 0 (clamped-free) or tan b = tanh b
// (pinned-free, the elastic modes; the rigid rotation is separate).
double beam_eigenvalue(BeamEnd end, int n);

// phi_n(x) and its first two derivatives (d/dx). clamped-free: phi(0) = phi'(0) = 0,
// phi''(1) = phi'''(1) = 0; pinned-free: phi(0) = phi''(0) = 0 and the same free end.
std::array<double, 3> beam_function(BeamEnd end, int n, double x);

}  // namespace rotorcraft::structure
