// Filling volumes with particles on a Cartesian lattice of spacing dx (cell-centred: a box
// [min, max] gets points min + (i + 1/2) dx, so its faces lie half a spacing from the
// outermost particles, the usual SPH convention). In 2D the lattice is in the x-z plane.
#pragma once
#include <array>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

std::vector<Vec3> fill_box(const Box& box, double dx, int dim);
// The whole cells of spacing dx along an extent: a side that is a whole number of spacings (up
// to rounding) gets exactly that many, any other loses its last part cell.
int cells_along(double extent, double dx);

// The cells a mesh's lattice covers, anchored at its bounding box's minimum (water on a floor or
// against a wall starts half a spacing from it): points origin + (i + 1/2) dx for 0 <= i < n[a]
// (n[1] = 1 in 2D). A side within 0.1% of a whole number of spacings counts as whole: meshes
// come in single precision (assimp), and a 49 mm side read as 48.99999872 mm would otherwise
// lose a layer, leaving one face 1.5 dx from its particles and the other 0.5 dx.
struct LatticeFrame {
  Vec3 origin = Vec3::Zero();
  std::array<int, 3> n{0, 0, 0};
};
LatticeFrame lattice_frame(const Box& bounds, double dx, int dim);

// Lattice points inside a closed mesh (3D) or inside its y = 0 cross-section (2D), on
// lattice_frame(mesh.bounds(), dx, dim); body particles use the same lattice.
std::vector<Vec3> fill_mesh(const TriangleMesh& mesh, double dx, int dim);

}  // namespace flotsam
