// Frontiers of `kind: particles`: the wall is a layer of solid particles behind its surface,
// seen by the fluid through the same free-slip coupling as the bodies (the paper's eq. 12-14,
// after Adami et al. 2012): a body of infinite mass that never moves. The layer is as deep as
// the kernel support (2h), so a fluid particle touching the wall has a full support.
#pragma once
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

// Lattice points of spacing dx (anchored so that lattice planes fall half a spacing from
// `anchor`, like the fluid lattice) that lie behind a wall face (signed distance in (-2h, 0)),
// each with the normal of its nearest face turned into the solid, V = dx^d, kind 2.
SolidParticles make_wall_particles(const WallGeometry& walls, double dx, double h,
                                   const Vec3& anchor);

}  // namespace flotsam
