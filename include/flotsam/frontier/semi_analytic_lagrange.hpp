// Cubic (4-point) Lagrange interpolation, shared by the tables of the semi-analytic walls.
#pragma once
#include <algorithm>
#include <array>

namespace flotsam::semi_analytic {

// Weights of the 4-point Lagrange polynomial through nodes 0, 1, 2, 3, at t (in node units).
inline std::array<double, 4> lagrange4_weights(double t) {
  return {-(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0, t * (t - 2.0) * (t - 3.0) / 2.0,
          -t * (t - 1.0) * (t - 3.0) / 2.0, t * (t - 1.0) * (t - 2.0) / 6.0};
}

// The stencil around fractional index u of a table with nodes 0..n: its first node (so that u
// sits between its middle nodes where it can) and the weights.
struct Lagrange4 {
  int first;
  std::array<double, 4> w;
};
inline Lagrange4 lagrange4_stencil(double u, int n) {
  const int first = std::clamp(static_cast<int>(u) - 1, 0, n - 3);
  return {first, lagrange4_weights(u - first)};
}

}  // namespace flotsam::semi_analytic
