// Semi-analytic fixed frontiers (Di Monaco et al. 2011; the paper's eq. 1-2 frontier terms).
//
// The kernel support of a fluid particle 0 cut by a wall is completed by a virtual continuum in
// V_h' (the part of the support outside the fluid) with p(x) = p_0 + rho_0 g.(x - x_0),
// rho = rho_0 and, for free slip, the mirrored normal velocity. The fluid rates then need, per
// particle, the integrals over V_h' gathered in WallTerms. With them (u_w = 0, fixed walls):
//   momentum:   a_0 += (2 p_0/rho_0) grad_p + moment_p^T g
//                      + 2 alpha c h viscosity (u_0 - u_w)
//   continuity: drho_0/dt += 2 rho_0 continuity . (u_w - u_0)
// The integrals are exact for a plane, right at edges and corners (the part of the support
// outside the fluid is found along rays from x_0, which stop at the first wall they meet), and
// cheap: see the implementation's header comment for how they are evaluated and stored.
#pragma once
#include <cstddef>
#include <memory>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/sph/kernels.hpp"

namespace flotsam {

// Integrals over V_h' for one fluid particle at x_0 (r = x - x_0, r_hat = r/|r|,
// F = (1/r) dW/dr, gradients with respect to x). n_f is the normal of face f (into the fluid);
// V'_f is the part of V_h' whose rays from x_0 leave the fluid through face f.
struct WallTerms {
  double gamma = 0.0;            // int_V' W dV (base kernel)
  Vec3 grad_p = Vec3::Zero();    // int_V' grad W dV (pressure kernel)
  Mat3 moment_p = Mat3::Zero();  // int_V' r (x) grad W dV (pressure kernel), symmetric
  // sum_f (n_f . int_V'f grad W dV) n_f (base kernel): a vector, because the continuity term is
  // the scalar 2 rho_0 continuity . (u_w - u_0).
  Vec3 continuity = Vec3::Zero();
  Mat3 viscosity = Mat3::Zero();  // sum_f (n_f^T [int_V'f r_hat r_hat^T F dV] n_f) n_f n_f^T (base)
  double distance = 0.0;          // to the nearest wall, > 0 on the fluid side
  Vec3 normal = Vec3::Zero();     // of the nearest wall, into the fluid
};

// Resolution of the precomputation (the defaults are the measured choices of the .cpp).
struct SemiAnalyticSettings {
  int map_subdivisions = 3;    // volume-map nodes per cell edge (cell ~ h, node spacing ~ h/3)
  int polar_rays = 16;         // 3D rays of the volume-map nodes: Gauss-Legendre in cos(theta)
  int azimuth_rays = 32;       // ... times uniform azimuths (2D nodes use an adaptive rule)
  int plane_intervals = 2048;  // table of the single-plane terms, in d/h on [0, 2]
};

// What the precomputation holds (for logs and benchmarks).
struct SemiAnalyticStats {
  std::size_t cells = 0, planar_cells = 0, complex_cells = 0;
  std::size_t map_nodes = 0;  // stored volume-map nodes (corners, rim corners, obstacles)
  std::size_t ray_nodes = 0;  // nodes whose terms needed ray casting
};

class SemiAnalyticWalls {
 public:
  // base: the kernel of continuity, viscosity and gamma; pressure: the kernel of the pressure
  // gradient (the anti-clustering one by default). Both share h and dim with walls.dim.
  SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base, const Kernel& pressure);
  SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base, const Kernel& pressure,
                    const SemiAnalyticSettings& settings);
  ~SemiAnalyticWalls();
  SemiAnalyticWalls(SemiAnalyticWalls&&) noexcept;
  SemiAnalyticWalls& operator=(SemiAnalyticWalls&&) noexcept;

  // Fills `out` and returns true when a wall is within 2h of x0; returns false (out untouched)
  // otherwise. Thread-safe (const).
  bool terms(const Vec3& x0, WallTerms& out) const;

  // The same terms by direct ray casting at x0 (no volume map; microseconds per call): the
  // reference the map is built from, for checks. Points behind a wall are projected as in terms().
  bool reference_terms(const Vec3& x0, WallTerms& out) const;

  enum class CellKind { Outside, Empty, Planar, Complex };  // Outside: off the grid
  CellKind cell_kind(const Vec3& x0) const;
  SemiAnalyticStats stats() const;

  std::size_t memory_bytes() const;
  double setup_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flotsam
