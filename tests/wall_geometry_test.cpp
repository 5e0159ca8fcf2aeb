// Wall faces from a hand-built Scene (no YAML): normals into the fluid for tanks and obstacles,
// 2D outlines and cross-sections, and the signed distance to the nearest wall.
#include "flotsam/frontier/wall_geometry.hpp"

#include <gtest/gtest.h>

#include <string>

namespace flotsam {
namespace {

std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(FLOTSAM_SOURCE_DIR) / "tests" / "data" / name;
}

FrontierSpec box_frontier(const std::string& name, Vec3 min, Vec3 max, FluidSide side,
                          bool open_top = false) {
  FrontierSpec f;
  f.name = name;
  f.kind = FrontierKind::SemiAnalytic;
  f.side = side;
  f.box = Box{min, max};
  f.open_top = open_top;
  f.where.file = "scene.yaml";
  f.where.key = "frontiers." + name;
  return f;
}

FrontierSpec mesh_frontier(const std::string& name, const std::string& file, FluidSide side) {
  FrontierSpec f;
  f.name = name;
  f.side = side;
  f.mesh = data(file);
  f.where.file = "scene.yaml";
  return f;
}

Scene scene_with(std::vector<FrontierSpec> frontiers, int dimensions = 3) {
  Scene s;
  s.dimensions = dimensions;
  s.frontiers = std::move(frontiers);
  return s;
}

Vec3 face_centre(const WallFace& f) { return (f.a + f.b + f.c) / 3.0; }

TEST(WallGeometry, TankNormalsPointIn) {
  const Scene s =
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(2, 1, 1), FluidSide::Inside)});
  const WallGeometry w = build_wall_geometry(s, FrontierKind::SemiAnalytic);
  EXPECT_EQ(w.dim, 3);
  ASSERT_EQ(w.faces.size(), 12u);
  int floor = 0;
  for (const WallFace& f : w.faces) {
    EXPECT_EQ(f.frontier, 0);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    EXPECT_LT(f.normal.dot(face_centre(f) - Vec3(1, 0.5, 0.5)), 0.0);  // towards the centre
    if (face_centre(f).z() < 1e-12) {
      EXPECT_TRUE(f.normal.isApprox(Vec3::UnitZ()));
      ++floor;
    }
  }
  EXPECT_EQ(floor, 2);
  const Box b = w.bounds();
  EXPECT_TRUE(b.min.isZero());
  EXPECT_TRUE(b.max.isApprox(Vec3(2, 1, 1)));
}

TEST(WallGeometry, ObstacleNormalsPointOut) {
  const Scene s =
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(4, 4, 4), FluidSide::Inside, true),
                  box_frontier("pillar", Vec3(1, 1, 0), Vec3(2, 2, 3), FluidSide::Outside)});
  const WallGeometry w = build_wall_geometry(s, FrontierKind::SemiAnalytic);
  ASSERT_EQ(w.faces.size(), 10u + 12u);
  int pillar = 0;
  for (const WallFace& f : w.faces) {
    if (f.frontier != 1) continue;
    ++pillar;
    EXPECT_GT(f.normal.dot(face_centre(f) - Vec3(1.5, 1.5, 1.5)), 0.0);  // away from its centre
  }
  EXPECT_EQ(pillar, 12);
}

TEST(WallGeometry, OnlyTheAskedKind) {
  FrontierSpec particles = box_frontier("p", Vec3(0, 0, 0), Vec3(1, 1, 1), FluidSide::Inside);
  particles.kind = FrontierKind::Particles;
  const Scene s = scene_with(
      {box_frontier("tank", Vec3(0, 0, 0), Vec3(1, 1, 1), FluidSide::Inside), particles});
  const WallGeometry semi = build_wall_geometry(s, FrontierKind::SemiAnalytic);
  const WallGeometry part = build_wall_geometry(s, FrontierKind::Particles);
  ASSERT_EQ(semi.faces.size(), 12u);
  ASSERT_EQ(part.faces.size(), 12u);
  for (const WallFace& f : part.faces) EXPECT_EQ(f.frontier, 1);  // index into scene.frontiers
}

TEST(WallGeometry, MeshTankIsPlacedAndOrientedIn) {
  // The inside-out cube is flipped on import, scaled to 2 m, centred at (5, 0, 1).
  FrontierSpec tank = mesh_frontier("tank", "cube-inside-out.obj", FluidSide::Inside);
  tank.scale = 2.0;
  tank.position = Vec3(5, 0, 1);
  const WallGeometry w = build_wall_geometry(scene_with({tank}), FrontierKind::SemiAnalytic);
  ASSERT_EQ(w.faces.size(), 12u);
  EXPECT_TRUE(w.bounds().min.isApprox(Vec3(4, -1, 0)));
  EXPECT_TRUE(w.bounds().max.isApprox(Vec3(6, 1, 2)));
  for (const WallFace& f : w.faces) {
    EXPECT_LT(f.normal.dot(face_centre(f) - Vec3(5, 0, 1)), 0.0);
  }
}

TEST(WallGeometry, OpenMeshChannelTrustsItsWinding) {
  const WallGeometry w =
      build_wall_geometry(scene_with({mesh_frontier("channel", "open-box.obj", FluidSide::Inside)}),
                          FrontierKind::SemiAnalytic);
  ASSERT_EQ(w.faces.size(), 10u);
  for (const WallFace& f : w.faces) {
    EXPECT_LT(f.normal.dot(face_centre(f) - Vec3(0.5, 0.5, 0.5)), 0.0);
  }
}

TEST(WallGeometry, InconsistentMeshNamesTheFile) {
  try {
    build_wall_geometry(
        scene_with({mesh_frontier("bad", "cube-one-face-flipped.obj", FluidSide::Inside)}),
        FrontierKind::SemiAnalytic);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cube-one-face-flipped.obj"), std::string::npos);
  }
}

TEST(WallGeometry, TwoDimensionalBoxGivesFourSegments) {
  const Scene s =
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(2, 0, 1), FluidSide::Inside)}, 2);
  const WallGeometry w = build_wall_geometry(s, FrontierKind::SemiAnalytic);
  EXPECT_EQ(w.dim, 2);
  ASSERT_EQ(w.faces.size(), 4u);
  for (const WallFace& f : w.faces) {
    EXPECT_EQ(f.c, f.b);
    EXPECT_EQ(f.normal.y(), 0.0);
    EXPECT_LT(f.normal.dot(0.5 * (f.a + f.b) - Vec3(1, 0, 0.5)), 0.0);
  }
  const Scene open =
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(2, 0, 1), FluidSide::Inside, true)}, 2);
  EXPECT_EQ(build_wall_geometry(open, FrontierKind::SemiAnalytic).faces.size(), 3u);
}

TEST(WallGeometry, TwoDimensionalMeshIsItsCrossSection) {
  // The wedge prism's section is the triangle (0,0), (1,0), (0,1); as an obstacle, normals out.
  const WallGeometry w = build_wall_geometry(
      scene_with({mesh_frontier("wedge", "wedge-prism.obj", FluidSide::Outside)}, 2),
      FrontierKind::SemiAnalytic);
  ASSERT_EQ(w.faces.size(), 3u);
  double perimeter = 0.0;
  for (const WallFace& f : w.faces) {
    perimeter += (f.b - f.a).norm();
    EXPECT_GT(f.normal.dot(0.5 * (f.a + f.b) - Vec3(1.0 / 3, 0, 1.0 / 3)), 0.0);
  }
  EXPECT_NEAR(perimeter, 2.0 + std::sqrt(2.0), 1e-12);
}

TEST(WallGeometry, TwoDimensionalMeshOffThePlaneIsAnError) {
  FrontierSpec wedge = mesh_frontier("wedge", "wedge-prism.obj", FluidSide::Outside);
  wedge.position = Vec3(0, 3, 0);
  try {
    build_wall_geometry(scene_with({wedge}, 2), FrontierKind::SemiAnalytic);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("frontier 'wedge'"), std::string::npos) << message;
    EXPECT_NE(message.find("y = 0"), std::string::npos) << message;
  }
}

TEST(WallGeometry, FrontierWithoutShapeIsAnError) {
  FrontierSpec nothing;
  nothing.name = "nothing";
  EXPECT_THROW(build_wall_geometry(scene_with({nothing}), FrontierKind::SemiAnalytic), InputError);
}

TEST(WallGeometry, NearestWallInsideATank) {
  const WallGeometry w = build_wall_geometry(
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(2, 1, 1), FluidSide::Inside)}),
      FrontierKind::SemiAnalytic);
  const WallDistance d = nearest_wall(w, Vec3(1.0, 0.4, 0.1));
  EXPECT_NEAR(d.distance, 0.1, 1e-12);
  EXPECT_TRUE(d.normal.isApprox(Vec3::UnitZ()));
  ASSERT_GE(d.face, 0);
  EXPECT_NEAR(face_centre(w.faces[d.face]).z(), 0.0, 1e-12);

  const WallDistance side = nearest_wall(w, Vec3(1.95, 0.5, 0.5));
  EXPECT_NEAR(side.distance, 0.05, 1e-12);
  EXPECT_TRUE(side.normal.isApprox(-Vec3::UnitX()));

  // Outside the tank (below its floor) the distance is negative.
  const WallDistance below = nearest_wall(w, Vec3(1.0, 0.5, -0.2));
  EXPECT_NEAR(below.distance, -0.2, 1e-12);
}

TEST(WallGeometry, NearestWallBesideAnObstacleEdge) {
  const WallGeometry w = build_wall_geometry(
      scene_with({box_frontier("pillar", Vec3(0, 0, 0), Vec3(1, 1, 1), FluidSide::Outside)}),
      FrontierKind::SemiAnalytic);
  // Off the edge x = 1, z = 1, mostly beyond the top face: both faces share the closest point;
  // the top faces it more squarely.
  const WallDistance d = nearest_wall(w, Vec3(1.1, 0.5, 1.3));
  EXPECT_NEAR(d.distance, std::sqrt(0.1 * 0.1 + 0.3 * 0.3), 1e-12);
  EXPECT_TRUE(d.normal.isApprox(Vec3::UnitZ()));
  // Inside the obstacle: negative.
  EXPECT_NEAR(nearest_wall(w, Vec3(0.5, 0.5, 0.8)).distance, -0.2, 1e-12);
}

TEST(WallGeometry, NearestWallTwoDimensions) {
  const WallGeometry w = build_wall_geometry(
      scene_with({box_frontier("tank", Vec3(0, 0, 0), Vec3(2, 0, 1), FluidSide::Inside)}, 2),
      FrontierKind::SemiAnalytic);
  const WallDistance d = nearest_wall(w, Vec3(0.3, 0, 0.5));
  EXPECT_NEAR(d.distance, 0.3, 1e-12);
  EXPECT_TRUE(d.normal.isApprox(Vec3::UnitX()));
  EXPECT_NEAR(nearest_wall(w, Vec3(1.0, 0, 1.25)).distance, -0.25, 1e-12);
}

TEST(WallGeometry, NoFacesMeansNoWall) {
  const WallDistance d = nearest_wall(WallGeometry{}, Vec3::Zero());
  EXPECT_EQ(d.face, -1);
  EXPECT_TRUE(std::isinf(d.distance));
}

}  // namespace
}  // namespace flotsam
