// The semi-analytic wall terms near the border (rim) of an open mesh: a half-plane face with a
// straight rim (2D: a half-line with an end point), Di Monaco et al. 2011's eq. 1-2 frontier
// integrals where the support reaches past the end of a wall (the top of an open tank's
// walls, the ends of an open channel). By translation invariance along the rim they depend on
// the distance d >= 0 from the plane and the in-plane distance s from the rim (s > 0 over the
// face) only; they are tabulated in polar coordinates about the rim, rho = |(s, d)| <= 2h,
// psi = atan2(d, s) in [0, pi], where they are smooth. Beyond rho = 2h they are the plane's
// terms (s > 0) or zero (s < 0). In the frame b1 = inward (in the plane, away from the rim),
// b3 = n, b2 along the rim:
//   gamma, grad_p = gx b1 + gz b3, moment_p = mxx b1b1 + mzz b3b3 + mxz (b1b3 + b3b1) + myy b2b2,
//   continuity = cont n, viscosity = visc n n^T.
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"

namespace flotsam::semi_analytic {

struct RimValues {
  double gamma = 0, gx = 0, gz = 0, mxx = 0, mzz = 0, mxz = 0, myy = 0, cont = 0, visc = 0;
};

class RimTable {
 public:
  RimTable(const RadialSet& radial, const PlaneIntegrals& plane, int n_rho = 48, int n_psi = 48,
           int n_eta = 8, int per_piece = 8);

  // Canonical-frame terms by direct quadrature (line_directions about the rim: spectral).
  RimValues quadrature(double d, double s) const;
  // Tabulated (4 x 4 Lagrange in rho, psi); d clamped at 0.
  RimValues at(double d, double s) const;
  // Adds the terms for a rim with plane normal n and in-plane inward direction `inward`.
  void add(double d, double s, const Vec3& n, const Vec3& inward, int dim, double& gamma,
           Vec3& grad_p, Mat3& moment_p, Vec3& continuity, Mat3& viscosity) const;

  std::size_t memory_bytes() const { return table_.capacity() * sizeof(RimValues); }

 private:
  RimValues beyond(double d, double s) const;  // rho >= 2h
  const RadialSet& radial_;
  const PlaneIntegrals& plane_;
  double h_;
  int n_rho_, n_psi_, n_eta_, per_piece_;
  double d_rho_, d_psi_;
  std::vector<RimValues> table_;  // (n_rho + 1) x (n_psi + 1), psi fastest
};

}  // namespace flotsam::semi_analytic
