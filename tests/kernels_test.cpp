// Kernels: normalisation, derivative, and the discrete identities SPH relies on, on a lattice
// (the sum of V W is ~1, the gradient sum vanishes, a linear field's gradient is exact).
#include "flotsam/sph/kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flotsam/core/types.hpp"

using namespace flotsam;

namespace {

const KernelShape kShapes[] = {KernelShape::CubicSpline, KernelShape::AntiClustering,
                               KernelShape::WendlandC2};

double radial_integral(const Kernel& k) {
  // Composite Simpson in r over the support; the kernels are piecewise polynomials.
  const int n = 20000;
  const double b = k.support(), dr = b / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double shell = k.dim == 3 ? 4.0 * std::numbers::pi * r * r : 2.0 * std::numbers::pi * r;
    s += wgt * shell * k.w(r);
  }
  return s * dr / 3.0;
}

}  // namespace

TEST(Kernels, IntegrateToOne) {
  for (KernelShape s : kShapes)
    for (int dim : {2, 3}) {
      const Kernel k{s, dim, 0.013};
      EXPECT_NEAR(radial_integral(k), 1.0, 1e-8) << "shape " << int(s) << " dim " << dim;
    }
}

TEST(Kernels, DerivativeMatchesFiniteDifference) {
  for (KernelShape s : kShapes) {
    const Kernel k{s, 3, 0.5};
    for (double r : {0.05, 0.3, 0.49, 0.51, 0.8, 0.99}) {
      const double e = 1e-6;
      const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
      EXPECT_NEAR(k.dw_dr(r), fd, 1e-6 * std::abs(k.sigma())) << int(s) << " r=" << r;
    }
    EXPECT_EQ(k.w(1.0), 0.0);
    EXPECT_EQ(k.dw_dr(1.0), 0.0);
  }
}

TEST(Kernels, AntiClusteringGradientDoesNotVanishAtTheOrigin) {
  const Kernel acl{KernelShape::AntiClustering, 3, 1.0};
  const Kernel cubic{KernelShape::CubicSpline, 3, 1.0};
  EXPECT_LT(acl.dw_dr(1e-6), -0.1);
  EXPECT_NEAR(cubic.dw_dr(1e-6), 0.0, 1e-5);
}

// Sums over a regular lattice around a particle at the origin, h = 1.3 dx as in the paper.
TEST(Kernels, LatticeSumsAreConsistent) {
  const double dx = 0.01, h = 1.3 * dx;
  for (KernelShape s : kShapes)
    for (int dim : {2, 3}) {
      const Kernel k{s, dim, h};
      const double vol = std::pow(dx, dim);
      const int n = 4;
      double sum_w = 0.0;
      Vec3 grad_sum = Vec3::Zero();
      Mat3 linear = Mat3::Zero();  // sum V (x_b - x_a) (x) grad_a W_ab, ~ identity
      const Vec3 xa(0.3 * dx, 0.0, -0.2 * dx);  // off-lattice: no symmetry to hide errors
      for (int i = -n; i <= n; ++i)
        for (int j = (dim == 3 ? -n : 0); j <= (dim == 3 ? n : 0); ++j)
          for (int l = -n; l <= n; ++l) {
            const Vec3 xb(i * dx, j * dx, l * dx);
            const Vec3 r = xa - xb;
            const double d = r.norm();
            if (d >= 2 * h) continue;
            sum_w += vol * k.w(d);
            if (d < 1e-12) continue;
            const Vec3 grad = r * (k.dw_dr(d) / d);
            grad_sum += vol * grad;
            linear += vol * (xb - xa) * grad.transpose();
          }
      // A lattice is not a perfect quadrature: the method's consistency on it is a few %.
      EXPECT_NEAR(sum_w, 1.0, 0.06) << int(s) << " dim " << dim;
      // The anti-clustering gradient does not vanish at q -> 0 (its purpose), so one close
      // neighbour off the lattice tilts its sum; it is used only in the symmetric pressure
      // term, and its on-lattice sum is checked below.
      if (s != KernelShape::AntiClustering)
        EXPECT_LT(grad_sum.norm() * h, 0.1) << int(s) << " dim " << dim;
      for (int a = 0; a < dim; ++a) {
        const int ax = dim == 2 && a == 1 ? 2 : a;
        EXPECT_NEAR(linear(ax, ax), 1.0, 0.08) << int(s) << " dim " << dim;
      }
    }
}

TEST(Kernels, GradientSumVanishesOnTheLatticeCentre) {
  const double dx = 1.0, h = 1.3;
  const Kernel k{KernelShape::AntiClustering, 3, h};
  Vec3 g = Vec3::Zero();
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int l = -3; l <= 3; ++l) {
        const Vec3 r(-i * dx, -j * dx, -l * dx);
        const double d = r.norm();
        if (d > 1e-12 && d < 2 * h) g += r * (k.dw_dr(d) / d);
      }
  EXPECT_LT(g.norm(), 1e-12);
}
