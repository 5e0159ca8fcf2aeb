// Exact piecewise-polynomial tails of the kernel profiles (see the header). The profiles of
// kernels.hpp are rebuilt here as monomial polynomials per piece; the unit tests check them
// against Kernel::profile and the tails against numerical quadrature.
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flotsam::semi_analytic {
namespace {

using Poly = std::vector<double>;  // coefficients, lowest power first

Poly multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

Poly power(const Poly& a, int n) {
  Poly p{1.0};
  for (int i = 0; i < n; ++i) p = multiply(p, a);
  return p;
}

Poly scale(Poly a, double s) {
  for (double& c : a) c *= s;
  return a;
}

Poly derivative(const Poly& a) {
  Poly d(a.size() > 1 ? a.size() - 1 : 1, 0.0);
  for (std::size_t i = 1; i < a.size(); ++i) d[i - 1] = static_cast<double>(i) * a[i];
  return d;
}

Poly antiderivative(const Poly& a) {  // zero at s = 0
  Poly p(a.size() + 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) p[i + 1] = a[i] / static_cast<double>(i + 1);
  return p;
}

double evaluate(const Poly& a, double s) {
  double v = 0.0;
  for (std::size_t i = a.size(); i-- > 0;) v = v * s + a[i];
  return v;
}

struct Piece {
  double lo, hi;
  Poly w;
};

// The profiles of kernels.hpp, piece by piece, as polynomials in q.
std::vector<Piece> profile_pieces(KernelShape shape) {
  const Poly two_minus_q{2.0, -1.0};
  switch (shape) {
    case KernelShape::CubicSpline:
      return {{0.0, 1.0, {1.0, 0.0, -1.5, 0.75}}, {1.0, 2.0, scale(power(two_minus_q, 3), 0.25)}};
    case KernelShape::AntiClustering:
      return {{0.0, 2.0, power(two_minus_q, 3)}};
    case KernelShape::WendlandC2:
      return {{0.0, 2.0, multiply(power(Poly{1.0, -0.5}, 4), Poly{1.0, 2.0})}};
  }
  throw std::invalid_argument("semi_analytic: unknown kernel shape");
}

}  // namespace

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  // P_n(x) and P_n'(x) by the three-term recurrence.
  auto legendre = [n](double x, double& dp) {
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (x * p1 - p0) / (x * x - 1.0);
    return p1;
  };
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double dx = legendre(x, dp) / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    legendre(x, dp);
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

RadialIntegral::RadialIntegral(KernelShape shape, Of of, int pow_q) {
  std::vector<Piece> pieces = profile_pieces(shape);
  Poly monomial(pow_q + 1, 0.0);
  monomial[pow_q] = 1.0;
  // Tail beyond each piece, accumulated from the last piece down.
  double tail = 0.0;
  std::vector<Poly> q_of_piece(pieces.size());
  for (std::size_t j = pieces.size(); j-- > 0;) {
    const Poly g = of == Of::Profile ? pieces[j].w : derivative(pieces[j].w);
    const Poly p = antiderivative(multiply(g, monomial));
    // tail(q) = P(hi) - P(q) + tail beyond hi, on this piece.
    Poly t = scale(p, -1.0);
    t[0] += evaluate(p, pieces[j].hi) + tail;
    tail = evaluate(t, pieces[j].lo);
    if (t.size() > static_cast<std::size_t>(kCoefficients))
      throw std::logic_error("semi_analytic: radial integral degree too high");
    q_of_piece[j] = t;
  }
  auto copy = [](const Poly& p, std::array<double, kCoefficients>& out) {
    out.fill(0.0);
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i];
  };
  copy(q_of_piece.front(), inner_);
  copy(q_of_piece.back(), outer_);
  split_ = pieces.size() > 1 ? pieces[0].hi : 2.0;
}

RadialSet::RadialSet(const Kernel& base, const Kernel& pressure) : dim_(base.dim), h_(base.h) {
  using Of = RadialIntegral::Of;
  const int d = dim_;
  gamma_ = RadialIntegral(base.shape, Of::Profile, d - 1);
  grad_p_ = RadialIntegral(pressure.shape, Of::Derivative, d - 1);
  moment_p_ = RadialIntegral(pressure.shape, Of::Derivative, d);
  grad_b_ = RadialIntegral(base.shape, Of::Derivative, d - 1);
  visc_b_ = RadialIntegral(base.shape, Of::Derivative, d - 2);
  // sigma h^dim = c_d, so the physical factors are c_d times powers of 1/h (see the header).
  const double cb = Kernel::norm(base.shape, d), cp = Kernel::norm(pressure.shape, d);
  f_gamma_ = cb;
  f_grad_p_ = cp / h_;
  f_moment_p_ = cp;
  f_grad_b_ = cb / h_;
  f_visc_b_ = cb / (h_ * h_);
}

}  // namespace flotsam::semi_analytic
