#include "flotsam/frontier/openings.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {
namespace {

// In-plane axes for a unit normal.
void plane_axes(FrontierOpening& o) {
  const Vec3 helper = std::abs(o.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  o.u = o.normal.cross(helper).normalized();
  o.v = o.normal.cross(o.u);
}

void add_segment(FrontierOpening& o, const Vec3& a, const Vec3& b) {
  o.rim.push_back({(a - o.point).dot(o.u), (a - o.point).dot(o.v), (b - o.point).dot(o.u),
                   (b - o.point).dot(o.v)});
}

// A box's open top: the plane z = max, its outline the box's x-y rectangle (2D: its x-interval,
// as a rectangle of the box's own y extent widened so that y = 0 falls inside).
FrontierOpening open_top(const FrontierSpec& f, int index, int dim) {
  FrontierOpening o;
  o.frontier = index;
  o.point = Vec3(f.box->min.x(), f.box->min.y(), f.box->max.z());
  o.normal = Vec3::UnitZ();
  o.u = Vec3::UnitX(), o.v = Vec3::UnitY();
  const double y0 = dim == 2 ? -1.0 : f.box->min.y(), y1 = dim == 2 ? 1.0 : f.box->max.y();
  const double z = f.box->max.z();
  const Vec3 c[4] = {{f.box->min.x(), y0, z},
                     {f.box->max.x(), y0, z},
                     {f.box->max.x(), y1, z},
                     {f.box->min.x(), y1, z}};
  for (int k = 0; k < 4; ++k) add_segment(o, c[k], c[(k + 1) % 4]);
  return o;
}

// An open mesh's rim, which must lie in one plane; its normal points away from the surface's
// centroid (the side the opening faces).
std::optional<FrontierOpening> open_mesh(const FrontierSpec& f, int index, const TriangleMesh& mesh,
                                         const std::vector<std::pair<int, int>>& rim,
                                         std::vector<std::string>& notes) {
  FrontierOpening o;
  o.frontier = index;
  Vec3 centre = Vec3::Zero();
  for (const auto& [a, b] : rim) centre += 0.5 * (mesh.vertices[a] + mesh.vertices[b]);
  centre /= static_cast<double>(rim.size());
  // The rim's plane: the direction in which it is thinnest.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double size = 0.0;
  for (const auto& [a, b] : rim)
    for (int e : {a, b}) {
      const Vec3 d = mesh.vertices[e] - centre;
      scatter += d * d.transpose();
      size = std::max(size, d.norm());
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  o.normal = eig.eigenvectors().col(0).normalized();
  o.point = centre;
  double off_plane = 0.0;
  for (const auto& [a, b] : rim)
    for (int e : {a, b})
      off_plane = std::max(off_plane, std::abs((mesh.vertices[e] - centre).dot(o.normal)));
  if (off_plane > 1e-6 * std::max(size, 1.0)) {
    notes.push_back("frontier '" + f.name + "' is open, but its rim is not in one plane (" +
                    std::to_string(off_plane) +
                    " m off it): flotsam lets fluid out only through planar rims, so fluid "
                    "leaving over this one stops the run");
    return std::nullopt;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : mesh.vertices) mean += p;
  mean /= static_cast<double>(mesh.vertices.size());
  if ((centre - mean).dot(o.normal) < 0.0) o.normal = -o.normal;
  plane_axes(o);
  for (const auto& [a, b] : rim) add_segment(o, mesh.vertices[a], mesh.vertices[b]);
  return o;
}

}  // namespace

// Beyond the plane, and outside the outline by the even-odd rule (a ray along +u crosses the
// outline an even number of times).
bool FrontierOpening::left_through(const Vec3& p) const {
  if (!beyond(p)) return false;
  const Vec3 d = p - point;
  const double pu = d.dot(u), pv = d.dot(v);
  bool inside = false;
  for (const auto& [u0, v0, u1, v1] : rim) {
    if ((v0 > pv) == (v1 > pv)) continue;
    const double cross_u = u0 + (pv - v0) * (u1 - u0) / (v1 - v0);
    if (cross_u > pu) inside = !inside;
  }
  return !inside;
}

std::vector<FrontierOpening> frontier_openings(const Scene& scene,
                                               std::vector<std::string>& notes) {
  std::vector<FrontierOpening> out;
  for (int i = 0; i < static_cast<int>(scene.frontiers.size()); ++i) {
    const FrontierSpec& f = scene.frontiers[i];
    if (f.box && !f.mesh) {
      if (f.open_top) out.push_back(open_top(f, i, scene.dimensions));
      continue;
    }
    if (scene.dimensions == 2) continue;  // 2D meshes: not yet
    const TriangleMesh mesh = frontier_surface(f);
    const std::vector<std::pair<int, int>> rim = open_edges(mesh);
    if (rim.empty()) continue;
    if (auto o = open_mesh(f, i, mesh, rim, notes)) out.push_back(std::move(*o));
  }
  return out;
}

}  // namespace flotsam
