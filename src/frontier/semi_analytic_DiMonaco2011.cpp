// Semi-analytic fixed frontiers (Di Monaco et al. 2011; the paper's eq. 1-2 frontier terms),
// evaluated exactly for planes and wedges, by ray casting at corners and rims, and cheaply at
// run time through a precomputed cell grid and volume map (Bender et al. 2019's idea).
//
// [The design and the measurements that chose it are described at the end of this comment
//  block; see "Design".]
//
// Design
// ------
// What is integrated. V' is the part of the support ball (radius 2h) around x_0 that lies
// beyond the walls along rays from x_0: a ray stops at the first face it meets, and one that
// meets a face from behind adds nothing (SPHERA's ComputeBoundaryVolumeIntegrals). Along a ray
// the support beyond the hit q_X = r_X/h adds exact piecewise-polynomial tails of the kernel
// (semi_analytic_radial_integrals: SPHERA's IWro2dro/JdWsRn in closed form).
//
//  1. Planes (semi_analytic_plane_integrals): six scalar functions of d/h, from 1D
//     Gauss-Legendre integrals over the ray angle on dyadic pieces (round-off accuracy),
//     tabulated on 4096 intervals with 4-point Lagrange interpolation (~1e-12).
//  2. Wedges (semi_analytic_edge_integrals): two planes meeting in a convex edge. The terms are
//     P_a + P_b + E(d_a, d_b), E tabulated per dihedral angle in polar coordinates about the
//     edge (where the face-split terms, which depend on the direction from the edge, are
//     smooth) from ray quadratures whose every jump lies on a meridian about the edge
//     (spectral accuracy).
//  3. A uniform cell grid (cell ~ h; per axis the cell is stretched so that the bounds of the
//     walls fall on cell faces, which puts the walls of axis-aligned tanks on volume-map node
//     planes) covers the walls' bounds + 2h. Each cell keeps a conservative list of the faces
//     within 2h + its half-diagonal of its centre, and of the mesh rims likewise. Cells are
//       empty:   no face (terms() returns false);
//       planar:  one coplanar group and no rim: the exact plane terms at the distance to that
//                plane (d <= 0 reads as d = 0, so gamma = 1/2 on and behind the wall);
//       complex: anything else. Distance and normal come exactly from the nearest face of the
//                cell's list.
//  4. Complex cells with at most three planes, no rim and the fluid on the fluid side of all of
//     them at every node ("polyhedral": the edges and corners of tanks and channels) use
//     inclusion-exclusion, which is exact for the intersection of half-spaces:
//       T = sum_k P_k + sum_{k<l} E_kl + C,
//     where C (rays meeting all three planes) is nonzero only within 2h of three planes, i.e.
//     at corners. C lives in a volume map (below); edges away from corners need no map at all.
//     Other complex cells (rims of open meshes, obstacles, curved meshes) map
//     R = T - sum_{planes of the cell} P (or T itself when the fluid is not on the fluid side
//     of those planes everywhere: the clamped plane terms would put a kink into the fluid).
//  5. The volume map: node values on a sub-grid of spacing ~h/3 (nodes shared between complex
//     cells of the same kind and plane set), interpolated trilinearly (2D bilinearly), stored
//     as floats. Node values come from ray casting at set-up (RayIntegrator, OpenMP over nodes)
//     with the planes and wedges of the cell as control variates (their exact values replace
//     their ray estimates), so the rays resolve only what the exact parts leave. 3D uses
//     16 Gauss-Legendre polar x 32 azimuth directions; 2D breaks the circle at every direction
//     where the integrand jumps (face ends, plane horizons, wedge splits) and is spectral.
//     Nodes whose support meets one plane and no rim, or (polyhedral) at most two planes,
//     are exact without rays.
//  6. Nodes behind a wall (outside the fluid) are used only by the interpolation of points in
//     the fluid next to them, so they carry the linear extrapolation of the fluid-side field
//     along the grid axis closest to the wall normal (from the first two fluid nodes on that
//     axis): that keeps trilinear interpolation second-order up to a wall that cuts a sub-cell,
//     where the projected (constant) extension would leave an O(h/3 * slope) error. Nodes
//     deeper than one sub-cell diagonal are never used and share a zero slot.
//  7. terms() on a point behind the wall (d < 0) evaluates the integrals at its projection onto
//     the nearest face nudged 1e-6 h into the fluid, and returns the true signed distance and
//     that face's normal, so the solver can push the particle back.
#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include "flotsam/frontier/semi_analytic_edge_integrals.hpp"
#include "flotsam/frontier/semi_analytic_faces.hpp"
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"
#include "flotsam/frontier/semi_analytic_ray_integrals.hpp"
#include "flotsam/frontier/semi_analytic_rim_integrals.hpp"

namespace flotsam {
namespace sa = semi_analytic;

namespace {

// Node layout: gamma, grad_p (3), moment_p (symmetric: xx, yy, zz, xy, xz, yz), continuity (3),
// viscosity (symmetric); padded to 20 floats.
constexpr int kFields = 19;
constexpr int kStride = 20;
constexpr std::uint32_t kNoMap = 0xffffffffu;

enum : std::uint8_t { kEmpty = 0, kPlanar = 1, kComplex = 2 };

struct Cell {
  std::uint8_t kind = kEmpty;
  std::int32_t index = -1;  // planar: plane group; complex: index into the complex cells
};

struct ComplexCell {
  std::uint32_t face_begin = 0, face_count = 0;
  std::uint32_t slot_begin = kNoMap;                 // kNoMap: no volume map (exact wedge)
  std::array<std::int32_t, 3> planes{-1, -1, -1};    // groups whose plane terms are added
  std::array<std::int32_t, 3> pair_table{-1, -1, -1};  // per pair (0,1), (0,2), (1,2): table
  std::uint8_t plane_count = 0;
  bool polyhedral = false;  // inclusion-exclusion cell (design point 4)
  std::int32_t rim = -1;    // rim cell: index of its rim line (design point 4)
};

// A straight rim of one plane's faces: a point on it, its direction, the in-plane direction
// into the face, the plane.
struct RimLine {
  Vec3 point, dir, inward;
  int group;
};

void pack_sym(const Mat3& m, double* v) {
  v[0] = m(0, 0), v[1] = m(1, 1), v[2] = m(2, 2), v[3] = m(0, 1), v[4] = m(0, 2), v[5] = m(1, 2);
}
Mat3 unpack_sym(const double* v) {
  Mat3 m;
  m << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return m;
}
void pack(const WallTerms& t, double* v) {
  v[0] = t.gamma;
  v[1] = t.grad_p.x(), v[2] = t.grad_p.y(), v[3] = t.grad_p.z();
  pack_sym(t.moment_p, v + 4);
  v[10] = t.continuity.x(), v[11] = t.continuity.y(), v[12] = t.continuity.z();
  pack_sym(t.viscosity, v + 13);
}
void unpack(const double* v, WallTerms& t) {
  t.gamma = v[0];
  t.grad_p = Vec3(v[1], v[2], v[3]);
  t.moment_p = unpack_sym(v + 4);
  t.continuity = Vec3(v[10], v[11], v[12]);
  t.viscosity = unpack_sym(v + 13);
}
void clear_integrals(WallTerms& t) {
  t.gamma = 0.0;
  t.grad_p.setZero();
  t.moment_p.setZero();
  t.continuity.setZero();
  t.viscosity.setZero();
}
void add_integrals(const WallTerms& a, double s, WallTerms& t) {
  t.gamma += s * a.gamma;
  t.grad_p += s * a.grad_p;
  t.moment_p += s * a.moment_p;
  t.continuity += s * a.continuity;
  t.viscosity += s * a.viscosity;
}
void add_ray_terms(const sa::RayTerms& r, WallTerms& t) {
  t.gamma += r.gamma;
  t.grad_p += r.grad;
  t.moment_p += r.moment;
  for (std::size_t k = 0; k < r.ids.size(); ++k) {
    t.continuity += r.cont[k] * r.normals[k];
    t.viscosity += r.visc[k] * (r.normals[k] * r.normals[k].transpose());
  }
}

using Lattice = std::array<int, 3>;

// The plane set of a complex cell: its groups (sorted, -1 padded) and whether inclusion-
// exclusion with wedges applies (polyhedral) or only the planes are subtracted (general).
struct PlaneSet {
  std::array<int, 3> groups{-1, -1, -1};
  bool polyhedral = false;
  auto operator<=>(const PlaneSet&) const = default;
};

}  // namespace

struct SemiAnalyticWalls::Impl {
  Impl(const WallGeometry& geometry, const Kernel& base_kernel, const Kernel& pressure_kernel,
       const SemiAnalyticSettings& settings);

  int dim;
  double h;
  Kernel base, pressure;
  sa::RadialSet radial;
  sa::PlaneIntegrals plane;
  sa::PreparedWalls walls;
  sa::RayIntegrator rays;
  std::vector<sa::Direction> sphere;  // 3D direction rule of the map nodes
  std::vector<std::unique_ptr<sa::EdgeTable>> edges;
  std::unique_ptr<sa::RimTable> rim_table;
  std::vector<RimLine> rim_lines;

  // Grid: per axis origin, cell size, cell count, map subdivisions (2D: y has one cell, m = 0).
  std::array<double, 3> origin{0, 0, 0}, size{1, 1, 1}, inv{0, 0, 0};
  std::array<int, 3> n{0, 0, 0}, m{0, 0, 0};
  std::vector<Cell> cells;
  std::vector<ComplexCell> complex;
  std::vector<int> complex_faces;
  std::vector<std::uint32_t> slots;  // per mapped complex cell, (m+1)^dim node slots
  std::vector<float> nodes;          // kStride per slot; slot 0 is all zeros
  SemiAnalyticStats stats;
  double setup_s = 0.0;

  // Cell containing x: linear index (or -1) and its integer coordinates.
  long locate(const Vec3& x, std::array<int, 3>& c) const {
    for (int a = 0; a < 3; ++a) {
      if (dim == 2 && a == 1) {
        c[a] = 0;
        continue;
      }
      const double u = (x[a] - origin[a]) * inv[a];
      if (!(u >= 0.0) || u >= n[a]) return -1;
      c[a] = std::min(static_cast<int>(u), n[a] - 1);
    }
    return (static_cast<long>(c[0]) * n[1] + c[1]) * n[2] + c[2];
  }

  double plane_distance(int group, const Vec3& x) const {
    return walls.groups[group].n.dot(x) - walls.groups[group].offset;
  }

  void plane_terms(int group, double d, double scale, WallTerms& out) const {
    if (d >= 2.0 * h) return;
    sa::PlaneValues v = plane.at(d);
    if (scale != 1.0)
      for (double* f : {&v.gamma, &v.grad_p, &v.moment_n, &v.moment_t, &v.grad_b, &v.visc_b})
        *f *= scale;
    sa::add_plane_terms(v, walls.groups[group].n, dim, out.gamma, out.grad_p, out.moment_p,
                        out.continuity, out.viscosity);
  }

  void edge_terms(int table, int ga, int gb, const Vec3& x, WallTerms& out) const {
    edges[table]->add(plane_distance(ga, x), plane_distance(gb, x), walls.groups[ga].n,
                      walls.groups[gb].n, dim, out.gamma, out.grad_p, out.moment_p,
                      out.continuity, out.viscosity);
  }

  // The exact parts of a complex cell's terms: its planes and (polyhedral) its wedges.
  void exact_parts(const std::array<std::int32_t, 3>& planes, int count,
                   const std::array<std::int32_t, 3>& pair_table, const Vec3& x,
                   double scale, WallTerms& out) const {
    for (int p = 0; p < count; ++p) plane_terms(planes[p], plane_distance(planes[p], x), scale, out);
    constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
    for (int q = 0; q < 3; ++q) {
      if (pair_table[q] < 0) continue;
      if (scale == 1.0) {
        edge_terms(pair_table[q], planes[kA[q]], planes[kB[q]], x, out);
      } else {
        WallTerms e;
        edge_terms(pair_table[q], planes[kA[q]], planes[kB[q]], x, e);
        add_integrals(e, scale, out);
      }
    }
  }

  // Signed distance of x to the walls of its cell (planar: the plane; complex: nearest face).
  sa::Nearest cell_distance(long ci, const Vec3& x) const {
    const Cell& cell = cells[ci];
    sa::Nearest r;
    if (cell.kind == kPlanar) {
      r.distance = plane_distance(cell.index, x);
      r.normal = walls.groups[cell.index].n;
      r.face = 0;
    } else if (cell.kind == kComplex) {
      const ComplexCell& cc = complex[cell.index];
      if (cc.polyhedral) {
        // Inside a convex polyhedron the nearest wall is the nearest plane.
        r.distance = std::numeric_limits<double>::infinity();
        for (int p = 0; p < cc.plane_count; ++p) {
          const double d = plane_distance(cc.planes[p], x);
          if (d < r.distance) r.distance = d, r.normal = walls.groups[cc.planes[p]].n, r.face = 0;
        }
        if (r.distance >= 0.0) return r;
      }
      r = sa::nearest_face(walls.faces,
                           std::span<const int>(complex_faces.data() + cc.face_begin, cc.face_count),
                           x, dim);
    }
    return r;
  }

  // The integrals at x, a point on the fluid side (d >= 0) in cell ci.
  void evaluate(const Vec3& x, long ci, const std::array<int, 3>& c, WallTerms& out) const {
    clear_integrals(out);
    const Cell& cell = cells[ci];
    if (cell.kind == kPlanar) {
      plane_terms(cell.index, plane_distance(cell.index, x), 1.0, out);
      return;
    }
    if (cell.kind != kComplex) return;
    const ComplexCell& cc = complex[cell.index];
    if (cc.rim >= 0) {
      const RimLine& r = rim_lines[cc.rim];
      const Vec3& nr = walls.groups[r.group].n;
      rim_table->add(plane_distance(r.group, x), (x - r.point).dot(r.inward), nr, r.inward, dim,
                     out.gamma, out.grad_p, out.moment_p, out.continuity, out.viscosity);
      return;
    }
    if (cc.slot_begin != kNoMap) interpolate(x, c, cc.slot_begin, out);
    exact_parts(cc.planes, cc.plane_count, cc.pair_table, x, 1.0, out);
  }

  void interpolate(const Vec3& x, const std::array<int, 3>& c, std::uint32_t slot_begin,
                   WallTerms& out) const {
    std::array<int, 3> s{0, 0, 0};
    std::array<float, 3> f{0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      if (m[a] == 0) continue;
      const double u = std::clamp((x[a] - origin[a]) * inv[a] - c[a], 0.0, 1.0) * m[a];
      s[a] = std::min(static_cast<int>(u), m[a] - 1);
      f[a] = static_cast<float>(u - s[a]);
    }
    const int st2 = 1, st1 = m[2] + 1, st0 = (m[1] + 1) * (m[2] + 1);
    const std::uint32_t* sl = slots.data() + slot_begin + s[0] * st0 + s[1] * st1 + s[2] * st2;
    alignas(32) float acc[kStride] = {};
    auto add = [&](int off, float w) {
      const float* v = nodes.data() + static_cast<std::size_t>(sl[off]) * kStride;
      for (int k = 0; k < kStride; ++k) acc[k] += w * v[k];
    };
    if (dim == 3) {
      const float fx = f[0], fy = f[1], fz = f[2];
      add(0, (1 - fx) * (1 - fy) * (1 - fz));
      add(st2, (1 - fx) * (1 - fy) * fz);
      add(st1, (1 - fx) * fy * (1 - fz));
      add(st1 + st2, (1 - fx) * fy * fz);
      add(st0, fx * (1 - fy) * (1 - fz));
      add(st0 + st2, fx * (1 - fy) * fz);
      add(st0 + st1, fx * fy * (1 - fz));
      add(st0 + st1 + st2, fx * fy * fz);
    } else {
      const float fx = f[0], fz = f[2];
      add(0, (1 - fx) * (1 - fz));
      add(st2, (1 - fx) * fz);
      add(st0, fx * (1 - fz));
      add(st0 + st2, fx * fz);
    }
    double v[kFields];
    for (int k = 0; k < kFields; ++k) v[k] = acc[k];
    WallTerms r;
    unpack(v, r);
    add_integrals(r, 1.0, out);
  }

  // Moves a point behind the walls onto the fluid side (the nearest face, nudged 1e-6 h).
  template <class DistanceAt>
  Vec3 project_inside(Vec3 x, sa::Nearest near, DistanceAt distance_at) const {
    for (int it = 0; it < 3 && near.face >= 0 && near.distance < 0.0; ++it) {
      x -= (near.distance - 1e-6 * h) * near.normal;
      near = distance_at(x);
    }
    return x;
  }

  // Direction rule at x: 3D the fixed sphere rule; 2D the circle broken wherever the integrand
  // jumps (face ends, plane horizons, the split line of each wedge).
  std::vector<sa::Direction> directions_2d(const Vec3& x, std::span<const int> faces,
                                           const sa::ControlVariates& cv) const {
    const double half_pi = 0.5 * std::numbers::pi;
    std::vector<double> breaks;
    for (int fi : faces) {
      const sa::Face& f = walls.faces[fi];
      for (const Vec3& p : {f.a, f.b})
        if ((p - x).norm() > 1e-12 * h) breaks.push_back(sa::angle_xz(p - x));
      breaks.push_back(sa::angle_xz(f.n) + half_pi);
      breaks.push_back(sa::angle_xz(f.n) - half_pi);
    }
    for (const auto& [a, b] : cv.pairs) {
      const Vec3 na = walls.groups[a].n, nb = walls.groups[b].n;
      const Vec3 split = std::max(plane_distance(b, x), 0.0) * na - std::max(plane_distance(a, x), 0.0) * nb;
      if (split.norm() == 0.0) continue;
      breaks.push_back(sa::angle_xz(split) + half_pi);
      breaks.push_back(sa::angle_xz(split) - half_pi);
    }
    return sa::circle_directions(breaks, 16);
  }

  void ray_terms(const Vec3& x, std::span<const int> faces, const sa::ControlVariates& cv,
                 sa::RayTerms& out) const {
    if (dim == 3) {
      rays.integrate(x, faces, cv, sphere, out);
    } else {
      const std::vector<sa::Direction> d = directions_2d(x, faces, cv);
      rays.integrate(x, faces, cv, d, out);
    }
  }

  int edge_table(int ga, int gb) {
    const double c = walls.groups[ga].n.dot(walls.groups[gb].n);
    if (std::abs(c) > 1.0 - 1e-8) return -1;  // parallel planes: no common support behind both
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (std::abs(edges[k]->cos_angle() - c) < 1e-9) return static_cast<int>(k);
    edges.push_back(std::make_unique<sa::EdgeTable>(radial, c));
    return static_cast<int>(edges.size()) - 1;
  }

  void build(const SemiAnalyticSettings& settings);
};

SemiAnalyticWalls::Impl::Impl(const WallGeometry& geometry, const Kernel& base_kernel,
                              const Kernel& pressure_kernel, const SemiAnalyticSettings& settings)
    : dim(geometry.dim),
      h(base_kernel.h),
      base{base_kernel.shape, geometry.dim, base_kernel.h},
      pressure{pressure_kernel.shape, geometry.dim, base_kernel.h},
      radial(base, pressure),
      plane(radial, settings.plane_intervals),
      walls(sa::prepare_walls(geometry, base_kernel.h)),
      rays(walls, radial) {
  if (dim == 3) sphere = sa::sphere_directions(settings.polar_rays, settings.azimuth_rays);
  build(settings);
}

void SemiAnalyticWalls::Impl::build(const SemiAnalyticSettings& settings) {
  nodes.assign(kStride, 0.0f);  // slot 0: zeros
  if (walls.faces.empty()) return;
  const std::array<int, 3> axes3{0, 1, 2}, axes2{0, 2, -1};
  const std::array<int, 3>& axes = dim == 3 ? axes3 : axes2;
  const int n_axes = dim;
  const int sub = std::max(1, settings.map_subdivisions);

  // Grid: cells of ~h stretched so that the walls' bounds fall on cell faces.
  double half_diag2 = 0.0;
  for (int k = 0; k < n_axes; ++k) {
    const int a = axes[k];
    const double length = walls.hi[a] - walls.lo[a];
    const long count = std::lround(length / h);
    const double s = count > 0 ? length / static_cast<double>(count) : h;
    const int margin = static_cast<int>(std::ceil(2.0 * h / s - 1e-9));
    size[a] = s;
    inv[a] = 1.0 / s;
    n[a] = static_cast<int>(count) + 2 * margin;
    origin[a] = walls.lo[a] - margin * s;
    m[a] = sub;
    half_diag2 += 0.25 * s * s;
  }
  if (dim == 2) n[1] = 1, m[1] = 0, origin[1] = 0.0, size[1] = 1.0, inv[1] = 0.0;
  const double reach = 2.0 * h + std::sqrt(half_diag2);
  const std::size_t n_cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  auto cell_linear = [&](const std::array<int, 3>& c) {
    return (static_cast<long>(c[0]) * n[1] + c[1]) * n[2] + c[2];
  };
  auto cell_centre = [&](const std::array<int, 3>& c) {
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < n_axes; ++k) p[axes[k]] = origin[axes[k]] + (c[axes[k]] + 0.5) * size[axes[k]];
    return p;
  };
  auto cell_coords = [&](long ci) {
    std::array<int, 3> c;
    c[2] = static_cast<int>(ci % n[2]);
    c[1] = static_cast<int>((ci / n[2]) % n[1]);
    c[0] = static_cast<int>(ci / (static_cast<long>(n[1]) * n[2]));
    return c;
  };

  // Conservative face and rim lists per cell.
  std::vector<std::vector<int>> face_lists(n_cells), rim_lists(n_cells);
  auto scatter = [&](const Vec3& lo, const Vec3& hi, auto&& near,
                     std::vector<std::vector<int>>& lists, int id) {
    std::array<int, 3> c0{0, 0, 0}, c1{0, 0, 0};
    for (int k = 0; k < n_axes; ++k) {
      const int a = axes[k];
      c0[a] = std::clamp(static_cast<int>(std::floor((lo[a] - reach - origin[a]) * inv[a])), 0, n[a] - 1);
      c1[a] = std::clamp(static_cast<int>(std::floor((hi[a] + reach - origin[a]) * inv[a])), 0, n[a] - 1);
    }
    std::array<int, 3> c;
    for (c[0] = c0[0]; c[0] <= c1[0]; ++c[0])
      for (c[1] = c0[1]; c[1] <= c1[1]; ++c[1])
        for (c[2] = c0[2]; c[2] <= c1[2]; ++c[2])
          if (near(cell_centre(c))) lists[cell_linear(c)].push_back(id);
  };
  for (std::size_t i = 0; i < walls.faces.size(); ++i) {
    const sa::Face& f = walls.faces[i];
    const Vec3 lo = f.a.cwiseMin(f.b).cwiseMin(f.c), hi = f.a.cwiseMax(f.b).cwiseMax(f.c);
    scatter(lo, hi, [&](const Vec3& p) { return (sa::closest_point(f, p, dim) - p).norm() <= reach; },
            face_lists, static_cast<int>(i));
  }
  for (std::size_t i = 0; i < walls.rims.size(); ++i) {
    const sa::RimEdge& e = walls.rims[i];
    scatter(e.a.cwiseMin(e.b), e.a.cwiseMax(e.b),
            [&](const Vec3& p) { return sa::distance_to_rim(e, p) <= reach; }, rim_lists,
            static_cast<int>(i));
  }

  // Classify.
  cells.assign(n_cells, Cell{});
  std::vector<long> complex_ids;
  auto groups_of = [&](std::span<const int> list) {
    std::vector<int> g;
    for (int fi : list) {
      const int gi = walls.faces[fi].group;
      if (std::find(g.begin(), g.end(), gi) == g.end()) g.push_back(gi);
    }
    std::sort(g.begin(), g.end());
    return g;
  };
  for (std::size_t ci = 0; ci < n_cells; ++ci) {
    if (face_lists[ci].empty()) continue;
    const std::vector<int> g = groups_of(face_lists[ci]);
    if (g.size() == 1 && rim_lists[ci].empty()) {
      cells[ci] = {kPlanar, g[0]};
      ++stats.planar_cells;
    } else {
      cells[ci] = {kComplex, static_cast<std::int32_t>(complex_ids.size())};
      complex_ids.push_back(static_cast<long>(ci));
    }
  }
  stats.cells = n_cells;
  stats.complex_cells = complex_ids.size();
  if (complex_ids.empty()) return;

  // Rim cells: one plane whose faces in reach end on one straight rim and lie on one side of
  // it (the half-plane of the rim table). 2D: the rim is a segment's end point, its line y.
  std::vector<int> cell_rim(complex_ids.size(), -1);
  std::map<std::array<long long, 7>, int> rim_line_ids;
  for (std::size_t k = 0; k < complex_ids.size(); ++k) {
    const long ci = complex_ids[k];
    const std::vector<int> g = groups_of(face_lists[ci]);
    if (g.size() != 1 || rim_lists[ci].empty()) continue;
    const Vec3 n0 = walls.groups[g[0]].n;
    const sa::RimEdge& e0 = walls.rims[rim_lists[ci].front()];
    const Vec3 dir = dim == 3 ? Vec3((e0.b - e0.a).normalized()) : Vec3(0.0, 1.0, 0.0);
    const double tol = 1e-9 * h;
    auto off_line = [&](const Vec3& p) {
      const Vec3 r = p - e0.a;
      return (r - r.dot(dir) * dir).norm();
    };
    bool ok = true;
    for (int ri : rim_lists[ci]) {
      const sa::RimEdge& e = walls.rims[ri];
      ok = ok && off_line(e.a) < tol && off_line(e.b) < tol && std::abs(plane_distance(g[0], e.a)) < tol;
    }
    if (!ok) continue;
    const sa::Face& f0 = walls.faces[face_lists[ci].front()];
    Vec3 w = (f0.a + f0.b + f0.c) / 3.0 - e0.a;
    w -= w.dot(dir) * dir + w.dot(n0) * n0;
    if (w.norm() < tol) continue;
    const Vec3 inward = w.normalized();
    for (int fi : face_lists[ci])
      for (const Vec3& v : {walls.faces[fi].a, walls.faces[fi].b, walls.faces[fi].c})
        ok = ok && (v - e0.a).dot(inward) >= -tol;
    if (!ok) continue;
    // One record per distinct line (keyed by its closest point to the origin and direction).
    const Vec3 foot = e0.a - e0.a.dot(dir) * dir;
    const double q = 1e-6 * h;
    const std::array<long long, 7> key{std::llround(foot.x() / q), std::llround(foot.y() / q),
                                       std::llround(foot.z() / q), std::llround(inward.x() * 1e6),
                                       std::llround(inward.y() * 1e6), std::llround(inward.z() * 1e6),
                                       g[0]};
    auto [it, added] = rim_line_ids.try_emplace(key, static_cast<int>(rim_lines.size()));
    if (added) rim_lines.push_back({e0.a, dir, inward, g[0]});
    cell_rim[k] = it->second;
  }
  if (!rim_lines.empty()) rim_table = std::make_unique<sa::RimTable>(radial, plane);

  // Volume-map lattice: node L (per axis 0..n*m) at origin + L * size/m.
  const std::array<int, 3> nl{n[0] * m[0] + 1, n[1] * m[1] + 1, n[2] * m[2] + 1};
  auto lattice_id = [&](const Lattice& L) {
    return (static_cast<std::uint64_t>(L[0]) * nl[1] + L[1]) * nl[2] + L[2];
  };
  auto lattice_pos = [&](const Lattice& L) {
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < n_axes; ++k) p[axes[k]] = origin[axes[k]] + L[axes[k]] * size[axes[k]] / m[axes[k]];
    return p;
  };
  auto lattice_cell = [&](const Lattice& L) {
    std::array<int, 3> c{0, 0, 0};
    for (int k = 0; k < n_axes; ++k) c[axes[k]] = std::min(L[axes[k]] / m[axes[k]], n[axes[k]] - 1);
    return cell_linear(c);
  };
  auto in_lattice = [&](const Lattice& L) {
    for (int a = 0; a < 3; ++a)
      if (L[a] < 0 || L[a] >= nl[a]) return false;
    return true;
  };

  // Nodes on a wall (round-off either side) count as fluid nodes.
  const double on_wall = -1e-9 * h;
  // Signed distance of every node the map touches (memoised).
  struct NodeInfo {
    double d;
    Vec3 normal;
  };
  std::unordered_map<std::uint64_t, NodeInfo> info;
  auto node_info = [&](const Lattice& L) -> NodeInfo {
    const std::uint64_t id = lattice_id(L);
    auto it = info.find(id);
    if (it != info.end()) return it->second;
    const sa::Nearest near =
        sa::nearest_face(walls.faces, face_lists[lattice_cell(L)], lattice_pos(L), dim);
    const NodeInfo ni{near.face >= 0 ? near.distance : std::numeric_limits<double>::infinity(),
                      near.normal};
    info.emplace(id, ni);
    return ni;
  };
  const int cpa[3] = {m[0] + 1, m[1] + 1, m[2] + 1};
  const int corners = cpa[0] * cpa[1] * cpa[2];
  auto for_corners = [&](long ci, auto&& fn) {
    const std::array<int, 3> c = cell_coords(ci);
    for (int i = 0; i < cpa[0]; ++i)
      for (int j = 0; j < cpa[1]; ++j)
        for (int l = 0; l < cpa[2]; ++l) fn(Lattice{c[0] * m[0] + i, c[1] * m[1] + j, c[2] * m[2] + l});
  };

  auto for_cell_corners = [&](const std::array<int, 3>& c, auto&& fn) {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < (dim == 3 ? 2 : 1); ++j)
        for (int l = 0; l < 2; ++l)
          fn(Lattice{(c[0] + i) * m[0], (c[1] + j) * m[1], (c[2] + l) * m[2]});
  };
  // Plane sets of the complex cells.
  std::map<PlaneSet, int> set_ids;
  std::vector<PlaneSet> sets;
  std::vector<int> cell_set(complex_ids.size());
  for (std::size_t k = 0; k < complex_ids.size(); ++k) {
    const long ci = complex_ids[k];
    const std::vector<int> all = groups_of(face_lists[ci]);
    // A plane's terms are subtracted (design point 4) when the field of the cell really
    // contains them: every fluid node of the cell is on the plane's fluid side and its foot on
    // the plane lies on one of the plane's faces. This keeps an obstacle's planes out where
    // their extensions pass through the fluid, and where the obstacle only casts a shadow.
    std::vector<int> g;
    const std::array<int, 3> cc0 = cell_coords(ci);
    for (int gi : all) {
      bool present = true;
      // Tested at the cell's corners (the cell-level property it stands for).
      for_cell_corners(cc0, [&](const Lattice& L) {
        if (!present || node_info(L).d < on_wall) return;
        const Vec3 p = lattice_pos(L);
        const double d = plane_distance(gi, p);
        if (d < on_wall) {
          present = false;
          return;
        }
        const Vec3 foot = p - d * walls.groups[gi].n;
        bool on_face = false;
        for (int fi : face_lists[ci])
          if (walls.faces[fi].group == gi)
            on_face = on_face || (sa::closest_point(walls.faces[fi], foot, dim) - foot).norm() <= 1e-9 * h;
        present = on_face;
      });
      if (present) g.push_back(gi);
    }
    PlaneSet ps;
    if (g.size() <= 3) {
      for (std::size_t i = 0; i < g.size(); ++i) ps.groups[i] = g[i];
      // Inclusion-exclusion needs the walls in reach to bound the intersection of the
      // half-spaces: all planes present, no rim, every face on the fluid side of the other
      // planes (an obstacle's edge, seen from the fluid, fails this).
      bool bounded = !g.empty() && g.size() == all.size() && rim_lists[ci].empty();
      for (int fi : face_lists[ci]) {
        const sa::Face& f = walls.faces[fi];
        for (int gi : g)
          if (gi != f.group)
            for (const Vec3& v : {f.a, f.b, f.c}) bounded = bounded && plane_distance(gi, v) >= -1e-9 * h;
      }
      ps.polyhedral = bounded;
    }
    auto [it, added] = set_ids.try_emplace(ps, static_cast<int>(sets.size()));
    if (added) sets.push_back(ps);
    cell_set[k] = it->second;
  }
  // Wedge tables of the polyhedral sets.
  std::vector<std::array<std::int32_t, 3>> set_pairs(sets.size(), {-1, -1, -1});
  for (std::size_t s = 0; s < sets.size(); ++s) {
    if (!sets[s].polyhedral) continue;
    constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
    for (int q = 0; q < 3; ++q) {
      const int ga = sets[s].groups[kA[q]], gb = sets[s].groups[kB[q]];
      if (ga >= 0 && gb >= 0) set_pairs[s][q] = edge_table(ga, gb);
    }
  }
  auto cv_of = [&](int s, const Vec3& p, const std::vector<int>& near_groups) {
    sa::ControlVariates cv;
    const PlaneSet& ps = sets[s];
    if (ps.polyhedral) {
      for (int g : ps.groups)
        if (g >= 0 && plane_distance(g, p) >= -1e-9 * h) cv.planes.push_back(g);
      constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
      for (int q = 0; q < 3; ++q)
        if (set_pairs[s][q] >= 0) cv.pairs.push_back({ps.groups[kA[q]], ps.groups[kB[q]]});
    } else {
      for (int g : near_groups)
        if (plane_distance(g, p) >= -1e-9 * h) cv.planes.push_back(g);
    }
    return cv;
  };

  // Recipes of the map nodes: a fluid node stores its own value; a node behind a wall within
  // one sub-cell diagonal extrapolates from fluid nodes (design point 6).
  enum class Recipe { Own, Extrapolate, Constant, Average, Zero };
  struct MapNode {
    Recipe recipe = Recipe::Zero;
    int set = 0;
    std::uint64_t self = 0;
    std::array<std::uint64_t, 2> src{0, 0};  // lattice ids
    int k1 = 0;
    std::vector<std::uint64_t> average;
    int guide = -1;  // plane crossed, when the cell does not subtract it (see below)
    Vec3 pos;
    std::array<Vec3, 2> src_pos;
    std::vector<Vec3> average_pos;
  };
  double sub_diag2 = 0.0;
  for (int k = 0; k < n_axes; ++k) sub_diag2 += std::pow(size[axes[k]] / m[axes[k]], 2);
  const double deep = std::sqrt(sub_diag2) + 1e-9 * h;
  const std::uint64_t n_sets = sets.size();
  std::unordered_map<std::uint64_t, std::uint32_t> map_node_of;  // (node, set) -> map node
  std::vector<MapNode> map_nodes;
  std::unordered_map<std::uint64_t, int> value_index;  // (node, set) -> values to compute
  std::vector<std::pair<Lattice, int>> value_nodes;
  auto need = [&](const Lattice& L, int set) {
    const std::uint64_t key = lattice_id(L) * n_sets + set;
    if (value_index.try_emplace(key, static_cast<int>(value_nodes.size())).second)
      value_nodes.push_back({L, set});
    return lattice_id(L);
  };
  std::vector<std::uint32_t> cell_nodes;
  cell_nodes.reserve(complex_ids.size() * corners);
  for (std::size_t k = 0; k < complex_ids.size(); ++k) {
    const int set = cell_set[k];
    // Exact without a map: rim cells, and polyhedral cells with at most two planes (wedges).
    const PlaneSet& ps = sets[set];
    const bool wedge = ps.polyhedral && ps.groups[2] < 0;
    if (cell_rim[k] >= 0 || wedge) {
      cell_nodes.insert(cell_nodes.end(), corners, 0u);
      cell_rim[k] = cell_rim[k] >= 0 ? cell_rim[k] : -2;  // -2: no map, no rim
      continue;
    }
    for_corners(complex_ids[k], [&](const Lattice& L) {
      const std::uint64_t key = lattice_id(L) * n_sets + set;
      auto [it, added] = map_node_of.try_emplace(key, static_cast<std::uint32_t>(map_nodes.size()));
      cell_nodes.push_back(it->second);
      if (!added) return;
      MapNode mn;
      mn.set = set;
      mn.pos = lattice_pos(L);
      const NodeInfo ni = node_info(L);
      if (ni.d >= on_wall) {
        mn.recipe = Recipe::Own;
        mn.self = need(L, set);
      } else if (ni.d > -deep) {
        // Grid axes ordered by how far they lead into the fluid.
        std::vector<std::pair<double, Lattice>> dirs;
        for (int q = 0; q < n_axes; ++q)
          for (int sgn : {1, -1}) {
            const double along = sgn * ni.normal[axes[q]];
            if (along < 0.3) continue;
            Lattice e{0, 0, 0};
            e[axes[q]] = sgn;
            dirs.push_back({along, e});
          }
        std::sort(dirs.begin(), dirs.end(),
                  [](const auto& a, const auto& b) { return a.first > b.first; });
        mn.recipe = Recipe::Average;
        for (const auto& d : dirs) {
          const Lattice& e = d.second;
          for (int step = 1; step <= 4 && mn.recipe == Recipe::Average; ++step) {
            const Lattice L1{L[0] + step * e[0], L[1] + step * e[1], L[2] + step * e[2]};
            if (!in_lattice(L1)) break;
            if (node_info(L1).d < on_wall) continue;
            const Lattice L2{L1[0] + e[0], L1[1] + e[1], L1[2] + e[2]};
            mn.src[0] = need(L1, set);
            mn.src_pos[0] = lattice_pos(L1);
            mn.k1 = step;
            if (in_lattice(L2) && node_info(L2).d >= on_wall) {
              mn.src[1] = need(L2, set);
              mn.src_pos[1] = lattice_pos(L2);
              mn.recipe = Recipe::Extrapolate;
            } else {
              mn.recipe = Recipe::Constant;
            }
          }
          if (mn.recipe != Recipe::Average) break;
        }
        if (mn.recipe == Recipe::Average) {
          // No fluid node straight along an axis (behind two walls, across an edge): the mean
          // of the fluid neighbours, or zero.
          for (int di = -1; di <= 1; ++di)
            for (int dj = (dim == 3 ? -1 : 0); dj <= (dim == 3 ? 1 : 0); ++dj)
              for (int dk = -1; dk <= 1; ++dk) {
                const Lattice L1{L[0] + di, L[1] + dj, L[2] + dk};
                if ((di == 0 && dj == 0 && dk == 0) || !in_lattice(L1) || node_info(L1).d < on_wall)
                  continue;
                mn.average.push_back(need(L1, set));
                mn.average_pos.push_back(lattice_pos(L1));
              }
          if (mn.average.empty()) mn.recipe = Recipe::Zero;
        }
        // The wall crossed: when the cell does not subtract its plane, the field keeps that
        // plane's steep profile, so extrapolate the rest and add the plane's own smooth
        // continuation (PlaneIntegrals::extended) instead of extending the profile linearly.
        const sa::Nearest nf = sa::nearest_face(walls.faces, face_lists[lattice_cell(L)], mn.pos, dim);
        if (nf.face >= 0) {
          const int g = walls.faces[nf.face].group;
          if (std::find(sets[set].groups.begin(), sets[set].groups.end(), g) == sets[set].groups.end())
            mn.guide = g;
        }
      }
      map_nodes.push_back(std::move(mn));
    });
  }

  // Values at the needed (node, set) pairs, in parallel: rays only where the exact parts do not
  // already give the terms (design point 5).
  std::vector<std::array<double, kFields>> values(value_nodes.size());
  std::vector<char> used_rays(value_nodes.size(), 0);
#pragma omp parallel for schedule(dynamic, 4)
  for (long i = 0; i < static_cast<long>(value_nodes.size()); ++i) {
    const auto& [L, set] = value_nodes[i];
    const PlaneSet& ps = sets[set];
    const Vec3 p = lattice_pos(L);
    const long ci = lattice_cell(L);
    std::vector<int> near;
    for (int fi : face_lists[ci])
      if ((sa::closest_point(walls.faces[fi], p, dim) - p).norm() < 2.0 * h) near.push_back(fi);
    bool rim = false;
    for (int ri : rim_lists[ci]) rim = rim || sa::distance_to_rim(walls.rims[ri], p) < 2.0 * h;
    const std::vector<int> g = groups_of(near);
    bool in_set = true;
    for (int gi : g) in_set = in_set && std::find(ps.groups.begin(), ps.groups.end(), gi) != ps.groups.end();
    WallTerms r;  // the value stored: T minus the exact parts the cell adds at run time
    std::array<std::int32_t, 3> planes = ps.groups, none{-1, -1, -1};
    const int count = static_cast<int>(std::count_if(planes.begin(), planes.end(), [](int x) { return x >= 0; }));
    if (ps.polyhedral && in_set && g.size() <= 2 && !rim) {
      // Exact: at most one wedge of the set in reach.
    } else if (!ps.polyhedral && g.size() <= 1 && !rim) {
      if (g.size() == 1) plane_terms(g[0], plane_distance(g[0], p), 1.0, r);
      exact_parts(planes, count, none, p, -1.0, r);
    } else {
      const sa::ControlVariates cv = cv_of(set, p, g);
      sa::RayTerms rt;
      ray_terms(p, near, cv, rt);
      add_ray_terms(rt, r);
      // Add back the control variates exactly, take off what the cell adds at run time.
      if (!ps.polyhedral) {
        for (int gi : cv.planes) plane_terms(gi, plane_distance(gi, p), 1.0, r);
        exact_parts(planes, count, none, p, -1.0, r);
      }
      used_rays[i] = 1;
    }
    pack(r, values[i].data());
  }
  for (char u : used_rays) stats.ray_nodes += u;

  auto value = [&](std::uint64_t lattice, int set) -> const std::array<double, kFields>& {
    return values[value_index.at(lattice * n_sets + set)];
  };
  auto guide_value = [&](int g, const Vec3& p) {
    std::array<double, kFields> v{};
    if (g < 0) return v;
    WallTerms t;
    sa::add_plane_terms(plane.extended(plane_distance(g, p)), walls.groups[g].n, dim, t.gamma,
                        t.grad_p, t.moment_p, t.continuity, t.viscosity);
    pack(t, v.data());
    return v;
  };
  std::vector<std::uint32_t> node_slot(map_nodes.size(), 0);
  for (std::size_t i = 0; i < map_nodes.size(); ++i) {
    const MapNode& mn = map_nodes[i];
    std::array<double, kFields> v{};
    const auto here = guide_value(mn.guide, mn.pos);
    switch (mn.recipe) {
      case Recipe::Own: v = value(mn.self, mn.set); break;
      case Recipe::Extrapolate: {
        const auto& a = value(mn.src[0], mn.set);
        const auto& b = value(mn.src[1], mn.set);
        const auto ga = guide_value(mn.guide, mn.src_pos[0]), gb = guide_value(mn.guide, mn.src_pos[1]);
        for (int q = 0; q < kFields; ++q)
          v[q] = (1.0 + mn.k1) * (a[q] - ga[q]) - mn.k1 * (b[q] - gb[q]) + here[q];
        break;
      }
      case Recipe::Constant: {
        const auto& a = value(mn.src[0], mn.set);
        const auto ga = guide_value(mn.guide, mn.src_pos[0]);
        for (int q = 0; q < kFields; ++q) v[q] = a[q] - ga[q] + here[q];
        break;
      }
      case Recipe::Average:
        for (std::size_t j = 0; j < mn.average.size(); ++j) {
          const auto& a = value(mn.average[j], mn.set);
          const auto ga = guide_value(mn.guide, mn.average_pos[j]);
          const double w = 1.0 / static_cast<double>(mn.average.size());
          for (int q = 0; q < kFields; ++q) v[q] += w * (a[q] - ga[q] + here[q]);
        }
        break;
      case Recipe::Zero: break;
    }
    if (std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; })) continue;
    node_slot[i] = static_cast<std::uint32_t>(nodes.size() / kStride);
    for (int q = 0; q < kStride; ++q) nodes.push_back(q < kFields ? static_cast<float>(v[q]) : 0.0f);
  }
  stats.map_nodes = nodes.size() / kStride - 1;

  complex.resize(complex_ids.size());
  for (std::size_t k = 0; k < complex_ids.size(); ++k) {
    const long ci = complex_ids[k];
    ComplexCell& cc = complex[k];
    cc.face_begin = static_cast<std::uint32_t>(complex_faces.size());
    cc.face_count = static_cast<std::uint32_t>(face_lists[ci].size());
    complex_faces.insert(complex_faces.end(), face_lists[ci].begin(), face_lists[ci].end());
    const std::uint32_t* mine = cell_nodes.data() + k * corners;
    if (cell_rim[k] == -1 &&
        std::any_of(mine, mine + corners, [&](std::uint32_t q) { return node_slot[q] != 0; })) {
      cc.slot_begin = static_cast<std::uint32_t>(slots.size());
      for (int q = 0; q < corners; ++q) slots.push_back(node_slot[mine[q]]);
    }
    const PlaneSet& ps = sets[cell_set[k]];
    for (int gi : ps.groups)
      if (gi >= 0) cc.planes[cc.plane_count++] = gi;
    cc.pair_table = set_pairs[cell_set[k]];
    cc.polyhedral = ps.polyhedral;
    cc.rim = std::max(cell_rim[k], -1);
    if (cc.rim >= 0) {
      cc.slot_begin = kNoMap;
      cc.plane_count = 0;
      cc.pair_table = {-1, -1, -1};
      cc.polyhedral = false;
    }
  }
}

SemiAnalyticWalls::SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base,
                                     const Kernel& pressure)
    : SemiAnalyticWalls(walls, base, pressure, SemiAnalyticSettings{}) {}

SemiAnalyticWalls::SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base,
                                     const Kernel& pressure, const SemiAnalyticSettings& settings) {
  if (base.dim != walls.dim || pressure.dim != walls.dim)
    throw std::invalid_argument("SemiAnalyticWalls: kernel dim differs from the walls' dim");
  if (std::abs(base.h - pressure.h) > 1e-12 * base.h || !(base.h > 0.0))
    throw std::invalid_argument("SemiAnalyticWalls: the two kernels need one positive h");
  const auto t0 = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(walls, base, pressure, settings);
  impl_->setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

SemiAnalyticWalls::~SemiAnalyticWalls() = default;
SemiAnalyticWalls::SemiAnalyticWalls(SemiAnalyticWalls&&) noexcept = default;
SemiAnalyticWalls& SemiAnalyticWalls::operator=(SemiAnalyticWalls&&) noexcept = default;

bool SemiAnalyticWalls::terms(const Vec3& x0, WallTerms& out) const {
  const Impl& im = *impl_;
  std::array<int, 3> c;
  const long ci = im.locate(x0, c);
  if (ci < 0 || im.cells[ci].kind == kEmpty) return false;
  const sa::Nearest near = im.cell_distance(ci, x0);
  if (near.face < 0 || near.distance >= 2.0 * im.h) return false;
  if (near.distance >= 0.0 || im.cells[ci].kind == kPlanar) {
    im.evaluate(x0, ci, c, out);  // planar cells clamp d <= 0 to d = 0 themselves
  } else {
    const Vec3 x = im.project_inside(x0, near, [&](const Vec3& p) {
      std::array<int, 3> cp;
      const long k = im.locate(p, cp);
      return k < 0 ? sa::Nearest{} : im.cell_distance(k, p);
    });
    std::array<int, 3> cx;
    const long k = im.locate(x, cx);
    if (k >= 0)
      im.evaluate(x, k, cx, out);
    else
      clear_integrals(out);
  }
  out.distance = near.distance;
  out.normal = near.normal;
  return true;
}

bool SemiAnalyticWalls::reference_terms(const Vec3& x0, WallTerms& out) const {
  const Impl& im = *impl_;
  std::vector<int> all(im.walls.faces.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const sa::Nearest near = sa::nearest_face(im.walls.faces, all, x0, im.dim);
  if (near.face < 0 || near.distance >= 2.0 * im.h) return false;
  const Vec3 x = im.project_inside(
      x0, near, [&](const Vec3& p) { return sa::nearest_face(im.walls.faces, all, p, im.dim); });
  std::vector<int> close, groups;
  for (int i : all)
    if ((sa::closest_point(im.walls.faces[i], x, im.dim) - x).norm() < 2.0 * im.h) {
      close.push_back(i);
      const int g = im.walls.faces[i].group;
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    }
  // Control variates: the planes in reach with x on their fluid side, and, in a polyhedral
  // cell, its wedges (the same exact parts as terms(), the rays at x itself for the rest).
  sa::ControlVariates cv;
  for (int g : groups)
    if (im.plane_distance(g, x) >= -1e-9 * im.h) cv.planes.push_back(g);
  std::array<int, 3> c;
  const long ci = im.locate(x, c);
  const ComplexCell* cc = nullptr;
  if (ci >= 0 && im.cells[ci].kind == kComplex) {
    cc = &im.complex[im.cells[ci].index];
    bool polyhedral = false;
    for (int q = 0; q < 3; ++q) polyhedral = polyhedral || cc->pair_table[q] >= 0;
    if (!polyhedral) cc = nullptr;
  }
  if (cc) {
    cv.planes.assign(cc->planes.begin(), cc->planes.begin() + cc->plane_count);
    constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
    for (int q = 0; q < 3; ++q)
      if (cc->pair_table[q] >= 0) cv.pairs.push_back({cc->planes[kA[q]], cc->planes[kB[q]]});
  }
  clear_integrals(out);
  sa::RayTerms rt;
  im.ray_terms(x, close, cv, rt);
  add_ray_terms(rt, out);
  if (cc)
    im.exact_parts(cc->planes, cc->plane_count, cc->pair_table, x, 1.0, out);
  else
    for (int g : cv.planes) im.plane_terms(g, im.plane_distance(g, x), 1.0, out);
  out.distance = near.distance;
  out.normal = near.normal;
  return true;
}

SemiAnalyticWalls::CellKind SemiAnalyticWalls::cell_kind(const Vec3& x0) const {
  std::array<int, 3> c;
  const long ci = impl_->locate(x0, c);
  if (ci < 0) return CellKind::Outside;
  switch (impl_->cells[ci].kind) {
    case kPlanar: return CellKind::Planar;
    case kComplex: return CellKind::Complex;
    default: return CellKind::Empty;
  }
}

SemiAnalyticStats SemiAnalyticWalls::stats() const { return impl_->stats; }

std::size_t SemiAnalyticWalls::memory_bytes() const {
  const Impl& im = *impl_;
  std::size_t bytes = sizeof(Impl) + im.cells.capacity() * sizeof(Cell) +
                      im.complex.capacity() * sizeof(ComplexCell) +
                      im.complex_faces.capacity() * sizeof(int) +
                      im.slots.capacity() * sizeof(std::uint32_t) +
                      im.nodes.capacity() * sizeof(float) +
                      im.walls.faces.capacity() * sizeof(sa::Face) +
                      im.walls.groups.capacity() * sizeof(sa::PlaneGroup) +
                      im.walls.rims.capacity() * sizeof(sa::RimEdge) + im.plane.memory_bytes() +
                      im.sphere.capacity() * sizeof(sa::Direction);
  for (const auto& e : im.edges) bytes += e->memory_bytes();
  if (im.rim_table) bytes += im.rim_table->memory_bytes();
  bytes += im.rim_lines.capacity() * sizeof(RimLine);
  return bytes;
}

double SemiAnalyticWalls::setup_seconds() const { return impl_->setup_s; }

}  // namespace flotsam
