// Particle shifting next to bodies (after Lind et al. 2012, J. Comput. Phys. 231:1499): each
// fluid particle within the support of a body particle moves down the gradient of the kernel's
// filled share C = sum_j V_j W + sum_s V_s W + gamma_walls, dr = -coefficient h^2 grad C, at most
// max_step dx a step. Its density follows the hydrostatic profile over the shift,
// rho += rho_ref g.dr / c^2; its velocity is kept.
//
// Two uses (simulation_settle.cpp, simulation.cpp):
//  - the packing of time.settle: the rows next to a held body fill the gaps that the lattice's
//    cut left round it;
//  - fluid.body_shifting: at every step, so that the water can fill a gap that a moving body
//    opens. Without it the rows of a thin layer cannot rearrange: three rows of water under a
//    block lifting off a floor stretch rather than take in a fourth, the stretched rows' density
//    and pressure fall, and the block is held down (README, "Particle shifting next to bodies").
#pragma once

#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/neighbour_grid.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

struct ShiftRule {
  double coefficient = 0.2;  // dr = -coefficient h^2 grad C
  double max_step = 0.02;    // the largest shift of one step, in dx
  // Where C < 0.9 the kernel reaches the air: a free surface, where C falls for want of water
  // and not of packing. `true`: such a particle keeps only the part of its shift that is not
  // upward (it may still move sideways into a gap at a waterline, and still water's surface
  // stays level); `false`: it does not move (a surface in motion is left to the flow).
  bool surface_moves_sideways = true;
};

// Shifts the fluid particles within 2h of a body particle (kind 1). `walls` may be null (no
// semi-analytic frontier). `scratch` holds one shift per fluid particle between the passes.
void shift_fluid_near_bodies(const FluidConstants& k, const ShiftRule& rule,
                             const SolidParticles& s, const NeighbourGrid& solid_grid,
                             const NeighbourGrid& grid, const SemiAnalyticWalls* walls,
                             FluidParticles& f, std::vector<Vec3>& scratch);

}  // namespace flotsam
