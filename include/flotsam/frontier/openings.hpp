// Where the fluid may leave the scene: the openings of open frontiers (a channel without a lid,
// `open_top` boxes), so that water thrown over a rim is taken out of the run, as it leaves the
// real flume, instead of being taken for a particle through a wall (which stops the run).
//
// An opening is the plane of a frontier's rim (the loop of edges that belong to one triangle
// only, when they lie in one plane) with its normal pointing away from the frontier, and the rim's
// outline in that plane. A fluid particle has left through it once it is beyond the plane and
// outside the outline (over the rim, not above the water inside): falling back in is still possible
// above the opening, not once past its edge. One thrown so high above the opening that it leaves
// the domain has left too. 2D scenes: the open tops of box frontiers only.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

struct FrontierOpening {
  int frontier = -1;
  Vec3 point = Vec3::Zero();                  // on the plane of the rim
  Vec3 normal = Vec3::UnitZ();                // out of the frontier
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();  // in the plane
  std::vector<std::array<double, 4>> rim;     // the outline: segments (u0, v0, u1, v1)
  bool beyond(const Vec3& p) const { return (p - point).dot(normal) > 0.0; }
  bool left_through(const Vec3& p) const;  // beyond and outside the outline
};

// Every opening of the scene's frontiers (none for closed ones). An open mesh whose rim is not
// planar (a channel open at its top and at one end) gives none, and a line in `notes` says so:
// fluid leaving over it stops the run, as a particle through a wall or out of the domain.
std::vector<FrontierOpening> frontier_openings(const Scene& scene, std::vector<std::string>& notes);

}  // namespace flotsam
