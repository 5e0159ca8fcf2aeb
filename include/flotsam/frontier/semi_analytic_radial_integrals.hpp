// Exact radial integrals of the kernel profiles for the semi-analytic walls (Di Monaco et al.
// 2011): along a ray from x_0 that leaves the fluid at q_X = r_X/h, the part of the support
// beyond the wall contributes tail integrals int_{q_X}^2 g(q) q^k dq with g = w or g = dw/dq
// (SPHERA's IWro2dro and JdWsRn, METHOD_NOTES 3.1). Every kernel of kernels.hpp is piecewise
// polynomial in q, so these tails are piecewise polynomials too: they are built once, exactly,
// as antiderivatives, instead of SPHERA's 41-point table.
#pragma once
#include <array>
#include <vector>

#include "flotsam/sph/kernels.hpp"

namespace flotsam::semi_analytic {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; exact for degree 2n-1).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

// tail(q) = int_q^2 g(s) s^power ds for g = w (Of::Profile) or g = dw/dq (Of::Derivative) of
// the dimensionless profile (no normalisation c_d). Zero for q >= 2; q < 0 reads as q = 0.
class RadialIntegral {
 public:
  enum class Of { Profile, Derivative };
  RadialIntegral() = default;
  RadialIntegral(KernelShape shape, Of of, int power);

  double operator()(double q) const {
    if (q >= 2.0) return 0.0;
    if (q < 0.0) q = 0.0;
    const auto& c = q < split_ ? inner_ : outer_;
    double v = c[kCoefficients - 1];
    for (int i = kCoefficients - 2; i >= 0; --i) v = v * q + c[i];
    return v;
  }

  static constexpr int kCoefficients = 11;  // Wendland w' q^3 antiderivative: degree 9

 private:
  double split_ = 2.0;  // the profile's breakpoint (1 for the cubic spline)
  std::array<double, kCoefficients> inner_{}, outer_{};
};

// The five radial integrals one ray needs, already scaled to physical units: for a ray of
// weight dOmega (3D solid angle, 2D angle) whose first wall hit is at q = r_X/h,
//   gamma  += dOmega * gamma(q)            (int W dV along the ray, base kernel)
//   grad_p += dOmega * r_hat * grad_p(q)   (pressure kernel)
//   moment += dOmega * r_hat r_hat^T * moment_p(q)
//   grad_b: as grad_p with the base kernel (the continuity term)
//   visc   += dOmega * (r_hat.n)^2 * visc_b(q)   (int r_hat r_hat^T F dV, base kernel)
// With sigma = c_d/h^dim, the radial measure r^(dim-1) dr gives the powers of the task brief:
// 3D: sigma h^3 int w q^2, sigma h^2 int w' q^2, sigma h^3 int w' q^3, sigma h int w' q;
// 2D: one power of q (and of h) less.
struct RayValues {
  double gamma, grad_p, moment_p, grad_b, visc_b;
};

class RadialSet {
 public:
  RadialSet(const Kernel& base, const Kernel& pressure);
  RayValues at(double q) const {
    return {f_gamma_ * gamma_(q), f_grad_p_ * grad_p_(q), f_moment_p_ * moment_p_(q),
            f_grad_b_ * grad_b_(q), f_visc_b_ * visc_b_(q)};
  }
  int dim() const { return dim_; }
  double h() const { return h_; }

 private:
  int dim_;
  double h_;
  RadialIntegral gamma_, grad_p_, moment_p_, grad_b_, visc_b_;
  double f_gamma_, f_grad_p_, f_moment_p_, f_grad_b_, f_visc_b_;
};

}  // namespace flotsam::semi_analytic
