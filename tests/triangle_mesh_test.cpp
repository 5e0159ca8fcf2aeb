// Geometry of triangle surfaces: volumes, checks, orientation, inside tests, closest points and
// 2D cross-sections, on boxes and a closed icosahedron where the answers are known exactly.
#include "flotsam/geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flotsam {
namespace {

Box make_box(Vec3 min, Vec3 max) { return Box{min, max}; }

// Box [1,3] x [-1,0] x [0.5,2]: volume 3, centroid (2, -0.5, 1.25); offset from the origin so
// that reference-point mistakes show.
Box test_box() { return make_box(Vec3(1, -1, 0.5), Vec3(3, 0, 2)); }

// A regular icosahedron of circumradius 1 (inradius ~0.7947), outward.
TriangleMesh icosahedron() {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-1.0, 1.0}) {
      m.vertices.emplace_back(0, s, t * g);
      m.vertices.emplace_back(s, t * g, 0);
      m.vertices.emplace_back(t * g, 0, s);
    }
  }
  for (Vec3& v : m.vertices) v.normalize();
  // The faces are the triples of mutually adjacent vertices (at the shortest distance, the edge).
  const int n = static_cast<int>(m.vertices.size());
  const double edge = 4.0 / std::sqrt(10.0 + 2.0 * std::sqrt(5.0));
  auto adjacent = [&](int i, int j) {
    return std::abs((m.vertices[i] - m.vertices[j]).norm() - edge) < 1e-9;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(k, i)) continue;
        const Vec3 a = m.vertices[i], b = m.vertices[j], c = m.vertices[k];
        const bool outward = (b - a).cross(c - a).dot(a + b + c) > 0;  // away from the origin
        m.triangles.emplace_back(i, outward ? j : k, outward ? k : j);
      }
    }
  }
  return m;
}

TEST(TriangleMesh, NormalAndArea) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  m.triangles = {Eigen::Vector3i(0, 1, 2)};
  EXPECT_TRUE(m.normal(0).isApprox(Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(m.area(0), 2.0);
}

TEST(TriangleMesh, BoxVolumeCentroidBounds) {
  const TriangleMesh m = box_mesh(test_box());
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(m.signed_volume(), 3.0, 1e-12);
  EXPECT_TRUE(m.centroid().isApprox(Vec3(2, -0.5, 1.25), 1e-12));
  const Box b = m.bounds();
  EXPECT_TRUE(b.min.isApprox(test_box().min));
  EXPECT_TRUE(b.max.isApprox(test_box().max));
}

TEST(TriangleMesh, BoxNormalsPointOut) {
  const TriangleMesh m = box_mesh(test_box());
  const Vec3 centre(2, -0.5, 1.25);
  for (int t = 0; t < 12; ++t) {
    const Vec3 face_centre = (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3.0;
    EXPECT_GT(m.normal(t).dot(face_centre - centre), 0.0) << "triangle " << t;
    EXPECT_NEAR(m.normal(t).cwiseAbs().maxCoeff(), 1.0, 1e-15);  // axis-aligned
  }
}

TEST(TriangleMesh, OpenTopBoxHasTenTrianglesAndFourOpenEdges) {
  const TriangleMesh m = box_mesh(test_box(), /*open_top=*/true);
  ASSERT_EQ(m.triangles.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_LT(m.normal(t).z(), 0.5);  // no top face left
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.open_edges, 4);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_FALSE(c.closed());
  // Open: the centroid falls back to the area centroid (bottom area 2 at z=0.5, four walls).
  const Vec3 c_area = m.centroid();
  EXPECT_NEAR(c_area.x(), 2.0, 1e-12);
  EXPECT_NEAR(c_area.y(), -0.5, 1e-12);
  // Areas: bottom 2 (z 0.5), x-walls 1.5 each, y-walls 3 each (z centre 1.25): total 11.
  EXPECT_NEAR(c_area.z(), (2 * 0.5 + 9 * 1.25) / 11.0, 1e-12);
}

TEST(TriangleMesh, ClosedBoxChecksClean) {
  const MeshCheck c = check_mesh(box_mesh(test_box()));
  EXPECT_EQ(c.open_edges, 0);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_TRUE(c.closed());
  EXPECT_TRUE(c.consistently_oriented());
}

TEST(TriangleMesh, RemovingOneTriangleOpensItsThreeEdges) {
  TriangleMesh m = box_mesh(test_box());
  m.triangles.pop_back();
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.open_edges, 3);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
}

TEST(TriangleMesh, OneFlippedTriangleMakesThreeInconsistentEdges) {
  TriangleMesh m = box_mesh(test_box());
  std::swap(m.triangles[4][1], m.triangles[4][2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed());
  EXPECT_EQ(c.inconsistent_edges, 3);
  EXPECT_FALSE(c.consistently_oriented());
}

TEST(TriangleMesh, ThirdTriangleOnAnEdgeIsNonManifold) {
  TriangleMesh m = box_mesh(test_box());
  m.vertices.emplace_back(2, -3, -3);
  m.triangles.emplace_back(0, 1, static_cast<int>(m.vertices.size()) - 1);  // on edge 0-1
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.non_manifold_edges, 1);
  EXPECT_EQ(c.open_edges, 2);
  EXPECT_FALSE(c.closed());
}

TEST(TriangleMesh, OrientOutwardFlipsAnInsideOutBox) {
  TriangleMesh m = box_mesh(test_box());
  for (Eigen::Vector3i& t : m.triangles) std::swap(t[0], t[1]);
  EXPECT_NEAR(m.signed_volume(), -3.0, 1e-12);
  EXPECT_TRUE(orient_outward(m));
  EXPECT_NEAR(m.signed_volume(), 3.0, 1e-12);
  EXPECT_FALSE(orient_outward(m));  // already outward
  EXPECT_EQ(check_mesh(m).inconsistent_edges, 0);
}

TEST(TriangleMesh, OrientOutwardLeavesOpenMeshes) {
  TriangleMesh m = box_mesh(test_box(), true);
  for (Eigen::Vector3i& t : m.triangles) std::swap(t[0], t[1]);
  const TriangleMesh before = m;
  EXPECT_FALSE(orient_outward(m));
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(TriangleMesh, PlaceMeshScalesRotatesAndMoves) {
  TriangleMesh m = box_mesh(make_box(Vec3(0, 0, 0), Vec3(1, 2, 4)));
  Orientation quarter_turn_z;
  quarter_turn_z.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ());
  place_mesh(m, 0.5, quarter_turn_z, Vec3(10, 20, 30));
  // Scaled to 0.5 x 1 x 2, turned so x and y swap extents, centred at the position.
  EXPECT_TRUE(m.centroid().isApprox(Vec3(10, 20, 30), 1e-12));
  const Box b = m.bounds();
  EXPECT_TRUE((b.max - b.min).isApprox(Vec3(1, 0.5, 2), 1e-12));
  EXPECT_NEAR(m.signed_volume(), 1.0, 1e-12);
}

TEST(TriangleMesh, PlaceMeshWithoutPositionTurnsAboutTheCentroid) {
  TriangleMesh m = box_mesh(test_box());
  Orientation turn;
  turn.rotation = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized());
  place_mesh(m, 1.0, turn, std::nullopt);
  EXPECT_TRUE(m.centroid().isApprox(Vec3(2, -0.5, 1.25), 1e-12));
  EXPECT_NEAR(m.signed_volume(), 3.0, 1e-12);
}

TEST(TriangleMesh, ContainsBoxPoints) {
  const TriangleMesh m = box_mesh(test_box());
  EXPECT_TRUE(contains(m, Vec3(2, -0.5, 1.25)));
  EXPECT_TRUE(contains(m, Vec3(1.001, -0.999, 0.501)));  // just inside a corner
  EXPECT_TRUE(contains(m, Vec3(2.999, -0.001, 1.999)));  // the opposite corner
  EXPECT_FALSE(contains(m, Vec3(0.999, -0.5, 1.25)));
  EXPECT_FALSE(contains(m, Vec3(3.001, 0.001, 2.001)));  // just outside a corner
  EXPECT_FALSE(contains(m, Vec3(100, 100, 100)));
}

TEST(TriangleMesh, ContainsIcosahedronPoints) {
  const TriangleMesh m = icosahedron();
  ASSERT_EQ(m.triangles.size(), 20u);
  EXPECT_TRUE(check_mesh(m).closed());
  EXPECT_EQ(check_mesh(m).inconsistent_edges, 0);
  EXPECT_GT(m.signed_volume(), 0.0);
  EXPECT_TRUE(m.centroid().isZero(1e-12));
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0.3, -0.7, 0.2), Vec3(-1, -1, 1)}) {
    const Vec3 u = dir.normalized();
    EXPECT_TRUE(contains(m, 0.78 * u)) << u.transpose();   // inside the inscribed sphere
    EXPECT_FALSE(contains(m, 1.01 * u)) << u.transpose();  // outside the circumscribed one
  }
  EXPECT_TRUE(contains(m, Vec3::Zero()));
}

TEST(TriangleMesh, ClosestPointOnTriangleRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Face interior: straight down.
  EXPECT_TRUE(closest_point_on_triangle(Vec3(0.2, 0.3, 5), a, b, c).isApprox(Vec3(0.2, 0.3, 0)));
  // Vertex regions.
  EXPECT_TRUE(closest_point_on_triangle(Vec3(-1, -1, 1), a, b, c).isApprox(a));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(3, -1, 0), a, b, c).isApprox(b));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(-0.5, 4, 0), a, b, c).isApprox(c));
  // Edge regions: ab, ac, bc.
  EXPECT_TRUE(closest_point_on_triangle(Vec3(0.5, -2, 1), a, b, c).isApprox(Vec3(0.5, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(-2, 0.25, 0), a, b, c).isApprox(Vec3(0, 0.25, 0)));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(1, 1, 0), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
  // A degenerate (collinear) triangle behaves as its longest edge.
  EXPECT_TRUE(
      closest_point_on_triangle(Vec3(0.5, 1, 0), a, b, Vec3(2, 0, 0)).isApprox(Vec3(0.5, 0, 0)));
}

TEST(TriangleMesh, ClosestPointOnSegment) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  EXPECT_TRUE(closest_point_on_segment(Vec3(1, 0, 3), a, b).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(closest_point_on_segment(Vec3(-1, 0, 3), a, b).isApprox(a));
  EXPECT_TRUE(closest_point_on_segment(Vec3(5, 0, 3), a, b).isApprox(b));
  EXPECT_TRUE(closest_point_on_segment(Vec3(5, 0, 3), a, a).isApprox(a));
}

void expect_rectangle(const std::vector<Segment>& s, double x0, double x1, double z0, double z1) {
  ASSERT_EQ(s.size(), 4u);
  double perimeter = 0.0;
  const Vec3 centre(0.5 * (x0 + x1), 0, 0.5 * (z0 + z1));
  int bottom = 0, top = 0, left = 0, right = 0;
  for (const Segment& seg : s) {
    EXPECT_EQ(seg.a.y(), 0.0);
    EXPECT_EQ(seg.b.y(), 0.0);
    EXPECT_NEAR(seg.normal.norm(), 1.0, 1e-12);
    EXPECT_GT(seg.normal.dot(0.5 * (seg.a + seg.b) - centre), 0.0);  // outward
    // Counter-clockwise in (x, z).
    EXPECT_TRUE(Vec3::UnitY().cross(seg.b - seg.a).normalized().isApprox(seg.normal, 1e-12));
    perimeter += (seg.b - seg.a).norm();
    bottom += seg.normal.isApprox(-Vec3::UnitZ()) && std::abs(seg.a.z() - z0) < 1e-12;
    top += seg.normal.isApprox(Vec3::UnitZ()) && std::abs(seg.a.z() - z1) < 1e-12;
    left += seg.normal.isApprox(-Vec3::UnitX()) && std::abs(seg.a.x() - x0) < 1e-12;
    right += seg.normal.isApprox(Vec3::UnitX()) && std::abs(seg.a.x() - x1) < 1e-12;
  }
  EXPECT_NEAR(perimeter, 2 * ((x1 - x0) + (z1 - z0)), 1e-12);
  EXPECT_EQ(bottom + top + left + right, 4);
  EXPECT_EQ(bottom, 1);
  EXPECT_EQ(top, 1);
}

TEST(TriangleMesh, CrossSectionOfABoxPrism) {
  const TriangleMesh m = box_mesh(make_box(Vec3(-1, -0.5, 0), Vec3(2, 0.5, 3)));
  expect_rectangle(cross_section_y0(m), -1, 2, 0, 3);
}

TEST(TriangleMesh, CrossSectionOfAPrismTouchingThePlane) {
  // Extruded from y = 0 or to y = 0: the cap in the plane is skipped, each side counted once.
  expect_rectangle(cross_section_y0(box_mesh(make_box(Vec3(0, 0, 0), Vec3(1, 2, 1)))), 0, 1, 0, 1);
  expect_rectangle(cross_section_y0(box_mesh(make_box(Vec3(0, -2, 0), Vec3(1, 0, 1)))), 0, 1, 0, 1);
}

// A prism along y over a convex x-z polygon (counter-clockwise), its sides split into bands at
// the given y levels (ascending), caps fanned; outward.
TriangleMesh layered_prism(const std::vector<Vec3>& polygon, const std::vector<double>& levels) {
  TriangleMesh m;
  const int n = static_cast<int>(polygon.size());
  const int bands = static_cast<int>(levels.size());
  for (double y : levels) {
    for (const Vec3& p : polygon) m.vertices.emplace_back(p.x(), y, p.z());
  }
  auto v = [&](int level, int k) { return level * n + (k % n); };
  for (int l = 0; l + 1 < bands; ++l) {
    for (int k = 0; k < n; ++k) {
      m.triangles.emplace_back(v(l, k), v(l + 1, k), v(l + 1, k + 1));
      m.triangles.emplace_back(v(l, k), v(l + 1, k + 1), v(l, k + 1));
    }
  }
  for (int k = 1; k + 1 < n; ++k) {
    m.triangles.emplace_back(v(0, 0), v(0, k), v(0, k + 1));
    m.triangles.emplace_back(v(bands - 1, 0), v(bands - 1, k + 1), v(bands - 1, k));
  }
  return m;
}

TEST(TriangleMesh, CrossSectionThroughARingOfVertices) {
  // Side faces split at y = 0 have triangles touching the plane from both sides; each side must
  // still come out once.
  const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 1), Vec3(0, 0, 1)};
  for (const std::vector<double>& levels :
       {std::vector<double>{-1, 0, 1}, {0, 0.5, 1}, {-1, -0.5, 0}, {-1, -0.2, 0, 0.3, 1}}) {
    const TriangleMesh m = layered_prism(square, levels);
    ASSERT_TRUE(check_mesh(m).closed());
    ASSERT_EQ(check_mesh(m).inconsistent_edges, 0);
    ASSERT_GT(m.signed_volume(), 0.0);
    expect_rectangle(cross_section_y0(m), 0, 1, 0, 1);
  }
}

TEST(TriangleMesh, CrossSectionOfARoundPrismKeepsEverySide) {
  // A 24-gon: neighbouring sides are not parallel and must not be merged.
  std::vector<Vec3> polygon;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * std::numbers::pi * k / 24;
    polygon.emplace_back(std::cos(a), 0, std::sin(a));
  }
  const std::vector<Segment> s = cross_section_y0(layered_prism(polygon, {-1, 1}));
  ASSERT_EQ(s.size(), 24u);
  for (const Segment& seg : s) {
    EXPECT_GT(seg.normal.dot(seg.a + seg.b), 0.0);
    EXPECT_TRUE(contains_2d(s, 0.9 * seg.a));
    EXPECT_FALSE(contains_2d(s, 1.1 * (seg.a + seg.b) / 2));
  }
}

TEST(TriangleMesh, WeldPoints) {
  std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1e-12, 0, -1e-12),
                              Vec3(1, 1e-11, 0), Vec3(0.5, 0, 0)};
  const std::vector<int> id = weld_points(points, 1e-9);
  EXPECT_EQ(id, (std::vector<int>{0, 1, 0, 1, 2}));
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], Vec3(0, 0, 0));  // the first of each group is kept
}

TEST(TriangleMesh, CrossSectionOfATurnedPrism) {
  // A box turned 45 degrees about y is a diamond in x-z.
  TriangleMesh m = box_mesh(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1)));
  Orientation turn;
  turn.rotation = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY());
  place_mesh(m, 1.0, turn, std::nullopt);
  const std::vector<Segment> s = cross_section_y0(m);
  ASSERT_EQ(s.size(), 4u);
  for (const Segment& seg : s) {
    EXPECT_NEAR((seg.b - seg.a).norm(), 2.0, 1e-12);
    EXPECT_NEAR(std::abs(seg.normal.x()), std::sqrt(0.5), 1e-12);
    EXPECT_GT(seg.normal.dot(seg.a + seg.b), 0.0);
  }
}

TEST(TriangleMesh, CrossSectionMissingThePlaneIsEmpty) {
  EXPECT_TRUE(cross_section_y0(box_mesh(make_box(Vec3(0, 1, 0), Vec3(1, 2, 1)))).empty());
}

TEST(TriangleMesh, BoxOutline) {
  const Box box = make_box(Vec3(-1, 0, 0), Vec3(2, 0, 3));
  expect_rectangle(box_outline(box), -1, 2, 0, 3);
  const std::vector<Segment> open = box_outline(box, /*open_top=*/true);
  ASSERT_EQ(open.size(), 3u);
  for (const Segment& s : open) EXPECT_FALSE(s.normal.isApprox(Vec3::UnitZ()));
}

TEST(TriangleMesh, Contains2d) {
  const std::vector<Segment> square = box_outline(make_box(Vec3(0, 0, 0), Vec3(1, 0, 1)));
  EXPECT_TRUE(contains_2d(square, Vec3(0.5, 0, 0.5)));
  EXPECT_TRUE(contains_2d(square, Vec3(0.01, 0, 0.99)));
  EXPECT_FALSE(contains_2d(square, Vec3(1.5, 0, 0.5)));
  EXPECT_FALSE(contains_2d(square, Vec3(-0.5, 0, 0.5)));
  EXPECT_FALSE(contains_2d(square, Vec3(0.5, 0, 1.01)));
  // A diamond from a turned prism: its corners are on the ray's level.
  TriangleMesh m = box_mesh(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1)));
  Orientation turn;
  turn.rotation = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY());
  place_mesh(m, 1.0, turn, std::nullopt);
  const std::vector<Segment> diamond = cross_section_y0(m);
  EXPECT_TRUE(contains_2d(diamond, Vec3(0, 0, 0)));
  EXPECT_TRUE(contains_2d(diamond, Vec3(1.3, 0, 0)));
  EXPECT_FALSE(contains_2d(diamond, Vec3(1.0, 0, 1.0)));
  EXPECT_FALSE(contains_2d(diamond, Vec3(-1.5, 0, 0)));
}

}  // namespace
}  // namespace flotsam
