// Mass properties by signed simplices (the divergence theorem in its simplest discrete form).
//
// 3D: a closed surface S = sum of triangles (a, b, c) bounds V; for a reference point o, V is the
// signed sum of the tetrahedra (o, a, b, c): every point of space outside V is covered by as many
// positive as negative tetrahedra, every point inside by one more positive one. So any integral
// over V is the signed sum of that integral over the tetrahedra, and for a simplex with one vertex
// at the origin and the others at v_1..v_n (n = 2 or 3) the moments are closed forms:
//   int 1 dV     = det / n!                                  (det = det[v_1 .. v_n])
//   int x dV     = vol * s / (n + 1)                         (s = v_1 + ... + v_n)
//   int x x^T dV = vol / ((n + 1)(n + 2)) * (sum_k v_k v_k^T + s s^T)
// (the last from the Dirichlet integral int l_i l_j = vol (1 + delta_ij) / ((n+1)(n+2)) over the
// barycentric coordinates l, applied to x = sum_k l_k v_k with the vertex at the origin dropping
// out). The same integrals as in Eberly, "Polyhedral Mass Properties", and Tonon (2004, explicit
// tetrahedron inertia formulas), here derived and written in the covariance form.
//
// Precision: o is the bounding-box centre, so the vertices' coordinates relative to o are of the
// body's size even far from the origin; the second moment is then moved to the centroid by the
// parallel-axis theorem C_c = C_o - V d d^T (d = centroid - o, small), and the inertia tensor is
// I = tr(C_c) Id - C_c.
#include "flotsam/geometry/mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <unordered_map>

#include "flotsam/core/errors.hpp"

namespace flotsam {

namespace {

// Below this fraction of the bounding-box diagonal (squared or cubed) an area or volume is zero,
// as in triangle_mesh.cpp.
constexpr double kRelativeZero = 1e-12;
// Segment endpoints closer than this fraction of the diagonal are one point (round-off of a cut).
constexpr double kWeldTolerance = 1e-9;

// I = int (r^2 Id - r r^T) dV from the second moment C = int r r^T dV.
Mat3 inertia_from_second_moment(const Mat3& second_moment) {
  return second_moment.trace() * Mat3::Identity() - second_moment;
}

// The moments summed about a reference point, and what follows from them.
struct Moments {
  double volume = 0.0;
  Vec3 first = Vec3::Zero();   // int (x - o) dV
  Mat3 second = Mat3::Zero();  // int (x - o)(x - o)^T dV
};

VolumeProperties about_centroid(const Moments& m, const Vec3& reference) {
  VolumeProperties p;
  p.volume = m.volume;
  const Vec3 d = m.first / m.volume;  // centroid - o; exact for either sign of the volume
  p.centroid = reference + d;
  p.inertia = inertia_from_second_moment(m.second - m.volume * d * d.transpose());
  return p;
}

std::string describe(const MeshCheck& c) {
  return std::to_string(c.open_edges) + " open, " + std::to_string(c.non_manifold_edges) +
         " non-manifold and " + std::to_string(c.inconsistent_edges) +
         " inconsistently oriented edges";
}

// Every endpoint, after joining round-off, must start as many segments as it ends: then the
// segments form closed loops, each run one way, and Green's sum does not depend on the reference.
void require_closed_loops(const std::vector<Segment>& polygon, double diagonal) {
  std::vector<Vec3> ends;
  ends.reserve(2 * polygon.size());
  for (const Segment& s : polygon) {
    ends.emplace_back(s.a.x(), 0.0, s.a.z());
    ends.emplace_back(s.b.x(), 0.0, s.b.z());
  }
  const std::vector<int> id = weld_points(ends, kWeldTolerance * diagonal);
  std::unordered_map<int, int> starts_minus_ends;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    ++starts_minus_ends[id[2 * i]];
    --starts_minus_ends[id[2 * i + 1]];
  }
  for (const auto& [point, balance] : starts_minus_ends) {
    if (balance == 0) continue;
    const Vec3& p = ends[point];
    throw InputError("area_properties: the " + std::to_string(polygon.size()) +
                     " segments do not form closed loops run one way: at (x, z) = (" +
                     std::to_string(p.x()) + ", " + std::to_string(p.z()) + ") " +
                     std::to_string(std::abs(balance)) + " more segment(s) " +
                     (balance > 0 ? "start than end" : "end than start"));
  }
}

}  // namespace

VolumeProperties volume_properties(const TriangleMesh& mesh) {
  const MeshCheck check = check_mesh(mesh);
  if (!check.closed() || !check.consistently_oriented()) {
    throw InputError("volume_properties: the mesh of " + std::to_string(mesh.triangles.size()) +
                     " triangles is not a closed, consistently oriented surface (" +
                     describe(check) + ")");
  }
  const Box bounds = mesh.bounds();
  const Vec3 o = 0.5 * (bounds.min + bounds.max);
  Moments m;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Vec3 a = mesh.corner(t, 0) - o, b = mesh.corner(t, 1) - o, c = mesh.corner(t, 2) - o;
    const double vol = a.dot(b.cross(c)) / 6.0;  // signed: > 0 when (a, b, c) faces away from o
    const Vec3 s = a + b + c;
    m.volume += vol;
    m.first += vol / 4.0 * s;
    m.second += vol / 20.0 *
                (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const double diagonal = (bounds.max - bounds.min).norm();
  if (!(std::abs(m.volume) > kRelativeZero * diagonal * diagonal * diagonal)) {
    throw InputError("volume_properties: the closed mesh of " +
                     std::to_string(mesh.triangles.size()) + " triangles encloses no volume (" +
                     std::to_string(m.volume) + " m^3)");
  }
  return about_centroid(m, o);
}

VolumeProperties area_properties(const std::vector<Segment>& polygon) {
  if (polygon.empty()) throw InputError("area_properties: no segments");
  // Bounding box of the endpoints in x-z; its centre is the reference point.
  Vec3 lo(polygon.front().a.x(), 0.0, polygon.front().a.z()), hi = lo;
  for (const Segment& s : polygon) {
    for (const Vec3& p : {s.a, s.b}) {
      const Vec3 q(p.x(), 0.0, p.z());
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  const double diagonal = (hi - lo).norm();
  require_closed_loops(polygon, diagonal);

  // Triangles (o, a, b) in the plane with coordinates u = (x, z) - o; det = u_a x u_b (the 2D
  // cross product, x first), > 0 when a -> b runs counter-clockwise about o with x right and z up.
  const Vec3 o = 0.5 * (lo + hi);
  Moments m;  // in x-z, kept in Vec3/Mat3 with y = 0
  for (const Segment& seg : polygon) {
    const Vec3 a(seg.a.x() - o.x(), 0.0, seg.a.z() - o.z());
    const Vec3 b(seg.b.x() - o.x(), 0.0, seg.b.z() - o.z());
    const double area = 0.5 * (a.x() * b.z() - a.z() * b.x());
    const Vec3 s = a + b;
    m.volume += area;
    m.first += area / 3.0 * s;
    m.second += area / 12.0 * (a * a.transpose() + b * b.transpose() + s * s.transpose());
  }
  if (!(std::abs(m.volume) > kRelativeZero * diagonal * diagonal)) {
    throw InputError("area_properties: the " + std::to_string(polygon.size()) +
                     " segments enclose no area (" + std::to_string(m.volume) + " m^2)");
  }
  // With y = 0 throughout, tr(C) Id - C gives exactly the per-metre prism values of the header:
  // Ixx = Czz, Iyy = Cxx + Czz, Izz = Cxx, Ixz = -Cxz, and zero y couplings.
  VolumeProperties p = about_centroid(m, o);
  p.centroid.y() = 0.0;
  return p;
}

PrincipalFrame principal_frame(const Mat3& inertia) {
  const Mat3 symmetric = 0.5 * (inertia + inertia.transpose());
  // The iterative (QR) solver rather than computeDirect: Eigen documents the closed-form 3x3
  // path as less accurate, and bodies of revolution have (nearly) equal moments.
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(symmetric);
  if (solver.info() != Eigen::Success) {
    throw InputError("principal_frame: no eigen-decomposition of the inertia tensor (not finite?)");
  }
  PrincipalFrame frame;
  frame.moments = solver.eigenvalues();  // ascending, as Eigen returns them
  frame.axes = solver.eigenvectors();
  // An orthonormal eigenbasis can come out left-handed; flipping one direction keeps it an
  // eigenbasis and makes it a rotation.
  if (frame.axes.determinant() < 0.0) frame.axes.col(2) = -frame.axes.col(2);
  return frame;
}

}  // namespace flotsam
