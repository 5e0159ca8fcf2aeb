// Wall faces prepared for the semi-analytic walls: per face its plane and its coplanar group
// (faces in one plane with one normal: the "planes" of the volume map), and the rims of the
// mesh (edges, 2D: end points, used by one face only: the borders of open meshes). A point
// whose support meets one group and no rim sees an infinite plane (the exact case).
#pragma once
#include <span>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/wall_geometry.hpp"

namespace flotsam::semi_analytic {

struct Face {
  Vec3 a, b, c;   // corners (2D: segment a-b, c == b)
  Vec3 n;         // unit, into the fluid
  double offset;  // n . x on the plane
  int group;
};

struct PlaneGroup {
  Vec3 n;
  double offset;
};

struct RimEdge {  // 2D: a point (a == b)
  Vec3 a, b;
  int group;
};

struct PreparedWalls {
  int dim = 3;
  std::vector<Face> faces;
  std::vector<PlaneGroup> groups;
  std::vector<RimEdge> rims;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounds of all face corners
};

// length: the scale of the tolerances (h): coplanar within 1e-9 length and 1e-9 in the normal;
// corners welded within 1e-7 length. Degenerate faces (no area) are dropped.
PreparedWalls prepare_walls(const WallGeometry& walls, double length);

// Closest point of a face to p (3D: Ericson's region test; 2D: the segment).
Vec3 closest_point(const Face& f, const Vec3& p, int dim);
double distance_to_rim(const RimEdge& e, const Vec3& p);

struct Nearest {
  double distance = 0.0;  // signed: > 0 on the fluid side
  Vec3 normal = Vec3::Zero();
  int face = -1;  // -1: no candidate
};

// Nearest face among candidates (indices into faces). Ties (the closest point on an edge shared
// by faces) go to the face whose plane separates p most, |(p - c) . n|, which gives the right
// side at convex and concave edges alike.
Nearest nearest_face(const std::vector<Face>& faces, std::span<const int> candidates, const Vec3& p,
                     int dim);

}  // namespace flotsam::semi_analytic
