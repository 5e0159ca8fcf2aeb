// Solid particles that the fluid sees through the free-slip coupling of the paper (eq. 12-14,
// Adami et al. 2012 adapted by Amicarelli et al.): wall particles of `kind: particles`
// frontiers and body particles of rigid bodies. Flat arrays, like FluidParticles, kept in cell
// order by the solid neighbour grid.
#pragma once
#include <cstdint>
#include <vector>

#include "flotsam/core/types.hpp"

namespace flotsam {

struct SolidParticles {
  std::vector<double> x, y, z;     // position
  std::vector<double> vx, vy, vz;  // velocity (0 for fixed walls)
  std::vector<double> ax, ay, az;  // acceleration a_s of eq. (14) (0 for fixed walls)
  std::vector<double> nx, ny, nz;  // unit normal n_s, pointing INTO the solid (out of the fluid)
  std::vector<double> volume;      // V_s = dx_s^d
  std::vector<double> p;           // pressure p_s of eq. (14), recomputed every step
  std::vector<double> depth;       // body particles: distance under the surface along n_s
                                   // (0 for walls); places the mirror point of eq. (12)
  std::vector<double> gx, gy, gz;  // body particles: the mirrored fluid velocity that the
                                   // continuity term eq. (12) sees (mirror_velocity_Marrone2011)
  std::vector<double> mirror_fill;  // body particles: the filled share (fluid, walls, other
                                    // bodies) of the mirror point's support, 0..1, recomputed
                                    // with gx, gy, gz; 1 for walls and with the fill off
  std::vector<std::int8_t> kind;   // 1 body particle, 2 wall particle (fields.h5 codes)
  std::vector<std::int32_t> body;  // body index, -1 for walls
  std::vector<std::int32_t> source;  // body particles: index m in BodyParticleModel; -1 walls

  std::size_t size() const { return x.size(); }
  void push_back(const Vec3& pos, const Vec3& normal_into_solid, double vol, std::int8_t k,
                 std::int32_t b, std::int32_t source_index = -1);
  // Reorders every array so that new index k holds old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace flotsam
