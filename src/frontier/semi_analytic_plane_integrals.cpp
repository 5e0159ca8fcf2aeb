// One infinite plane at distance d = x h from x_0 (see the header). A ray at mu (3D: cosine of
// its angle to -n; 2D: cos theta) hits at q_X = x/mu and counts while mu > x/2. The integrand
// is a polynomial in 1/mu on each side of q_X = 1 (the cubic spline's breakpoint, mu = x) but it
// varies on the scale x near mu ~ x, so the mu range is cut into dyadic pieces
// [x/2, x], [x, 2x], [2x, 4x], ..., each smooth with its pole (mu = 0) one piece-length away:
// 20 Gauss-Legendre nodes per piece then give round-off accuracy (checked in the tests against
// brute-force volume quadrature). 2D integrates in theta on the same pieces (mapped through
// arccos) so that the 1/sqrt(1 - mu^2) of the angle measure never appears.
// The table is uniform in x on [0, 2] with 2048 intervals and 4-point Lagrange interpolation:
// error ~ 1e-10, ~1e-8 in the first intervals, where x^2 log x terms limit the smoothness.
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"

#include "flotsam/frontier/semi_analytic_lagrange.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotsam::semi_analytic {
namespace {

constexpr int kNodesPerPiece = 20;

}  // namespace

PlaneValues PlaneIntegrals::quadrature(const RadialSet& radial, double d) {
  const double h = radial.h();
  const double x = std::max(d, 0.0) / h;
  PlaneValues v;
  if (x >= 2.0) return v;
  std::vector<double> gx, gw;
  gauss_legendre(kNodesPerPiece, gx, gw);
  // Breakpoints in mu.
  std::vector<double> cuts;
  if (x <= 0.0) {
    cuts = {0.0, 1.0};
  } else {
    for (double c = 0.5 * x; c < 1.0; c *= 2.0) cuts.push_back(c);
    cuts.push_back(1.0);
  }
  const bool three = radial.dim() == 3;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    // 3D: integrate in mu; 2D: in theta = acos(mu) (theta decreasing with mu).
    const double a = three ? cuts[p] : std::acos(cuts[p + 1]);
    const double b = three ? cuts[p + 1] : std::acos(cuts[p]);
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int k = 0; k < kNodesPerPiece; ++k) {
      const double s = mid + half * gx[k];
      const double wgt = half * gw[k];
      const double mu = three ? s : std::cos(s);
      const RayValues r = radial.at(mu > 0.0 ? x / mu : 0.0);
      if (three) {
        // dOmega = 2 pi dmu; <r_hat> = -mu n; <r_hat r_hat^T> = mu^2 nn + (1-mu^2)/2 (I - nn).
        const double w2 = 2.0 * std::numbers::pi * wgt;
        v.gamma += w2 * r.gamma;
        v.grad_p -= w2 * mu * r.grad_p;
        v.moment_n += w2 * mu * mu * r.moment_p;
        v.moment_t += w2 * 0.5 * (1.0 - mu * mu) * r.moment_p;
        v.grad_b -= w2 * mu * r.grad_b;
        v.visc_b += w2 * mu * mu * r.visc_b;
      } else {
        // theta in [-theta_max, theta_max]: twice the half range; r_hat = -cos n + sin t.
        const double w2 = 2.0 * wgt;
        const double sn = std::sin(s);
        v.gamma += w2 * r.gamma;
        v.grad_p -= w2 * mu * r.grad_p;
        v.moment_n += w2 * mu * mu * r.moment_p;
        v.moment_t += w2 * sn * sn * r.moment_p;
        v.grad_b -= w2 * mu * r.grad_b;
        v.visc_b += w2 * mu * mu * r.visc_b;
      }
    }
  }
  return v;
}

PlaneIntegrals::PlaneIntegrals(const RadialSet& radial, int intervals)
    : dim_(radial.dim()), h_(radial.h()), step_(2.0 / intervals), intervals_(intervals) {
  table_.resize(intervals + 1);
  for (int i = 0; i < intervals; ++i) table_[i] = quadrature(radial, i * step_ * h_);
  table_[intervals] = PlaneValues{};
}

PlaneValues PlaneIntegrals::at(double d) const {
  const double x = std::max(d, 0.0) / h_;
  if (x >= 2.0) return {};
  const Lagrange4 l = lagrange4_stencil(x / step_, intervals_);
  const int i0 = l.first;
  // Weights by name rather than a structured binding: clang 14's lambdas cannot capture one.
  const std::array<double, 4>& w = l.w;
  const PlaneValues& a = table_[i0];
  const PlaneValues& b = table_[i0 + 1];
  const PlaneValues& c = table_[i0 + 2];
  const PlaneValues& e = table_[i0 + 3];
  auto mix = [&](double PlaneValues::*f) {
    return w[0] * a.*f + w[1] * b.*f + w[2] * c.*f + w[3] * e.*f;
  };
  return {mix(&PlaneValues::gamma),    mix(&PlaneValues::grad_p), mix(&PlaneValues::moment_n),
          mix(&PlaneValues::moment_t), mix(&PlaneValues::grad_b), mix(&PlaneValues::visc_b)};
}

PlaneValues PlaneIntegrals::extended(double d) const {
  if (d >= 0.0) return at(d);
  const double s = 0.15 * h_;  // nodes at d = 0, s, 2s, 3s
  const std::array<double, 4> w = lagrange4_weights(d / s);
  const PlaneValues a = at(0.0), b = at(s), c = at(2.0 * s), e = at(3.0 * s);
  auto mix = [&](double PlaneValues::*f) {
    return w[0] * a.*f + w[1] * b.*f + w[2] * c.*f + w[3] * e.*f;
  };
  return {mix(&PlaneValues::gamma),    mix(&PlaneValues::grad_p), mix(&PlaneValues::moment_n),
          mix(&PlaneValues::moment_t), mix(&PlaneValues::grad_b), mix(&PlaneValues::visc_b)};
}

void add_plane_terms(const PlaneValues& v, const Vec3& n, int dim, double& gamma, Vec3& grad_p,
                     Mat3& moment_p, Vec3& continuity, Mat3& viscosity) {
  const Mat3 nn = n * n.transpose();
  Mat3 pt = Mat3::Identity() - nn;
  if (dim == 2) pt(1, 1) = 0.0;  // 2D: in-plane is the x-z plane only (n has no y)
  gamma += v.gamma;
  grad_p += v.grad_p * n;
  moment_p += v.moment_n * nn + v.moment_t * pt;
  continuity += v.grad_b * n;
  viscosity += v.visc_b * nn;
}

}  // namespace flotsam::semi_analytic
