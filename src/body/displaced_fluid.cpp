#include "flotsam/body/displaced_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace flotsam {
namespace {

// The deepest inside a body that a fluid particle may be kept for the count (and then moved out
// to dx/2 off the surface): the outer row of body particles lies half a body spacing (a quarter
// of dx at dx/dx_s = 2) inside the faces.
constexpr double kKeptDepth = 0.25;  // spacings

// Points placed alike about the body's centre, mirror images of one another through it along the
// lattice's axes (a ring round a disc centred on a cell corner, the two ends of a face's row that
// the centre halves), get the same key and go or stay together: a body placed symmetrically on
// the lattice takes out symmetric water and feels no sideways force from its set-up (a disc of
// radius 0.05 m centred on a cell corner, dx = 0.005 m, held after settling, felt 1.3 N/m
// sideways, 1.7% of its buoyancy, with its rings split along the key alone). Other points get
// different keys, spread over [0, 1) (fractional parts of an irrational combination of their
// half-spacing offsets, a Kronecker sequence), so that a part of a tied row is taken evenly
// along it, not as a clump at one end.
double mirror_key(const Vec3& p, const Vec3& centre, double dx) {
  auto offset = [&](int a) { return std::round(2.0 * std::abs(p[a] - centre[a]) / dx); };
  const double v = 0.6180339887498949 * offset(0) + 0.4142135623730951 * offset(1) +
                   0.7320508075688772 * offset(2);
  return v - std::floor(v);
}

}  // namespace

double inside_share(const BodyModel& body, const Vec3& p, double dx, int dim) {
  const int n = dim == 2 ? 8 : 4;
  const int ny = dim == 2 ? 1 : n;
  auto offset = [&](int a) { return dx * ((a + 0.5) / n - 0.5); };
  int inside = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < n; ++c) {
        const Vec3 q = p + Vec3(offset(a), dim == 2 ? 0.0 : offset(b), offset(c));
        inside += body_contains(body, q, dim) ? 1 : 0;
      }
  return static_cast<double>(inside) / static_cast<double>(n * ny * n);
}

void displace_fluid(const BodyModel& body, std::vector<Vec3>& points, double dx, int dim,
                    std::vector<Fate>& fate) {
  // Beyond half a cell's diagonal from the surface a cell lies wholly on one side of it.
  const double reach = 0.5 * std::sqrt(static_cast<double>(dim)) * dx;
  struct Candidate {
    double depth;  // signed distance to the surface, negative inside, in units of 1e-6 dx
    double key;
    std::size_t index;
    Vec3 surface;  // the nearest point of the body's surface
  };
  std::vector<Candidate> band;
  double wet_cells = 0.0;  // the body's volume inside this block, in cells
  long taken = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    if (!inside_bounds(body.bounds, p, reach, dim)) continue;
    const Vec3 q = closest_surface_point(body, p, dim);
    const double distance = (p - q).norm();
    const double depth = body_contains(body, p, dim) ? -distance : distance;
    if (depth >= reach) continue;
    if (depth <= -reach) {
      wet_cells += 1.0;
      ++taken;
      fate[i] = Fate::taken;
      continue;
    }
    wet_cells += inside_share(body, p, dx, dim);
    if (fate[i] == Fate::taken) {  // another body's: its volume is out already
      ++taken;
      continue;
    }
    // Depths equal to 1e-6 dx tie: a row on a face parallel to the lattice, or a ring round a
    // body centred on the lattice's symmetry, up to round-off.
    band.push_back({std::round(depth / (1e-6 * dx)), mirror_key(p, body.centre, dx), i, q});
  }
  auto order = [](const Candidate& c) { return std::tie(c.depth, c.key, c.index); };
  std::sort(band.begin(), band.end(),
            [&](const Candidate& a, const Candidate& b) { return order(a) < order(b); });
  // Deepest first, a group of mirror images at a time: each is taken where that leaves the count
  // nearer the body's volume than not, and after one is left, only the rest of its depth is
  // tried. Exact where no points tie (a body at an angle to the lattice), to within half a
  // group where they do.
  const long wanted = std::lround(wet_cells);
  const double deepest_kept = -kKeptDepth / 1e-6;
  bool left_one = false;
  double left_depth = 0.0;
  for (std::size_t first = 0; first < band.size();) {
    std::size_t last = first;
    while (last < band.size() && band[last].depth == band[first].depth &&
           band[last].key == band[first].key)
      ++last;
    const double depth = band[first].depth;
    if (left_one && depth != left_depth) break;
    const auto group = static_cast<long>(last - first);
    if (depth < deepest_kept || taken + group - wanted <= wanted - taken) {
      for (std::size_t j = first; j < last; ++j) fate[band[j].index] = Fate::taken;
      taken += group;
    } else {
      left_one = true;
      left_depth = depth;
    }
    first = last;
  }
  // A point kept nearer the surface than dx/2, or a little inside it (where the count keeps part
  // of a row that the surface just passes), goes to dx/2 off it along the normal through it: no
  // water starts inside a body or nearer it than a face on the cell planes has it, and the count
  // stands. Why: a row left a quarter spacing off a face presses on the body, where a gap only
  // lets water fall in. The 49 x 24 mm block of BodyCases.FloatingBlockStaysFaceUp (its sides a
  // quarter spacing off the cell planes) stays within 1.6 deg of face-up with these rows moved
  // out, and rolls 4.8 deg in 1 s with them left.
  for (const Candidate& c : band) {
    if (fate[c.index] == Fate::taken || !(c.depth < 0.5e6)) continue;  // 0.5e6: dx/2 in 1e-6 dx
    Vec3& p = points[c.index];
    const Vec3& q = c.surface;
    const double d = (p - q).norm();
    if (d == 0.0) continue;  // on the surface: no normal to go along
    p = q + (0.5 * dx / d) * (c.depth < 0.0 ? q - p : p - q);
    fate[c.index] = Fate::moved;
  }
}

}  // namespace flotsam
