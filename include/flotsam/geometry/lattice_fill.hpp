// Filling volumes with particles on a Cartesian lattice of spacing dx (cell-centred: a box
// [min, max] gets points min + (i + 1/2) dx, so its faces lie half a spacing from the
// outermost particles, the usual SPH convention). In 2D the lattice is in the x-z plane.
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

std::vector<Vec3> fill_box(const Box& box, double dx, int dim);

// Lattice points inside a closed mesh (3D) or inside its y = 0 cross-section (2D); the lattice
// is anchored at the mesh's bounding-box minimum.
std::vector<Vec3> fill_mesh(const TriangleMesh& mesh, double dx, int dim);

}  // namespace flotsam
