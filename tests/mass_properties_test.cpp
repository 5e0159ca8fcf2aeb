// Mass properties of closed meshes and polygons against closed forms derived by hand: boxes,
// a right-triangular prism, a concave L prism (as two boxes), the regular icosahedron and the
// sphere its refinements converge to; principal frames of rotated boxes.
//
// Tolerances. The method is exact for flat-faced bodies, so what is left is round-off: each term
// is a product of a few coordinates of the body's size (relative error ~1e-16) and the sums have
// at most a few thousand terms, so 1e-12 relative to the size of the quantity (|V|, the diagonal,
// the tensor's norm) leaves orders of magnitude of margin while catching any wrong coefficient.
#include "flotsam/geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <utility>

#include "flotsam/core/errors.hpp"

namespace flotsam {
namespace {

constexpr double kRoundOff = 1e-12;  // relative; see the top of the file

// |actual - expected| <= tol * scale, element by element, with one scale for the whole tensor
// (an off-diagonal zero has no size of its own).
void expect_near(const Mat3& actual, const Mat3& expected, double scale, const char* what) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(actual(i, j), expected(i, j), kRoundOff * scale)
          << what << " (" << i << ", " << j << ")\nactual\n"
          << actual << "\nexpected\n"
          << expected;
    }
  }
}

void expect_near(const Vec3& actual, const Vec3& expected, double scale, const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual[i], expected[i], kRoundOff * scale)
        << what << " [" << i << "] actual " << actual.transpose() << " expected "
        << expected.transpose();
  }
}

void expect_same(const VolumeProperties& actual, const VolumeProperties& expected, double length) {
  const double v = std::abs(expected.volume);
  EXPECT_NEAR(actual.volume, expected.volume, kRoundOff * v);
  expect_near(actual.centroid, expected.centroid, length, "centroid");
  expect_near(actual.inertia, expected.inertia, expected.inertia.norm(), "inertia");
}

// Solid box of sides d about its centre, unit density: I_xx = V (d_y^2 + d_z^2) / 12, etc.
VolumeProperties box_analytic(const Vec3& min, const Vec3& max) {
  const Vec3 d = max - min;
  VolumeProperties p;
  p.volume = d.prod();
  p.centroid = 0.5 * (min + max);
  const Vec3 d2 = d.cwiseProduct(d);
  p.inertia =
      (p.volume / 12.0 * Vec3(d2.y() + d2.z(), d2.x() + d2.z(), d2.x() + d2.y())).asDiagonal();
  return p;
}

// Several bodies as one: masses add, the centroid is the mass-weighted mean, and each inertia is
// carried to the common centroid by the parallel-axis theorem I + m (|r|^2 Id - r r^T).
VolumeProperties composite(const std::vector<VolumeProperties>& parts) {
  VolumeProperties total;
  for (const VolumeProperties& p : parts) {
    total.volume += p.volume;
    total.centroid += p.volume * p.centroid;
  }
  total.centroid /= total.volume;
  for (const VolumeProperties& p : parts) {
    const Vec3 r = p.centroid - total.centroid;
    total.inertia +=
        p.inertia + p.volume * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  return total;
}

// A prism: the polygon `outline` (x, z), counter-clockwise with x right and z up, extruded over
// y in [y0, y1]; `cap` triangulates the outline (index triples, counter-clockwise too).
// Orientation: seen with x right and z up the viewer looks along +y, so a counter-clockwise
// (x, z) triangle has its right-hand normal along -y: the y0 cap keeps the outline's order and
// the y1 cap reverses it. A side quad over edge p -> q faces y_hat x (q - p) (outward) when run
// (p, y0), (p, y1), (q, y1), (q, y0).
TriangleMesh prism(const std::vector<std::array<double, 2>>& outline,
                   const std::vector<Eigen::Vector3i>& cap, double y0, double y1) {
  TriangleMesh m;
  const int n = static_cast<int>(outline.size());
  for (double y : {y0, y1}) {
    for (const auto& [x, z] : outline) m.vertices.emplace_back(x, y, z);
  }
  for (const Eigen::Vector3i& t : cap) {
    m.triangles.emplace_back(t[0], t[1], t[2]);
    m.triangles.emplace_back(n + t[0], n + t[2], n + t[1]);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.emplace_back(i, n + i, n + j);
    m.triangles.emplace_back(i, n + j, j);
  }
  return m;
}

std::vector<Segment> polygon(const std::vector<std::array<double, 2>>& outline) {
  std::vector<Segment> segments;
  const int n = static_cast<int>(outline.size());
  for (int i = 0; i < n; ++i) {
    const auto& [ax, az] = outline[i];
    const auto& [bx, bz] = outline[(i + 1) % n];
    const Vec3 a(ax, 0, az), b(bx, 0, bz);
    segments.push_back({a, b, Vec3::UnitY().cross(b - a).normalized()});
  }
  return segments;
}

// The test's own meshes must be what they claim, or a failure would blame the wrong code.
void expect_closed_outward(const TriangleMesh& m) {
  const MeshCheck c = check_mesh(m);
  ASSERT_TRUE(c.closed());
  ASSERT_TRUE(c.consistently_oriented());
  ASSERT_GT(m.signed_volume(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Boxes

TEST(MassPropertiesBox, NonCubicAwayFromOrigin) {
  // Dyadic coordinates: every vertex is exact, so the only error is the sums' round-off.
  for (const auto& [min, max] :
       {std::pair{Vec3(0, 0, 0), Vec3(1, 1, 1)}, std::pair{Vec3(1, -1, 0.5), Vec3(3, 0, 2)},
        std::pair{Vec3(-0.25, 2, 7), Vec3(0.5, 6, 7.125)},
        std::pair{Vec3(1000.5, -2000, 500), Vec3(1001.75, -1997, 500.5)}}) {
    const TriangleMesh m = box_mesh(Box{min, max});
    expect_same(volume_properties(m), box_analytic(min, max), (max - min).norm());
  }
}

TEST(MassPropertiesBox, RotatedByQuaternion) {
  // A body turned by R: I' = R I R^T about the (moved) centroid; the volume is unchanged.
  const Vec3 min(0, 0, 0), max(1, 2, 3);
  const Vec3 position(3, -2, 5);
  for (const Eigen::Quaterniond& q :
       {Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(),
        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec3(1, 1, 1).normalized())),
        Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()))}) {
    TriangleMesh m = box_mesh(Box{min, max});
    place_mesh(m, 1.0, Orientation{q}, position);
    VolumeProperties expected = box_analytic(min, max);
    const Mat3 R = q.toRotationMatrix();
    expected.inertia = R * expected.inertia * R.transpose();
    expected.centroid = position;
    expect_same(volume_properties(m), expected, (max - min).norm());
  }
}

TEST(MassPropertiesBox, InsideOutGivesNegativeVolumeSameCentroidNegatedInertia) {
  TriangleMesh m = box_mesh(Box{Vec3(1, -1, 0.5), Vec3(3, 0, 2)});
  const VolumeProperties outward = volume_properties(m);
  for (Eigen::Vector3i& t : m.triangles) std::swap(t[1], t[2]);
  const VolumeProperties inside_out = volume_properties(m);
  VolumeProperties expected = outward;
  expected.volume = -outward.volume;
  expected.inertia = -outward.inertia;
  expect_same(inside_out, expected, 2.0);
  EXPECT_LT(inside_out.volume, 0.0);
}

TEST(MassPropertiesBox, OpenOrFlatMeshIsAnInputError) {
  EXPECT_THROW(volume_properties(box_mesh(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, true)), InputError);
  // Two faces back to back: closed and consistently oriented, but enclosing nothing.
  TriangleMesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  flat.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 1)};
  EXPECT_THROW(volume_properties(flat), InputError);
}

// ---------------------------------------------------------------------------------------------
// Prisms, by hand

// Right triangle with legs p along x and q along z from the corner (x0, z0), extruded over
// y in [y0, y1] (length L). Hand integration over the triangle {x, z >= 0, x/p + z/q <= 1}:
//   A = p q / 2; centroid (p/3, q/3);
//   int x^2 dA = p^3 q / 12  -> about the centroid p^3 q/12 - A p^2/9  = p^3 q / 36;
//   int z^2 dA = p q^3 / 12  -> about the centroid                      = p q^3 / 36;
//   int x z dA = p^2 q^2 / 24 -> about the centroid p^2q^2/24 - A pq/9  = -p^2 q^2 / 72;
// and along y, int y^2 dy about the middle = L^3 / 12. Hence, per unit density,
//   Ixx = L pq^3/36 + A L^3/12, Iyy = L (p^3 q + p q^3)/36, Izz = L p^3 q/36 + A L^3/12,
//   Ixz = -L int xz = +L p^2 q^2 / 72, Ixy = Iyz = 0 (each section is symmetric in y about the
//   middle).
struct RightTriangle {
  double p = 2.0, q = 3.0, x0 = 1.0, z0 = -0.5;
  std::vector<std::array<double, 2>> outline() const {
    return {{x0, z0}, {x0 + p, z0}, {x0, z0 + q}};
  }
  // Per metre of length (2D) when L = 1 and the y terms are left out.
  VolumeProperties per_metre() const {
    VolumeProperties e;
    e.volume = p * q / 2;
    e.centroid = Vec3(x0 + p / 3, 0, z0 + q / 3);
    e.inertia << p * q * q * q / 36, 0, p * p * q * q / 72,  //
        0, (p * p * p * q + p * q * q * q) / 36, 0,          //
        p * p * q * q / 72, 0, p * p * p * q / 36;
    return e;
  }
  VolumeProperties prism(double y0, double y1) const {
    const double L = y1 - y0;
    VolumeProperties e = per_metre();
    e.volume *= L;
    e.inertia *= L;
    e.inertia(0, 0) += e.volume * L * L / 12;
    e.inertia(2, 2) += e.volume * L * L / 12;
    e.centroid.y() = 0.5 * (y0 + y1);
    return e;
  }
};

TEST(MassPropertiesPrism, RightTriangularPrism) {
  const RightTriangle tri;
  const TriangleMesh m = prism(tri.outline(), {Eigen::Vector3i(0, 1, 2)}, -0.5, 1.0);
  expect_closed_outward(m);
  expect_same(volume_properties(m), tri.prism(-0.5, 1.0), 4.0);
}

// The concave L (x, z): [0, 3] x [0, 1] joined with [0, 1] x [1, 2.5], shifted by (x0, z0).
// Fanned from the reflex corner (1, 1) the four cap triangles all lie inside the L.
struct LShape {
  double x0 = -1.5, z0 = 0.25;
  std::vector<std::array<double, 2>> outline() const {
    return {{x0, z0},         {x0 + 3, z0},       {x0 + 3, z0 + 1},
            {x0 + 1, z0 + 1}, {x0 + 1, z0 + 2.5}, {x0, z0 + 2.5}};
  }
  std::vector<Eigen::Vector3i> cap() const {
    return {Eigen::Vector3i(3, 4, 5), Eigen::Vector3i(3, 5, 0), Eigen::Vector3i(3, 0, 1),
            Eigen::Vector3i(3, 1, 2)};
  }
  // As two boxes combined by the parallel-axis theorem.
  VolumeProperties prism(double y0, double y1) const {
    return composite({box_analytic(Vec3(x0, y0, z0), Vec3(x0 + 3, y1, z0 + 1)),
                      box_analytic(Vec3(x0, y0, z0 + 1), Vec3(x0 + 1, y1, z0 + 2.5))});
  }
};

TEST(MassPropertiesPrism, ConcaveLShapedPrism) {
  const LShape l;
  const TriangleMesh m = prism(l.outline(), l.cap(), -1.0, 0.75);
  expect_closed_outward(m);
  const VolumeProperties expected = l.prism(-1.0, 0.75);
  EXPECT_NEAR(expected.volume, 4.5 * 1.75, 1e-15);  // the composite itself: (3 + 1.5) * L
  expect_same(volume_properties(m), expected, 4.0);
}

// ---------------------------------------------------------------------------------------------
// Icosahedron and icospheres

// Regular icosahedron with circumradius 1: the 12 vertices are the cyclic permutations of
// (0, +-1, +-phi), normalised; the 20 faces are the triples at mutual distance = edge.
TriangleMesh icosahedron() {
  const double phi = std::numbers::phi;
  TriangleMesh m;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-phi, phi}) {
      m.vertices.push_back(Vec3(0, s, t).normalized());
      m.vertices.push_back(Vec3(s, t, 0).normalized());
      m.vertices.push_back(Vec3(t, 0, s).normalized());
    }
  }
  // (0, 1, phi) to (0, -1, phi) is an edge: length 2 before normalising by sqrt(1 + phi^2).
  const double edge = 2.0 / std::sqrt(1.0 + phi * phi);
  auto adjacent = [&](int i, int j) {
    return std::abs((m.vertices[i] - m.vertices[j]).norm() - edge) < 1e-9;
  };
  for (int i = 0; i < 12; ++i) {
    for (int j = i + 1; j < 12; ++j) {
      for (int k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const Vec3 &a = m.vertices[i], &b = m.vertices[j], &c = m.vertices[k];
        if ((b - a).cross(c - a).dot(a) > 0) {
          m.triangles.emplace_back(i, j, k);
        } else {
          m.triangles.emplace_back(i, k, j);
        }
      }
    }
  }
  return m;
}

// Each triangle into four through its edge midpoints pushed out to the unit sphere (shared
// midpoints made once, so the mesh stays closed). Keeps the icosahedral symmetry.
TriangleMesh subdivide(const TriangleMesh& coarse) {
  TriangleMesh fine;
  fine.vertices = coarse.vertices;
  std::map<std::pair<int, int>, int> midpoint;
  auto middle = [&](int i, int j) {
    const std::pair<int, int> key = std::minmax(i, j);
    const auto found = midpoint.find(key);
    if (found != midpoint.end()) return found->second;
    fine.vertices.push_back((fine.vertices[i] + fine.vertices[j]).normalized());
    const int id = static_cast<int>(fine.vertices.size()) - 1;
    midpoint[key] = id;
    return id;
  };
  for (const Eigen::Vector3i& t : coarse.triangles) {
    const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
    fine.triangles.emplace_back(t[0], ab, ca);
    fine.triangles.emplace_back(ab, t[1], bc);
    fine.triangles.emplace_back(ca, bc, t[2]);
    fine.triangles.emplace_back(ab, bc, ca);
  }
  return fine;
}

TEST(MassPropertiesSphere, RegularIcosahedronExact) {
  // Edge s = 4 / sqrt(10 + 2 sqrt 5) for circumradius 1; V = (5/12)(3 + sqrt 5) s^3 and, for the
  // solid of mass m, the isotropic I = (phi^2 / 10) m s^2 (standard closed forms).
  const TriangleMesh m = icosahedron();
  ASSERT_EQ(m.triangles.size(), 20u);
  expect_closed_outward(m);
  const double s = 4.0 / std::sqrt(10.0 + 2.0 * std::sqrt(5.0));
  const double phi = std::numbers::phi;
  VolumeProperties expected;
  expected.volume = 5.0 / 12.0 * (3.0 + std::sqrt(5.0)) * s * s * s;
  expected.inertia = phi * phi / 10.0 * expected.volume * s * s * Mat3::Identity();
  expect_same(volume_properties(m), expected, 2.0);
}

TEST(MassPropertiesSphere, IcosphereConvergesWithinChordBound) {
  // Unit sphere: V = 4 pi / 3 and I = (2/5) V = 8 pi / 15 (isotropic).
  const double sphere_volume = 4.0 * std::numbers::pi / 3.0;
  const double sphere_inertia = 8.0 * std::numbers::pi / 15.0;
  TriangleMesh m = icosahedron();
  double previous_volume_error = 0.0, previous_inertia_error = 0.0;
  for (int level = 0; level <= 4; ++level) {
    if (level > 0) m = subdivide(m);
    expect_closed_outward(m);
    const VolumeProperties p = volume_properties(m);

    // The polyhedron's own exact volume by another route: the pyramids from the centre over each
    // face, V = sum A_f h_f / 3 (h_f the face plane's distance from the centre).
    double pyramids = 0.0, h_min = 1.0;
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
      const double h = m.normal(t).dot(m.corner(t, 0));
      pyramids += m.area(t) * h / 3.0;
      h_min = std::min(h_min, h);
    }
    EXPECT_NEAR(p.volume, pyramids, kRoundOff * pyramids) << "level " << level;

    // Icosahedral symmetry leaves only isotropic rank-2 tensors: I = lambda Id about the centre.
    const double lambda = p.inertia.trace() / 3.0;
    expect_near(p.inertia, lambda * Mat3::Identity(), lambda, "isotropy");
    expect_near(p.centroid, Vec3::Zero(), 1.0, "centroid");

    // Chord bound: every vertex is on the unit sphere and each ray from the centre crosses one
    // face, at a distance between h_f (the plane's) and 1 (a chord stays inside the ball). So
    // ball(h_min) c polyhedron c ball(1), and V and lambda = (2/3) int r^2 dV lie between the
    // balls' values: (4 pi/3) h^3 and (8 pi/15) h^5.
    EXPECT_LE(p.volume, sphere_volume);
    EXPECT_GE(p.volume, sphere_volume * std::pow(h_min, 3));
    EXPECT_LE(lambda, sphere_inertia);
    EXPECT_GE(lambda, sphere_inertia * std::pow(h_min, 5));

    // The gap is O(sagitta) = O(edge^2) and every level halves the edges, so the errors fall at
    // every level, and by a factor 4 (1 + O(edge^2)) once the edges are short: from level 3
    // (edge ~ 0.13, 4 edge^2 ~ 0.07) within 0.15 of 4. The first levels are far from that regime
    // (the icosahedron's edge is ~1), so there only a fall is asserted.
    const double volume_error = sphere_volume - p.volume;
    const double inertia_error = sphere_inertia - lambda;
    if (level > 0) {
      EXPECT_LT(volume_error, previous_volume_error / 2.5) << "level " << level;
      EXPECT_LT(inertia_error, previous_inertia_error / 2.5) << "level " << level;
    }
    if (level >= 3) {
      EXPECT_NEAR(previous_volume_error / volume_error, 4.0, 0.15) << "level " << level;
      EXPECT_NEAR(previous_inertia_error / inertia_error, 4.0, 0.15) << "level " << level;
    }
    previous_volume_error = volume_error;
    previous_inertia_error = inertia_error;
  }
}

// ---------------------------------------------------------------------------------------------
// 2D cross-sections

VolumeProperties rectangle_per_metre(double x0, double z0, double x1, double z1) {
  // Per metre: A = w h, Ixx = int z^2 = w h^3 / 12, Izz = int x^2 = w^3 h / 12, and
  // Iyy = the polar moment A (w^2 + h^2) / 12.
  const double w = x1 - x0, h = z1 - z0;
  VolumeProperties e;
  e.volume = w * h;
  e.centroid = Vec3(0.5 * (x0 + x1), 0, 0.5 * (z0 + z1));
  e.inertia =
      Vec3(w * h * h * h / 12, w * h * (w * w + h * h) / 12, w * w * w * h / 12).asDiagonal();
  return e;
}

TEST(MassPropertiesSection, Rectangle) {
  for (const auto& [x0, z0] : {std::pair{-0.75, 0.5}, std::pair{1000.25, -500.5}}) {
    const Box box{Vec3(x0, -1, z0), Vec3(x0 + 2, 1, z0 + 3)};
    const VolumeProperties p = area_properties(box_outline(box));
    expect_same(p, rectangle_per_metre(x0, z0, x0 + 2, z0 + 3), 4.0);
    // The polar moment: int (x^2 + z^2) dA = 6 (4 + 9) / 12.
    EXPECT_NEAR(p.inertia(1, 1), 6.5, kRoundOff * 6.5);
    EXPECT_NEAR(p.inertia(1, 1), p.inertia(0, 0) + p.inertia(2, 2), kRoundOff * 6.5);
  }
}

TEST(MassPropertiesSection, BoxPrismCrossSectionEqualsOutline) {
  const Box box{Vec3(-0.5, -1, 0.25), Vec3(1.5, 2, 1.75)};
  const std::vector<Segment> cut = cross_section_y0(box_mesh(box));
  ASSERT_FALSE(cut.empty());
  expect_same(area_properties(cut), area_properties(box_outline(box)), 3.0);
}

TEST(MassPropertiesSection, TriangleWedge) {
  const RightTriangle tri;
  expect_same(area_properties(polygon(tri.outline())), tri.per_metre(), 4.0);
  // The wedge prism's cross-section at y = 0 is the same triangle.
  const TriangleMesh m = prism(tri.outline(), {Eigen::Vector3i(0, 1, 2)}, -0.5, 1.0);
  expect_same(area_properties(cross_section_y0(m)), tri.per_metre(), 4.0);
  EXPECT_NEAR(tri.per_metre().inertia(1, 1), 2.0 * 3.0 * (4.0 + 9.0) / 36.0, 1e-15);
}

TEST(MassPropertiesSection, ConcaveLPolygonAndItsPrism) {
  const LShape l;
  const VolumeProperties p = area_properties(polygon(l.outline()));
  const VolumeProperties expected =
      composite({rectangle_per_metre(l.x0, l.z0, l.x0 + 3, l.z0 + 1),
                 rectangle_per_metre(l.x0, l.z0 + 1, l.x0 + 1, l.z0 + 2.5)});
  expect_same(p, expected, 4.0);
  EXPECT_NEAR(p.inertia(1, 1), p.inertia(0, 0) + p.inertia(2, 2), kRoundOff * p.inertia(1, 1));

  // The 3D prism of length L holds L times each per-metre value that has no y in it.
  const double L = 1.75;
  const TriangleMesh m = prism(l.outline(), l.cap(), -1.0, 0.75);
  const VolumeProperties solid = volume_properties(m);
  EXPECT_NEAR(solid.volume, L * p.volume, kRoundOff * solid.volume);
  EXPECT_NEAR(solid.inertia(1, 1), L * p.inertia(1, 1), kRoundOff * solid.inertia.norm());
  EXPECT_NEAR(solid.inertia(0, 2), L * p.inertia(0, 2), kRoundOff * solid.inertia.norm());
  EXPECT_NEAR(solid.centroid.x(), p.centroid.x(), kRoundOff * 4.0);
  EXPECT_NEAR(solid.centroid.z(), p.centroid.z(), kRoundOff * 4.0);
  expect_same(area_properties(cross_section_y0(m)), p, 4.0);
}

TEST(MassPropertiesSection, SegmentOrderDoesNotMatter) {
  const LShape l;
  std::vector<Segment> segments = polygon(l.outline());
  const VolumeProperties reference = area_properties(segments);
  std::mt19937 random(12345);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(segments.begin(), segments.end(), random);
    expect_same(area_properties(segments), reference, 4.0);
  }
}

TEST(MassPropertiesSection, ClockwiseIsNegativeAndHolesSubtract) {
  const std::vector<Segment> outer = box_outline(Box{Vec3(0, 0, 0), Vec3(4, 0, 3)});
  std::vector<Segment> hole = box_outline(Box{Vec3(1, 0, 0.5), Vec3(2, 0, 2.5)});
  const VolumeProperties ccw_hole = area_properties(hole);
  for (Segment& s : hole) std::swap(s.a, s.b);  // clockwise: the inside is now outside

  VolumeProperties expected = ccw_hole;
  expected.volume = -ccw_hole.volume;
  expected.inertia = -ccw_hole.inertia;
  expect_same(area_properties(hole), expected, 3.0);

  // Outer minus hole: the hole's moments subtract (a composite with a negative part).
  std::vector<Segment> ring = outer;
  ring.insert(ring.end(), hole.begin(), hole.end());
  const VolumeProperties with_hole = area_properties(ring);
  expect_same(with_hole, composite({rectangle_per_metre(0, 0, 4, 3), expected}), 5.0);
  EXPECT_NEAR(with_hole.volume, 12.0 - 2.0, kRoundOff * 10.0);
}

TEST(MassPropertiesSection, OpenOrMisdirectedPolygonIsAnInputError) {
  const Box box{Vec3(0, 0, 0), Vec3(1, 0, 1)};
  EXPECT_THROW(area_properties(box_outline(box, /*open_top=*/true)), InputError);
  std::vector<Segment> one_reversed = box_outline(box);
  std::swap(one_reversed[1].a, one_reversed[1].b);
  EXPECT_THROW(area_properties(one_reversed), InputError);
  EXPECT_THROW(area_properties({}), InputError);
}

// ---------------------------------------------------------------------------------------------
// Principal frame

void expect_rotation_and_reconstruction(const PrincipalFrame& f, const Mat3& inertia) {
  expect_near(Mat3(f.axes.transpose() * f.axes), Mat3::Identity(), 1.0, "orthonormal axes");
  EXPECT_NEAR(f.axes.determinant(), 1.0, kRoundOff);
  EXPECT_LE(f.moments[0], f.moments[1]);
  EXPECT_LE(f.moments[1], f.moments[2]);
  expect_near(Mat3(f.axes * f.moments.asDiagonal() * f.axes.transpose()), inertia, inertia.norm(),
              "reconstruction");
}

TEST(MassPropertiesPrincipal, RotatedBoxRecoversItsAxesAndMoments) {
  // Sides (1, 2, 3): moments V (d_y^2 + d_z^2)/12 ... = (13, 10, 5) V/12 about the box's x, y, z,
  // so in ascending order the principal directions are the box's z, y, x axes.
  const Vec3 min(0, 0, 0), max(1, 2, 3);
  const VolumeProperties box = box_analytic(min, max);
  const std::array<int, 3> box_axis_of = {2, 1, 0};
  for (const Eigen::Quaterniond& q :
       {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(),
        Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Vec3(-1, 2, 0.5).normalized()))}) {
    TriangleMesh m = box_mesh(Box{min, max});
    place_mesh(m, 1.0, Orientation{q}, Vec3(-3, 1, 2));
    const VolumeProperties p = volume_properties(m);
    const PrincipalFrame f = principal_frame(p.inertia);
    expect_rotation_and_reconstruction(f, p.inertia);
    const Mat3 R = q.toRotationMatrix();
    for (int k = 0; k < 3; ++k) {
      const int j = box_axis_of[k];
      EXPECT_NEAR(f.moments[k], box.inertia(j, j), kRoundOff * box.inertia.norm());
      // Parallel up to sign; the error of an eigenvector is ~ eps |I| / gap with gaps ~ |I| / 3.
      EXPECT_NEAR(std::abs(f.axes.col(k).dot(R.col(j))), 1.0, kRoundOff) << "axis " << k;
    }
  }
}

TEST(MassPropertiesPrincipal, AlwaysARotationAlsoForEqualMoments) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const Vec3& moments : {Vec3(1, 2, 3), Vec3(2, 2, 3), Vec3(1, 3, 3), Vec3(5, 5, 5)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Mat3 R =
          Eigen::Quaterniond(uniform(random), uniform(random), uniform(random), uniform(random))
              .normalized()
              .toRotationMatrix();
      const Mat3 inertia = R * moments.asDiagonal() * R.transpose();
      const PrincipalFrame f = principal_frame(inertia);
      expect_rotation_and_reconstruction(f, inertia);
      expect_near(f.moments, moments, moments.norm(), "moments");
    }
  }
}

}  // namespace
}  // namespace flotsam
