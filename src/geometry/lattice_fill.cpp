#include "flotsam/geometry/lattice_fill.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {
namespace {

// Number of lattice cells along an extent; a box whose side is a whole number of spacings
// (up to rounding) gets exactly that many.
int cells_along(double extent, double dx) {
  return std::max(0, static_cast<int>(std::floor(extent / dx + 1e-6)));
}

template <class Keep>
std::vector<Vec3> fill_lattice(const Box& box, double dx, int dim, Keep keep) {
  const Vec3 e = box.max - box.min;
  const int nx = cells_along(e.x(), dx), nz = cells_along(e.z(), dx);
  const int ny = dim == 3 ? cells_along(e.y(), dx) : 1;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 p(box.min.x() + (i + 0.5) * dx,
                     dim == 3 ? box.min.y() + (j + 0.5) * dx : 0.0,
                     box.min.z() + (k + 0.5) * dx);
        if (keep(p)) points.push_back(p);
      }
  return points;
}

}  // namespace

std::vector<Vec3> fill_box(const Box& box, double dx, int dim) {
  return fill_lattice(box, dx, dim, [](const Vec3&) { return true; });
}

std::vector<Vec3> fill_mesh(const TriangleMesh& mesh, double dx, int dim) {
  Box b = mesh.bounds();
  if (dim == 2) {
    const std::vector<Segment> outline = cross_section_y0(mesh);
    return fill_lattice(b, dx, 2, [&](const Vec3& p) { return contains_2d(outline, p); });
  }
  // Round the box up to whole spacings so points near the max faces are tried too.
  const Vec3 e = b.max - b.min;
  for (int a = 0; a < 3; ++a) b.max[a] = b.min[a] + std::ceil(e[a] / dx) * dx;
  return fill_lattice(b, dx, 3, [&](const Vec3& p) { return contains(mesh, p); });
}

}  // namespace flotsam
