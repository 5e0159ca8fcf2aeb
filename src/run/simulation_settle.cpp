// time.settle: the fluid relaxes around bodies held still before the clock starts.
//
// Why: the fluid is set up on a lattice, cut where a body is. Round a face that is not aligned
// with the lattice (a disc, a tilted cube, a wedge's flank) the cut leaves gaps of up to a
// spacing, and the first row of water falls into them, compressed, before the pressure of
// eq. (13) holds it. That skin relaxes slowly: a disc of radius 0.05 m held 0.2 m deep in 2D
// (dx = 0.005 m) felt 93 N/m in its first 0.1 s where Archimedes gives 77, and 77.5 only after
// 0.9 s; released at once with the density of water it rose 0.21 m in 0.7 s and broke the
// surface, where after 1 s of settling it moved 12 mm and stopped. An experiment starts from
// still water round a body at rest: settling is how the set-up gets there.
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

}  // namespace flotsam
