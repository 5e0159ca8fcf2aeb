// Triangle-surface geometry shared by meshes, boxes and frontiers.
//
// Precision: volumes and centroids are summed about the bounding-box centre rather than the
// origin, so a small mesh placed far from the origin keeps its digits (for a closed mesh the
// reference point does not change the result). Point-in-mesh uses the generalised winding
// number (Jacobson et al. 2013), which is robust to small holes and needs no ray casting.
#include "flotsam/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

namespace flotsam {

namespace {

// Below this fraction of the bounding-box diagonal (or its cube, for volumes) a length is zero.
constexpr double kRelativeZero = 1e-12;
// Points closer than this fraction of the bounding-box diagonal are one point.
constexpr double kWeldTolerance = 1e-9;

Vec3 bounds_centre(const TriangleMesh& mesh) {
  const Box b = mesh.bounds();
  return 0.5 * (b.min + b.max);
}

double bounds_diagonal(const TriangleMesh& mesh) {
  const Box b = mesh.bounds();
  return (b.max - b.min).norm();
}

// Signed volume of the tetrahedron (o, a, b, c), times 6.
double tet6(const Vec3& o, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (a - o).dot((b - o).cross(c - o));
}

Vec3 area_centroid(const TriangleMesh& mesh) {
  double total = 0.0;
  Vec3 sum = Vec3::Zero();
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const double a = mesh.area(t);
    sum += a * (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    total += a;
  }
  if (total > 0.0) return sum / total;
  // All triangles degenerate: the mean vertex is the only meaningful centre left.
  if (mesh.vertices.empty()) return Vec3::Zero();
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) mean += v;
  return mean / static_cast<double>(mesh.vertices.size());
}

// An undirected edge as one key: the smaller vertex index in the high half.
std::uint64_t edge_key(int i, int j) {
  const auto lo = static_cast<std::uint64_t>(std::min(i, j));
  const auto hi = static_cast<std::uint64_t>(std::max(i, j));
  return (lo << 32) | hi;
}

struct EdgeUse {
  int forward = 0;   // run from the smaller index to the larger
  int backward = 0;  // the other way
};

// Ericson's region tests divide by edge lengths and the triangle's area; a degenerate
// triangle is a segment (or a point), whose closest point is the best over its edges.
Vec3 closest_point_on_degenerate(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 best = closest_point_on_segment(p, a, b);
  for (const Vec3& q : {closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)}) {
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

// Solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee 1983).
double solid_angle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double det = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2.0 * std::atan2(det, den);
}

// The segment where triangle t meets the plane y = 0, when a vertex lying exactly on the plane
// counts as above it (zero_is_above) or below it. Counting such vertices on one side only is
// a symbolic shift of the plane: every edge is then cut once, so a closed mesh gives a closed
// polygon with no doubled segments even when its vertices or faces lie on y = 0.
std::optional<Segment> cut_triangle(const TriangleMesh& mesh, int t, bool zero_is_above,
                                    double min_length) {
  Vec3 corner[3];
  bool above[3];
  for (int k = 0; k < 3; ++k) {
    corner[k] = mesh.corner(t, k);
    above[k] = zero_is_above ? corner[k].y() >= 0.0 : corner[k].y() > 0.0;
  }
  if (above[0] == above[1] && above[1] == above[2]) return std::nullopt;

  Vec3 points[2];
  int n = 0;
  for (int k = 0; k < 3 && n < 2; ++k) {
    const Vec3& a = corner[k];
    const Vec3& b = corner[(k + 1) % 3];
    if (above[k] == above[(k + 1) % 3]) continue;
    Vec3 q = a + (b - a) * (a.y() / (a.y() - b.y()));
    q.y() = 0.0;
    points[n++] = q;
  }
  if ((points[1] - points[0]).norm() <= min_length) return std::nullopt;

  Vec3 normal = mesh.normal(t);
  normal.y() = 0.0;
  if (normal.norm() == 0.0) return std::nullopt;
  normal.normalize();

  // Runs counter-clockwise in (x, z): normal = y_hat x (b - a) / |b - a| for outward normals.
  Segment s{points[0], points[1], normal};
  if (Vec3::UnitY().cross(s.b - s.a).dot(normal) < 0.0) std::swap(s.a, s.b);
  return s;
}

std::vector<Segment> cut_mesh(const TriangleMesh& mesh, bool zero_is_above) {
  const double min_length = kRelativeZero * bounds_diagonal(mesh);
  std::vector<Segment> segments;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    if (auto s = cut_triangle(mesh, t, zero_is_above, min_length)) segments.push_back(*s);
  }
  return segments;
}

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the three cell indices
    for (std::int64_t x : c) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Two pieces of one flat face (a quad's two triangles) give collinear segments end to end; one
// segment per face side is what a user expects, and fewer faces is cheaper downstream. Pieces
// join where one ends at the other's start (after snapping endpoints that differ by round-off)
// with the same normal; a point where more than two pieces meet is left alone.
std::vector<Segment> merge_collinear(const std::vector<Segment>& pieces, double tolerance) {
  const int n = static_cast<int>(pieces.size());
  std::vector<Vec3> ends;
  ends.reserve(2 * n);
  for (const Segment& s : pieces) {
    ends.push_back(s.a);
    ends.push_back(s.b);
  }
  std::vector<Vec3> snapped = ends;
  const std::vector<int> id = weld_points(snapped, tolerance);
  std::unordered_map<int, std::vector<int>> starting_at;
  for (int i = 0; i < n; ++i) starting_at[id[2 * i]].push_back(i);

  constexpr double kParallel = 1.0 - 1e-12;
  std::vector<int> next(n, -1), predecessors(n, 0);
  for (int i = 0; i < n; ++i) {
    for (int j : starting_at[id[2 * i + 1]]) {
      if (j == i || pieces[i].normal.dot(pieces[j].normal) < kParallel) continue;
      next[i] = next[i] == -1 ? j : -2;  // -2: ambiguous, do not join
      ++predecessors[j];
    }
  }
  auto joins = [&](int i) { return next[i] >= 0 && predecessors[next[i]] == 1; };

  std::vector<Segment> merged;
  std::vector<bool> used(n, false);
  auto follow = [&](int i) {
    int last = i;
    used[i] = true;
    while (joins(last) && !used[next[last]]) {
      last = next[last];
      used[last] = true;
    }
    const int from = id[2 * i], to = id[2 * last + 1];
    if (from != to) merged.push_back({snapped[from], snapped[to], pieces[i].normal});
  };
  // Chains start at a piece that nothing joins onto; what is left are closed loops.
  std::vector<bool> joined_onto(n, false);
  for (int i = 0; i < n; ++i) {
    if (joins(i)) joined_onto[next[i]] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (!joined_onto[i]) follow(i);
  }
  for (int i = 0; i < n; ++i) {
    if (!used[i]) follow(i);
  }
  return merged;
}

}  // namespace

Vec3 TriangleMesh::normal(int t) const {
  const Vec3 a = corner(t, 0);
  return (corner(t, 1) - a).cross(corner(t, 2) - a).normalized();
}

double TriangleMesh::area(int t) const {
  const Vec3 a = corner(t, 0);
  return 0.5 * (corner(t, 1) - a).cross(corner(t, 2) - a).norm();
}

double TriangleMesh::signed_volume() const {
  const Vec3 o = bounds_centre(*this);
  double sum = 0.0;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    sum += tet6(o, corner(t, 0), corner(t, 1), corner(t, 2));
  }
  return sum / 6.0;
}

Vec3 TriangleMesh::centroid() const {
  if (triangles.empty()) return area_centroid(*this);
  // An open surface encloses nothing: its "volume" would depend on the reference point.
  const double diagonal = bounds_diagonal(*this);
  const double volume = signed_volume();
  if (!check_mesh(*this).closed() ||
      std::abs(volume) <= kRelativeZero * diagonal * diagonal * diagonal) {
    return area_centroid(*this);
  }
  const Vec3 o = bounds_centre(*this);
  Vec3 sum = Vec3::Zero();
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
    sum += tet6(o, a, b, c) / 6.0 * (o + a + b + c) / 4.0;
  }
  return sum / volume;
}

Box TriangleMesh::bounds() const {
  Box box;
  if (vertices.empty()) return box;
  box.min = box.max = vertices.front();
  for (const Vec3& v : vertices) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

std::vector<int> weld_points(std::vector<Vec3>& points, double tolerance) {
  std::vector<int> index_of(points.size());
  if (!(tolerance > 0.0)) {  // nothing to join within
    for (std::size_t v = 0; v < points.size(); ++v) index_of[v] = static_cast<int>(v);
    return index_of;
  }
  if (points.empty()) return index_of;
  // Cells of the tolerance's size, counted from the lowest corner so that indices stay small;
  // a match can sit in a neighbouring cell, so the 27 around a point are searched.
  Vec3 origin = points.front();
  for (const Vec3& p : points) origin = origin.cwiseMin(p);
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> cells;
  std::vector<Vec3> welded;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const Vec3& p = points[v];
    std::array<std::int64_t, 3> cell;
    for (int k = 0; k < 3; ++k) {
      cell[k] = static_cast<std::int64_t>(std::floor((p[k] - origin[k]) / tolerance));
    }
    int match = -1;
    for (int d = 0; d < 27 && match < 0; ++d) {
      const auto it =
          cells.find({cell[0] + d % 3 - 1, cell[1] + d / 3 % 3 - 1, cell[2] + d / 9 - 1});
      if (it == cells.end()) continue;
      for (int w : it->second) {
        if ((welded[w] - p).cwiseAbs().maxCoeff() <= tolerance) {
          match = w;
          break;
        }
      }
    }
    if (match < 0) {
      match = static_cast<int>(welded.size());
      welded.push_back(p);
      cells[cell].push_back(match);
    }
    index_of[v] = match;
  }
  points = std::move(welded);
  return index_of;
}

namespace {

// How often each undirected edge is run, in each direction, by the triangles.
std::unordered_map<std::uint64_t, EdgeUse> edge_uses(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 3 / 2 + 1);
  for (const Eigen::Vector3i& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3];
      if (i == j) continue;  // a collapsed edge joins nothing
      EdgeUse& use = edges[edge_key(i, j)];
      (i < j ? use.forward : use.backward) += 1;
    }
  }
  return edges;
}

}  // namespace

std::vector<std::pair<int, int>> open_edges(const TriangleMesh& mesh) {
  std::vector<std::uint64_t> keys;
  for (const auto& [key, use] : edge_uses(mesh))
    if (use.forward + use.backward == 1) keys.push_back(key);
  std::sort(keys.begin(), keys.end());  // a fixed order, whatever the hash map's
  std::vector<std::pair<int, int>> out;
  for (std::uint64_t key : keys)
    out.emplace_back(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu));
  return out;
}

MeshCheck check_mesh(const TriangleMesh& mesh) {
  const std::unordered_map<std::uint64_t, EdgeUse> edges = edge_uses(mesh);
  MeshCheck check;
  for (const auto& [key, use] : edges) {
    const int count = use.forward + use.backward;
    if (count == 1) {
      ++check.open_edges;
    } else if (count > 2) {
      ++check.non_manifold_edges;
    } else if (use.forward != 1) {
      ++check.inconsistent_edges;  // both triangles run the edge the same way
    }
  }
  return check;
}

bool orient_outward(TriangleMesh& mesh) {
  // Only a closed surface has an inside; an open one keeps the winding its file gave it.
  if (!check_mesh(mesh).closed() || mesh.signed_volume() >= 0.0) return false;
  for (Eigen::Vector3i& tri : mesh.triangles) std::swap(tri[1], tri[2]);
  return true;
}

TriangleMesh box_mesh(const Box& box, bool open_top) {
  TriangleMesh mesh;
  // Corner i + 2j + 4k takes max x when i, max y when j, max z when k.
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        mesh.vertices.emplace_back(i ? box.max.x() : box.min.x(), j ? box.max.y() : box.min.y(),
                                   k ? box.max.z() : box.min.z());
      }
    }
  }
  // Each face's corners run counter-clockwise seen from outside the box.
  const int faces[6][4] = {
      {0, 2, 3, 1},  // z = min
      {0, 1, 5, 4},  // y = min
      {2, 6, 7, 3},  // y = max
      {0, 4, 6, 2},  // x = min
      {1, 3, 7, 5},  // x = max
      {4, 5, 7, 6},  // z = max (last, so open_top simply stops early)
  };
  const int n_faces = open_top ? 5 : 6;
  for (int f = 0; f < n_faces; ++f) {
    const int* q = faces[f];
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

void place_mesh(TriangleMesh& mesh, double scale, const Orientation& orientation,
                const std::optional<Vec3>& position) {
  for (Vec3& v : mesh.vertices) v *= scale;
  const Vec3 centre = mesh.centroid();
  const Mat3 rotation = orientation.rotation.normalized().toRotationMatrix();
  const Vec3 target = position.value_or(centre);
  for (Vec3& v : mesh.vertices) v = rotation * (v - centre) + target;
}

bool contains(const TriangleMesh& mesh, const Vec3& p) {
  double total = 0.0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    total += solid_angle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
  }
  return total / (4.0 * std::numbers::pi) > 0.5;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const double scale2 = std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  if (ab.cross(ac).squaredNorm() <= kRelativeZero * kRelativeZero * scale2 * scale2) {
    return closest_point_on_degenerate(p, a, b, c);
  }
  return closest_feature_on_triangle(p, a, b, c).point;
}

ClosestOnTriangle closest_feature_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c) {
  using F = TriangleFeature;
  const Vec3 ab = b - a, ac = c - a;
  // Vertex regions, then edge regions, then the face (Ericson 2005, 5.1.5).
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, F::VertexA};

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, F::VertexB};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, F::EdgeAB};

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, F::VertexC};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, F::EdgeCA};

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), F::EdgeBC};
  }

  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), F::Face};
}

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

std::vector<Segment> cross_section_y0(const TriangleMesh& mesh) {
  // A prism that only touches y = 0 (e.g. extruded from y = 0 to y = L) has every vertex on the
  // plane counted "above" by the first rule and gives nothing; the other rule then cuts it.
  std::vector<Segment> segments = cut_mesh(mesh, /*zero_is_above=*/true);
  if (segments.empty()) segments = cut_mesh(mesh, /*zero_is_above=*/false);
  return merge_collinear(segments, kWeldTolerance * bounds_diagonal(mesh));
}

std::vector<Segment> box_outline(const Box& box, bool open_top) {
  const Vec3 p00(box.min.x(), 0.0, box.min.z()), p10(box.max.x(), 0.0, box.min.z());
  const Vec3 p11(box.max.x(), 0.0, box.max.z()), p01(box.min.x(), 0.0, box.max.z());
  // Counter-clockwise in (x, z), as cross_section_y0 gives them.
  std::vector<Segment> sides = {
      {p00, p10, -Vec3::UnitZ()},  // bottom
      {p10, p11, Vec3::UnitX()},   // right
      {p01, p00, -Vec3::UnitX()},  // left
  };
  if (!open_top) sides.push_back({p11, p01, Vec3::UnitZ()});
  return sides;
}

bool contains_2d(const std::vector<Segment>& polygon, const Vec3& p) {
  // Even-odd rule along a ray in +x; the half-open test (z > pz) counts a vertex once.
  bool inside = false;
  for (const Segment& s : polygon) {
    const double az = s.a.z(), bz = s.b.z();
    if ((az > p.z()) == (bz > p.z())) continue;
    const double x = s.a.x() + (p.z() - az) * (s.b.x() - s.a.x()) / (bz - az);
    if (p.x() < x) inside = !inside;
  }
  return inside;
}

}  // namespace flotsam
