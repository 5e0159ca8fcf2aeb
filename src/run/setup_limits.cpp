#include "flotsam/run/setup_limits.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "flotsam/geometry/lattice_fill.hpp"

namespace flotsam {
namespace {

// Cells (or lattice points) of size `step` over `box`, counted in double so that an absurd
// count is a large number rather than an overflowed integer.
double count_over(const Box& box, double step, int dim, double extra_per_axis) {
  double n = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (dim == 2 && axis == 1) continue;
    n *= std::floor((box.max[axis] - box.min[axis]) / step) + extra_per_axis;
  }
  return n;
}

}  // namespace

void check_grid_fits(const Scene& scene, const Box& domain, double cell) {
  // The grid keeps one ghost cell on each side and 8 slabs per cell along x (neighbour_grid).
  const double cells = 8.0 * count_over(domain, cell, scene.dimensions, 3.0);
  if (cells <= kMaxGridCells) return;
  throw InputError(
      SourceLocation{scene.file.string(), 0, 0, "resolution.dx"},
      "the neighbour grid over the domain " + point_text(domain.min) + " - " +
          point_text(domain.max) + " would need " + number_text(cells) + " cells of 2h = " +
          number_text(cell) + " m, more than the " + number_text(kMaxGridCells) +
          " it can index; raise resolution.dx or make the frontiers (or 'domain') smaller");
}

void check_lattice_fits(const Box& bounds, double dx, int dim, double before,
                        const SourceLocation& where) {
  const double points = before + count_over(bounds, dx, dim, 1.0);
  if (points <= kMaxParticles) return;
  throw InputError(where, "at dx = " + number_text(dx) + " m this fluid block would hold about " +
                              number_text(points - before) + " particles, more than the " +
                              number_text(kMaxParticles) +
                              " flotsam can number; raise resolution.dx or shrink the block");
}

std::string block_shortfall_note(const Box& box, double dx, int dim, const Vec3& g,
                                 const SourceLocation& where) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  std::ostringstream s;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const double extent = box.max[a] - box.min[a], cells = extent / dx;
    const int whole = cells_along(extent, dx);
    const double lost = extent - whole * dx;
    if (!(lost > 1e-3 * dx)) continue;
    // Along gravity the part cell is lost at the top: the block's free surface is lower.
    const bool height = std::abs(g[a]) > 0.5 * g.norm();
    const bool top_at_max = g[a] < 0.0;
    s << (s.tellp() > 0 ? "; " : "") << "its "
      << (height ? std::string("height") : std::string(kAxis[a]) + " side") << ", "
      << number_text(extent) << " m, is " << number_text(cells)
      << " spacings: the lattice fills " << whole << " of them, so ";
    if (height)
      s << "its water surface stands " << number_text(lost) << " m below the block's top at "
        << kAxis[a] << " = " << number_text(top_at_max ? box.max[a] : box.min[a]) << " m";
    else
      s << "its water stops " << number_text(lost) << " m short of its face at " << kAxis[a]
        << " = " << number_text(box.max[a]) << " m";
  }
  if (s.tellp() == 0) return "";
  return "fluid block at " + where.describe() + ", dx = " + number_text(dx) + " m: " + s.str() +
         ". Make the block's sides whole numbers of spacings (or pick dx to suit them) for the "
         "water the scene means";
}

void check_clock_advances(const Scene& scene, double dt) {
  const double t = scene.time.start;
  if (t + dt > t) return;
  const SourceLocation where{scene.file.string(), 0, 0, dt > 0.0 ? "time.start" : ""};
  // dt = cfl 2h / (c + |u|_max), or the acceleration bound: an absurd speed or force zeroes it.
  if (!(dt > 0.0))
    throw InputError(where, "the first time step is " + number_text(dt) +
                                " s: an initial velocity, the sound speed or gravity is so "
                                "large that the CFL limit is zero; check them");
  throw InputError(where, "at t = " + number_text(t) + " s the first time step, " +
                              number_text(dt) +
                              " s, is below the precision of the clock (t + dt == t), so the "
                              "run would never advance; shift time.start and time.end nearer 0");
}

}  // namespace flotsam
