// Body particles from a mesh: a shell of lattice particles with vector areas on its surface layer.
//
// Why this is not fill_mesh followed by a filter: fill_mesh tests every lattice point of the
// bounding box against every triangle (winding number), O(N_box x N_triangles), which for a body
// of 1e5 particles and a few thousand triangles takes minutes. We visit the same lattice points
// (same anchoring, count and expressions, so equal up to how the compiler fuses a + (i + 1/2) dx,
// 1 ulp), but only those in blocks of
// kBlock^3 cells that lie within depth + dx_s of some triangle: a block grid lists, for each
// block, the triangles that can be that near, nearest first, so a point costs a few closest-point
// queries. Inside/outside then comes from the sign of (p - q) . psi, q the closest surface point
// and psi the angle-weighted pseudonormal of the feature q lies on (Baerentzen & Aanaes 2005,
// IEEE TVCG 11:243): exact for a closed, consistently oriented mesh, and it needs no global
// query. Deeper points are never visited: no fluid particle sees them (METHOD_NOTES 6.3).
//
// The surface pieces (METHOD_NOTES 6.4): instead of congruent sub-triangles we cut every
// triangle by the lattice's cell planes and again at dx_s/kSubdivisions. Each piece then lies in
// one cell and spans at most dx_s/4 along each axis, its area and centroid are exact, and on
// faces that lie along the lattice (a box) the pieces tile each particle's cell face exactly, so
// a face particle gets exactly dx_s^2 and an edge particle dx_s^2 from each of its two faces
// (|S_s| = sqrt 2 dx_s^2). Pieces come grouped by cell, and one group shares the short list of
// surface particles that can be nearest to any point of that cell.
#include "flotsam/body/body_particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>

#include "flotsam/core/errors.hpp"
#include "flotsam/geometry/lattice_fill.hpp"

namespace flotsam {
namespace {

constexpr int kBlock = 4;         // lattice cells per block side in the search grids
constexpr int kSubdivisions = 4;  // sample pieces per cell side; a power of 2, so the sub-planes
                                  // (m dx)/4 with m = 4j fall exactly on the cell planes j dx
constexpr double kWeldTolerance = 1e-9;  // of the bounding-box diagonal, as triangle_mesh.cpp
constexpr double kRelativeZero = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// The lattice of fill_mesh (lattice_fill.cpp).

struct Lattice : LatticeFrame {  // origin, and the cells along x, y, z (n[1] = 1 in 2D)
  double dx = 0;
  int dim = 3;

  Vec3 point(int i, int j, int k) const {
    return Vec3(origin.x() + (i + 0.5) * dx, dim == 3 ? origin.y() + (j + 0.5) * dx : 0.0,
                origin.z() + (k + 0.5) * dx);
  }
  // Lattice order of fill_mesh: x fastest, then y, then z.
  std::int64_t order(const std::array<int, 3>& c) const {
    return (static_cast<std::int64_t>(c[2]) * n[1] + c[1]) * n[0] + c[0];
  }
  // Index of the cell holding x along axis a (may lie outside [0, n)).
  int cell_of(double x, int a) const { return static_cast<int>(std::floor((x - origin[a]) / dx)); }
};

Lattice lattice_of(const TriangleMesh& mesh, double dx, int dim) {
  return Lattice{lattice_frame(mesh.bounds(), dx, dim), dx, dim};
}

// ---------------------------------------------------------------------------------------------
// Blocks of kBlock^3 lattice cells, each listing items (triangles or particles).

using BlockCoord = std::array<int, 3>;

std::uint64_t block_key(const BlockCoord& b) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;  // 21 bits per axis
  auto part = [](int x) { return static_cast<std::uint64_t>(x + kOffset) & 0x1FFFFF; };
  return (part(b[0]) << 42) | (part(b[1]) << 21) | part(b[2]);
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

class BlockIndex {
 public:
  struct Entry {
    BlockCoord block;
    int item;
    double rank = 0;  // within a block, items run by ascending rank, then index
  };
  struct Block {
    BlockCoord coord;
    int begin, end;  // into items
  };

  void build(std::vector<Entry> entries) {
    std::vector<std::pair<std::uint64_t, Entry>> keyed(entries.size());
    for (std::size_t e = 0; e < entries.size(); ++e)
      keyed[e] = {block_key(entries[e].block), entries[e]};
    std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
      if (x.first != y.first) return x.first < y.first;
      if (x.second.rank != y.second.rank) return x.second.rank < y.second.rank;
      return x.second.item < y.second.item;
    });
    items_.resize(keyed.size());
    ranks_.resize(keyed.size());
    blocks_.clear();
    for (std::size_t p = 0; p < keyed.size(); ++p) {
      items_[p] = keyed[p].second.item;
      ranks_[p] = keyed[p].second.rank;
      if (p == 0 || keyed[p].first != keyed[p - 1].first) {
        if (!blocks_.empty()) blocks_.back().end = static_cast<int>(p);
        blocks_.push_back({keyed[p].second.block, static_cast<int>(p), static_cast<int>(p)});
      }
    }
    if (!blocks_.empty()) blocks_.back().end = static_cast<int>(keyed.size());
    index_blocks();
  }
  const std::vector<Block>& blocks() const { return blocks_; }
  const Block* find(const BlockCoord& b) const {
    for (int a = 0; a < 3; ++a) {
      if (b[a] < lo_[a] || b[a] > hi_[a]) return nullptr;
    }
    int slot = -1;
    if (!dense_.empty()) {
      slot = dense_[((std::size_t(b[2] - lo_[2]) * extent_[1]) + (b[1] - lo_[1])) * extent_[0] +
                    (b[0] - lo_[0])];
    } else {
      const auto it = sparse_.find(block_key(b));
      if (it != sparse_.end()) slot = it->second;
    }
    return slot < 0 ? nullptr : &blocks_[slot];
  }
  int item(int p) const { return items_[p]; }
  double rank(int p) const { return ranks_[p]; }
  const BlockCoord& lo() const { return lo_; }  // bounds of the occupied blocks
  const BlockCoord& hi() const { return hi_; }
  bool empty() const { return blocks_.empty(); }

 private:
  // A table over the occupied blocks' bounding box when it is small (the usual case: a body
  // spans tens of blocks a side), a hash map otherwise (a long thin body).
  void index_blocks() {
    lo_ = {0, 0, 0};
    hi_ = {-1, -1, -1};
    dense_.clear();
    sparse_.clear();
    if (blocks_.empty()) return;
    lo_ = hi_ = blocks_.front().coord;
    for (const Block& b : blocks_) {
      for (int a = 0; a < 3; ++a) {
        lo_[a] = std::min(lo_[a], b.coord[a]);
        hi_[a] = std::max(hi_[a], b.coord[a]);
      }
    }
    std::size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      extent_[a] = static_cast<std::size_t>(hi_[a] - lo_[a] + 1);
      cells *= extent_[a];
    }
    constexpr std::size_t kDenseLimit = std::size_t{1} << 22;
    if (cells <= std::max(kDenseLimit, 8 * blocks_.size())) {
      dense_.assign(cells, -1);
      for (int s = 0; s < static_cast<int>(blocks_.size()); ++s) {
        const BlockCoord& c = blocks_[s].coord;
        dense_[((std::size_t(c[2] - lo_[2]) * extent_[1]) + (c[1] - lo_[1])) * extent_[0] +
               (c[0] - lo_[0])] = s;
      }
    } else {
      for (int s = 0; s < static_cast<int>(blocks_.size()); ++s) {
        sparse_[block_key(blocks_[s].coord)] = s;
      }
    }
  }

  std::vector<Block> blocks_;
  std::vector<int> items_;
  std::vector<double> ranks_;
  std::vector<int> dense_;
  std::unordered_map<std::uint64_t, int> sparse_;
  BlockCoord lo_{0, 0, 0}, hi_{-1, -1, -1};
  std::array<std::size_t, 3> extent_{0, 0, 0};
};

double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

// Points (particles) on the block grid, with nearest and within-radius queries.
class PointGrid {
 public:
  PointGrid(const Lattice& lattice, const std::vector<Vec3>& points) : lattice_(lattice) {
    std::vector<BlockIndex::Entry> entries(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      entries[i] = {block_of(points[i]), static_cast<int>(i)};
    }
    points_ = &points;
    index_.build(std::move(entries));
  }

  // The nearest point (lowest index among equals), -1 when there are none. Searches rings of
  // blocks outwards until nothing unvisited can be nearer.
  int nearest(const Vec3& p) const {
    if (index_.empty()) return -1;
    const BlockCoord b = block_of(p);
    const double size = kBlock * lattice_.dx;
    double best = kInf;
    int best_i = -1;
    for (int k = 0;; ++k) {
      visit_ring(b, k, [&](int i) {
        const double d2 = ((*points_)[i] - p).squaredNorm();
        if (d2 < best || (d2 == best && i < best_i)) {
          best = d2;
          best_i = i;
        }
      });
      double bound = kInf;  // distance from p to the nearest block not yet visited
      bool covers = true;   // the visited blocks hold every occupied block
      for (int a = 0; a < 3; ++a) {
        if (a == 1 && lattice_.dim == 2) continue;
        bound = std::min({bound, p[a] - (lattice_.origin[a] + (b[a] - k) * size),
                          lattice_.origin[a] + (b[a] + k + 1) * size - p[a]});
        covers = covers && b[a] - k <= index_.lo()[a] && b[a] + k >= index_.hi()[a];
      }
      if ((best_i >= 0 && best < bound * bound) || covers) return best_i;
    }
  }

  // The same, given any point `hint` as a first guess: only blocks nearer than the guess are
  // searched, which is cheap when the guess is good (a neighbour's answer).
  int nearest(const Vec3& p, int hint) const {
    if (hint < 0) return nearest(p);
    double best = ((*points_)[hint] - p).squaredNorm();
    int best_i = hint;
    const double r = std::sqrt(best), size = kBlock * lattice_.dx;
    BlockCoord lo = block_of(p - Vec3::Constant(r)), hi = block_of(p + Vec3::Constant(r));
    if (lattice_.dim == 2) lo[1] = hi[1] = 0;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const BlockIndex::Block* block = index_.find({x, y, z});
          if (!block) continue;
          Vec3 corner = lattice_.origin + size * Vec3(x, y, z);
          Vec3 far = corner + Vec3::Constant(size);
          if (lattice_.dim == 2) far.y() = corner.y() = 0.0;
          if (box_distance2(p, corner, far) > best) continue;
          for (int q = block->begin; q < block->end; ++q) {
            const int i = index_.item(q);
            const double d2 = ((*points_)[i] - p).squaredNorm();
            if (d2 < best || (d2 == best && i < best_i)) {
              best = d2;
              best_i = i;
            }
          }
        }
    return best_i;
  }

  // Every point within `radius` of p, in no particular order.
  void within(const Vec3& p, double radius, std::vector<int>& out) const {
    out.clear();
    const double r2 = radius * radius;
    BlockCoord lo = block_of(p - Vec3::Constant(radius)), hi = block_of(p + Vec3::Constant(radius));
    if (lattice_.dim == 2) lo[1] = hi[1] = 0;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const BlockIndex::Block* block = index_.find({x, y, z});
          if (!block) continue;
          for (int q = block->begin; q < block->end; ++q) {
            const int i = index_.item(q);
            if (((*points_)[i] - p).squaredNorm() <= r2) out.push_back(i);
          }
        }
  }

 private:
  BlockCoord block_of(const Vec3& p) const {
    BlockCoord b;
    for (int a = 0; a < 3; ++a) b[a] = floor_div(lattice_.cell_of(p[a], a), kBlock);
    if (lattice_.dim == 2) b[1] = 0;
    return b;
  }
  template <class Visit>
  void visit_ring(const BlockCoord& b, int k, Visit&& visit) const {
    const int ky = lattice_.dim == 2 ? 0 : k;
    for (int z = -k; z <= k; ++z)
      for (int y = -ky; y <= ky; ++y)
        for (int x = -k; x <= k; ++x) {
          if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != k) continue;
          const BlockIndex::Block* block = index_.find({b[0] + x, b[1] + y, b[2] + z});
          if (!block) continue;
          for (int q = block->begin; q < block->end; ++q) visit(index_.item(q));
        }
  }

  Lattice lattice_;
  const std::vector<Vec3>* points_ = nullptr;
  BlockIndex index_;
};

// ---------------------------------------------------------------------------------------------
// The surface as elements (triangles in 3D, segments of the y = 0 cross-section in 2D) with the
// pseudonormals of their faces, edges and vertices.

struct Element {
  Vec3 a, b, c;                       // 2D: segment a-b, c unused
  Vec3 lo, hi;                        // bounding box
  Vec3 face_normal;                   // outward unit
  std::array<Vec3, 3> edge_normal{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};    // on ab, bc, ca (3D)
  std::array<Vec3, 3> vertex_normal{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // at a, b, c (2D: a, b)
};

std::uint64_t edge_key(int i, int j) {
  return (static_cast<std::uint64_t>(std::min(i, j)) << 32) |
         static_cast<std::uint64_t>(std::max(i, j));
}

double diagonal_of(const TriangleMesh& mesh) {
  const Box b = mesh.bounds();
  return (b.max - b.min).norm();
}

std::vector<Element> triangle_elements(const TriangleMesh& mesh) {
  // Adjacency from welded vertices, so that a mesh whose facets carry their own vertices (STL)
  // still shares its edges; coordinates stay the mesh's own.
  std::vector<Vec3> welded = mesh.vertices;
  const std::vector<int> id = weld_points(welded, kWeldTolerance * diagonal_of(mesh));
  std::vector<Element> elements;
  std::vector<std::array<int, 3>> corners;  // welded vertex ids
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    Element e;
    e.a = mesh.corner(t, 0);
    e.b = mesh.corner(t, 1);
    e.c = mesh.corner(t, 2);
    const Vec3 cross = (e.b - e.a).cross(e.c - e.a);
    const double scale2 =
        std::max({(e.b - e.a).squaredNorm(), (e.c - e.a).squaredNorm(), (e.c - e.b).squaredNorm()});
    // A degenerate triangle has no inside or outside; its points lie on its neighbours' edges.
    if (!(cross.norm() > kRelativeZero * scale2)) continue;
    e.face_normal = cross.normalized();
    e.lo = e.a.cwiseMin(e.b).cwiseMin(e.c);
    e.hi = e.a.cwiseMax(e.b).cwiseMax(e.c);
    elements.push_back(e);
    const Eigen::Vector3i& tri = mesh.triangles[t];
    corners.push_back({id[tri[0]], id[tri[1]], id[tri[2]]});
  }
  std::unordered_map<std::uint64_t, std::vector<int>> users;
  std::unordered_map<int, Vec3> vertex_sum;
  for (int e = 0; e < static_cast<int>(elements.size()); ++e) {
    const Vec3 p[3] = {elements[e].a, elements[e].b, elements[e].c};
    for (int k = 0; k < 3; ++k) {
      users[edge_key(corners[e][k], corners[e][(k + 1) % 3])].push_back(e);
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
      vertex_sum.try_emplace(corners[e][k], Vec3::Zero()).first->second +=
          angle * elements[e].face_normal;
    }
  }
  for (int e = 0; e < static_cast<int>(elements.size()); ++e) {
    Element& el = elements[e];
    for (int k = 0; k < 3; ++k) {
      const std::vector<int>& u = users[edge_key(corners[e][k], corners[e][(k + 1) % 3])];
      // A manifold edge's pseudonormal is the sum of its two faces' normals; an open or
      // non-manifold edge has none, and its own face's is the best guess.
      el.edge_normal[k] = el.face_normal;
      if (u.size() == 2) el.edge_normal[k] += elements[u[0] == e ? u[1] : u[0]].face_normal;
      el.vertex_normal[k] = vertex_sum[corners[e][k]];
    }
  }
  return elements;
}

std::vector<Element> segment_elements(const std::vector<Segment>& segments, double diagonal) {
  std::vector<Vec3> ends;
  for (const Segment& s : segments) {
    ends.push_back(s.a);
    ends.push_back(s.b);
  }
  const std::vector<int> id = weld_points(ends, kWeldTolerance * diagonal);
  std::vector<Vec3> end_sum(ends.size(), Vec3::Zero());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    end_sum[id[2 * s]] += segments[s].normal;
    end_sum[id[2 * s + 1]] += segments[s].normal;
  }
  std::vector<Element> elements;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    Element e;
    e.a = segments[s].a;
    e.b = segments[s].b;
    e.c = e.b;
    e.lo = e.a.cwiseMin(e.b);
    e.hi = e.a.cwiseMax(e.b);
    e.face_normal = segments[s].normal;
    // In 2D a vertex's pseudonormal is the sum of its two segments' normals.
    e.vertex_normal = {end_sum[id[2 * s]], end_sum[id[2 * s + 1]], Vec3::Zero()};
    e.edge_normal = {e.face_normal, e.face_normal, e.face_normal};
    elements.push_back(e);
  }
  return elements;
}

// Closest point of the element to p, and the pseudonormal of the feature it lies on (3D: the
// feature closest_feature_on_triangle names).
Vec3 closest_on_element(const Element& e, const Vec3& p, int dim, Vec3& pseudonormal) {
  const Vec3& a = e.a;
  const Vec3& b = e.b;
  const Vec3 ab = b - a, ap = p - a;
  if (dim == 2) {
    const double t = ap.dot(ab) / ab.squaredNorm();
    if (t <= 0.0) {
      pseudonormal = e.vertex_normal[0];
      return a;
    }
    if (t >= 1.0) {
      pseudonormal = e.vertex_normal[1];
      return b;
    }
    pseudonormal = e.face_normal;
    return a + t * ab;
  }
  const ClosestOnTriangle closest = closest_feature_on_triangle(p, a, b, e.c);
  switch (closest.feature) {
    case TriangleFeature::VertexA: pseudonormal = e.vertex_normal[0]; break;
    case TriangleFeature::VertexB: pseudonormal = e.vertex_normal[1]; break;
    case TriangleFeature::VertexC: pseudonormal = e.vertex_normal[2]; break;
    case TriangleFeature::EdgeAB: pseudonormal = e.edge_normal[0]; break;
    case TriangleFeature::EdgeBC: pseudonormal = e.edge_normal[1]; break;
    case TriangleFeature::EdgeCA: pseudonormal = e.edge_normal[2]; break;
    case TriangleFeature::Face: pseudonormal = e.face_normal; break;
  }
  return closest.point;
}

// ---------------------------------------------------------------------------------------------
// The shell: lattice points inside the body within `reach` of its surface.

struct ShellPoint {
  std::array<int, 3> cell;
  Vec3 x;
  double distance;  // to the surface
};

std::vector<ShellPoint> find_shell(const Lattice& lattice, const std::vector<Element>& elements,
                                   double reach) {
  const int dim = lattice.dim;
  const double dx = lattice.dx;
  // The points of block b run from cell kBlock b to kBlock b + kBlock - 1, clipped to the
  // lattice; the box they span, with its centre and half-diagonal, decides which elements can
  // come within `reach` of one of them.
  auto block_range = [&](const BlockCoord& b, int a, int& first, int& last) {
    first = std::max(0, b[a] * kBlock);
    last = std::min(lattice.n[a] - 1, b[a] * kBlock + kBlock - 1);
  };
  struct BlockBox {
    std::array<int, 3> first, last;  // lattice cells
    Vec3 centre;
    double half_diagonal;
  };
  auto block_box = [&](const BlockCoord& b) {
    BlockBox box;
    for (int a = 0; a < 3; ++a) block_range(b, a, box.first[a], box.last[a]);
    const Vec3 p0 = lattice.point(box.first[0], box.first[1], box.first[2]);
    const Vec3 p1 = lattice.point(box.last[0], box.last[1], box.last[2]);
    box.centre = 0.5 * (p0 + p1);
    box.half_diagonal = 0.5 * (p1 - p0).norm();
    return box;
  };
  std::vector<BlockIndex::Entry> entries;
  for (int e = 0; e < static_cast<int>(elements.size()); ++e) {
    BlockCoord lo, hi;
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      if (a == 1 && dim == 2) {
        lo[a] = hi[a] = 0;
        continue;
      }
      // Lattice points origin + (i + 1/2) dx in [lo - reach, hi + reach].
      const double o = lattice.origin[a];
      const int first =
          std::max(0, static_cast<int>(std::ceil((elements[e].lo[a] - reach - o) / dx - 0.5)));
      const int last =
          std::min(lattice.n[a] - 1,
                   static_cast<int>(std::floor((elements[e].hi[a] + reach - o) / dx - 0.5)));
      if (first > last) empty = true;
      lo[a] = first / kBlock;
      hi[a] = std::max(first, last) / kBlock;
    }
    if (empty) continue;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const BlockCoord b{x, y, z};
          const BlockBox box = block_box(b);
          Vec3 unused;
          const double d =
              (closest_on_element(elements[e], box.centre, dim, unused) - box.centre).norm();
          if (d > reach + box.half_diagonal + kRelativeZero * dx) continue;
          // Ranked by distance from the block centre: the nearest are tried first.
          entries.push_back({b, e, d});
        }
  }
  BlockIndex index;
  index.build(std::move(entries));

  const std::vector<BlockIndex::Block>& blocks = index.blocks();
  std::vector<std::vector<ShellPoint>> found(blocks.size());
  const double reach2 = reach * reach;
#pragma omp parallel for schedule(dynamic, 4)
  for (int bi = 0; bi < static_cast<int>(blocks.size()); ++bi) {
    const BlockIndex::Block& block = blocks[bi];
    const BlockBox box = block_box(block.coord);
    for (int k = box.first[2]; k <= box.last[2]; ++k)
      for (int j = box.first[1]; j <= box.last[1]; ++j)
        for (int i = box.first[0]; i <= box.last[0]; ++i) {
          const Vec3 p = lattice.point(i, j, k);
          // Elements run by distance r_e from the block centre c, and |p - e| >= r_e - |p - c|:
          // once that exceeds the best distance, no later element can be nearer.
          const double offset = (p - box.centre).norm();
          double best = reach2;
          Vec3 q, psi = Vec3::Zero();
          bool near = false;
          for (int m = block.begin; m < block.end; ++m) {
            const double gap = index.rank(m) - offset;
            if (gap > 0.0 && gap * gap > best) break;
            const Element& e = elements[index.item(m)];
            if (box_distance2(p, e.lo, e.hi) > best) continue;
            Vec3 n;
            const Vec3 c = closest_on_element(e, p, dim, n);
            const double d2 = (c - p).squaredNorm();
            if (d2 <= best) {
              best = d2;
              q = c;
              psi = n;
              near = true;
            }
          }
          // Inside when p lies behind the pseudonormal at its closest point (Baerentzen &
          // Aanaes 2005); a point on the surface counts as outside, as fill_mesh may too.
          if (near && (p - q).dot(psi) < 0.0) {
            found[bi].push_back({{i, j, k}, p, std::sqrt(best)});
          }
        }
  }
  std::vector<ShellPoint> shell;
  for (const auto& f : found) shell.insert(shell.end(), f.begin(), f.end());
  std::sort(shell.begin(), shell.end(), [&](const ShellPoint& x, const ShellPoint& y) {
    return lattice.order(x.cell) < lattice.order(y.cell);
  });
  return shell;
}

// ---------------------------------------------------------------------------------------------
// Surface pieces: each triangle (segment) cut by the cell planes, then by the sub-planes.

struct Polygon {
  std::array<Vec3, 32> v;  // convex: a triangle cut by at most 12 planes has at most 15 corners
  int n = 0;
  void push(const Vec3& p) { v[n++] = p; }
};

// The plane of index m along an axis, at spacing dx / sub.
double plane_at(const Lattice& lattice, int axis, int sub, int m) {
  return lattice.origin[axis] + (m * lattice.dx) / sub;
}

void split(const Polygon& in, int axis, double plane, Polygon& below, Polygon& above) {
  below.n = above.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Vec3& p = in.v[i];
    const Vec3& q = in.v[(i + 1) % in.n];
    const double sp = p[axis] - plane, sq = q[axis] - plane;
    if (sp <= 0.0) below.push(p);
    if (sp >= 0.0) above.push(p);
    if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) {
      Vec3 x = p + (q - p) * (sp / (sp - sq));
      x[axis] = plane;
      below.push(x);
      above.push(x);
    }
  }
}

// Cuts a convex polygon by the planes along `axis` (spacing dx / sub) that pass strictly
// through it, and hands on the slabs. A polygon lying in one such plane is left whole, so no
// piece is counted on both sides.
template <class Emit>
void slice(const Polygon& poly, int axis, const Lattice& lattice, int sub, Emit&& emit) {
  double lo = kInf, hi = -kInf;
  for (int i = 0; i < poly.n; ++i) {
    lo = std::min(lo, poly.v[i][axis]);
    hi = std::max(hi, poly.v[i][axis]);
  }
  const double step = lattice.dx / sub;
  int m = static_cast<int>(std::floor((lo - lattice.origin[axis]) / step));
  Polygon rest = poly, below, above;
  for (;; ++m) {
    const double plane = plane_at(lattice, axis, sub, m);
    if (plane >= hi) break;
    if (plane <= lo) continue;
    split(rest, axis, plane, below, above);
    if (below.n >= 3) emit(below);
    rest = above;
  }
  if (rest.n >= 3) emit(rest);
}

template <class Emit>
void slice_3d(const Polygon& poly, const Lattice& lattice, int sub, Emit&& emit) {
  slice(poly, 0, lattice, sub, [&](const Polygon& p0) {
    slice(p0, 1, lattice, sub, [&](const Polygon& p1) { slice(p1, 2, lattice, sub, emit); });
  });
}

// The surface as a list of flat elements (triangles in 3D, cross-section segments in 2D) that
// hand on, cell by cell, their pieces in that cell together with a point of the cell.
class PieceSource {
 public:
  PieceSource(const TriangleMesh& mesh, const Lattice& lattice) : mesh_(mesh), lattice_(lattice) {
    if (lattice.dim == 2) segments_ = cross_section_y0(mesh);
  }
  int count() const {
    return static_cast<int>(lattice_.dim == 3 ? mesh_.triangles.size() : segments_.size());
  }
  template <class OnCell>
  void cells_of(int e, std::vector<SurfaceSample>& pieces, OnCell&& on_cell) const {
    if (lattice_.dim == 3) {
      triangle_cells(e, pieces, on_cell);
    } else {
      segment_cells(segments_[e], pieces, on_cell);
    }
  }

 private:
  template <class OnCell>
  void triangle_cells(int t, std::vector<SurfaceSample>& pieces, OnCell&& on_cell) const {
    if (!(mesh_.area(t) > 0.0)) return;
    const Vec3 n = mesh_.normal(t);
    Polygon tri;
    for (int k = 0; k < 3; ++k) tri.push(mesh_.corner(t, k));
    slice_3d(tri, lattice_, 1, [&](const Polygon& cell) {
      pieces.clear();
      slice_3d(cell, lattice_, kSubdivisions, [&](const Polygon& piece) {
        // Fan from the first corner: exact area and centroid of a flat convex polygon.
        double area = 0.0;
        Vec3 moment = Vec3::Zero();
        for (int i = 1; i + 1 < piece.n; ++i) {
          const Vec3& a = piece.v[0];
          const Vec3& b = piece.v[i];
          const Vec3& c = piece.v[i + 1];
          const double part = 0.5 * (b - a).cross(c - a).dot(n);
          area += part;
          moment += part * (a + b + c) / 3.0;
        }
        if (area > 0.0) pieces.push_back({moment / area, -n, area});
      });
      if (pieces.empty()) return;
      Vec3 inside = Vec3::Zero();
      for (int i = 0; i < cell.n; ++i) inside += cell.v[i];
      on_cell(inside / cell.n, pieces);
    });
  }

  template <class OnCell>
  void segment_cells(const Segment& s, std::vector<SurfaceSample>& pieces, OnCell&& on_cell) const {
    const Vec3 d = s.b - s.a;
    const double length = d.norm();
    // Parameters where the segment crosses planes (spacing dx / sub) strictly inside [t0, t1].
    auto cuts = [&](double t0, double t1, int sub) {
      std::vector<double> t{t0, t1};
      for (int a : {0, 2}) {
        if (d[a] == 0.0) continue;
        const double x0 = s.a[a] + t0 * d[a], x1 = s.a[a] + t1 * d[a];
        const double lo = std::min(x0, x1), hi = std::max(x0, x1);
        const double step = lattice_.dx / sub;
        for (int m = static_cast<int>(std::floor((lo - lattice_.origin[a]) / step));; ++m) {
          const double plane = plane_at(lattice_, a, sub, m);
          if (plane >= hi) break;
          if (plane > lo) t.push_back((plane - s.a[a]) / d[a]);
        }
      }
      std::sort(t.begin(), t.end());
      t.erase(std::unique(t.begin(), t.end()), t.end());
      return t;
    };
    const std::vector<double> cell_t = cuts(0.0, 1.0, 1);
    for (std::size_t c = 0; c + 1 < cell_t.size(); ++c) {
      pieces.clear();
      const std::vector<double> t = cuts(cell_t[c], cell_t[c + 1], kSubdivisions);
      for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const double area = (t[i + 1] - t[i]) * length;
        if (area > 0.0) pieces.push_back({s.a + 0.5 * (t[i] + t[i + 1]) * d, -s.normal, area});
      }
      if (!pieces.empty()) on_cell(s.a + 0.5 * (cell_t[c] + cell_t[c + 1]) * d, pieces);
    }
  }

  const TriangleMesh& mesh_;
  const Lattice& lattice_;
  std::vector<Segment> segments_;
};

// ---------------------------------------------------------------------------------------------
// Sharing the pieces out, and proxies.

// What the surface pieces give each surface candidate: sum a_k n_k, sum a_k c_k, sum a_k.
struct AreaShares {
  std::vector<Vec3> vector_area, moment;
  std::vector<double> area;
};

// The candidates that can be nearest to some point of the cell with centre `centre`, ascending.
// For any x in the cell (half-diagonal h_c) the nearest candidate lies within d_c + 2 h_c of the
// centre, d_c the centre's nearest; of those, one farther from the cell than the smallest
// farthest distance of any of them to the cell is never the nearest.
void cell_candidates(const PointGrid& grid, const std::vector<Vec3>& x, const Lattice& lattice,
                     const Vec3& centre, std::vector<int>& near) {
  const double half = 0.5 * lattice.dx;
  const double half_diagonal = half * std::sqrt(static_cast<double>(lattice.dim));
  const double reach = (x[grid.nearest(centre)] - centre).norm() + 2.0 * half_diagonal * (1 + 1e-9);
  grid.within(centre, reach, near);
  Vec3 lo = centre - Vec3::Constant(half), hi = centre + Vec3::Constant(half);
  if (lattice.dim == 2) lo.y() = hi.y() = 0.0;
  double bound = kInf;
  for (int c : near) {
    bound = std::min(bound, (x[c] - lo).cwiseAbs().cwiseMax((x[c] - hi).cwiseAbs()).squaredNorm());
  }
  near.erase(std::remove_if(near.begin(), near.end(),
                            [&](int c) { return box_distance2(x[c], lo, hi) > bound; }),
             near.end());
  std::sort(near.begin(), near.end());
}

// Every piece goes to its nearest candidate (SPHERA's CAE rule, [DOC] 6.63; the lowest index
// wins a tie). Elements run in parallel; their shares are added in element order, so the sums do
// not depend on the thread count.
AreaShares share_out_pieces(const TriangleMesh& mesh, const Lattice& lattice,
                            const std::vector<Vec3>& candidate_x) {
  const std::size_t n = candidate_x.size();
  AreaShares total{std::vector<Vec3>(n, Vec3::Zero()), std::vector<Vec3>(n, Vec3::Zero()),
                   std::vector<double>(n, 0.0)};
  const PointGrid grid(lattice, candidate_x);
  const PieceSource source(mesh, lattice);
  struct Share {  // what one element gives one candidate within one cell
    int candidate;
    Vec3 vector_area, moment;
    double area;
  };
  constexpr int kChunk = 256;
  std::vector<std::vector<Share>> shares(kChunk);
  for (int first = 0; first < source.count(); first += kChunk) {
    const int last = std::min(source.count(), first + kChunk);
#pragma omp parallel
    {
      std::vector<SurfaceSample> pieces;
      std::vector<int> near;
#pragma omp for schedule(dynamic, 1)
      for (int e = first; e < last; ++e) {
        std::vector<Share>& out = shares[e - first];
        out.clear();
        source.cells_of(
            e, pieces, [&](const Vec3& inside, const std::vector<SurfaceSample>& in_cell) {
              Vec3 centre;
              for (int a = 0; a < 3; ++a) {
                centre[a] = lattice.origin[a] + (lattice.cell_of(inside[a], a) + 0.5) * lattice.dx;
              }
              if (lattice.dim == 2) centre.y() = 0.0;
              cell_candidates(grid, candidate_x, lattice, centre, near);
              const std::size_t cell_begin = out.size();
              for (const SurfaceSample& piece : in_cell) {
                int best = -1;
                double best_d2 = kInf;
                for (int c : near) {
                  const double d2 = (candidate_x[c] - piece.centroid).squaredNorm();
                  if (d2 < best_d2) {
                    best_d2 = d2;
                    best = c;
                  }
                }
                auto it = std::find_if(out.begin() + cell_begin, out.end(),
                                       [&](const Share& s) { return s.candidate == best; });
                if (it == out.end())
                  it = out.insert(out.end(), {best, Vec3::Zero(), Vec3::Zero(), 0.0});
                it->vector_area += piece.area * piece.inward_normal;
                it->moment += piece.area * piece.centroid;
                it->area += piece.area;
              }
            });
      }
    }
    for (int e = first; e < last; ++e) {
      for (const Share& s : shares[e - first]) {
        total.vector_area[s.candidate] += s.vector_area;
        total.moment[s.candidate] += s.moment;
        total.area[s.candidate] += s.area;
      }
    }
  }
  return total;
}

// For each query point, the nearest of `points` (lowest index among equals).
std::vector<int> nearest_of(const Lattice& lattice, const std::vector<Vec3>& points,
                            const std::vector<Vec3>& queries) {
  const PointGrid grid(lattice, points);
  std::vector<int> nearest(queries.size());
  // Queries in lattice order mostly follow a neighbouring cell's: that one's answer is then a
  // first guess at most dx_s worse, and only blocks nearer than it are searched.
  constexpr int kRun = 1024;
  const int n = static_cast<int>(queries.size());
  const double adjacent2 = 1.5 * lattice.dx * lattice.dx;
#pragma omp parallel for schedule(dynamic, 1)
  for (int r = 0; r < (n + kRun - 1) / kRun; ++r) {
    for (int i = r * kRun; i < std::min(n, (r + 1) * kRun); ++i) {
      const bool follows = i > r * kRun && (queries[i] - queries[i - 1]).squaredNorm() < adjacent2;
      nearest[i] = grid.nearest(queries[i], follows ? nearest[i - 1] : -1);
    }
  }
  return nearest;
}

// ---------------------------------------------------------------------------------------------

void check_arguments(const TriangleMesh& mesh, double dx_s, double depth, int dim) {
  if (dim != 2 && dim != 3) {
    throw InputError(SourceLocation{},
                     "body sampling: dimension must be 2 or 3, got " + std::to_string(dim));
  }
  if (!(dx_s > 0.0) || !std::isfinite(dx_s)) {
    throw InputError(SourceLocation{}, "body sampling: the spacing dx_s must be positive");
  }
  if (!(depth >= 0.0) || !std::isfinite(depth)) {
    throw InputError(SourceLocation{}, "body sampling: the fill depth must be >= 0");
  }
  if (mesh.triangles.empty()) {
    throw InputError(SourceLocation{}, "body sampling: the body's mesh has no triangles");
  }
}

[[noreturn]] void throw_too_thin(const TriangleMesh& mesh, double dx_s, int dim) {
  const Vec3 e = mesh.bounds().max - mesh.bounds().min;
  std::ostringstream s;
  s << "body too thin to hold a particle at body spacing dx_s = " << dx_s << " m: its size is ";
  if (dim == 3) {
    s << e.x() << " x " << e.y() << " x " << e.z();
  } else {
    s << e.x() << " x " << e.z() << " (x-z cross-section at y = 0)";
  }
  s << " m; refine the resolution (smaller dx) or raise resolution.body_dx_ratio";
  throw InputError(SourceLocation{}, s.str());
}

}  // namespace

std::size_t BodyParticleSet::surface_count() const {
  // Surface particles (area > 0) come first, so this is a binary search, cheap in loop bounds.
  return static_cast<std::size_t>(
      std::partition_point(area.begin(), area.end(), [](double a) { return a > 0.0; }) -
      area.begin());
}

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double dx_s, int dim) {
  check_arguments(mesh, dx_s, 0.0, dim);
  std::vector<SurfaceSample> samples, pieces;
  const Lattice lattice = lattice_of(mesh, dx_s, dim);
  const PieceSource source(mesh, lattice);
  for (int e = 0; e < source.count(); ++e) {
    source.cells_of(e, pieces, [&](const Vec3&, const std::vector<SurfaceSample>& in_cell) {
      samples.insert(samples.end(), in_cell.begin(), in_cell.end());
    });
  }
  return samples;
}

BodyParticleSet sample_body(const TriangleMesh& mesh, double dx_s, double depth, int dim) {
  check_arguments(mesh, dx_s, depth, dim);
  const Lattice lattice = lattice_of(mesh, dx_s, dim);
  const std::vector<Element> elements =
      dim == 3 ? triangle_elements(mesh)
               : segment_elements(cross_section_y0(mesh), diagonal_of(mesh));
  if (elements.empty()) throw_too_thin(mesh, dx_s, dim);

  // Deeper than depth + dx_s: not made. The relative slack keeps a layer that sits exactly at
  // that depth (up to round-off) on the same side for every particle of it.
  const std::vector<ShellPoint> shell = find_shell(lattice, elements, (depth + dx_s) * (1 + 1e-9));
  if (shell.empty()) throw_too_thin(mesh, dx_s, dim);

  // Surface candidates: the particle's cell touches the surface, d < (sqrt(dim)/2) dx_s.
  const double touch = 0.5 * std::sqrt(static_cast<double>(dim)) * dx_s;
  std::vector<int> candidate_of;  // shell index of each candidate
  std::vector<Vec3> candidate_x;
  for (int p = 0; p < static_cast<int>(shell.size()); ++p) {
    if (shell[p].distance < touch) {
      candidate_of.push_back(p);
      candidate_x.push_back(shell[p].x);
    }
  }
  if (candidate_of.empty()) throw_too_thin(mesh, dx_s, dim);

  const AreaShares shares = share_out_pieces(mesh, lattice, candidate_x);
  const std::vector<Vec3>& vector_area = shares.vector_area;
  const std::vector<Vec3>& moment = shares.moment;
  const std::vector<double>& piece_area = shares.area;

  // A candidate that received no area (or whose pieces cancel, as on a plate one cell thick)
  // has no normal: it becomes an interior particle.
  std::vector<int> surface, interior;               // shell indices
  std::vector<int> surface_slot(shell.size(), -1);  // candidate index of a surface particle
  {
    std::size_t c = 0;
    for (int p = 0; p < static_cast<int>(shell.size()); ++p) {
      const bool is_candidate = c < candidate_of.size() && candidate_of[c] == p;
      if (is_candidate && vector_area[c].norm() > kRelativeZero * piece_area[c]) {
        surface_slot[p] = static_cast<int>(c);
        surface.push_back(p);
      } else {
        interior.push_back(p);
      }
      if (is_candidate) ++c;
    }
  }
  if (surface.empty()) throw_too_thin(mesh, dx_s, dim);

  BodyParticleSet set;
  set.spacing = dx_s;
  set.volume = std::pow(dx_s, dim);
  const std::size_t n = shell.size();
  set.position.reserve(n);
  set.normal.reserve(n);
  set.area.reserve(n);
  set.surface_point.reserve(n);
  set.proxy.reserve(n);
  for (int p : surface) {
    const int c = surface_slot[p];
    const double a = vector_area[c].norm();
    set.position.push_back(shell[p].x);
    set.normal.push_back(vector_area[c] / a);
    set.area.push_back(a);
    set.surface_point.push_back(moment[c] / piece_area[c]);
    set.proxy.push_back(static_cast<int>(set.proxy.size()));
  }
  // Interior particles copy the normal of the nearest surface particle (METHOD_NOTES 1.2 (c)).
  std::vector<Vec3> interior_x;
  interior_x.reserve(interior.size());
  for (int p : interior) interior_x.push_back(shell[p].x);
  const std::vector<int> proxy = nearest_of(lattice, set.position, interior_x);
  for (std::size_t i = 0; i < interior.size(); ++i) {
    set.position.push_back(shell[interior[i]].x);
    set.normal.push_back(set.normal[proxy[i]]);
    set.area.push_back(0.0);
    set.surface_point.push_back(set.surface_point[proxy[i]]);
    set.proxy.push_back(proxy[i]);
  }
  return set;
}

}  // namespace flotsam
