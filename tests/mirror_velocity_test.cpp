// The free-slip continuity term eq. (12) with the mirrored flow (mirror_velocity_Marrone2011):
// next to a body, a divergence-free flow that turns at the surface must keep the density still.
#include "flotsam/sph/mirror_velocity_Marrone2011.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace flotsam;

namespace {

// A 2D stagnation flow u = K (x - x_c, 0, -z) over a flat body at rest filling z < 0: the
// fluid on its lattice above, body particles on the finer lattice dx_s = dx/2 below, 2h deep.
struct Stagnation {
  FluidConstants k;
  FluidParticles f;
  SolidParticles s;
  NeighbourGrid grid, solid_grid;
  static constexpr double K = 2.0;  // strain rate [1/s]
  double x_c = 0.0;
};

Stagnation make_stagnation(BodyContinuity how, double gap = 0.0) {
  Stagnation c;
  FluidConstants& k = c.k;
  k.dim = 2, k.dx = 0.01, k.h = 1.3 * k.dx, k.c = 20.0;
  k.mass = k.rho_ref * k.dx * k.dx;
  k.body_continuity = how;
  const int nx = 24, nz = 10;
  c.x_c = 0.5 * nx * k.dx;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3 p((i + 0.5) * k.dx, 0.0, gap + (j + 0.5) * k.dx);
      c.f.push_back(p, Stagnation::K * Vec3(p.x() - c.x_c, 0.0, -p.z()), k.rho_ref, j * nx + i);
    }
  const double dxs = 0.5 * k.dx;
  const int layers = static_cast<int>(std::ceil(2.0 * k.h / dxs)) + 1;
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < 2 * nx; ++i) {
      const double depth = (j + 0.5) * dxs;
      c.s.push_back(Vec3((i + 0.5) * dxs, 0.0, -depth), Vec3(0, 0, -1), dxs * dxs, /*kind=*/1,
                    /*body=*/0, /*source=*/j * 2 * nx + i);
      c.s.depth.back() = depth;
    }
  const Box box{Vec3(0, 0, -(layers + 1) * dxs), Vec3(nx * k.dx, 0, gap + nz * k.dx)};
  c.grid = NeighbourGrid(box, 2.0 * k.h, 2);
  c.solid_grid = NeighbourGrid(box, 2.0 * k.h, 2);
  std::vector<std::uint32_t> order;
  EXPECT_EQ(c.grid.sort(c.f.x.data(), c.f.y.data(), c.f.z.data(), c.f.size(), order), -1);
  std::vector<double> scratch;
  std::vector<std::int32_t> scratch_id;
  c.f.permute(order, scratch, scratch_id);
  EXPECT_EQ(c.solid_grid.sort(c.s.x.data(), c.s.y.data(), c.s.z.data(), c.s.size(), order), -1);
  c.s.permute(order);
  c.f.pvx = c.f.vx, c.f.pvy = c.f.vy, c.f.pvz = c.f.vz;
  c.f.prho = c.f.rho;
  c.f.p.assign(c.f.size(), 0.0);
  return c;
}

// The fluid's rates with the body particles as they stand (ghost velocities and fill).
void compute_rates(Stagnation& c) {
  RateSources sources;
  sources.solids = &c.s;
  sources.solid_grid = &c.solid_grid;
  compute_fluid_rates(c.k, c.f, c.grid, sources);
}

// The largest |drho/dt| / (rho K) over the fluid particles within 2h of the body and 2h of the
// stagnation line (away from the block's open sides).
double near_wall_source(BodyContinuity how) {
  Stagnation c = make_stagnation(how);
  if (mirrors_the_flow(how))
    compute_mirror_velocities(c.k, c.f, c.grid, c.solid_grid, WallGeometry{}, nullptr, c.s);
  compute_rates(c);
  double worst = 0.0;
  for (std::size_t i = 0; i < c.f.size(); ++i)
    if (c.f.z[i] < 2.0 * c.k.h && std::abs(c.f.x[i] - c.x_c) < 2.0 * c.k.h)
      worst = std::max(worst, std::abs(c.f.drho[i]) / (c.k.rho_ref * Stagnation::K));
  return worst;
}

}  // namespace

// div u = 0 and u.n = 0 at the surface: the density must not change. The SPH sums on these
// lattices are exact for a linear field to the lattice's own consistency (a few per cent of the
// strain rate, the anisotropy of the kernel moments on the two lattices): bound 5%. The paper's
// eq. (12) as written mirrors only each particle's own velocity, so the body half of the kernel
// misses the stretching along the surface, du_x/dx = K: a source of 0.19 K on these lattices
// (the body's share of the kernel moments times K) that raised the density at every front
// stagnation point of a moving body. Adami's form (body-velocity: the body particles' own
// velocity, zero here, over the whole support) must meet the same bound; measured 0.023 against
// 0.015 for the mirrored flow.
TEST(MirrorVelocity, StagnationFlowKeepsTheDensityNextToABody) {
  const double mirrored = near_wall_source(BodyContinuity::MirrorLinear);
  const double own = near_wall_source(BodyContinuity::OwnVelocity);
  const double body = near_wall_source(BodyContinuity::BodyVelocity);
  EXPECT_LT(mirrored, 0.05) << "own-velocity eq. (12) gives " << own;
  EXPECT_LT(body, 0.05) << "Adami's form with the body's own velocity";
  std::printf("near-wall source / (rho K): mirrored %.4f, own velocity %.4f, body velocity %.4f\n",
              mirrored, own, body);
  EXPECT_GT(own, 0.1) << "the paper's eq. (12) should show the missing stretching";
}

// A uniform flow along the surface of a body at rest: the mirrored flow is the flow itself, and
// no density change may appear (free slip).
TEST(MirrorVelocity, SlipAlongTheSurfaceIsFree) {
  Stagnation c = make_stagnation(BodyContinuity::MirrorLinear);
  for (std::size_t i = 0; i < c.f.size(); ++i) c.f.pvx[i] = 0.3, c.f.pvz[i] = 0.0;
  compute_mirror_velocities(c.k, c.f, c.grid, c.solid_grid, WallGeometry{}, nullptr, c.s);
  for (std::size_t j = 0; j < c.s.size(); ++j) {
    EXPECT_NEAR(c.s.gx[j], 0.3, 1e-9);
    EXPECT_NEAR(c.s.gz[j], 0.0, 1e-9);
  }
}

// Under a fluid that fills the body's side, every mirror point is in the fluid: the body
// particles count whole (the fill is the lattice's Shepard sum over the continuous half-space
// value, 1 within the few per cent of the lattice sums; away from the block's open sides).
TEST(MirrorVelocity, BodyParticlesUnderTheFluidCountWhole) {
  Stagnation c = make_stagnation(BodyContinuity::MirrorLinear);
  const semi_analytic::PlaneIntegrals flat_face = flat_face_integrals(c.k);
  compute_mirror_velocities(c.k, c.f, c.grid, c.solid_grid, WallGeometry{}, &flat_face, c.s);
  int checked = 0;
  for (std::size_t j = 0; j < c.s.size(); ++j) {
    if (std::abs(c.s.x[j] - c.x_c) > 0.25 * 24 * c.k.dx) continue;
    EXPECT_GT(c.s.mirror_fill[j], 0.95) << "body particle at depth " << c.s.depth[j];
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// A body approaching water across an air gap: its ghosts stand for the air at their mirror
// points, so the fluid must not be compressed before the body reaches it. With the fluid's
// lowest particles 1.5 h above the surface (their supports reach the body's first layers), a
// body rising at 5 m/s gave them drho/dt of order rho V / h when every body particle counted
// as water; with the fill, only the mirror points that the fluid's own supports reach count.
TEST(MirrorVelocity, ABodyAcrossAnAirGapDoesNotCompressTheFluid) {
  Stagnation c = make_stagnation(BodyContinuity::MirrorLinear, 1.5 * 1.3 * 0.01 - 0.005);
  for (std::size_t i = 0; i < c.f.size(); ++i) c.f.pvx[i] = 0.0, c.f.pvz[i] = 0.0;
  for (std::size_t j = 0; j < c.s.size(); ++j) c.s.vz[j] = 5.0;
  const semi_analytic::PlaneIntegrals flat_face = flat_face_integrals(c.k);
  compute_mirror_velocities(c.k, c.f, c.grid, c.solid_grid, WallGeometry{}, &flat_face, c.s);
  compute_rates(c);
  double with_fill = 0.0;
  for (std::size_t i = 0; i < c.f.size(); ++i) with_fill = std::max(with_fill, c.f.drho[i]);
  std::fill(c.s.mirror_fill.begin(), c.s.mirror_fill.end(), 1.0);
  compute_rates(c);
  double as_water = 0.0;
  for (std::size_t i = 0; i < c.f.size(); ++i) as_water = std::max(as_water, c.f.drho[i]);
  std::printf("largest drho/dt: %.1f with the fill, %.1f counting every ghost as water\n",
              with_fill, as_water);
  EXPECT_GT(as_water, 0.0);
  EXPECT_LT(with_fill, 0.1 * as_water);
}
