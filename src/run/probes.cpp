#include "flotsam/run/probes.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {
namespace {

// Shepard sum and weighted averages at a point from the fluid neighbours found by the grid.
struct Interpolation {
  double weight = 0.0;    // sum_b V_b W
  double pressure = 0.0;  // sum_b [p_b + rho_b g.(x - x_b)] V_b W
  Vec3 velocity = Vec3::Zero();
};

Interpolation interpolate(const ProbeContext& c, const Vec3& at) {
  const Kernel w{c.k.base, c.k.dim, c.k.h};
  const double support2 = 4.0 * c.k.h * c.k.h;
  std::array<NeighbourGrid::Range, 9> rows;
  const int n = c.grid.neighbour_rows_of_point(at, rows);
  Interpolation out;
  for (int r = 0; r < n; ++r)
    for (std::uint32_t b = rows[r].first; b < rows[r].second; ++b) {
      const Vec3 d = at - c.fluid.position(b);
      const double r2 = d.squaredNorm();
      if (r2 >= support2) continue;
      const double vw = c.k.mass / c.fluid.rho[b] * w.w(std::sqrt(r2));
      out.weight += vw;
      out.pressure += (c.pressure[b] + c.fluid.rho[b] * c.k.g.dot(d)) * vw;
      out.velocity += c.fluid.velocity(b) * vw;
    }
  return out;
}

double fluid_fraction(const ProbeContext& c, const Vec3& at) {
  double fraction = interpolate(c, at).weight;
  WallTerms t;
  if (c.walls && c.walls->terms(at, t)) fraction += t.gamma;
  return fraction;
}

double free_surface(const ProbeContext& c, const Vec3& column) {
  // Scan down from above the highest particle of the column, in steps of dx/4.
  const double reach2 = 4.0 * c.k.h * c.k.h;
  double top = -1e300;
  const std::size_t n = c.fluid.size();
  for (std::size_t b = 0; b < n; ++b) {
    const double dxh = c.fluid.x[b] - column.x();
    const double dyh = c.k.dim == 3 ? c.fluid.y[b] - column.y() : 0.0;
    if (dxh * dxh + dyh * dyh < reach2) top = std::max(top, c.fluid.z[b]);
  }
  if (top < -1e299) return c.floor_z;
  const double step = 0.25 * c.k.dx;
  double z = top + 2.0 * c.k.h;
  double above = fluid_fraction(c, Vec3(column.x(), column.y(), z));
  for (; z > c.floor_z - step; z -= step) {
    const double below = fluid_fraction(c, Vec3(column.x(), column.y(), z - step));
    if (below >= 0.5 && above < 0.5) return z - step + step * (below - 0.5) / (below - above);
    above = below;
  }
  return c.floor_z;
}

double front(const ProbeContext& c, const Vec3& direction) {
  const Vec3 dir = direction.normalized();
  const std::size_t n = c.fluid.size();
  std::vector<std::pair<double, std::uint32_t>> lead(n);
  for (std::size_t b = 0; b < n; ++b)
    lead[b] = {c.fluid.position(b).dot(dir), static_cast<std::uint32_t>(b)};
  const std::size_t candidates = std::min<std::size_t>(n, 256);
  std::partial_sort(lead.begin(), lead.begin() + candidates, lead.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  const double support2 = 4.0 * c.k.h * c.k.h;
  for (std::size_t k = 0; k < candidates; ++k) {
    const Vec3 x = c.fluid.position(lead[k].second);
    std::array<NeighbourGrid::Range, 9> rows;
    const int nr = c.grid.neighbour_rows_of_point(x, rows);
    int neighbours = 0;
    for (int r = 0; r < nr; ++r)
      for (std::uint32_t b = rows[r].first; b < rows[r].second; ++b)
        if (b != lead[k].second && (c.fluid.position(b) - x).squaredNorm() < support2) ++neighbours;
    if (neighbours >= 2) return lead[k].first;
  }
  return candidates ? lead[0].first : 0.0;
}

}  // namespace

const char* probe_quantity_name(ProbeQuantity q) {
  switch (q) {
    case ProbeQuantity::FreeSurface: return "free-surface";
    case ProbeQuantity::Pressure: return "pressure";
    case ProbeQuantity::Velocity: return "velocity";
    case ProbeQuantity::Front: return "front";
  }
  return "?";
}

std::vector<ProbeValue> measure_probe(const ProbeSpec& probe, const ProbeContext& ctx) {
  switch (probe.quantity) {
    case ProbeQuantity::FreeSurface: return {{"free-surface", free_surface(ctx, probe.at)}};
    case ProbeQuantity::Front: return {{"front", front(ctx, probe.direction)}};
    case ProbeQuantity::Pressure: {
      const Interpolation i = interpolate(ctx, probe.at);
      return {{"pressure", i.weight > 0.1 ? i.pressure / i.weight : 0.0}};
    }
    case ProbeQuantity::Velocity: {
      const Interpolation i = interpolate(ctx, probe.at);
      const Vec3 u = i.weight > 0.1 ? Vec3(i.velocity / i.weight) : Vec3::Zero();
      return {{"velocity", u.norm()}, {"velocity-x", u.x()}, {"velocity-y", u.y()},
              {"velocity-z", u.z()}};
    }
  }
  return {};
}

}  // namespace flotsam
