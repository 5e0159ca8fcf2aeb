#include "flotsam/frontier/particle_wall_Adami2012.hpp"

#include <cmath>

namespace flotsam {

SolidParticles make_wall_particles(const WallGeometry& walls, double dx, double h,
                                   const Vec3& anchor) {
  SolidParticles out;
  if (walls.faces.empty()) return out;
  const int dim = walls.dim;
  const double depth = 2.0 * h;
  const Box b = walls.bounds();
  // Lattice indices covering the faces' box grown by the layer depth.
  auto first = [&](double lo, double a) { return static_cast<long>(std::floor((lo - depth - a) / dx)) - 1; };
  auto last = [&](double hi, double a) { return static_cast<long>(std::ceil((hi + depth - a) / dx)) + 1; };
  const long i0 = first(b.min.x(), anchor.x()), i1 = last(b.max.x(), anchor.x());
  const long k0 = first(b.min.z(), anchor.z()), k1 = last(b.max.z(), anchor.z());
  const long j0 = dim == 3 ? first(b.min.y(), anchor.y()) : 0;
  const long j1 = dim == 3 ? last(b.max.y(), anchor.y()) : 0;
  const double volume = std::pow(dx, dim);
  for (long k = k0; k <= k1; ++k)
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const Vec3 p(anchor.x() + (i + 0.5) * dx, dim == 3 ? anchor.y() + (j + 0.5) * dx : 0.0,
                     anchor.z() + (k + 0.5) * dx);
        const WallDistance d = nearest_wall(walls, p);
        if (d.distance < 0.0 && d.distance > -depth)
          out.push_back(p, -d.normal, volume, /*kind=*/2, /*body=*/-1);
      }
  return out;
}

}  // namespace flotsam
