// A triangle surface: the one geometry type that meshes, boxes and frontiers share.
// Convention: a closed mesh is oriented so that its triangles' normals (right-hand rule on
// a, b, c) point OUT of the enclosed volume; then signed_volume() > 0.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices

  Vec3 corner(int t, int k) const { return vertices[triangles[t][k]]; }
  Vec3 normal(int t) const;       // unit, right-hand rule (zero for a degenerate triangle)
  double area(int t) const;
  // (1/6) sum a . (b x c), summed about the bounding-box centre for precision (the same value
  // for a closed mesh); > 0 for outward orientation.
  double signed_volume() const;
  // Of the enclosed volume for a closed mesh with non-zero volume, else of the area.
  Vec3 centroid() const;
  Box bounds() const;
};

// What check_mesh found: a closed, consistently oriented 2-manifold has zeros everywhere.
struct MeshCheck {
  int open_edges = 0;           // edges used by one triangle only
  int non_manifold_edges = 0;   // edges used by more than two triangles
  int inconsistent_edges = 0;   // edges whose two triangles run them the same way
  bool closed() const { return open_edges == 0 && non_manifold_edges == 0; }
  bool consistently_oriented() const { return inconsistent_edges == 0; }
};

MeshCheck check_mesh(const TriangleMesh& mesh);

// The edges used by one triangle only (an open surface's rim), as (smaller, larger) vertex
// indices, in increasing order.
std::vector<std::pair<int, int>> open_edges(const TriangleMesh& mesh);

// Joins points closer than `tolerance` (> 0; per coordinate), keeping the first of each group,
// in place. Returns, for every original point, its index among the joined ones. (Mesh import
// uses it to weld the separate vertices of STL facets and of different meshes in one file.)
std::vector<int> weld_points(std::vector<Vec3>& points, double tolerance);

// Flips every triangle when a closed mesh is inside out (signed volume < 0); an open mesh is
// left as it is. Returns true when it flipped.
bool orient_outward(TriangleMesh& mesh);

// The six faces of a box (two triangles each), normals outward; without the top face
// (z = max) when open_top.
TriangleMesh box_mesh(const Box& box, bool open_top = false);

// Scales about the origin, then turns about the centroid by `orientation`, then moves the
// centroid to `position` when given (DESIGN.md: a mesh's centroid sits at `position`).
void place_mesh(TriangleMesh& mesh, double scale, const Orientation& orientation,
                const std::optional<Vec3>& position);

// Point-in-closed-mesh test (generalised winding number > 1/2, Jacobson et al. 2013), for an
// outward-oriented mesh. Points on the surface may go either way.
bool contains(const TriangleMesh& mesh, const Vec3& p);

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5);
// a degenerate triangle is treated as its edges.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
// The same for a non-degenerate triangle, naming the feature the closest point lies on (for
// angle-weighted pseudonormals: a vertex, an edge or the face).
enum class TriangleFeature { VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA, Face };
struct ClosestOnTriangle {
  Vec3 point;
  TriangleFeature feature;
};
ClosestOnTriangle closest_feature_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c);
// Closest point on segment a-b to p (a when a == b).
Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

// 2D scenes: the cross-section of a prism mesh (extruded along y) by the plane y = 0, as
// segments in the x-z plane (y = 0), each with the outward unit normal of the triangle it was
// cut from (projected to x-z and normalised). Segments run counter-clockwise in (x, z) (x to the
// right, z up) for an outward mesh: normal = y_hat x (b - a) / |b - a|. Triangles lying in the
// plane are skipped, and vertices exactly on it count on one side only, so a closed prism gives
// a closed polygon without doubled segments (also when it only touches y = 0 from one side).
// Collinear pieces of one flat face (a quad's two triangles) are joined into one segment.
struct Segment {
  Vec3 a, b;    // y = 0
  Vec3 normal;  // outward for an outward-oriented mesh; y = 0
};
std::vector<Segment> cross_section_y0(const TriangleMesh& mesh);
// The four sides of a rectangle in x-z (box.min/max x and z), normals outward; without the
// top side (z = max) when open_top. Counter-clockwise, as cross_section_y0.
std::vector<Segment> box_outline(const Box& box, bool open_top = false);
// Point-in-polygon (x-z, even-odd rule) for closed cross-sections; segments from
// cross_section_y0 or box_outline, in any order and direction.
bool contains_2d(const std::vector<Segment>& polygon, const Vec3& p);

}  // namespace flotsam
