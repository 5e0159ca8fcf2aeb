// Body particles from meshes: closure of the vector areas, hydrostatic (Archimedes) forces, the
// shell's depth, and the areas and normals of face, edge and corner particles, on cubes, a 2D
// square, a rotated cube and an icosphere, where the answers are known or derived below.
#include "flotsam/body/body_particles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "flotsam/core/errors.hpp"
#include "flotsam/geometry/lattice_fill.hpp"

namespace flotsam {
namespace {

constexpr double kRho = 1000.0, kG = 9.81;
constexpr double kL = 0.05, kDx = 0.0025;  // L / dx = 20 cells a side
constexpr double kDepth = 0.005;           // 2h of the brief's layer-count case

TriangleMesh cube(double side, const Vec3& min = Vec3::Zero()) {
  return box_mesh(Box{min, min + Vec3::Constant(side)});
}

// A prism along y whose y = 0 cross-section is the square [0, side]^2 in x-z.
TriangleMesh square_prism(double side) {
  return box_mesh(Box{Vec3(0, -0.1, 0), Vec3(side, 0.1, side)});
}

TriangleMesh rotated_cube() {
  TriangleMesh m = cube(kL);
  Orientation o;
  o.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 6, Vec3(1, 2, 3).normalized()));
  place_mesh(m, 1.0, o, Vec3(0.3, -0.2, 0.1));
  return m;
}

// An icosahedron subdivided `levels` times, vertices pushed onto the sphere; outward.
TriangleMesh icosphere(double radius, int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      m.vertices.emplace_back(0, s, t * g);
      m.vertices.emplace_back(s, t * g, 0);
      m.vertices.emplace_back(t * g, 0, s);
    }
  const int n = static_cast<int>(m.vertices.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        auto edge = [&](int a, int b) {
          return std::abs((m.vertices[a] - m.vertices[b]).norm() - 2.0) < 1e-9;
        };
        if (!edge(i, j) || !edge(j, k) || !edge(k, i)) continue;
        const Vec3 c = m.vertices[i] + m.vertices[j] + m.vertices[k];
        const Vec3 nrm = (m.vertices[j] - m.vertices[i]).cross(m.vertices[k] - m.vertices[i]);
        m.triangles.emplace_back(i, nrm.dot(c) > 0 ? j : k, nrm.dot(c) > 0 ? k : j);
      }
  for (Vec3& v : m.vertices) v.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return middle[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const Eigen::Vector3i& t : m.triangles) {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.emplace_back(t[0], ab, ca);
      finer.emplace_back(ab, t[1], bc);
      finer.emplace_back(ca, bc, t[2]);
      finer.emplace_back(ab, bc, ca);
    }
    m.triangles = finer;
  }
  for (Vec3& v : m.vertices) v *= radius;
  return m;
}

double mesh_area(const TriangleMesh& m) {
  double a = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) a += m.area(t);
  return a;
}

double distance_to_mesh(const TriangleMesh& m, const Vec3& p) {
  double best = INFINITY;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    best = std::min(
        best,
        (closest_point_on_triangle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)) - p).norm());
  }
  return best;
}

// Hydrostatic pressure of a free surface at z = level, zero above it when dry_above.
double pressure(const Vec3& x, double level, bool dry_above) {
  const double p = kRho * kG * (level - x.z());
  return dry_above ? std::max(0.0, p) : p;
}

// Eq. (7): the pressure force on the body, p evaluated at each particle's surface point.
Vec3 particle_force(const BodyParticleSet& s, double level, bool dry_above = false) {
  Vec3 f = Vec3::Zero();
  for (std::size_t i = 0; i < s.surface_count(); ++i) {
    f += pressure(s.surface_point[i], level, dry_above) * s.area[i] * s.normal[i];
  }
  return f;
}

// The same integral over the samples themselves (midpoint rule on flat pieces).
Vec3 sample_force(const std::vector<SurfaceSample>& samples, double level) {
  Vec3 f = Vec3::Zero();
  for (const SurfaceSample& k : samples) {
    f += pressure(k.centroid, level, false) * k.area * k.inward_normal;
  }
  return f;
}

int find_particle(const BodyParticleSet& s, const Vec3& x) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((s.position[i] - x).norm() < 1e-9 * kDx) return static_cast<int>(i);
  }
  return -1;
}

// --- closure and coverage ----------------------------------------------------------------

TEST(BodyParticlesAreas, CubeVectorAreasCloseAndSamplesCoverTheMesh) {
  const TriangleMesh m = cube(kL, Vec3(0.1, -0.2, 0.3));
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 3);
  Vec3 sum = Vec3::Zero();
  double total = 0;
  for (std::size_t i = 0; i < s.surface_count(); ++i) {
    sum += s.area[i] * s.normal[i];
    total += s.area[i];
  }
  // Each triangle's pieces add up to its own vector area, and a closed mesh's vector areas
  // cancel: what is left is round-off over ~5e4 pieces (1e-16 each, relative).
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(sum[a] / total, 0.0, 1e-13) << "axis " << a;

  // Cut planes partition every triangle, so the pieces' areas sum to the mesh's (round-off).
  const std::vector<SurfaceSample> samples = sample_surface(m, kDx, 3);
  double sample_area = 0;
  for (const SurfaceSample& k : samples) sample_area += k.area;
  EXPECT_NEAR(sample_area / mesh_area(m), 1.0, 1e-12);

  // On a lattice-aligned cube each particle gets exactly the faces in its cell: 18^2 face
  // particles per face with dx^2, 18 per edge with sqrt 2 dx^2, 8 corners with sqrt 3 dx^2.
  const double expected = (6 * 18 * 18 + 12 * 18 * std::sqrt(2.0) + 8 * std::sqrt(3.0)) * kDx * kDx;
  EXPECT_NEAR(total / expected, 1.0, 1e-12);
  EXPECT_EQ(s.volume, kDx * kDx * kDx);
}

TEST(BodyParticlesAreas, SquareVectorAreasClose2D) {
  const TriangleMesh m = square_prism(kL);
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 2);
  Vec3 sum = Vec3::Zero();
  double total = 0;
  for (std::size_t i = 0; i < s.surface_count(); ++i) {
    sum += s.area[i] * s.normal[i];
    total += s.area[i];
    EXPECT_EQ(s.position[i].y(), 0.0);
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(sum[a] / total, 0.0, 1e-13);
  double length = 0;
  for (const SurfaceSample& k : sample_surface(m, kDx, 2)) length += k.area;
  EXPECT_NEAR(length / (4 * kL), 1.0, 1e-12);
  // 4 x 18 side particles with dx, 4 corners with sqrt 2 dx (per metre).
  EXPECT_NEAR(total / ((4 * 18 + 4 * std::sqrt(2.0)) * kDx), 1.0, 1e-12);
  EXPECT_EQ(s.volume, kDx * kDx);
  EXPECT_EQ(s.surface_count(), 4u * 19u);
}

// --- face, edge and corner particles ------------------------------------------------------

TEST(BodyParticlesAreas, FaceEdgeAndCornerParticles) {
  const TriangleMesh m = cube(kL);
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 3);
  const double h = 0.5 * kDx;
  // Face x = 0, cell (0, 9, 9): only that face's pieces, normal exactly +x (inward), area dx^2.
  const int face = find_particle(s, Vec3(h, 9.5 * kDx, 9.5 * kDx));
  ASSERT_GE(face, 0);
  EXPECT_EQ(s.normal[face], Vec3(1, 0, 0));
  EXPECT_NEAR(s.area[face] / (kDx * kDx), 1.0, 1e-12);
  EXPECT_NEAR(s.surface_point[face].x(), 0.0, 1e-15);
  // Edge x = 0, z = 0: dx^2 from each face, so S = dx^2 (1, 0, 1), |S| = sqrt 2 dx^2.
  const int edge = find_particle(s, Vec3(h, 9.5 * kDx, h));
  ASSERT_GE(edge, 0);
  EXPECT_LT((s.normal[edge] - Vec3(1, 0, 1).normalized()).norm(), 1e-12);
  EXPECT_NEAR(s.area[edge] / (std::sqrt(2.0) * kDx * kDx), 1.0, 1e-12);
  // Its surface point is the centroid of the two face pieces, (dx/4, y, dx/4).
  EXPECT_LT((s.surface_point[edge] - Vec3(0.25 * kDx, 9.5 * kDx, 0.25 * kDx)).norm(), 1e-15);
  // Corner at the max corner: three faces, normal -(1,1,1)/sqrt 3, |S| = sqrt 3 dx^2.
  const int corner = find_particle(s, Vec3::Constant(kL - h));
  ASSERT_GE(corner, 0);
  EXPECT_LT((s.normal[corner] + Vec3(1, 1, 1).normalized()).norm(), 1e-12);
  EXPECT_NEAR(s.area[corner] / (std::sqrt(3.0) * kDx * kDx), 1.0, 1e-12);
  // The second layer is interior (distance 1.5 dx > (sqrt 3 / 2) dx).
  const int second = find_particle(s, Vec3(3 * h, 9.5 * kDx, 9.5 * kDx));
  ASSERT_GE(second, 0);
  EXPECT_EQ(s.area[second], 0.0);
}

// --- Archimedes ---------------------------------------------------------------------------
//
// Over the samples, sum p(c_k) a_k n_k is the midpoint rule on flat pieces, exact for linear p:
// it must give rho g V z_hat to round-off. Per particle, p(surface_point) S_s is exact too when
// a particle's pieces share one normal (a flat patch). An edge or corner particle mixes pieces
// of different normals at different heights and makes an O(dx^3) error, derived here for the
// lattice-aligned cube (side L, n = L/dx):
//  - horizontal-edge particle: a side piece dx^2 at mid-cell height and a horizontal piece dx^2
//    at the face; the centroid sits dx/4 from the horizontal face, so the vertical force is off
//    by -rho g dx^3 / 4 (top and bottom alike); 8 edges x (n - 2) particles;
//  - corner: two side pieces and one horizontal, centroid dx/3 off: -rho g dx^3 / 3; 8 corners;
//  - vertical edges: both pieces at the same heights, exact. Horizontal errors cancel.
// Total: F_z = rho g V [1 - (dx/L)^2 (2 - (4/3) dx/L)], 0.48 % below rho g V for n = 20.
// In 2D (square): the 4 corners are off by -rho g dx^2 / 4 each: F_z = rho g L^2 [1 - (dx/L)^2].

TEST(BodyParticlesArchimedes, SubmergedCube) {
  const TriangleMesh m = cube(kL, Vec3(0.1, -0.2, 0.3));
  const double level = 1.0, weight = kRho * kG * kL * kL * kL;
  const Vec3 f_samples = sample_force(sample_surface(m, kDx, 3), level);
  EXPECT_LT((f_samples - weight * Vec3::UnitZ()).norm() / weight, 1e-9);
  const Vec3 f = particle_force(sample_body(m, kDx, kDepth, 3), level);
  const double r = kDx / kL;
  EXPECT_NEAR(f.z() / (weight * (1 - r * r * (2 - 4.0 / 3.0 * r))), 1.0, 1e-9);
  EXPECT_NEAR(f.x() / weight, 0.0, 1e-9);
  EXPECT_NEAR(f.y() / weight, 0.0, 1e-9);
  EXPECT_NEAR(f.z() / weight, 1.0, 0.01);  // the brief's 1 %
}

TEST(BodyParticlesArchimedes, SubmergedSquare2D) {
  const TriangleMesh m = square_prism(kL);
  const double level = 1.0, weight = kRho * kG * kL * kL;
  const Vec3 f_samples = sample_force(sample_surface(m, kDx, 2), level);
  EXPECT_LT((f_samples - weight * Vec3::UnitZ()).norm() / weight, 1e-9);
  const Vec3 f = particle_force(sample_body(m, kDx, kDepth, 2), level);
  const double r = kDx / kL;
  EXPECT_NEAR(f.z() / (weight * (1 - r * r)), 1.0, 1e-9);
  EXPECT_NEAR(f.x() / weight, 0.0, 1e-9);
}

TEST(BodyParticlesArchimedes, HalfSubmergedCube) {
  // Waterline at the centre z = L/2, a cell plane: each side particle is wholly wet or dry,
  // so only the bottom edges and corners err, as derived above: 4 edges x (n - 2) x dx^3 / 4
  // plus 4 x dx^3 / 3, i.e. F_z = rho g V/2 [1 - 2 (dx/L)^2 (1 - (2/3) dx/L)].
  const TriangleMesh m = cube(kL);
  const Vec3 f = particle_force(sample_body(m, kDx, kDepth, 3), 0.5 * kL, true);
  const double half = 0.5 * kRho * kG * kL * kL * kL, r = kDx / kL;
  EXPECT_NEAR(f.z() / (half * (1 - 2 * r * r * (1 - 2.0 / 3.0 * r))), 1.0, 1e-9);
  EXPECT_NEAR(f.z() / half, 1.0, 0.01);
  EXPECT_NEAR(f.x() / half, 0.0, 1e-9);
}

TEST(BodyParticlesArchimedes, RotatedCube) {
  // Samples: exact. Particles: the edge error of the aligned cube, 2 (dx/L)^2 = 0.5 %, changes
  // by an O(1) factor when the edges cross the cells obliquely; 1 % allows twice that.
  const TriangleMesh m = rotated_cube();
  const double level = 1.0, weight = kRho * kG * m.signed_volume();
  const Vec3 f_samples = sample_force(sample_surface(m, kDx, 3), level);
  EXPECT_LT((f_samples - weight * Vec3::UnitZ()).norm() / weight, 1e-9);
  const Vec3 f = particle_force(sample_body(m, kDx, kDepth, 3), level);
  EXPECT_LT((f - weight * Vec3::UnitZ()).norm() / weight, 0.01);
}

TEST(BodyParticlesArchimedes, Icosphere) {
  // Against the mesh's own volume. A curved surface turns the normal within every particle's
  // patch (by ~dx/R), which makes an error of order (dx/R)^2 = 0.4 %; 1 % bounds it.
  const TriangleMesh m = icosphere(0.03, 3);
  const double dx = 0.002, level = 1.0, weight = kRho * kG * m.signed_volume();
  const Vec3 f_samples = sample_force(sample_surface(m, dx, 3), level);
  EXPECT_LT((f_samples - weight * Vec3::UnitZ()).norm() / weight, 1e-9);
  const Vec3 f = particle_force(sample_body(m, dx, 2.6 * 2 * dx, 3), level);
  EXPECT_LT((f - weight * Vec3::UnitZ()).norm() / weight, 0.01);
}

// --- the shell ----------------------------------------------------------------------------

// Brute force: fill_mesh's points within `reach` of the surface.
std::vector<Vec3> brute_shell(const TriangleMesh& m, double dx, double reach, int dim) {
  std::vector<Vec3> kept;
  for (const Vec3& p : fill_mesh(m, dx, dim)) {
    double d = dim == 3 ? distance_to_mesh(m, p) : INFINITY;
    if (dim == 2) {
      for (const Segment& s : cross_section_y0(m)) {
        d = std::min(d, (closest_point_on_segment(p, s.a, s.b) - p).norm());
      }
    }
    if (d <= reach) kept.push_back(p);
  }
  return kept;
}

// Same lattice points: compared by lattice index, and positions to round-off (the two fills may
// contract a + (i + 1/2) dx into a fused multiply-add differently: 1 ulp).
void expect_same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double dx) {
  ASSERT_FALSE(b.empty());
  Vec3 origin = b.front();
  for (const Vec3& p : b) origin = origin.cwiseMin(p);
  auto index = [&](const std::vector<Vec3>& points) {
    std::map<std::array<long, 3>, Vec3> by_index;
    for (const Vec3& p : points) {
      std::array<long, 3> c;
      for (int k = 0; k < 3; ++k) c[k] = std::lround((p[k] - origin[k]) / dx);
      by_index[c] = p;
    }
    return by_index;
  };
  const auto ia = index(a), ib = index(b);
  ASSERT_EQ(ia.size(), a.size());
  ASSERT_EQ(ia.size(), ib.size());
  for (auto x = ia.begin(), y = ib.begin(); x != ia.end(); ++x, ++y) {
    ASSERT_EQ(x->first, y->first);
    EXPECT_LT((x->second - y->second).norm(), 1e-12 * dx);
  }
}

TEST(BodyParticlesShell, CubeLayersReachTheDepth) {
  // Layers at (m + 1/2) dx from the faces; depth + dx = 3 dx keeps m = 0, 1, 2 (2.5 dx) and
  // drops m = 3 (3.5 dx): 20^3 - 14^3 particles, 20^3 - 18^3 of them on the surface.
  const TriangleMesh m = cube(kL, Vec3(0.1, -0.2, 0.3));
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 3);
  EXPECT_EQ(s.size(), 8000u - 2744u);
  EXPECT_EQ(s.surface_count(), 8000u - 5832u);
  expect_same_points(s.position, brute_shell(m, kDx, kDepth + kDx, 3), kDx);
  // 2D: 20^2 - 14^2.
  const BodyParticleSet s2 = sample_body(square_prism(kL), kDx, kDepth, 2);
  EXPECT_EQ(s2.size(), 400u - 196u);
}

TEST(BodyParticlesShell, SmallCubeIsFilledEntirely) {
  // Side 4 dx < 2 depth: the deepest particle is 1.5 dx under the surface.
  const TriangleMesh m = cube(4 * kDx);
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 3);
  EXPECT_EQ(s.size(), 64u);
  EXPECT_EQ(s.surface_count(), 64u - 8u);
  EXPECT_EQ(sample_body(square_prism(4 * kDx), kDx, kDepth, 2).size(), 16u);
}

TEST(BodyParticlesShell, RotatedCubeAndSphereMatchTheLatticeFill) {
  // Same points as fill_mesh (winding number) cut at depth + dx, found without it.
  const TriangleMesh rc = rotated_cube();
  const BodyParticleSet s = sample_body(rc, kDx, kDepth, 3);
  expect_same_points(s.position, brute_shell(rc, kDx, kDepth + kDx, 3), kDx);
  for (const Vec3& p : s.position) EXPECT_TRUE(contains(rc, p));

  const TriangleMesh sphere = icosphere(0.03, 2);
  const double dx = 0.002, depth = 0.0052;
  const BodyParticleSet ss = sample_body(sphere, dx, depth, 3);
  expect_same_points(ss.position, brute_shell(sphere, dx, depth + dx, 3), dx);
}

TEST(BodyParticlesShell, InteriorParticlesCopyTheNearestSurfaceParticle) {
  const TriangleMesh m = rotated_cube();
  const BodyParticleSet s = sample_body(m, kDx, kDepth, 3);
  const std::size_t n_surface = s.surface_count();
  ASSERT_GT(n_surface, 0u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool surface = i < n_surface;
    EXPECT_EQ(s.area[i] > 0, surface);  // surface particles come first
    EXPECT_NEAR(s.normal[i].norm(), 1.0, 1e-12);
    if (surface) {
      EXPECT_EQ(s.proxy[i], static_cast<int>(i));
      // A surface particle's cell touches the mesh; its normal points into the solid.
      EXPECT_LT(distance_to_mesh(m, s.position[i]), 0.5 * std::sqrt(3.0) * kDx);
      continue;
    }
    const int p = s.proxy[i];
    ASSERT_GE(p, 0);
    ASSERT_LT(p, static_cast<int>(n_surface));
    EXPECT_EQ(s.normal[i], s.normal[p]);
    EXPECT_EQ(s.surface_point[i], s.surface_point[p]);
    double nearest = INFINITY;
    for (std::size_t j = 0; j < n_surface; ++j) {
      nearest = std::min(nearest, (s.position[j] - s.position[i]).norm());
    }
    EXPECT_EQ((s.position[p] - s.position[i]).norm(), nearest);
  }
}

// --- input errors -------------------------------------------------------------------------

TEST(BodyParticlesInput, TooThinBodyIsAnInputError) {
  // A plate 1 mm thick holds no lattice point at dx_s = 2.5 mm (the first sits 1.25 mm in).
  const TriangleMesh plate = box_mesh(Box{Vec3::Zero(), Vec3(0.05, 0.05, 0.001)});
  try {
    sample_body(plate, kDx, kDepth, 3);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("0.0025"), std::string::npos) << what;
    EXPECT_NE(what.find("0.001"), std::string::npos) << what;
    EXPECT_NE(what.find("body_dx_ratio"), std::string::npos) << what;
  }
  const TriangleMesh strip = box_mesh(Box{Vec3(0, -0.1, 0), Vec3(0.05, 0.1, 0.001)});
  EXPECT_THROW(sample_body(strip, kDx, kDepth, 2), InputError);
  EXPECT_THROW(sample_body(cube(kL), 0.0, kDepth, 3), InputError);
}

}  // namespace
}  // namespace flotsam
