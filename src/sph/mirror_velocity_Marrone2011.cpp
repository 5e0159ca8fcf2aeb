#include "flotsam/sph/mirror_velocity_Marrone2011.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace flotsam {

void compute_mirror_velocities(const FluidConstants& k, const FluidParticles& f,
                               const NeighbourGrid& grid, SolidParticles& s) {
  const Kernel w{k.base, k.dim, k.h};
  const double support2 = 4.0 * k.h * k.h, inv_h = 1.0 / k.h;
  const bool linear = k.body_continuity == BodyContinuity::MirrorLinear;
  const std::size_t n = s.size();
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
  }
}

}  // namespace flotsam
