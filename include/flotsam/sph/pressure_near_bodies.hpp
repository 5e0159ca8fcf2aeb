// The pressure gradient next to bodies in difference form (fluid.body_pressure_gradient:
// difference; the default, `symmetric`, is the paper's eq. (13) as written).
//
// The symmetric form of eq. (2) and (13), -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W_ab, is
// the difference form -sum_b m_b (p_b/rho_b^2 - p_a/rho_a^2) grad W_ab plus the zeroth-order
// term -2 (p_a/rho_a^2) G_a, G_a = sum_b m_b grad_a W_ab over every pair (fluid, solid
// particles with m_s = rho_ref V_s, and the walls' integral). G_a vanishes only where the
// support is filled evenly. Next to a body it is the mismatch between the fluid's particles and
// the body's lattice, and it is multiplied by the full pressure, hydrostatic part included.
// It then acts as a spring that ties the first rows of water to the body's particles. Measured
// (2D square, 0.05 m, 0.2 m under the surface, accelerated sideways at 2.875 m/s2, g = 19.62):
// the first row in front of it moved at 91% of its speed, and the force on the square grew
// from 1.08 to 1.94 times the potential flow's m_a a over 30 ms. The force grew with g and
// with the body lattice's density (dx/dx_s), and did not change with dx or c. The difference
// form is exact for a linear pressure field whatever the particles' arrangement; with it the
// force stays at m_a a within 3% (README, "The pressure gradient next to bodies"; test
// BodyCases.AcceleratedSquareFeelsThePotentialFlowAddedMassAtDepth).
//
// Off by default: with it the floating cube (cases/floating-cube) rolls away from face-up too
// slowly to pass (README).
//
// The term is taken out only where it is spurious:
//  - next to a body: a fluid particle with a body particle in its support;
//  - where the support is filled: where the kernel reaches the air, G_a stands for the air's
//    p = 0, so the share filled, sum_b V_b W_ab + gamma (fluid, solids, walls), weighs it from 0
//    at 0.9 to 1 at 0.97 (next to a submerged body it is 0.999-1.012);
//  - in compression (p_a > 0): in tension the body pair is bounded (p_s + p_a >= 0,
//    fluid_rates.cpp), and the form it bounds is the symmetric one.
// Away from bodies the symmetric form is kept: there its term regularises the particles.
#pragma once

#include <cstdint>
#include <vector>

#include "flotsam/sph/fluid_particles.hpp"

namespace flotsam {

struct FluidConstants;

enum class BodyPressureGradient { Symmetric, Difference };

// Per fluid particle, filled by the rates pass (compute_fluid_rates: fluid and solid pairs;
// add_semi_analytic_terms: the walls) where a body particle is in its support.
struct NearBodyMoments {
  std::vector<std::uint8_t> near;  // 1: a body particle is in the support
  std::vector<double> gx, gy, gz;  // G_a = sum_b m_b grad_a W_ab (pressure kernel, scaled)
  std::vector<double> share;       // sum_b V_b W_ab (base kernel) + gamma of the walls

  void reset(std::size_t n);
};

// a_a += 2 w(share) max(p_a, 0)/rho_a^2 G_a at every particle marked near a body.
void apply_difference_form_near_bodies(const FluidConstants& k, const NearBodyMoments& moments,
                                       FluidParticles& f);

}  // namespace flotsam
