// Which fluid particles of a block a body displaces at set-up: exactly as many as its wet
// volume holds, those deepest inside it first.
//
// Why a count, and not a distance: once the water has settled round a held body, the fluid
// keeps the volume its particles were given (continuity density), so the body feels the weight
// of the water set-up took out, whatever the rows next to it do. Removing every particle within
// dx/2 of the surface, as METHOD.md section 3 reads, takes that out exactly only where the faces
// lie on the planes of the lattice's cells; along a face at an angle to the lattice it takes a
// half row more (the first row left stands about dx from the face, not dx/2), and the body
// floats on that extra water: a 0.05 m square held 15 deg off the lattice under water (2D,
// dx = 0.005 m) felt 28.01 N/m where Archimedes gives 24.53, with 120 particles removed for its
// 100 spacings of area. Removing just those inside (104) gave 25.54, and 24.60 with the square
// moved off the lattice's symmetry (100 removed): the force followed the count, never the gap.
// So the count is made exact: the cells of the lattice round the surface are measured (the
// share of each inside the body, sampled), and as many particles go as those shares add up to.
// A 0.05 m square held at 15, 30 or 45 deg then feels 24.31-24.74 N/m (-0.9% to +0.9%).
#pragma once
#include <vector>

#include "flotsam/body/body_setup.hpp"

namespace flotsam {

// What set-up does with a point of a fluid block's lattice.
enum class Fate : char {
  kept,   // where the lattice put it
  taken,  // displaced by a body
  moved,  // kept, moved out to dx/2 off a body (it may now be too near a frontier)
};

// Sets in `fate` (one per point, same order) the points of one fluid block's lattice (spacing
// dx) that `body` displaces: round(sum of the cells' inside shares) of them, the
// deepest inside the body first. Points at the same depth that are mirror images of one another
// about the body's centre go or stay together (symmetric water for a body placed symmetrically
// on the lattice), and a part of a tied row is spread along it. A point that the count keeps
// nearer the surface than dx/2, or inside the body (never deeper than a quarter spacing), is
// moved to dx/2 off the surface (Fate::moved). A point another body took stays taken; none
// farther than half a cell's diagonal outside the body is taken.
void displace_fluid(const BodyModel& body, std::vector<Vec3>& points, double dx, int dim,
                    std::vector<Fate>& fate);

// The share of the lattice cell of side dx centred on p that lies inside the body, sampled on
// 8^2 points (2D) or 4^3 (3D).
double inside_share(const BodyModel& body, const Vec3& p, double dx, int dim);

}  // namespace flotsam
