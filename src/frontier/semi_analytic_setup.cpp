// Set-up of the semi-analytic walls (Di Monaco et al. 2011): the cell grid, the cell kinds,
// the wedge and rim tables and the volume map, as described in the design comment at the top of
// semi_analytic_DiMonaco2011.cpp.
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "flotsam/frontier/semi_analytic_impl.hpp"

namespace flotsam {
namespace sa = semi_analytic;
using sa::add_ray_terms;
using sa::Cell;
using sa::clear_integrals;
using sa::ComplexCell;
using sa::kComplex;
using sa::kEmpty;
using sa::kFields;
using sa::kNoMap;
using sa::kPlanar;
using sa::kStride;
using sa::Lattice;
using sa::pack;
using sa::PlaneSet;
using sa::RimLine;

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
    n[a] = static_cast<int>(std::ceil(length / s - 1e-9)) + 2 * margin;
    origin[a] = walls.lo[a] - margin * s;
    m[a] = sub;
    half_diag2 += 0.25 * s * s;
  }
  if (dim == 2) n[1] = 1, m[1] = 0, origin[1] = 0.0, size[1] = 1.0, inv[1] = 0.0;
  const double reach = 2.0 * h + std::sqrt(half_diag2);
  const std::size_t n_cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  // The grid is dense over the walls' bounds: fine for tanks and channels (the 1.6 m tank at
  // h = 0.013 m has 3e5 cells), hopeless for walls spread over a domain 1e3 h wide.
  if (n_cells > 200'000'000)
    throw std::length_error("SemiAnalyticWalls: the walls' bounds span " + std::to_string(n_cells) +
                            " cells of size h; too many");
  auto cell_linear = [&](const std::array<int, 3>& c) {
    return (static_cast<long>(c[0]) * n[1] + c[1]) * n[2] + c[2];
  };
  auto cell_centre = [&](const std::array<int, 3>& c) {
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < n_axes; ++k)
      p[axes[k]] = origin[axes[k]] + (c[axes[k]] + 0.5) * size[axes[k]];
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
      c0[a] = std::clamp(static_cast<int>(std::floor((lo[a] - reach - origin[a]) * inv[a])), 0,
                         n[a] - 1);
      c1[a] = std::clamp(static_cast<int>(std::floor((hi[a] + reach - origin[a]) * inv[a])), 0,
                         n[a] - 1);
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
    scatter(
        lo, hi, [&](const Vec3& p) { return (sa::closest_point(f, p, dim) - p).norm() <= reach; },
        face_lists, static_cast<int>(i));
  }
  for (std::size_t i = 0; i < walls.rims.size(); ++i) {
    const sa::RimEdge& e = walls.rims[i];
    scatter(
        e.a.cwiseMin(e.b), e.a.cwiseMax(e.b),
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
      ok = ok && off_line(e.a) < tol && off_line(e.b) < tol &&
           std::abs(plane_distance(g[0], e.a)) < tol;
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
    const std::array<long long, 7> key{std::llround(foot.x() / q),
                                       std::llround(foot.y() / q),
                                       std::llround(foot.z() / q),
                                       std::llround(inward.x() * 1e6),
                                       std::llround(inward.y() * 1e6),
                                       std::llround(inward.z() * 1e6),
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
    for (int k = 0; k < n_axes; ++k)
      p[axes[k]] = origin[axes[k]] + L[axes[k]] * size[axes[k]] / m[axes[k]];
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
        for (int l = 0; l < cpa[2]; ++l)
          fn(Lattice{c[0] * m[0] + i, c[1] * m[1] + j, c[2] * m[2] + l});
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
            on_face = on_face ||
                      (sa::closest_point(walls.faces[fi], foot, dim) - foot).norm() <= 1e-9 * h;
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
            for (const Vec3& v : {f.a, f.b, f.c})
              bounded = bounded && plane_distance(gi, v) >= -1e-9 * h;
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
        const sa::Nearest nf =
            sa::nearest_face(walls.faces, face_lists[lattice_cell(L)], mn.pos, dim);
        if (nf.face >= 0) {
          const int g = walls.faces[nf.face].group;
          if (std::find(sets[set].groups.begin(), sets[set].groups.end(), g) ==
              sets[set].groups.end())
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
    for (int gi : g)
      in_set = in_set && std::find(ps.groups.begin(), ps.groups.end(), gi) != ps.groups.end();
    WallTerms r;  // the value stored: T minus the exact parts the cell adds at run time
    std::array<std::int32_t, 3> planes = ps.groups, none{-1, -1, -1};
    const int count =
        static_cast<int>(std::count_if(planes.begin(), planes.end(), [](int x) { return x >= 0; }));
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
      case Recipe::Own:
        v = value(mn.self, mn.set);
        break;
      case Recipe::Extrapolate: {
        const auto& a = value(mn.src[0], mn.set);
        const auto& b = value(mn.src[1], mn.set);
        const auto ga = guide_value(mn.guide, mn.src_pos[0]),
                   gb = guide_value(mn.guide, mn.src_pos[1]);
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
      case Recipe::Zero:
        break;
    }
    if (std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; })) continue;
    node_slot[i] = static_cast<std::uint32_t>(nodes.size() / kStride);
    for (int q = 0; q < kStride; ++q)
      nodes.push_back(q < kFields ? static_cast<float>(v[q]) : 0.0f);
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

}  // namespace flotsam
