#pragma once
// Gauss-Legendre quadrature nodes and weights on an interval (base layer: the one rule of the
// project, used by core/ and by wake_kernels/reference.cpp) (Golub-Welsch would be overkill:
// Newton iteration on the Legendre recurrence converges to machine precision in a few steps).
#include <vector>

namespace rotorcraft::numerics {

struct Quadrature {
  std::vector<double> nodes;
  std::vector<double> weights;
};

// n-point rule on [a, b], nodes increasing. Exact for polynomials of degree 2n - 1. n >= 1.
Quadrature gauss_legendre(int n, double a, double b);

}  // namespace rotorcraft::numerics
