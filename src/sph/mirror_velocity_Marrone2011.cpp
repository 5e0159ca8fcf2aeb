#include "flotsam/sph/mirror_velocity_Marrone2011.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace flotsam {

namespace {

// Whether some fluid particle lies within the support of x (only then does a body particle there
// act on the fluid, and its fill matter).
bool fluid_within_support(const FluidConstants& k, const FluidParticles& f,
                          const NeighbourGrid& grid, const Vec3& x) {
  std::array<NeighbourGrid::Range, 9> rows;
  const double support2 = 4.0 * k.h * k.h;
  const int nrows = grid.neighbour_rows_within(x.x(), x.y(), x.z(), 2.0 * k.h, rows);
  for (int r = 0; r < nrows; ++r)
    for (std::uint32_t i = rows[r].first; i < rows[r].second; ++i)
      if ((Vec3(f.x[i], f.y[i], f.z[i]) - x).squaredNorm() < support2) return true;
  return false;
}

}  // namespace

semi_analytic::PlaneIntegrals flat_face_integrals(const FluidConstants& k) {
  return semi_analytic::PlaneIntegrals(
      semi_analytic::RadialSet(Kernel{k.base, k.dim, k.h}, Kernel{k.pressure, k.dim, k.h}));
}

void compute_mirror_velocities(const FluidConstants& k, const FluidParticles& f,
                               const NeighbourGrid& grid, const NeighbourGrid& solid_grid,
                               const WallGeometry& walls, const semi_analytic::PlaneIntegrals* fill,
                               SolidParticles& s) {
  const Kernel w{k.base, k.dim, k.h};
  const double support2 = 4.0 * k.h * k.h, inv_h = 1.0 / k.h;
  const bool linear = k.body_continuity == BodyContinuity::MirrorLinear;
  const std::size_t n = s.size();
  s.mirror_fill.resize(n, 1.0);
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    if (s.kind[j] != 1) continue;
    std::array<NeighbourGrid::Range, 9> rows;
    const Vec3 xs(s.x[j], s.y[j], s.z[j]);
    const Vec3 ns(s.nx[j], s.ny[j], s.nz[j]);
    const Vec3 us(s.vx[j], s.vy[j], s.vz[j]);
    const Vec3 xm = xs - 2.0 * s.depth[j] * ns;
    // Moments of the fit about x_m, lengths in units of h so that the matrix is O(1). Basis
    // (1, r_x, r_y, r_z); in 2D the r_y row stays empty and is pinned below.
    Eigen::Matrix4d moments = Eigen::Matrix4d::Zero();
    Eigen::Matrix<double, 4, 3> rhs = Eigen::Matrix<double, 4, 3>::Zero();
    int count = 0;
    const int nrows = grid.neighbour_rows_within(xm.x(), xm.y(), xm.z(), 2.0 * k.h, rows);
    for (int r = 0; r < nrows; ++r)
      for (std::uint32_t i = rows[r].first; i < rows[r].second; ++i) {
        const Vec3 xi(f.x[i], f.y[i], f.z[i]);
        const Vec3 d = xi - xm;
        const double r2 = d.squaredNorm();
        if (r2 >= support2) continue;
        if ((xs - xi).dot(ns) <= 1e-12) continue;  // the fluid that sees s, as in eq. (14)
        const double weight = w.w(std::sqrt(r2)) * k.mass / f.prho[i];
        const Eigen::Vector4d basis(1.0, d.x() * inv_h, d.y() * inv_h, d.z() * inv_h);
        moments += weight * basis * basis.transpose();
        rhs += weight * basis * Vec3(f.pvx[i], f.pvy[i], f.pvz[i]).transpose();
        ++count;
      }
    Vec3 um = us;  // no fluid near: the body's velocity (no source)
    const double shepard = moments(0, 0);
    if (shepard > 1e-3) {
      um = rhs.row(0).transpose() / shepard;
      if (linear && count > 2 * k.dim) {
        if (k.dim == 2) moments(2, 2) = 1.0;
        // A fit over fluid on one side of a thin gap or under a free surface can be singular:
        // keep Shepard there. The threshold is on the determinant of the scaled moments, whose
        // full-support value is of order (sum W V)(1/(2d))^d.
        Eigen::FullPivLU<Eigen::Matrix4d> lu(moments);
        if (std::abs(lu.determinant()) > 1e-4 * std::pow(shepard, 4)) {
          const Eigen::Matrix<double, 4, 3> coef = lu.solve(rhs);
          um = coef.row(0).transpose();
        }
      }
    }
    const Vec3 ug = um - 2.0 * (um - us).dot(ns) * ns;
    s.gx[j] = ug.x(), s.gy[j] = ug.y(), s.gz[j] = ug.z();
    if (!fill) continue;  // every body particle counts whole (mirror_fill stays 1)
    // Fluid reaches up to the surface, d_s from x_m: a fluid filling its side of a flat face
    // gives x_m the Shepard sum 1 - gamma(d_s), gamma being the kernel's share beyond the face.
    const double full = 1.0 - fill->at(s.depth[j]).gamma;
    double filled = shepard;
    if (filled < full && fluid_within_support(k, f, grid, xs)) {
      // What is not fluid may be solid rather than air: a wall or another body across a gap,
      // or the floor under a body's face (there the ghosts must go on holding the fluid off
      // the edge, though no fluid sees them).
      std::array<NeighbourGrid::Range, 9> srows;
      const int ns = solid_grid.neighbour_rows_within(xm.x(), xm.y(), xm.z(), 2.0 * k.h, srows);
      for (int r = 0; r < ns && filled < full; ++r)
        for (std::uint32_t i = srows[r].first; i < srows[r].second; ++i) {
          if (s.body[i] == s.body[j] && s.body[i] >= 0) continue;
          const double r2 = Vec3(s.x[i] - xm.x(), s.y[i] - xm.y(), s.z[i] - xm.z()).squaredNorm();
          if (r2 < support2) filled += w.w(std::sqrt(r2)) * s.volume[i];
        }
      if (filled < full && !walls.faces.empty()) {
        const double d = nearest_wall(walls, xm).distance;  // > 0 on the fluid side
        filled += d <= 0.0 ? 1.0 : fill->at(d).gamma;
      }
    }
    s.mirror_fill[j] = std::clamp(filled / full, 0.0, 1.0);
  }
}

}  // namespace flotsam
