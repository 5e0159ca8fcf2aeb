// The fixed frontiers of a scene as one list of faces, each with its unit normal pointing INTO
// THE FLUID (METHOD.md section 2: n_w). In 3D the faces are triangles; in 2D they are segments
// in the x-z plane (c == b). Built once from the scene; walls never move.
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

struct WallFace {
  Vec3 a, b, c;   // triangle corners (2D: a segment a-b, c == b)
  Vec3 normal;    // unit, into the fluid
  int frontier;   // index into Scene::frontiers
};

struct WallGeometry {
  int dim = 3;
  std::vector<WallFace> faces;
  Box bounds() const;
};

// The nearest face to a point: signed distance > 0 on the fluid side of that face.
struct WallDistance {
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();  // of the nearest face, into the fluid
  int face = -1;
};

// Reads every frontier of the scene (meshes through assimp, or boxes), places it, checks it and
// orients its normals into the fluid according to its `side`. Throws InputError naming the
// frontier. Only frontiers of the given kind are included. Boxes are in world coordinates (no
// placement); an open mesh's winding is taken as outward (right-hand rule) and must be
// consistent. 2D: boxes give their x-z rectangle, meshes their cross-section at y = 0.
WallGeometry build_wall_geometry(const Scene& scene, FrontierKind kind);

// One frontier's surface, placed, in world coordinates, as its file winds it (a box: outward).
// InputError naming the frontier when its mesh cannot be read.
TriangleMesh frontier_surface(const FrontierSpec& frontier);

// Every frontier of the scene, of both kinds, as one list (semi-analytic faces first): what bodies
// may touch or overlap.
WallGeometry build_all_wall_geometry(const Scene& scene);

// The faces of a and b together (a's first).
WallGeometry joined(WallGeometry a, const WallGeometry& b);

// Brute-force nearest face (set-up time only; the hot paths use their own indexes). The
// distance is to the closest point of the face, signed by the side of the face's plane; where
// faces tie (beside an edge or a corner) the face the point faces most squarely wins. Without
// faces: face = -1 and distance = +infinity.
WallDistance nearest_wall(const WallGeometry& walls, const Vec3& p);

}  // namespace flotsam
