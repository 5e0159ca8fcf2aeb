// The semi-analytic wall terms of one infinite plane (Di Monaco et al. 2011, eq. 1-2 frontier
// integrals) as functions of the distance d of x_0 from it. By symmetry they reduce to six
// scalars; with n the plane's normal into the fluid and t the in-plane directions,
//   gamma, grad_p = gp n, moment_p = mn n n^T + mt P_t, continuity = gb n,
//   viscosity = vb n n^T,
// where P_t = I - n n^T in 3D and I - n n^T - e_y e_y^T in 2D (the x-z plane).
// They are 1D integrals over the ray angle (3D: mu = cos of the angle to -n, dOmega = 2 pi dmu
// after the azimuthal average; 2D: the angle itself), each ray hitting at r_X = d/mu. They are
// evaluated once by composite Gauss-Legendre and tabulated in d/h (see the .cpp).
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"

namespace flotsam::semi_analytic {

struct PlaneValues {
  double gamma = 0.0, grad_p = 0.0, moment_n = 0.0, moment_t = 0.0, grad_b = 0.0, visc_b = 0.0;
};

class PlaneIntegrals {
 public:
  // intervals: table resolution on d/h in [0, 2].
  explicit PlaneIntegrals(const RadialSet& radial, int intervals = 2048);

  // Tabulated (4-point Lagrange); d <= 0 reads as d = 0, zero for d >= 2h.
  PlaneValues at(double d) const;
  // For d >= 0 as at(d); for d < 0 the smooth continuation of the fluid-side functions (cubic
  // through d/h = 0, 0.15, 0.3, 0.45): what a field that behaves like this plane's terms would
  // be behind the wall, used to extrapolate volume-map nodes there.
  PlaneValues extended(double d) const;
  // The same by direct quadrature (set-up and tests).
  static PlaneValues quadrature(const RadialSet& radial, double d);

  int dim() const { return dim_; }
  double h() const { return h_; }
  std::size_t memory_bytes() const { return table_.capacity() * sizeof(PlaneValues); }

 private:
  int dim_;
  double h_;
  double step_;  // in d/h
  int intervals_;
  std::vector<PlaneValues> table_;
};

// Adds the plane terms of normal n into the WallTerms-like fields.
void add_plane_terms(const PlaneValues& v, const Vec3& n, int dim, double& gamma, Vec3& grad_p,
                     Mat3& moment_p, Vec3& continuity, Mat3& viscosity);

}  // namespace flotsam::semi_analytic
