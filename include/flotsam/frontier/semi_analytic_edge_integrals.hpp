// The semi-analytic wall terms of a convex wedge: two infinite planes a, b (normals n_a, n_b
// into the fluid, cos(angle) = n_a . n_b) with the fluid in {d_a >= 0, d_b >= 0} (Di Monaco et
// al. 2011, eq. 1-2 frontier integrals at an edge of the walls). By translation invariance
// along the edge they depend on (d_a, d_b) only; what is stored is the residual
// E = T_wedge - P_a - P_b (P: PlaneIntegrals), which vanishes once d_a or d_b >= 2h. For
// the smooth terms E = -(the integrals over the part of the support behind both planes); the
// face-split terms (continuity, viscosity) keep their per-plane parts, which depend on the
// direction from the edge, so E is tabulated in polar coordinates about the edge,
// rho = |(d_a, d_b)|, psi = atan2(d_b, d_a), where it is smooth (uniform in tan psi).
// In the frame b1 = n_a, b3 = (n_b - cos n_a)/sin, b2 = b1 x b3 (b2 along the edge):
//   gamma, grad_p = gx b1 + gz b3, moment_p = mxx b1b1 + mzz b3b3 + mxz (b1b3 + b3b1) + myy b2b2,
//   continuity = cont_a n_a + cont_b n_b, viscosity = visc_a n_a n_a^T + visc_b n_b n_b^T.
#pragma once
#include <span>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"
#include "flotsam/frontier/semi_analytic_ray_integrals.hpp"

namespace flotsam::semi_analytic {

// A plane containing the y axis direction, at distance d from the point, normal n (n.y = 0).
struct LinePlane {
  double d;
  Vec3 n;
};
// Direction rule for a point near planes that all contain the y direction (a wedge's or a
// rim's line): every jump of the ray integrand then lies on a meridian about y (the planes'
// horizons and the given split planes u . m = 0) or on the known curves where a plane's hit
// crosses q = 2, 1, 1/2, ..., and the rule breaks both variables there: spectral accuracy.
std::vector<Direction> line_directions(int dim, double h, std::span<const LinePlane> planes,
                                       std::span<const Vec3> splits, int n_eta, int per_piece);

struct EdgeValues {
  double gamma = 0, gx = 0, gz = 0, mxx = 0, mzz = 0, mxz = 0, myy = 0;
  double cont_a = 0, cont_b = 0, visc_a = 0, visc_b = 0;
};

class EdgeTable {
 public:
  // n_rho x n_psi table intervals (tan psi over [0, 1]: the rest by symmetry); n_eta x
  // per_piece directions per piece of the direction rule.
  EdgeTable(const RadialSet& radial, double cos_angle, int n_rho = 48, int n_psi = 16,
            int n_eta = 8, int per_piece = 8);

  // Canonical-frame residual by direct quadrature (rays grouped on meridians about the edge:
  // every jump of the integrand lies on one, so Gauss-Legendre converges spectrally).
  EdgeValues quadrature(double da, double db) const;
  // Tabulated (4 x 4 Lagrange in rho, tan psi); distances clamped at 0; zero once da or
  // db >= 2h.
  EdgeValues at(double da, double db) const;
  // Adds E for planes of normals na, nb at distances da, db to the terms.
  void add(double da, double db, const Vec3& na, const Vec3& nb, int dim, double& gamma,
           Vec3& grad_p, Mat3& moment_p, Vec3& continuity, Mat3& viscosity) const;

  double cos_angle() const { return c_; }
  std::size_t memory_bytes() const { return table_.capacity() * sizeof(Entry); }

 private:
  const RadialSet& radial_;
  double c_, s_, h_;
  int n_rho_, n_psi_, n_eta_, per_piece_;
  double d_rho_, d_t_;  // table steps in rho and in t = tan(psi)
  struct alignas(64) Entry {
    float v[16];  // the EdgeValues fields in order, padded
  };
  std::vector<Entry> table_;  // (n_rho + 1) x (n_psi + 1), tan(psi) in [0, 1], psi fastest
};

}  // namespace flotsam::semi_analytic
