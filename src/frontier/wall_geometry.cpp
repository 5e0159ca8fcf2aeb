// The fixed frontiers as faces with normals into the fluid (METHOD.md section 2: n_w).
//
// Orientation rule: a frontier's surface is oriented outward (closed meshes are flipped to that
// on import; open meshes, e.g. a channel without a lid, have no inside to test, so the file's
// right-hand winding is trusted as outward and only its consistency is checked). The fluid is
// then inside a tank (normal = -outward) or outside an obstacle (normal = +outward).
#include "flotsam/frontier/wall_geometry.hpp"

#include <cmath>
#include <limits>

#include "flotsam/geometry/mesh_import.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {

namespace {

// Near-ties between faces (a point facing an edge or a corner) within this fraction of the
// distance are broken by how squarely the point faces each face.
constexpr double kTieTolerance = 1e-9;

Vec3 into_fluid(const Vec3& outward, FluidSide side) {
  return side == FluidSide::Inside ? Vec3(-outward) : outward;
}

void add_triangles(const FrontierSpec& frontier, int index, std::vector<WallFace>& faces) {
  const TriangleMesh mesh = frontier_surface(frontier);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    if (mesh.area(t) == 0.0) continue;  // no normal (a flat box, for one)
    const Vec3 normal = into_fluid(mesh.normal(t), frontier.side);
    faces.push_back({mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), normal, index});
  }
}

// 2D: a box is its rectangle in x-z; a mesh is a prism along y, cut at y = 0.
void add_segments(const FrontierSpec& frontier, int index, std::vector<WallFace>& faces) {
  const std::vector<Segment> segments = (frontier.box && !frontier.mesh)
                                            ? box_outline(*frontier.box, frontier.open_top)
                                            : cross_section_y0(frontier_surface(frontier));
  for (const Segment& s : segments) {
    if (s.a == s.b) continue;  // a flat box side
    faces.push_back({s.a, s.b, s.b, into_fluid(s.normal, frontier.side), index});
  }
}

std::string no_faces_message(const FrontierSpec& frontier, int dimensions) {
  std::string message = "frontier '" + frontier.name + "' gives no wall faces";
  if (dimensions == 2 && frontier.mesh) {
    message +=
        ": its mesh does not cross the plane y = 0 (2D scenes use the mesh's "
        "cross-section at y = 0; move it with 'position')";
  } else if (frontier.box) {
    message += ": its box has no extent";
  }
  return message;
}

Vec3 closest_point_on_face(const WallFace& face, const Vec3& p, int dim) {
  if (dim == 2 || face.c == face.b) return closest_point_on_segment(p, face.a, face.b);
  return closest_point_on_triangle(p, face.a, face.b, face.c);
}

}  // namespace

TriangleMesh frontier_surface(const FrontierSpec& frontier) {
  if (frontier.mesh) {
    TriangleMesh mesh;
    try {
      mesh = import_checked_mesh(*frontier.mesh, frontier.where, /*allow_open=*/true);
    } catch (const InputError& e) {  // the key names the list item; a user knows the name
      throw InputError(frontier.where, "frontier '" + frontier.name + "': " + e.detail());
    }
    place_mesh(mesh, frontier.scale, frontier.orientation, frontier.position);
    return mesh;
  }
  if (frontier.box) return box_mesh(*frontier.box, frontier.open_top);
  throw InputError(frontier.where, "frontier '" + frontier.name + "' has neither a mesh nor a box");
}

Box WallGeometry::bounds() const {
  Box box;
  if (faces.empty()) return box;
  box.min = box.max = faces.front().a;
  for (const WallFace& f : faces) {
    for (const Vec3& v : {f.a, f.b, f.c}) {
      box.min = box.min.cwiseMin(v);
      box.max = box.max.cwiseMax(v);
    }
  }
  return box;
}

WallGeometry joined(WallGeometry a, const WallGeometry& b) {
  a.faces.insert(a.faces.end(), b.faces.begin(), b.faces.end());
  return a;
}

WallGeometry build_all_wall_geometry(const Scene& scene) {
  return joined(build_wall_geometry(scene, FrontierKind::SemiAnalytic),
                build_wall_geometry(scene, FrontierKind::Particles));
}

WallGeometry build_wall_geometry(const Scene& scene, FrontierKind kind) {
  WallGeometry walls;
  walls.dim = scene.dimensions;
  for (int i = 0; i < static_cast<int>(scene.frontiers.size()); ++i) {
    const FrontierSpec& frontier = scene.frontiers[i];
    if (frontier.kind != kind) continue;
    const std::size_t before = walls.faces.size();
    if (walls.dim == 2) {
      add_segments(frontier, i, walls.faces);
    } else {
      add_triangles(frontier, i, walls.faces);
    }
    if (walls.faces.size() == before) {
      throw InputError(frontier.where, no_faces_message(frontier, walls.dim));
    }
  }
  return walls;
}

WallDistance nearest_wall(const WallGeometry& walls, const Vec3& p) {
  WallDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  double best_unsigned = std::numeric_limits<double>::infinity();
  double best_facing = 0.0;  // |(p - closest) . n| of the best face
  for (int f = 0; f < static_cast<int>(walls.faces.size()); ++f) {
    const WallFace& face = walls.faces[f];
    const Vec3 offset = p - closest_point_on_face(face, p, walls.dim);
    const double d = offset.norm();
    const double along_normal = offset.dot(face.normal);
    // Beside an edge or a corner several faces share the closest point; the one the point faces
    // most squarely gives the right side and the most useful normal.
    const bool tie =
        best.face >= 0 && std::abs(d - best_unsigned) <= kTieTolerance * std::max(d, best_unsigned);
    const bool better = tie ? std::abs(along_normal) > best_facing : d < best_unsigned;
    if (!better) continue;
    best_unsigned = d;
    best_facing = std::abs(along_normal);
    best.distance = along_normal >= 0.0 ? d : -d;
    best.normal = face.normal;
    best.face = f;
  }
  return best;
}

}  // namespace flotsam
