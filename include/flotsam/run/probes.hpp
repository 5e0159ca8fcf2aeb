// Probes: point measurements of the fluid, written to probes.csv.
//  - free-surface: the height of the free surface above a horizontal position, the highest z
//    where the fluid fraction (Shepard sum sum_b V_b W, completed by the walls' gamma) is 1/2;
//  - pressure: p at a point, extrapolated from each neighbour hydrostatically
//    (p_b + rho_b g.(x - x_b), as eq. 14 does for bodies) and Shepard-averaged;
//  - velocity: the Shepard average of u (rows velocity-x/y/z and the speed);
//  - front: the largest x.direction over fluid particles with at least two fluid neighbours
//    (so a lone splash does not count).
#pragma once
#include <string>
#include <vector>

#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/neighbour_grid.hpp"

namespace flotsam {

struct ProbeValue {
  std::string quantity;
  double value;
};

struct ProbeContext {
  const FluidConstants& k;
  const FluidParticles& fluid;   // positions, rho, velocities and p of the current state
  const std::vector<double>& pressure;
  const NeighbourGrid& grid;
  const SemiAnalyticWalls* walls;  // may be null
  double floor_z;                  // reported as the free surface of a dry column
};

std::vector<ProbeValue> measure_probe(const ProbeSpec& probe, const ProbeContext& ctx);

const char* probe_quantity_name(ProbeQuantity q);

}  // namespace flotsam
