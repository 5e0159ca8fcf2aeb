// Internal to the semi-analytic walls (semi_analytic_DiMonaco2011.cpp, semi_analytic_setup.cpp):
// the precomputed state of SemiAnalyticWalls and its run-time evaluation. See the design
// comment at the top of semi_analytic_DiMonaco2011.cpp.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/frontier/semi_analytic_edge_integrals.hpp"
#include "flotsam/frontier/semi_analytic_faces.hpp"
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"
#include "flotsam/frontier/semi_analytic_ray_integrals.hpp"
#include "flotsam/frontier/semi_analytic_rim_integrals.hpp"

namespace flotsam {
namespace semi_analytic {

// Node layout: gamma, grad_p (3), moment_p (symmetric: xx, yy, zz, xy, xz, yz), continuity (3),
// viscosity (symmetric); padded to 20 floats.
inline constexpr int kFields = 19;
inline constexpr int kStride = 20;
inline constexpr std::uint32_t kNoMap = 0xffffffffu;

enum : std::uint8_t { kEmpty = 0, kPlanar = 1, kComplex = 2 };

struct Cell {
  std::uint8_t kind = kEmpty;
  std::int32_t index = -1;  // planar: plane group; complex: index into the complex cells
};

struct ComplexCell {
  std::uint32_t face_begin = 0, face_count = 0;
  std::uint32_t slot_begin = kNoMap;                   // kNoMap: no volume map (exact wedge)
  std::array<std::int32_t, 3> planes{-1, -1, -1};      // groups whose plane terms are added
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

inline void pack_sym(const Mat3& m, double* v) {
  v[0] = m(0, 0), v[1] = m(1, 1), v[2] = m(2, 2), v[3] = m(0, 1), v[4] = m(0, 2), v[5] = m(1, 2);
}
inline Mat3 unpack_sym(const double* v) {
  Mat3 m;
  m << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return m;
}
inline void pack(const WallTerms& t, double* v) {
  v[0] = t.gamma;
  v[1] = t.grad_p.x(), v[2] = t.grad_p.y(), v[3] = t.grad_p.z();
  pack_sym(t.moment_p, v + 4);
  v[10] = t.continuity.x(), v[11] = t.continuity.y(), v[12] = t.continuity.z();
  pack_sym(t.viscosity, v + 13);
}
inline void unpack(const double* v, WallTerms& t) {
  t.gamma = v[0];
  t.grad_p = Vec3(v[1], v[2], v[3]);
  t.moment_p = unpack_sym(v + 4);
  t.continuity = Vec3(v[10], v[11], v[12]);
  t.viscosity = unpack_sym(v + 13);
}
inline void clear_integrals(WallTerms& t) {
  t.gamma = 0.0;
  t.grad_p.setZero();
  t.moment_p.setZero();
  t.continuity.setZero();
  t.viscosity.setZero();
}
inline void add_integrals(const WallTerms& a, double s, WallTerms& t) {
  t.gamma += s * a.gamma;
  t.grad_p += s * a.grad_p;
  t.moment_p += s * a.moment_p;
  t.continuity += s * a.continuity;
  t.viscosity += s * a.viscosity;
}
inline void add_ray_terms(const RayTerms& r, WallTerms& t) {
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

}  // namespace semi_analytic

struct SemiAnalyticWalls::Impl {
  Impl(const WallGeometry& geometry, const Kernel& base_kernel, const Kernel& pressure_kernel,
       const SemiAnalyticSettings& settings);

  int dim;
  double h;
  Kernel base, pressure;
  semi_analytic::RadialSet radial;
  semi_analytic::PlaneIntegrals plane;
  semi_analytic::PreparedWalls walls;
  semi_analytic::RayIntegrator rays;
  std::vector<semi_analytic::Direction> sphere;  // 3D direction rule of the map nodes
  std::vector<std::unique_ptr<semi_analytic::EdgeTable>> edges;
  std::unique_ptr<semi_analytic::RimTable> rim_table;
  std::vector<semi_analytic::RimLine> rim_lines;

  // Grid: per axis origin, cell size, cell count, map subdivisions (2D: y has one cell, m = 0).
  std::array<double, 3> origin{0, 0, 0}, size{1, 1, 1}, inv{0, 0, 0};
  std::array<int, 3> n{0, 0, 0}, m{0, 0, 0};
  std::vector<semi_analytic::Cell> cells;
  std::vector<semi_analytic::ComplexCell> complex;
  std::vector<int> complex_faces;
  std::vector<std::uint32_t> slots;  // per mapped complex cell, (m+1)^dim node slots
  std::vector<float> nodes;          // kStride floats per slot; slot 0 is all zeros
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
    semi_analytic::PlaneValues v = plane.at(d);
    if (scale != 1.0)
      for (double* f : {&v.gamma, &v.grad_p, &v.moment_n, &v.moment_t, &v.grad_b, &v.visc_b})
        *f *= scale;
    semi_analytic::add_plane_terms(v, walls.groups[group].n, dim, out.gamma, out.grad_p,
                                   out.moment_p, out.continuity, out.viscosity);
  }

  void edge_terms(int table, int ga, int gb, const Vec3& x, WallTerms& out) const {
    edges[table]->add(plane_distance(ga, x), plane_distance(gb, x), walls.groups[ga].n,
                      walls.groups[gb].n, dim, out.gamma, out.grad_p, out.moment_p, out.continuity,
                      out.viscosity);
  }

  // The exact parts of a complex cell's terms: its planes and (polyhedral) its wedges.
  void exact_parts(const std::array<std::int32_t, 3>& planes, int count,
                   const std::array<std::int32_t, 3>& pair_table, const Vec3& x, double scale,
                   WallTerms& out) const {
    for (int p = 0; p < count; ++p)
      plane_terms(planes[p], plane_distance(planes[p], x), scale, out);
    constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
    for (int q = 0; q < 3; ++q) {
      if (pair_table[q] < 0) continue;
      if (scale == 1.0) {
        edge_terms(pair_table[q], planes[kA[q]], planes[kB[q]], x, out);
      } else {
        WallTerms e;
        edge_terms(pair_table[q], planes[kA[q]], planes[kB[q]], x, e);
        semi_analytic::add_integrals(e, scale, out);
      }
    }
  }

  // Signed distance of x to the walls of its cell (planar: the plane; complex: nearest face).
  semi_analytic::Nearest cell_distance(long ci, const Vec3& x) const {
    const semi_analytic::Cell& cell = cells[ci];
    semi_analytic::Nearest r;
    if (cell.kind == semi_analytic::kPlanar) {
      r.distance = plane_distance(cell.index, x);
      r.normal = walls.groups[cell.index].n;
      r.face = 0;
    } else if (cell.kind == semi_analytic::kComplex) {
      const semi_analytic::ComplexCell& cc = complex[cell.index];
      if (cc.polyhedral) {
        // Inside a convex polyhedron the nearest wall is the nearest plane.
        r.distance = std::numeric_limits<double>::infinity();
        for (int p = 0; p < cc.plane_count; ++p) {
          const double d = plane_distance(cc.planes[p], x);
          if (d < r.distance) r.distance = d, r.normal = walls.groups[cc.planes[p]].n, r.face = 0;
        }
        if (r.distance >= 0.0) return r;
      }
      r = semi_analytic::nearest_face(
          walls.faces, std::span<const int>(complex_faces.data() + cc.face_begin, cc.face_count), x,
          dim);
    }
    return r;
  }

  // The integrals at x, a point on the fluid side (d >= 0) in cell ci.
  void evaluate(const Vec3& x, long ci, const std::array<int, 3>& c, WallTerms& out) const {
    semi_analytic::clear_integrals(out);
    const semi_analytic::Cell& cell = cells[ci];
    if (cell.kind == semi_analytic::kPlanar) {
      plane_terms(cell.index, plane_distance(cell.index, x), 1.0, out);
      return;
    }
    if (cell.kind != semi_analytic::kComplex) return;
    const semi_analytic::ComplexCell& cc = complex[cell.index];
    if (cc.rim >= 0) {
      const semi_analytic::RimLine& r = rim_lines[cc.rim];
      const Vec3& nr = walls.groups[r.group].n;
      rim_table->add(plane_distance(r.group, x), (x - r.point).dot(r.inward), nr, r.inward, dim,
                     out.gamma, out.grad_p, out.moment_p, out.continuity, out.viscosity);
      return;
    }
    if (cc.slot_begin != semi_analytic::kNoMap) interpolate(x, c, cc.slot_begin, out);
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
    alignas(32) float acc[semi_analytic::kStride] = {};
    auto add = [&](int off, float w) {
      const float* v = nodes.data() + static_cast<std::size_t>(sl[off]) * semi_analytic::kStride;
      for (int k = 0; k < semi_analytic::kStride; ++k) acc[k] += w * v[k];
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
    double v[semi_analytic::kFields];
    for (int k = 0; k < semi_analytic::kFields; ++k) v[k] = acc[k];
    WallTerms r;
    semi_analytic::unpack(v, r);
    semi_analytic::add_integrals(r, 1.0, out);
  }

  // Moves a point behind the walls onto the fluid side (the nearest face, nudged 1e-6 h).
  template <class DistanceAt>
  Vec3 project_inside(Vec3 x, semi_analytic::Nearest near, DistanceAt distance_at) const {
    for (int it = 0; it < 3 && near.face >= 0 && near.distance < 0.0; ++it) {
      x -= (near.distance - 1e-6 * h) * near.normal;
      near = distance_at(x);
    }
    return x;
  }

  // Direction rule at x: 3D the fixed sphere rule; 2D the circle broken wherever the integrand
  // jumps (face ends, plane horizons, the split line of each wedge).
  std::vector<semi_analytic::Direction> directions_2d(
      const Vec3& x, std::span<const int> faces, const semi_analytic::ControlVariates& cv) const {
    const double half_pi = 0.5 * std::numbers::pi;
    std::vector<double> breaks;
    for (int fi : faces) {
      const semi_analytic::Face& f = walls.faces[fi];
      for (const Vec3& p : {f.a, f.b})
        if ((p - x).norm() > 1e-12 * h) breaks.push_back(semi_analytic::angle_xz(p - x));
      breaks.push_back(semi_analytic::angle_xz(f.n) + half_pi);
      breaks.push_back(semi_analytic::angle_xz(f.n) - half_pi);
    }
    for (const auto& [a, b] : cv.pairs) {
      const Vec3 na = walls.groups[a].n, nb = walls.groups[b].n;
      const Vec3 split =
          std::max(plane_distance(b, x), 0.0) * na - std::max(plane_distance(a, x), 0.0) * nb;
      if (split.norm() == 0.0) continue;
      breaks.push_back(semi_analytic::angle_xz(split) + half_pi);
      breaks.push_back(semi_analytic::angle_xz(split) - half_pi);
    }
    return semi_analytic::circle_directions(breaks, 16);
  }

  void ray_terms(const Vec3& x, std::span<const int> faces,
                 const semi_analytic::ControlVariates& cv, semi_analytic::RayTerms& out) const {
    if (dim == 3) {
      rays.integrate(x, faces, cv, sphere, out);
    } else {
      const std::vector<semi_analytic::Direction> d = directions_2d(x, faces, cv);
      rays.integrate(x, faces, cv, d, out);
    }
  }

  int edge_table(int ga, int gb) {
    const double c = walls.groups[ga].n.dot(walls.groups[gb].n);
    if (std::abs(c) > 1.0 - 1e-8) return -1;  // parallel planes: no common support behind both
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (std::abs(edges[k]->cos_angle() - c) < 1e-9) return static_cast<int>(k);
    edges.push_back(std::make_unique<semi_analytic::EdgeTable>(radial, c));
    return static_cast<int>(edges.size()) - 1;
  }

  void build(const SemiAnalyticSettings& settings);
};

}  // namespace flotsam
