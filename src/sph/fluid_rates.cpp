#include "flotsam/sph/fluid_rates.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace flotsam {
namespace {

// (1/r) dW/dr from q = r/h and 1/r; sigma_over_h = c_d / h^(d+1). The shape is a template
// parameter so that the kernel's branches fold away in the hot loop.
template <KernelShape S>
inline double kernel_f(double q, double inv_r, double sigma_over_h) {
  return sigma_over_h * Kernel::profile_derivative(S, q) * inv_r;
}

// SPHERA's elastic safety reaction (AddElasticBoundaryReaction_3D): a particle closer than
// dx/4 to a semi-analytic wall and still approaching it is pushed back along the normal. It
// never acts in a well-resolved flow; it keeps a violent one from leaking through a wall.
inline double elastic_reaction(const FluidConstants& k, double distance) {
  const double arg = std::max((k.h + distance - 0.25 * k.dx) / k.h, 0.1);
  return -k.c * k.c * std::log(arg) / k.h;
}

template <int Dim, KernelShape Base, KernelShape Press>
void rates_kernel(const FluidConstants& k, FluidParticles& f, const NeighbourGrid& grid,
                  const RateSources& src) {
  const std::size_t n = f.size();
  const double h = k.h, inv_h = 1.0 / h, support2 = 4.0 * h * h, eta2 = 0.01 * h * h;
  const double sig_base = Kernel::norm(Base, Dim) / std::pow(h, Dim + 1);
  const double sig_press =
      Kernel::norm(Press, Dim) / std::pow(h, Dim + 1) * k.pressure_gradient_scale;
  const double m = k.mass, c = k.c, c2 = c * c;
  const double visc = k.alpha * c * h;
  const double diffusion = 2.0 * k.delta * h * c;
  // The hydrostatic density difference of delta-SPH, rho_ref g.r / c^2, as one dot product.
  const double hx = k.rho_ref * k.g.x() / c2, hy = k.rho_ref * k.g.y() / c2,
               hz = k.rho_ref * k.g.z() / c2;
  const double gx = k.g.x(), gy = k.g.y(), gz = k.g.z();
  const double* x = f.x.data();
  const double* y = f.y.data();
  const double* z = f.z.data();
  const double* vx = f.pvx.data();
  const double* vy = f.pvy.data();
  const double* vz = f.pvz.data();
  const double* rho = f.prho.data();
  const double* p = f.p.data();
  // Per-particle quotients, computed once rather than once per pair.
  f.inv_rho.resize(n);
  f.p_over_rho2.resize(n);
  double* inv_rho = f.inv_rho.data();
  double* pr2 = f.p_over_rho2.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    inv_rho[i] = 1.0 / rho[i];
    pr2[i] = p[i] * inv_rho[i] * inv_rho[i];
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    const double rhoi = rho[i], pi = p[i];
    const double p_over_rho2 = pr2[i];
    double axi = 0, ayi = 0, azi = 0, cont = 0, diff = 0;

    std::array<NeighbourGrid::Range, 9> rows;
    const long cell = grid.cell_of_sorted(i);
    const int nrows = grid.neighbour_rows(cell, rows);
    for (int r = 0; r < nrows; ++r) {
      for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j) {
        const double dx = xi - x[j], dy = Dim == 3 ? yi - y[j] : 0.0, dz = zi - z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= support2 || r2 < 1e-24 * support2) continue;
        const double inv_r = 1.0 / std::sqrt(r2), q = r2 * inv_r * inv_h;
        const double fc = kernel_f<Base>(q, inv_r, sig_base);
        const double fp = kernel_f<Press>(q, inv_r, sig_press);
        const double rhoj = rho[j];
        const double vol = m * inv_rho[j];
        const double u_dot_r =
            (vxi - vx[j]) * dx + (Dim == 3 ? (vyi - vy[j]) * dy : 0.0) + (vzi - vz[j]) * dz;
        cont += vol * u_dot_r * fc;
        // One division serves the viscosity's 1/(rho_bar (r^2 + eta^2)) and delta-SPH's
        // r^2 / (r^2 + eta^2).
        const double rho_sum = rhoi + rhoj;
        const double inv_den = 1.0 / (rho_sum * (r2 + eta2));
        const double h_dot_r = hx * dx + hy * dy + hz * dz;
        diff += vol * (rhoi - rhoj - h_dot_r) * fc * r2 * rho_sum * inv_den;
        const double pressure = -m * (p_over_rho2 + pr2[j]) * fp;
        const double viscous = 2.0 * m * visc * u_dot_r * inv_den * fc;
        const double s = pressure + viscous;
        axi += s * dx;
        if constexpr (Dim == 3) ayi += s * dy;
        azi += s * dz;
      }
    }
    double drho = rhoi * cont + diffusion * diff;

    if (src.solids) {
      const SolidParticles& s = *src.solids;
      std::array<NeighbourGrid::Range, 9> srows;
      const int ns = src.solid_grid->neighbour_rows(cell, srows);
      for (int r = 0; r < ns; ++r) {
        for (std::uint32_t j = srows[r].first; j < srows[r].second; ++j) {
          const double dx = xi - s.x[j], dy = Dim == 3 ? yi - s.y[j] : 0.0, dz = zi - s.z[j];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= support2 || r2 < 1e-24 * support2) continue;
          const double dist = std::sqrt(r2), inv_r = 1.0 / dist, q = dist * inv_h;
          const double fc = kernel_f<Base>(q, inv_r, sig_base);
          const double fp = kernel_f<Press>(q, inv_r, sig_press);
          const double vs = s.volume[j];
          // eq. (13) with the fluid-equivalent mass m_s = rho_ref V_s.
          const double pressure = -k.rho_ref * vs * (s.p[j] + pi) * inv_rho[i] * inv_rho[i] * fp;
          axi += pressure * dx;
          if constexpr (Dim == 3) ayi += pressure * dy;
          azi += pressure * dz;
          // eq. (12): 2 rho_a [(u_s - u_a).n_s] (n_s . r_sa) F V_s, r_sa = -r_as.
          const double un = (s.vx[j] - vxi) * s.nx[j] + (s.vy[j] - vyi) * s.ny[j] +
                            (s.vz[j] - vzi) * s.nz[j];
          const double n_dot_r = -(s.nx[j] * dx + s.ny[j] * dy + s.nz[j] * dz);
          drho += 2.0 * rhoi * un * n_dot_r * fc * vs;
        }
      }
    }

    f.ax[i] = axi + gx;
    f.ay[i] = Dim == 3 ? ayi + gy : 0.0;
    f.az[i] = azi + gz;
    f.drho[i] = drho;
  }
}

template <int Dim>
void dispatch_shapes(const FluidConstants& k, FluidParticles& f, const NeighbourGrid& grid,
                     const RateSources& src) {
  using S = KernelShape;
  const bool anti = k.pressure == S::AntiClustering;
  if (k.base == S::CubicSpline) {
    anti ? rates_kernel<Dim, S::CubicSpline, S::AntiClustering>(k, f, grid, src)
         : rates_kernel<Dim, S::CubicSpline, S::CubicSpline>(k, f, grid, src);
  } else {
    anti ? rates_kernel<Dim, S::WendlandC2, S::AntiClustering>(k, f, grid, src)
         : rates_kernel<Dim, S::WendlandC2, S::WendlandC2>(k, f, grid, src);
  }
}

}  // namespace

void compute_fluid_rates(const FluidConstants& k, FluidParticles& f, const NeighbourGrid& grid,
                         const RateSources& sources) {
  if (k.dim == 2)
    dispatch_shapes<2>(k, f, grid, sources);
  else
    dispatch_shapes<3>(k, f, grid, sources);
}

double lattice_gradient_consistency(KernelShape shape, int dim, double h, double dx) {
  const Kernel w{shape, dim, h};
  const int reach = static_cast<int>(std::ceil(2.0 * h / dx));
  const double volume = std::pow(dx, dim);
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = (dim == 3 ? -reach : 0); j <= (dim == 3 ? reach : 0); ++j)
      for (int l = -reach; l <= reach; ++l) {
        const double r = dx * std::sqrt(double(i * i + j * j + l * l));
        if (r > 0.0 && r < 2.0 * h) sum -= volume * r * r * w.f(r);
      }
  return sum / dim;
}

void add_semi_analytic_terms(const FluidConstants& k, FluidParticles& f,
                             const SemiAnalyticWalls& walls, RateDiagnostics& diag) {
  const std::size_t n = f.size();
  const double visc = k.alpha * k.c * k.h;
  diag.wall_distance.assign(n, std::numeric_limits<double>::infinity());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    WallTerms t;
    if (!walls.terms(Vec3(f.x[i], f.y[i], f.z[i]), t)) continue;
    const Vec3 u(f.pvx[i], f.pvy[i], f.pvz[i]);
    const double rho = f.prho[i];
    // Frontier terms of eq. (2): the virtual continuum in V_h' carries the hydrostatic
    // extrapolation of p_a (grad_p, moment_p) and the mirrored normal velocity (viscosity).
    Vec3 a = (2.0 * f.p[i] / rho) * t.grad_p + t.moment_p.transpose() * k.g +
             (2.0 * visc) * (t.viscosity * u);
    if (t.distance < 0.25 * k.dx && u.dot(t.normal) < 0.0)
      a += elastic_reaction(k, t.distance) * t.normal;
    f.ax[i] += a.x();
    if (k.dim == 3) f.ay[i] += a.y();
    f.az[i] += a.z();
    // Frontier term of eq. (1) with fixed walls (u_w = 0): the mirrored normal velocity.
    f.drho[i] -= 2.0 * rho * t.continuity.dot(u);
    diag.wall_distance[i] = t.distance;
  }
}

void compute_solid_pressures(const FluidConstants& k, const FluidParticles& f,
                             const NeighbourGrid& grid, SolidParticles& s) {
  const Kernel w{k.base, k.dim, k.h};
  const double support2 = 4.0 * k.h * k.h;
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    std::array<NeighbourGrid::Range, 9> rows;
    const Vec3 xs(s.x[j], s.y[j], s.z[j]);
    const Vec3 ns(s.nx[j], s.ny[j], s.nz[j]);
    const Vec3 as(s.ax[j], s.ay[j], s.az[j]);
    const double g_minus_a_n = (k.g - as).dot(ns);
    const int nrows = grid.neighbour_rows_of_point(xs, rows);
    double num = 0.0, den = 0.0;
    for (int r = 0; r < nrows; ++r) {
      for (std::uint32_t i = rows[r].first; i < rows[r].second; ++i) {
        const Vec3 d = xs - Vec3(f.x[i], f.y[i], f.z[i]);
        const double r2 = d.squaredNorm();
        if (r2 >= support2) continue;
        const double depth = d.dot(ns);
        if (depth <= 1e-12) continue;  // only fluid particles that see the solid particle
        const double weight = w.w(std::sqrt(r2)) * k.mass / f.prho[i];
        num += (f.p[i] + f.prho[i] * g_minus_a_n * depth) * weight;
        den += weight;
      }
    }
    // Shepard normalisation only with enough fluid around, as SPHERA (sum W V > 1e-3). No
    // tension: a free-slip solid pushes on the water but never pulls it (SPHERA's minimum
    // limiter); a negative p_s would draw fluid into a gate lifting off the floor.
    s.p[j] = std::max(0.0, den > 1e-3 ? num / den : num);
  }
}

}  // namespace flotsam
