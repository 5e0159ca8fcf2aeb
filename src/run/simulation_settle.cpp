// time.settle: the fluid relaxes around bodies held still before the clock starts.
//
// Why: the fluid is set up on a lattice, cut where a body is (displaced_fluid.hpp). Round a face
// that is not on the lattice's cell planes (a disc, a tilted cube, a wedge's flank) the first
// row stands from dx/2 to a spacing off it, where dx/2 is even, and the water falls in,
// compressed, where it stands far, before the pressure of eq. (13) holds it. That skin relaxes
// slowly: a disc of radius 0.05 m held 0.2 m deep in 2D (dx = 0.005 m) felt 93 N/m in its
// first 0.1 s where Archimedes gives 77, and 77.5 only after 0.9 s; released at once with the
// density of water it rose 0.21 m in 0.7 s and broke the surface, where after 1 s of settling it
// moved 12 mm and stopped (measured with the earlier half-spacing cut). An experiment starts
// from still water round a body at rest: settling is how the set-up gets there.
#include <algorithm>
#include <cmath>

#include "flotsam/body/free_slip_Adami2012.hpp"
#include "flotsam/core/errors.hpp"
#include "flotsam/run/simulation.hpp"

namespace flotsam {

void Simulation::settle() {
  const double start = model_.scene.time.start, duration = model_.scene.time.settle;
  if (!(duration > 0.0) || model_.dry || state_.t > start) return;
  SolidParticles& s = state_.solids;
  // Held: the fluid sees every body at rest where it starts (a wedge's entry speed, a script's
  // first velocity come back when the clock starts).
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.kind[j] != 1) continue;
    s.vx[j] = s.vy[j] = s.vz[j] = 0.0;
    s.ax[j] = s.ay[j] = s.az[j] = 0.0;
  }
  holding_bodies_ = true;
  state_.settle_kinetic = 0.0;
  state_.t = start - duration;
  try {
    while (state_.t < start - 1e-12 * duration) step();
  } catch (const UnstableRun& e) {
    holding_bodies_ = false;
    throw UnstableRun(std::string("while the fluid settled before the start (time.settle): ") +
                      e.what());
  }
  holding_bodies_ = false;
  state_.t = start;

  // Still water: what is left of the settling's motion is dropped, so the run starts from rest
  // as the experiment does; the largest speed dropped is reported (settle longer if it is not
  // small against the flow to come).
  FluidParticles& f = state_.fluid;
  double u2 = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    u2 = std::max(u2, f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]);
    f.vx[i] = f.vy[i] = f.vz[i] = 0.0;
  }
  state_.settle_residual_speed = std::sqrt(u2);
  if (state_.world)
    place_body_particles(model_.bodies.particles, state_.body_kinematics, model_.acceleration_cap,
                         s);
  // The first step's half kick reads these rates: they must be those of the still state (and
  // spray taken out in the last step left the grid unsorted).
  prime_rates();
}

// Kinetic damping (Cundall's dynamic relaxation): the fluid's kinetic energy is followed step by
// step, and when it falls, the motion has passed a peak of its swing towards the equilibrium,
// so every velocity is set to zero there and the swing starts again from nearer the rest state.
// Why: left to itself the fall of the first row into the gaps dies out slowly: the artificial
// viscosity (alpha 0.05) takes little of its energy, and a damping rate would have to suit both
// the acoustic swing of one row (c/h) and the sloshing of the whole tank (sqrt(g/H)); the peaks
// need no rate.
void Simulation::damp_settling() {
  FluidParticles& f = state_.fluid;
  const std::size_t n = f.size();
  double kinetic = 0.0;
#pragma omp parallel for schedule(static) if (n > 8192) reduction(+ : kinetic)
  for (std::size_t i = 0; i < n; ++i)
    kinetic += f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i];
  if (kinetic < state_.settle_kinetic) {
    std::fill(f.vx.begin(), f.vx.end(), 0.0);
    std::fill(f.vy.begin(), f.vy.end(), 0.0);
    std::fill(f.vz.begin(), f.vz.end(), 0.0);
    kinetic = 0.0;
    ++state_.settle_stops;
  }
  state_.settle_kinetic = kinetic;
}

// The packing: the rows next to a held body shift into the gaps that the lattice's cut left
// round it (particle_shifting_Lind2012.hpp), 0.2 h^2 grad C a step.
// Why: damping alone ends in the wrong still state. With continuity density the water does not
// see a gap as lower pressure; the first row stops short of it where a raised pressure balances
// the missing share of its support, and that pressure reaches the body through eq. (14). A
// 49 x 24 mm block of density 800.52 held at its floating draft (2D, dx = 2 mm; its sides a
// quarter spacing off the cell planes, its bottom 0.4; stable face-up, GM = 8 mm) feels, over
// 0.3 s, 12.1 N/m against its weight of 9.24 without settling and 10.2 N/m after 0.2 s of
// settling with this packing (13.3 and 11.5 with the earlier half-spacing cut): the packing
// takes away only part of the raised pressure, since evening the rows of a face parallel to the
// lattice needs the water to slide along it. Aligned with the lattice the same body floats
// within 0.15 deg without any of this.
// Near a free surface the air also lowers C: there the shift keeps no upward part (still water's
// surface is level; the rise would lift the surface rows off), but may still move the water
// sideways into a gap at the waterline.
void Simulation::shift_into_gaps() { shift_near_bodies({0.2, 0.02, true}); }

// The first half of the settling packs the water into the gaps; the second lets it find the
// balance of forces that the run starts from, without the packing's push.
void Simulation::settle_step() {
  damp_settling();
  if (state_.t < model_.scene.time.start - 0.5 * model_.scene.time.settle) shift_into_gaps();
}

void Simulation::shift_near_bodies(const ShiftRule& rule) {
  shift_fluid_near_bodies(model_.k, rule, state_.solids, state_.solid_grid, state_.grid,
                          model_.walls ? &*model_.walls : nullptr, state_.fluid,
                          state_.shift_scratch);
}

}  // namespace flotsam
