// Semi-analytic walls (Di Monaco et al. 2011, eq. 1-2 frontier integrals): the exact radial
// integrals, the single-plane terms, and SemiAnalyticWalls on hand-built walls (a floor square,
// a closed box tank, a box obstacle, 2D rectangles) against brute-force volume quadrature of
// V' (the part of the support beyond the walls along rays from x_0).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/frontier/semi_analytic_edge_integrals.hpp"
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"

namespace flotsam {
namespace {

namespace sa = semi_analytic;
using std::numbers::pi;

constexpr KernelShape kShapes[] = {KernelShape::CubicSpline, KernelShape::AntiClustering,
                                   KernelShape::WendlandC2};

std::string name(KernelShape s) {
  switch (s) {
    case KernelShape::CubicSpline:
      return "cubic";
    case KernelShape::AntiClustering:
      return "anti-clustering";
    case KernelShape::WendlandC2:
      return "wendland";
  }
  return "?";
}

// Composite Simpson on [a, b].
template <class F>
double simpson(F f, double a, double b, int n = 2000) {
  const double dx = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * dx) * (i % 2 ? 4.0 : 2.0);
  return s * dx / 3.0;
}

// --- Hand-built walls --------------------------------------------------------------------

void quad(std::vector<WallFace>& f, const Vec3& p, const Vec3& u, const Vec3& v, const Vec3& n) {
  f.push_back(WallFace{p, p + u, p + u + v, n, 0});
  f.push_back(WallFace{p, p + u + v, p + v, n, 0});
}

// Closed box tank, normals into the fluid (inside).
WallGeometry box3(const Vec3& lo, const Vec3& hi) {
  WallGeometry g;
  g.dim = 3;
  const Vec3 L = hi - lo, ex(L.x(), 0, 0), ey(0, L.y(), 0), ez(0, 0, L.z());
  quad(g.faces, lo, ex, ey, Vec3::UnitZ());
  quad(g.faces, lo + ez, ex, ey, -Vec3::UnitZ());
  quad(g.faces, lo, ey, ez, Vec3::UnitX());
  quad(g.faces, lo + ex, ey, ez, -Vec3::UnitX());
  quad(g.faces, lo, ex, ez, Vec3::UnitY());
  quad(g.faces, lo + ey, ex, ez, -Vec3::UnitY());
  return g;
}

// 2D rectangle of segments in the x-z plane, normals inside (or outside for an obstacle).
WallGeometry box2(const Vec3& lo, const Vec3& hi, bool obstacle = false) {
  WallGeometry g;
  g.dim = 2;
  const double s = obstacle ? -1.0 : 1.0;
  auto seg = [&](Vec3 a, Vec3 b, Vec3 n) { g.faces.push_back(WallFace{a, b, b, s * n, 0}); };
  seg(Vec3(lo.x(), 0, lo.z()), Vec3(hi.x(), 0, lo.z()), Vec3::UnitZ());
  seg(Vec3(hi.x(), 0, lo.z()), Vec3(hi.x(), 0, hi.z()), -Vec3::UnitX());
  seg(Vec3(hi.x(), 0, hi.z()), Vec3(lo.x(), 0, hi.z()), -Vec3::UnitZ());
  seg(Vec3(lo.x(), 0, hi.z()), Vec3(lo.x(), 0, lo.z()), Vec3::UnitX());
  return g;
}

// A floor: 3D a square of two triangles, 2D one segment; normal +z, open (rims all round).
WallGeometry floor_walls(int dim, double size) {
  WallGeometry g;
  g.dim = dim;
  if (dim == 3)
    quad(g.faces, Vec3(0, 0, 0), Vec3(size, 0, 0), Vec3(0, size, 0), Vec3::UnitZ());
  else
    g.faces.push_back(WallFace{Vec3::Zero(), Vec3(size, 0, 0), Vec3(size, 0, 0), Vec3::UnitZ(), 0});
  return g;
}

// --- Brute force ---------------------------------------------------------------------------

// Does the segment o -> o + d meet face f, at parameter s in (0, 1]? (A hit on an edge counts,
// so that no segment slips between two triangles.)
bool segment_hits(const WallFace& f, int dim, const Vec3& o, const Vec3& d, double& s) {
  constexpr double kTol = 1e-12;
  if (dim == 3) {
    const Vec3 e1 = f.b - f.a, e2 = f.c - f.a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) return false;
    const Vec3 t = o - f.a;
    const double u = t.dot(p) / det;
    if (u < -kTol || u > 1 + kTol) return false;
    const Vec3 q = t.cross(e1);
    const double v = d.dot(q) / det;
    if (v < -kTol || u + v > 1 + kTol) return false;
    s = e2.dot(q) / det;
    return s > 0 && s <= 1;
  }
  const Vec3 e = f.b - f.a, w = f.a - o;
  const double det = -d.x() * e.z() + d.z() * e.x();
  if (std::abs(det) < 1e-300) return false;
  s = (-w.x() * e.z() + e.x() * w.z()) / det;
  const double u = (d.x() * w.z() - d.z() * w.x()) / det;
  return u >= -kTol && u <= 1 + kTol && s > 0 && s <= 1;
}

// Midpoint rule on a grid of spacing h/per_h centred on x0 + offset: a point x of the ball is
// in V' when the segment x0 -> x first meets a face from its front; V'_f by that face.
// The offset lets the grid cells align with axis-aligned walls.
WallTerms brute_force(const Vec3& x0, const WallGeometry& g, const Kernel& kb, const Kernel& kp,
                      int per_h, const Vec3& grid_origin) {
  const int dim = g.dim;
  const double h = kb.h, s = h / per_h, vol = dim == 3 ? s * s * s : s * s;
  WallTerms t;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) {
      lo[a] = hi[a] = 0;
      continue;
    }
    lo[a] = static_cast<int>(std::floor((x0[a] - 2 * h - grid_origin[a]) / s)) - 1;
    hi[a] = static_cast<int>(std::ceil((x0[a] + 2 * h - grid_origin[a]) / s)) + 1;
  }
  for (int i = lo[0]; i <= hi[0]; ++i)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int k = lo[2]; k <= hi[2]; ++k) {
        const Vec3 x(grid_origin.x() + (i + 0.5) * s,
                     dim == 3 ? grid_origin.y() + (j + 0.5) * s : 0.0,
                     grid_origin.z() + (k + 0.5) * s);
        const Vec3 r = x - x0;
        const double rn = r.norm();
        if (rn >= 2 * h || rn == 0.0) continue;
        double best = 2.0;
        int face = -1;
        for (std::size_t f = 0; f < g.faces.size(); ++f) {
          double sp;
          if (segment_hits(g.faces[f], dim, x0, r, sp) && sp < best)
            best = sp, face = static_cast<int>(f);
        }
        if (face < 0 || r.dot(g.faces[face].normal) > 0) continue;
        const Vec3 nf = g.faces[face].normal, u = r / rn;
        const Vec3 gp = kp.dw_dr(rn) * u, gb = kb.dw_dr(rn) * u;
        t.gamma += vol * kb.w(rn);
        t.grad_p += vol * gp;
        t.moment_p += vol * r * gp.transpose();
        t.continuity += vol * nf.dot(gb) * nf;
        t.viscosity += vol * std::pow(u.dot(nf), 2) * kb.dw_dr(rn) / rn * nf * nf.transpose();
      }
  return t;
}

// Largest error on the natural scales: gamma, |grad| h, |moment|, |continuity| h,
// |viscosity| h^2 (all O(1)).
double scaled_error(const WallTerms& a, const WallTerms& b, double h) {
  double e = std::abs(a.gamma - b.gamma);
  e = std::max(e, (a.grad_p - b.grad_p).norm() * h);
  e = std::max(e, (a.moment_p - b.moment_p).norm());
  e = std::max(e, (a.continuity - b.continuity).norm() * h);
  e = std::max(e, (a.viscosity - b.viscosity).norm() * h * h);
  return e;
}

// --- Radial integrals ----------------------------------------------------------------------

TEST(SemiAnalyticRadial, GaussLegendreIsExactForPolynomials) {
  std::vector<double> x, w;
  sa::gauss_legendre(7, x, w);
  for (int k = 0; k <= 13; ++k) {
    double s = 0.0;
    for (int i = 0; i < 7; ++i) s += w[i] * std::pow(x[i], k);
    EXPECT_NEAR(s, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-14) << "x^" << k;
  }
}

TEST(SemiAnalyticRadial, TailsMatchQuadratureOfTheProfiles) {
  using Of = sa::RadialIntegral::Of;
  for (KernelShape shape : kShapes)
    for (Of of : {Of::Profile, Of::Derivative})
      for (int k = 0; k <= 3; ++k) {
        const sa::RadialIntegral tail(shape, of, k);
        auto g = [&](double s) {
          return (of == Of::Profile ? Kernel::profile(shape, s)
                                    : Kernel::profile_derivative(shape, s)) *
                 std::pow(s, k);
        };
        for (double q : {0.0, 0.3, 0.99, 1.0, 1.01, 1.5, 1.97, 2.0, 2.5}) {
          // Split at the cubic spline's breakpoint so that Simpson is exact to round-off.
          double ref = 0.0;
          if (q < 1.0)
            ref = simpson(g, q, 1.0) + simpson(g, 1.0, 2.0);
          else if (q < 2.0)
            ref = simpson(g, q, 2.0);
          EXPECT_NEAR(tail(q), ref, 1e-11) << name(shape) << " k=" << k << " q=" << q;
        }
      }
}

// --- Single plane --------------------------------------------------------------------------

TEST(SemiAnalyticPlane, AtTheWallHalfTheSupportAndTheSurfaceIntegral) {
  for (int dim : {2, 3})
    for (KernelShape shape : kShapes) {
      const double h = 0.1;
      const Kernel k{shape, dim, h};
      const sa::RadialSet radial(k, k);
      const sa::PlaneIntegrals plane(radial);
      const sa::PlaneValues v = plane.at(0.0);
      EXPECT_NEAR(v.gamma, 0.5, 1e-9) << name(shape) << " " << dim << "D";
      // int over a half-space of r (x) grad W = -I/2 (by parts: over all space it is -I).
      EXPECT_NEAR(v.moment_n, -0.5, 1e-9);
      EXPECT_NEAR(v.moment_t, -0.5, 1e-9);
      // n . int_V' grad W = int over the plane's disc (2D: chord) of W, by Gauss.
      const double c = Kernel::norm(shape, dim);
      const double surface =
          dim == 3 ? 2 * pi * c / h *
                         simpson([&](double q) { return Kernel::profile(shape, q) * q; }, 0, 2)
                   : 2 * c / h * simpson([&](double q) { return Kernel::profile(shape, q); }, 0, 2);
      EXPECT_NEAR(v.grad_p * h, surface * h, 1e-9);
      EXPECT_NEAR(v.grad_b * h, surface * h, 1e-9);
      const sa::PlaneValues far = plane.at(2.0 * h);
      EXPECT_EQ(far.gamma, 0.0);
      EXPECT_EQ(far.grad_p, 0.0);
    }
}

TEST(SemiAnalyticPlane, TableMatchesDirectQuadrature) {
  for (int dim : {2, 3}) {
    const double h = 0.02;
    const Kernel kb{KernelShape::CubicSpline, dim, h}, kp{KernelShape::AntiClustering, dim, h};
    const sa::RadialSet radial(kb, kp);
    const sa::PlaneIntegrals plane(radial);
    for (double x : {1e-4, 0.0137, 0.31, 0.999, 1.0, 1.4142, 1.93}) {
      const sa::PlaneValues a = plane.at(x * h), b = sa::PlaneIntegrals::quadrature(radial, x * h);
      EXPECT_NEAR(a.gamma, b.gamma, 1e-10);
      // ~1e-8 next to the wall, where x^2 log x terms limit the cubic interpolation.
      EXPECT_NEAR(a.grad_p * h, b.grad_p * h, 1e-7);
      EXPECT_NEAR(a.moment_n, b.moment_n, 1e-7);
      EXPECT_NEAR(a.moment_t, b.moment_t, 1e-7);
      EXPECT_NEAR(a.grad_b * h, b.grad_b * h, 1e-7);
      EXPECT_NEAR(a.visc_b * h * h, b.visc_b * h * h, 1e-7);
    }
  }
}

// The floor's centre cells are planar: exact single-plane terms, each kernel shape as both the
// base and the pressure kernel, against brute force within 0.1% of the scale; on the wall,
// gamma = 1/2, moment = -I/2 (by parts: over all space it is -I), n . grad = the surface
// integral of W over the plane's disc (2D: chord), by Gauss; behind the wall the wall's own
// terms with the true, negative distance; nothing from 2h on.
TEST(SemiAnalyticWalls, PlaneIsExact) {
  for (int dim : {2, 3})
    for (KernelShape shape : kShapes) {
      const double h = 0.1;
      const Kernel k{shape, dim, h};
      const WallGeometry g = floor_walls(dim, 12 * h);
      const SemiAnalyticWalls walls(g, k, k);
      const Vec3 centre(6 * h, dim == 3 ? 6 * h : 0.0, 0.0);
      for (double d : {0.1, 0.5, 1.0, 1.6}) {
        const Vec3 x0 = centre + Vec3(0, 0, d * h);
        ASSERT_EQ(walls.cell_kind(x0), SemiAnalyticWalls::CellKind::Planar);
        WallTerms t;
        ASSERT_TRUE(walls.terms(x0, t));
        const WallTerms b = brute_force(x0, g, k, k, dim == 3 ? 28 : 80, Vec3::Zero());
        EXPECT_LT(scaled_error(t, b, h), 5e-4) << name(shape) << " " << dim << "D d/h=" << d;
        EXPECT_NEAR(t.distance, d * h, 1e-12);
        EXPECT_NEAR(t.normal.z(), 1.0, 1e-12);
        // Same kernel for both: continuity = (n . grad) n; viscosity along n n^T only.
        EXPECT_NEAR((t.continuity - t.grad_p.dot(t.normal) * t.normal).norm() * h, 0.0, 1e-12);
        EXPECT_NEAR(t.viscosity(0, 0), 0.0, 1e-12);
        EXPECT_NEAR(t.viscosity(0, 2), 0.0, 1e-12);
      }
      WallTerms t;
      ASSERT_TRUE(walls.terms(centre, t));
      EXPECT_NEAR(t.gamma, 0.5, 1e-9) << name(shape) << " " << dim << "D";
      Mat3 half = -0.5 * Mat3::Identity();
      if (dim == 2) half(1, 1) = 0.0;
      EXPECT_NEAR((t.moment_p - half).norm(), 0.0, 1e-9);
      const double c = Kernel::norm(shape, dim);
      const double surface =
          dim == 3 ? 2 * pi * c / h *
                         simpson([&](double q) { return Kernel::profile(shape, q) * q; }, 0, 2)
                   : 2 * c / h * simpson([&](double q) { return Kernel::profile(shape, q); }, 0, 2);
      EXPECT_NEAR(t.grad_p.z() * h, surface * h, 1e-9);
      WallTerms behind;
      ASSERT_TRUE(walls.terms(centre - Vec3(0, 0, 0.3 * h), behind));
      EXPECT_NEAR(behind.gamma, 0.5, 1e-9);
      EXPECT_NEAR(behind.distance, -0.3 * h, 1e-12);
      EXPECT_FALSE(walls.terms(centre + Vec3(0, 0, 2.0 * h), t));
      EXPECT_FALSE(walls.terms(centre + Vec3(0, 0, 5.0 * h), t));
      EXPECT_FALSE(walls.terms(Vec3(100, 0, 100), t));
    }
}

// --- Edges and corners of a closed box tank --------------------------------------------------

TEST(SemiAnalyticWalls, BoxEdgeAndCornerMatchBruteForce3D) {
  struct Pair {
    KernelShape base, pressure;
  };
  for (Pair p : {Pair{KernelShape::CubicSpline, KernelShape::AntiClustering},
                 Pair{KernelShape::WendlandC2, KernelShape::WendlandC2}}) {
    const double h = 0.1;
    const Kernel kb{p.base, 3, h}, kp{p.pressure, 3, h};
    const Vec3 lo(0, 0, 0), hi(1.0, 0.8, 0.6);
    const WallGeometry g = box3(lo, hi);
    const SemiAnalyticWalls walls(g, kb, kp);
    // Edge of the floor and the y = 0 wall, far from the corners; a corner of three walls.
    for (const Vec3& x0 : {Vec3(0.5, 0.5 * h, 0.7 * h), Vec3(0.5 * h, 0.7 * h, 0.9 * h),
                           Vec3(0.3 * h, 0.4 * h, 1.1 * h)}) {
      ASSERT_EQ(walls.cell_kind(x0), SemiAnalyticWalls::CellKind::Complex);
      WallTerms t;
      ASSERT_TRUE(walls.terms(x0, t));
      const WallTerms b = brute_force(x0, g, kb, kp, 32, lo);
      EXPECT_LT(scaled_error(t, b, h), 5e-3)
          << name(p.base) << "/" << name(p.pressure) << " at " << x0.transpose() / h;
      EXPECT_NEAR((t.moment_p - t.moment_p.transpose()).norm(), 0.0, 1e-6);
    }
  }
}

TEST(SemiAnalyticWalls, BoxCornerMatchesBruteForce2D) {
  for (KernelShape shape : kShapes) {
    const double h = 0.1;
    const Kernel kb{shape, 2, h}, kp{KernelShape::AntiClustering, 2, h};
    const Vec3 lo(0, 0, 0), hi(1.0, 0, 0.6);
    const WallGeometry g = box2(lo, hi);
    const SemiAnalyticWalls walls(g, kb, kp);
    for (const Vec3& x0 : {Vec3(0.5 * h, 0, 0.7 * h), Vec3(1.0 - 0.2 * h, 0, 0.6 - 1.3 * h)}) {
      WallTerms t;
      ASSERT_TRUE(walls.terms(x0, t));
      const WallTerms b = brute_force(x0, g, kb, kp, 100, lo);
      EXPECT_LT(scaled_error(t, b, h), 5e-3) << name(shape) << " at " << x0.transpose() / h;
      EXPECT_EQ(t.grad_p.y(), 0.0);
      EXPECT_EQ(t.moment_p(1, 1), 0.0);
    }
  }
}

// Along one wall, far from the others, the box gives the single plane's terms.
TEST(SemiAnalyticWalls, FarFromTheEdgesTheBoxIsAPlane) {
  for (int dim : {2, 3}) {
    const double h = 0.1;
    const Kernel kb{KernelShape::CubicSpline, dim, h}, kp{KernelShape::AntiClustering, dim, h};
    const Vec3 lo(0, 0, 0), hi(1.0, dim == 3 ? 0.8 : 0.0, 0.6);
    const SemiAnalyticWalls box(dim == 3 ? box3(lo, hi) : box2(lo, hi), kb, kp);
    const SemiAnalyticWalls floor(floor_walls(dim, 1.0), kb, kp);
    for (double d : {0.0, 0.37, 1.2}) {
      // Near the floor's middle, and in a complex cell 2.3h from the x = 0 wall.
      for (double x : {0.5, 2.3 * h}) {
        const Vec3 x0(x, dim == 3 ? 0.4 : 0.0, d * h);
        WallTerms a, b;
        ASSERT_TRUE(box.terms(x0, a));
        ASSERT_TRUE(floor.terms(Vec3(0.5, dim == 3 ? 0.5 : 0.0, d * h), b));
        EXPECT_LT(scaled_error(a, b, h), 1e-3 * 0.5) << dim << "D x=" << x << " d/h=" << d;
      }
    }
    WallTerms t;
    EXPECT_FALSE(box.terms(Vec3(0.5, dim == 3 ? 0.4 : 0.0, 0.3), t));  // far from every wall
  }
}

// --- Open meshes and obstacles ---------------------------------------------------------------

TEST(SemiAnalyticWalls, RimOfAnOpenMeshMatchesBruteForce) {
  for (int dim : {2, 3}) {
    const double h = 0.1;
    const Kernel kb{KernelShape::CubicSpline, dim, h}, kp{KernelShape::AntiClustering, dim, h};
    const WallGeometry g = floor_walls(dim, 12 * h);
    const SemiAnalyticWalls walls(g, kb, kp);
    // Over the floor near its rim, and past the rim.
    for (const Vec3& x0 : {Vec3(0.3 * h, dim == 3 ? 6 * h : 0.0, 0.5 * h),
                           Vec3(-0.5 * h, dim == 3 ? 6 * h : 0.0, 0.3 * h)}) {
      WallTerms t;
      ASSERT_TRUE(walls.terms(x0, t));
      const WallTerms b = brute_force(x0, g, kb, kp, dim == 3 ? 32 : 100, Vec3::Zero());
      EXPECT_LT(scaled_error(t, b, h), 5e-3) << dim << "D at " << x0.transpose() / h;
    }
  }
}

TEST(SemiAnalyticWalls, ObstacleCornerMatchesBruteForce2D) {
  const double h = 0.1;
  const Kernel kb{KernelShape::CubicSpline, 2, h}, kp{KernelShape::AntiClustering, 2, h};
  const Vec3 lo(0, 0, 0), hi(0.4, 0, 0.4);
  const WallGeometry g = box2(lo, hi, /*obstacle=*/true);
  const SemiAnalyticWalls walls(g, kb, kp);
  for (const Vec3& x0 : {Vec3(-0.4 * h, 0, 0.4 + 0.4 * h), Vec3(0.2, 0, 0.4 + 0.3 * h),
                         Vec3(-0.5 * h, 0, -0.5 * h)}) {
    WallTerms t;
    ASSERT_TRUE(walls.terms(x0, t));
    const WallTerms b = brute_force(x0, g, kb, kp, 100, lo);
    EXPECT_LT(scaled_error(t, b, h), 1e-2) << "at " << x0.transpose() / h;
  }
}

// --- Wedge tables ----------------------------------------------------------------------------

TEST(SemiAnalyticEdges, TableMatchesQuadratureOnBothHalves) {
  for (int dim : {2, 3}) {
    const double h = 0.1;
    const Kernel kb{KernelShape::CubicSpline, dim, h}, kp{KernelShape::AntiClustering, dim, h};
    const sa::RadialSet radial(kb, kp);
    const sa::EdgeTable table(radial, -0.3, 24, 8, 8, 8);
    for (auto [a, b] : {std::pair{0.2, 0.9}, {0.9, 0.2}, {0.5, 0.5}, {1.7, 0.1}}) {
      const sa::EdgeValues x = table.at(a * h, b * h), y = table.quadrature(a * h, b * h);
      EXPECT_NEAR(x.gamma, y.gamma, 1e-4);
      EXPECT_NEAR(x.gx * h, y.gx * h, 1e-4);
      EXPECT_NEAR(x.gz * h, y.gz * h, 1e-4);
      EXPECT_NEAR(x.mxz, y.mxz, 1e-4);
      EXPECT_NEAR(x.cont_a * h, y.cont_a * h, 1e-4);
      EXPECT_NEAR(x.cont_b * h, y.cont_b * h, 1e-4);
    }
    EXPECT_EQ(table.at(2.0 * h, 0.1 * h).gamma, 0.0);
  }
}

TEST(SemiAnalyticWalls, ReportsItsCost) {
  const double h = 0.1;
  const Kernel kb{KernelShape::CubicSpline, 3, h}, kp{KernelShape::AntiClustering, 3, h};
  const SemiAnalyticWalls walls(box3(Vec3::Zero(), Vec3(1.0, 0.8, 0.6)), kb, kp);
  EXPECT_GT(walls.memory_bytes(), 0u);
  EXPECT_GT(walls.setup_seconds(), 0.0);
  const SemiAnalyticStats s = walls.stats();
  EXPECT_GT(s.planar_cells, 0u);
  EXPECT_GT(s.complex_cells, 0u);
  EXPECT_GT(s.ray_nodes, 0u);  // the corners
}

}  // namespace
}  // namespace flotsam
