// Face preparation and exact distances for the semi-analytic walls (see the header).
#include "flotsam/frontier/semi_analytic_faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

namespace flotsam::semi_analytic {
namespace {

// Groups faces by plane. Keys are coarse bins of (n, offset); a face also looks in the
// neighbouring bin of any coordinate within the tolerance of a bin edge, so no near-equal pair
// is missed, and the cost stays O(faces) for curved meshes with many planes.
class PlaneGrouper {
 public:
  PlaneGrouper(double length) : length_(length) {}
  int find_or_add(const Vec3& n, double offset, std::vector<PlaneGroup>& groups) {
    const std::array<double, 4> v{n.x(), n.y(), n.z(), offset / length_};
    std::array<std::array<long long, 3>, 4> cand{};
    std::array<int, 4> count{};
    for (int i = 0; i < 4; ++i) {
      const double s = v[i] / kBin;
      const long long b = static_cast<long long>(std::floor(s));
      const double frac = s - static_cast<double>(b);
      cand[i][count[i]++] = b;
      if (frac < kTol / kBin) cand[i][count[i]++] = b - 1;
      if (frac > 1.0 - kTol / kBin) cand[i][count[i]++] = b + 1;
    }
    for (int i0 = 0; i0 < count[0]; ++i0)
      for (int i1 = 0; i1 < count[1]; ++i1)
        for (int i2 = 0; i2 < count[2]; ++i2)
          for (int i3 = 0; i3 < count[3]; ++i3) {
            auto it = bins_.find(key(cand[0][i0], cand[1][i1], cand[2][i2], cand[3][i3]));
            if (it == bins_.end()) continue;
            for (int g : it->second) {
              const PlaneGroup& p = groups[g];
              if ((p.n - n).norm() <= kTol && std::abs(p.offset - offset) <= kTol * length_)
                return g;
            }
          }
    const int g = static_cast<int>(groups.size());
    groups.push_back({n, offset});
    bins_[key(cand[0][0], cand[1][0], cand[2][0], cand[3][0])].push_back(g);
    return g;
  }

 private:
  static constexpr double kBin = 1e-3, kTol = 1e-6;
  static std::uint64_t key(long long a, long long b, long long c, long long d) {
    std::uint64_t k = 1469598103934665603ull;
    for (long long x : {a, b, c, d}) k = (k ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
    return k;
  }
  double length_;
  std::unordered_map<std::uint64_t, std::vector<int>> bins_;
};

}  // namespace

PreparedWalls prepare_walls(const WallGeometry& walls, double length) {
  PreparedWalls out;
  out.dim = walls.dim;
  const bool three = walls.dim == 3;
  PlaneGrouper grouper(length);
  bool first = true;
  for (const WallFace& w : walls.faces) {
    const double size = three ? (w.b - w.a).cross(w.c - w.a).norm() : (w.b - w.a).norm();
    if (!(size > 1e-14 * length * length) || !(w.normal.norm() > 0.5)) continue;
    Face f{w.a, w.b, three ? w.c : w.b, w.normal.normalized(), 0.0, -1};
    f.offset = f.n.dot(f.a);
    f.group = grouper.find_or_add(f.n, f.offset, out.groups);
    for (const Vec3& p : {f.a, f.b, f.c}) {
      out.lo = first ? p : out.lo.cwiseMin(p);
      out.hi = first ? p : out.hi.cwiseMax(p);
      first = false;
    }
    out.faces.push_back(f);
  }
  // Rims: mesh borders, i.e. edges (2D: end points) used by one face only. A patch edge shared
  // with a face of another plane is no rim: that face is then within reach too. Corners are
  // welded on a 1e-7 length grid (exactly shared corners always weld; corners that differ by
  // round-off across a grid line do not, which only marks a false rim: conservative).
  const double weld = 1e-7 * length;
  std::map<std::array<long long, 3>, int> vertex_id;
  auto vid = [&](const Vec3& p) {
    const std::array<long long, 3> k{std::llround(p.x() / weld), std::llround(p.y() / weld),
                                     std::llround(p.z() / weld)};
    return vertex_id.try_emplace(k, static_cast<int>(vertex_id.size())).first->second;
  };
  // (vertex, vertex) -> count and one copy of the edge.
  std::map<std::array<int, 2>, std::pair<int, RimEdge>> edges;
  for (const Face& f : out.faces) {
    if (three) {
      const std::array<Vec3, 3> c{f.a, f.b, f.c};
      for (int e = 0; e < 3; ++e) {
        const Vec3& p = c[e];
        const Vec3& q = c[(e + 1) % 3];
        int i = vid(p), j = vid(q);
        if (i > j) std::swap(i, j);
        auto& slot = edges[{i, j}];
        slot.first += 1;
        slot.second = {p, q, f.group};
      }
    } else {
      for (const Vec3& p : {f.a, f.b}) {
        auto& slot = edges[{vid(p), -1}];
        slot.first += 1;
        slot.second = {p, p, f.group};
      }
    }
  }
  for (const auto& [k, v] : edges)
    if (v.first == 1) out.rims.push_back(v.second);
  return out;
}

Vec3 closest_point(const Face& f, const Vec3& p, int dim) {
  if (dim == 2) {
    const Vec3 e = f.b - f.a;
    const double t = std::clamp((p - f.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return f.a + t * e;
  }
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const Vec3 ab = f.b - f.a, ac = f.c - f.a, ap = p - f.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return f.a;
  const Vec3 bp = p - f.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return f.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return f.a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - f.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return f.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return f.a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return f.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (f.c - f.b);
  const double denom = 1.0 / (va + vb + vc);
  return f.a + ab * (vb * denom) + ac * (vc * denom);
}

double distance_to_rim(const RimEdge& e, const Vec3& p) {
  const Vec3 d = e.b - e.a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - e.a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (e.a + t * d)).norm();
}

Nearest nearest_face(const std::vector<Face>& faces, std::span<const int> candidates, const Vec3& p,
                     int dim) {
  constexpr double kTie = 1e-9;
  Nearest best;
  double best_d2 = std::numeric_limits<double>::infinity(), best_sep = -1.0;
  for (int i : candidates) {
    const Face& f = faces[i];
    const double s = f.n.dot(p) - f.offset;  // plane distance: a lower bound
    if (s * s > best_d2 * (1.0 + kTie)) continue;
    const Vec3 c = closest_point(f, p, dim);
    const Vec3 r = p - c;
    const double d2 = r.squaredNorm();
    const double sep = std::abs(r.dot(f.n));
    const bool tie = best.face >= 0 && std::abs(d2 - best_d2) <= kTie * best_d2;
    if ((!tie && d2 < best_d2) || (tie && sep > best_sep)) {
      best_d2 = d2;
      best_sep = sep;
      best.face = i;
      best.normal = f.n;
      best.distance = r.dot(f.n) >= 0.0 ? std::sqrt(d2) : -std::sqrt(d2);
    }
  }
  return best;
}

}  // namespace flotsam::semi_analytic
