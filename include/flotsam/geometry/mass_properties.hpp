// Exact mass properties (volume, centroid, inertia tensor) of a closed triangle mesh and of a
// closed polygon in the x-z plane, and the principal frame of an inertia tensor: what a rigid
// body needs before it is handed to Bullet (mass = density * volume, inertia = density * inertia,
// body frame = principal frame at the centroid).
//
// Both are exact for the piecewise-flat boundary (no quadrature error): the divergence theorem
// turns each volume integral into a sum of signed simplices (tetrahedra from a reference point to
// each triangle in 3D, triangles from it to each segment in 2D), whose moments are closed forms.
// Signed, not absolute, simplices: the parts outside the body cancel, so concave bodies are right.
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {

// Of the enclosed region, for unit density (multiply volume and inertia by the density).
struct VolumeProperties {
  // m^3 (3D), or m^2 (2D: the cross-section's area, i.e. the volume per metre of length along y).
  double volume = 0.0;
  // y = 0 in 2D.
  Vec3 centroid = Vec3::Zero();
  // Inertia tensor about the centroid in world axes, for unit density: kg m^2 per kg/m^3 (3D).
  // 2D, per metre of length of the prism along y, with x, z about the centroid:
  //   Ixx = int z^2 dA, Iyy = int (x^2 + z^2) dA (the polar moment), Izz = int x^2 dA,
  //   Ixz = Izx = -int x z dA, Ixy = Iyz = 0.
  // (Ixx and Izz leave out the prism's int y^2 term, which a motion in the x-z plane never uses.)
  Mat3 inertia = Mat3::Zero();
};

// Of a closed, consistently oriented mesh. For an outward mesh (TriangleMesh's convention) the
// volume is > 0. An inside-out mesh (every triangle flipped) gives the same centroid but a negative
// volume and the negated inertia tensor (every integral changes sign with the orientation); call
// orient_outward first when the orientation is unknown. Throws InputError for a mesh that is open,
// non-manifold or inconsistently oriented (the result would depend on the reference point), or that
// encloses no volume (no centroid).
VolumeProperties volume_properties(const TriangleMesh& closed_outward_mesh);

// Of a closed polygon in the x-z plane (y ignored), from segments in any order. Each segment's
// direction a -> b gives the orientation; its normal is not used. Counter-clockwise in (x, z),
// seen with x to the right and z up (as cross_section_y0 and box_outline give them), the area is
// > 0; clockwise it is < 0 with the negated inertia, as for an inside-out mesh. Several loops
// (holes run clockwise) are fine. Throws InputError when the segments do not join into closed
// loops running one way (an endpoint where as many segments do not start as end, after joining
// endpoints that differ by round-off), or when they enclose no area.
VolumeProperties area_properties(const std::vector<Segment>& closed_polygon);

// inertia = axes * moments.asDiagonal() * axes^T, with the columns of axes the principal
// directions (orthonormal, det(axes) = +1: a rotation from the body frame to world axes) and the
// principal moments in ascending order. For equal moments the directions within their eigenspace
// are any orthonormal choice. The input is symmetrised first (0.5 (I + I^T)).
struct PrincipalFrame {
  Mat3 axes = Mat3::Identity();
  Vec3 moments = Vec3::Zero();
};
PrincipalFrame principal_frame(const Mat3& inertia);

}  // namespace flotsam
