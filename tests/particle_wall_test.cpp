// Particle frontiers: layers of wall particles behind the wall, 2h deep, with normals into the
// solid.
#include "flotsam/frontier/particle_wall_Adami2012.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "flotsam/geometry/lattice_fill.hpp"
#include "flotsam/sph/kernels.hpp"

using namespace flotsam;

TEST(ParticleWalls, FillTheSupportBehindATank) {
  WallGeometry walls;
  walls.dim = 2;
  // A 2D tank 1 x 1 (x-z) with normals into the fluid.
  const Vec3 c[] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 1), Vec3(0, 0, 1)};
  const Vec3 n[] = {Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, 0, -1), Vec3(1, 0, 0)};
  for (int i = 0; i < 4; ++i) walls.faces.push_back({c[i], c[(i + 1) % 4], c[(i + 1) % 4], n[i], 0});
  const double dx = 0.05, h = 1.3 * dx;
  const SolidParticles s = make_wall_particles(walls, dx, h, Vec3::Zero());
  // Layers at -dx/2, -3dx/2, -5dx/2 (2h = 2.6 dx deep): 3 layers of 20 per side, plus corners.
  EXPECT_GE(s.size(), 4u * 3u * 20u + 4u);
  EXPECT_LE(s.size(), 4u * 3u * 20u + 4u * 9u);
  // Every fluid particle, corners included, sees a full lattice in its support: its Shepard sum
  // over fluid and wall particles is the one of a particle deep inside.
  const Kernel w{KernelShape::CubicSpline, 2, h};
  const auto fluid = fill_box(Box{Vec3(0, 0, 0), Vec3(1, 0, 1)}, dx, 2);
  auto shepard = [&](const Vec3& x) {
    double sum = 0.0;
    for (const Vec3& p : fluid) sum += dx * dx * w.w((p - x).norm());
    for (std::size_t i = 0; i < s.size(); ++i) sum += s.volume[i] * w.w((Vec3(s.x[i], 0, s.z[i]) - x).norm());
    return sum;
  };
  const double interior = shepard(Vec3(0.525, 0, 0.525));
  for (const Vec3& p : fluid)
    if (p.x() < 2 * h || p.z() < 2 * h) EXPECT_NEAR(shepard(p), interior, 1e-9) << p.transpose();
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.kind[i], 2);
    EXPECT_NEAR(std::hypot(s.nx[i], s.nz[i]), 1.0, 1e-12);
    EXPECT_NEAR(s.volume[i], dx * dx, 1e-15);
    if (s.x[i] > 0.2 && s.x[i] < 0.8 && s.z[i] < 0) {
      EXPECT_NEAR(s.nz[i], -1.0, 1e-12);  // under the floor: into the solid is -z
    }
  }
}
