// The fluid rates of one evaluation: continuity eq. (1) and momentum eq. (2) of the paper, with
// their frontier terms (semi-analytic walls) and the free-slip solid terms eq. (12)-(13).
//
// For fluid particle a and fluid neighbour b (r_ab = x_a - x_b, u_ab = u_a - u_b,
// F = (1/r) dW/dr, V_b = m/rho_b):
//   drho_a/dt = rho_a sum_b V_b (u_ab . r_ab) F_c                              continuity, eq. (1)
//             + 2 delta h c sum_b V_b (rho_a - rho_b - rho_ref g.r_ab / c^2) F_c r^2/(r^2+eta^2)
//                                       delta-SPH (Molteni & Colagrossi 2009, Fourtakas et al. 2019)
//   du_a/dt   = -sum_b m (p_a/rho_a^2 + p_b/rho_b^2) r_ab F_p                  pressure, eq. (2)
//             + sum_b m alpha c h (u_ab . r_ab) / (rho_bar (r^2 + eta^2)) r_ab F_c
//                                       Monaghan viscosity, every pair (as SPHERA), beta = 0
//             + g + frontier terms + solid terms
// Solid terms: eq. (13) with p_s of eq. (14); eq. (12) with, for body particles, the mirrored
// flow u_g of mirror_velocity_Marrone2011 as the neighbour velocity, rho_a V_s (u_a - u_g).r_as F_c,
// where the fluid particle sees s ((x_s - x_a).n_s > 0), and eq. (12) as written elsewhere.
// F_c is the base kernel's (cubic spline or Wendland), F_p the pressure kernel's (the
// anti-clustering kernel by default); eta^2 = 0.01 h^2. The rates are evaluated at predicted
// fields (pvx.., prho, p) and written to ax, ay, az, drho. With fluid.body_pressure_gradient:
// difference, the pressure term of a particle next to a body is turned into the difference form
// after the walls' terms (pressure_near_bodies.hpp); the passes here record what it needs.
#pragma once
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/kernels.hpp"
#include "flotsam/sph/neighbour_grid.hpp"
#include "flotsam/sph/pressure_near_bodies.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

// The velocity a body particle shows the continuity term eq. (12) (see
// mirror_velocity_Marrone2011.hpp): the fluid particle's own velocity mirrored (the paper's
// eq. 12 as written), or the fluid velocity at the body particle's mirror point, mirrored,
// interpolated by Shepard or by a linear fit (the default); or, with BodyVelocity, the body
// particle's own rigid velocity in the full vector form (Adami et al. 2012), over every body
// particle in the support.
enum class BodyContinuity { OwnVelocity, MirrorShepard, MirrorLinear, BodyVelocity };

// Whether body particles show eq. (12) the flow at their mirror points (which must then be
// interpolated before the rates, compute_mirror_velocities).
inline bool mirrors_the_flow(BodyContinuity c) {
  return c == BodyContinuity::MirrorShepard || c == BodyContinuity::MirrorLinear;
}

// Constant parameters of the fluid rates (part of the model).
struct FluidConstants {
  int dim = 3;
  double rho_ref = 1000.0;
  double c = 10.0;         // sound speed
  double mass = 1.0;       // particle mass rho_ref dx^d
  double h = 1.0;
  double dx = 1.0;
  double alpha = 0.05;     // Monaghan artificial viscosity
  double delta = 0.1;      // delta-SPH coefficient (0: off)
  Vec3 g = Vec3(0, 0, -9.81);
  KernelShape base = KernelShape::CubicSpline;
  KernelShape pressure = KernelShape::AntiClustering;
  // 1/kappa: the particle sums of the pressure gradient are divided by their lattice
  // consistency kappa (see lattice_gradient_consistency), so that a linear pressure field is
  // balanced exactly on the initial lattice. Semi-analytic wall integrals are exact and are
  // not scaled.
  double pressure_gradient_scale = 1.0;
  BodyContinuity body_continuity = BodyContinuity::MirrorLinear;
  BodyPressureGradient body_pressure = BodyPressureGradient::Symmetric;

  double pressure_of(double rho) const { return c * c * (rho - rho_ref); }  // eq. (3)
};

// kappa = -(1/d) sum_b V_b |x_a - x_b|^2 F(r) over a lattice of spacing dx around a particle:
// the discrete form of -(1/d) tr int r (x) grad W dV, which is exactly 1 for the continuous
// kernel. On a lattice with h = 1.3 dx it is 0.942 for the anti-clustering kernel in 2D (0.965
// in 3D), 1.011 (0.993) for the cubic spline: left alone, the anti-clustering pressure
// gradient would balance gravity only with pressures 6% too high at depth.
double lattice_gradient_consistency(KernelShape shape, int dim, double h, double dx);

// Solid particles the rates pass gathers besides the fluid; null when the scene has none (a
// scene pays only for what it has).
struct RateSources {
  const SolidParticles* solids = nullptr;
  const NeighbourGrid* solid_grid = nullptr;  // same geometry as the fluid grid
  // Where the pass records the moments of the difference form next to bodies
  // (pressure_near_bodies.hpp); null: none are recorded.
  NearBodyMoments* near_body = nullptr;
};

// Per-particle by-products of the rates pass that the watchdog and probes read.
struct RateDiagnostics {
  std::vector<double> wall_distance;  // signed distance to the nearest semi-analytic wall
                                      // (+inf where none is within 2h)
};

// Fluid-fluid terms, solid terms eq. (12)-(13) and gravity; overwrites ax, ay, az, drho.
void compute_fluid_rates(const FluidConstants& k, FluidParticles& f, const NeighbourGrid& grid,
                         const RateSources& sources);

// Adds the semi-analytic frontier terms of eq. (1)-(2) (see semi_analytic_DiMonaco2011.hpp)
// and SPHERA's elastic safety reaction (a particle closer than dx/4 to a wall and approaching
// it is pushed back: -c^2 ln((h + d - dx/4)/h)/h along the normal); records wall distances.
// With `near_body`, also adds the walls' share gamma and -rho grad_p to the moments of the
// particles marked there.
void add_semi_analytic_terms(const FluidConstants& k, FluidParticles& f,
                             const SemiAnalyticWalls& walls, RateDiagnostics& diag,
                             NearBodyMoments* near_body = nullptr);

// The pressure p_s of every solid particle from its fluid neighbours, eq. (14), free slip:
// p_s = sum_a [p_a + rho_a ((g - a_s).n_s)((x_s - x_a).n_s)] W_as V_a / sum_a W_as V_a over
// the fluid particles that see it ((x_s - x_a).n_s > 0); 0 when no fluid is near, and never
// below 0 (a solid does not pull on the water).
void compute_solid_pressures(const FluidConstants& k, const FluidParticles& f,
                             const NeighbourGrid& grid, SolidParticles& s);

}  // namespace flotsam
