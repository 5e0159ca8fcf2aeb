// Filling blocks with particles: boxes and closed meshes on the same lattice.
#include "flotsam/geometry/lattice_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace flotsam;

TEST(LatticeFill, BoxGetsWholeSpacingsCellCentred) {
  const auto p3 = fill_box(Box{Vec3(0, 0, 0), Vec3(0.1, 0.05, 0.2)}, 0.01, 3);
  EXPECT_EQ(p3.size(), 10u * 5u * 20u);
  EXPECT_NEAR(p3.front().x(), 0.005, 1e-12);
  EXPECT_NEAR(p3.back().z(), 0.195, 1e-12);
  const auto p2 = fill_box(Box{Vec3(0, 0, 0), Vec3(0.1, 0, 0.2)}, 0.01, 2);
  EXPECT_EQ(p2.size(), 10u * 20u);
  for (const Vec3& p : p2) EXPECT_EQ(p.y(), 0.0);
}

// A closed cube mesh holds the same particles as the box it bounds.
TEST(LatticeFill, ClosedMeshMatchesTheBox) {
  const Box box{Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)};
  const TriangleMesh cube = box_mesh(box);
  EXPECT_EQ(fill_mesh(cube, 0.01, 3).size(), fill_box(box, 0.01, 3).size());
  // 2D: the y = 0 cross-section of a prism extruded through y = 0.
  const TriangleMesh prism = box_mesh(Box{Vec3(0, -0.05, 0), Vec3(0.1, 0.05, 0.1)});
  EXPECT_EQ(fill_mesh(prism, 0.01, 2).size(), 100u);
}

// Meshes come in single precision (assimp): a 49 mm side reads as 48.99999872 mm. It must keep
// its 49 layers, with the outer particles half a spacing inside both faces.
TEST(LatticeFill, SideOfWholeSpacingsInSinglePrecisionKeepsEveryLayer) {
  const double half_x = static_cast<float>(0.0245), half_z = static_cast<float>(0.012);
  const TriangleMesh block =
      box_mesh(Box{Vec3(-half_x, -0.05, -half_z), Vec3(half_x, 0.05, half_z)});
  for (const int dim : {2, 3}) {
    const std::vector<Vec3> p = fill_mesh(block, 0.001, dim);
    EXPECT_EQ(p.size(), 49u * 24u * (dim == 3 ? 100u : 1u));
    double lo = 1.0, hi = -1.0;
    for (const Vec3& q : p) lo = std::min(lo, q.x()), hi = std::max(hi, q.x());
    EXPECT_NEAR(lo, -0.024, 1e-8);
    EXPECT_NEAR(hi, 0.024, 1e-8);
  }
}
