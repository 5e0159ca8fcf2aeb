#include "flotsam/geometry/lattice_fill.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {
namespace {

template <class Keep>
std::vector<Vec3> fill_lattice(const LatticeFrame& l, double dx, int dim, Keep keep) {
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(l.n[0]) * l.n[1] * l.n[2]);
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j)
      for (int i = 0; i < l.n[0]; ++i) {
        const Vec3 p(l.origin.x() + (i + 0.5) * dx,
                     dim == 3 ? l.origin.y() + (j + 0.5) * dx : 0.0,
                     l.origin.z() + (k + 0.5) * dx);
        if (keep(p)) points.push_back(p);
      }
  return points;
}

}  // namespace

int cells_along(double extent, double dx) {
  return std::max(0, static_cast<int>(std::floor(extent / dx + 1e-6)));
}

std::vector<Vec3> fill_box(const Box& box, double dx, int dim) {
  const Vec3 e = box.max - box.min;
  LatticeFrame l;
  l.origin = box.min;
  l.n = {cells_along(e.x(), dx), dim == 3 ? cells_along(e.y(), dx) : 1, cells_along(e.z(), dx)};
  return fill_lattice(l, dx, dim, [](const Vec3&) { return true; });
}

LatticeFrame lattice_frame(const Box& bounds, double dx, int dim) {
  constexpr double kWholeShare = 1e-3;  // of a spacing
  LatticeFrame l;
  l.origin = bounds.min;
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && dim == 2) {
      l.n[a] = 1;
      l.origin[a] = 0.0;
      continue;
    }
    // Every cell that starts inside the box, so that points near the max faces are tried too
    // (the mesh's test drops those outside).
    const double cells = (bounds.max[a] - bounds.min[a]) / dx;
    const double whole = std::floor(cells + kWholeShare);
    l.n[a] = std::max(0, static_cast<int>(whole < cells - kWholeShare ? whole + 1 : whole));
  }
  return l;
}

std::vector<Vec3> fill_mesh(const TriangleMesh& mesh, double dx, int dim) {
  const LatticeFrame l = lattice_frame(mesh.bounds(), dx, dim);
  if (dim == 2) {
    const std::vector<Segment> outline = cross_section_y0(mesh);
    return fill_lattice(l, dx, 2, [&](const Vec3& p) { return contains_2d(outline, p); });
  }
  return fill_lattice(l, dx, 3, [&](const Vec3& p) { return contains(mesh, p); });
}

}  // namespace flotsam
