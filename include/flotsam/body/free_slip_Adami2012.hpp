// The fluid-body coupling of the paper (METHOD.md section 3), free slip, after Adami et al.
// 2012 as adapted by Amicarelli et al.: the body side. The fluid side (eq. 12-14) is in
// sph/fluid_rates, which treats body particles like any solid particle.
//
// Each step the body particles follow their body (eq. 9-10) and carry to the fluid the velocity
// and the acceleration a_s of eq. (14); after the rates, the pressures p_s of the surface
// particles are summed into the force and moment on the body (eq. 7-8).
#pragma once
#include <cstdint>
#include <vector>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/core/types.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/neighbour_grid.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

// A body's rigid motion at one time (centre of mass, rotation from the set-up attitude).
struct BodyKinematics {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero(), angular_acceleration = Vec3::Zero();
};

struct BodyLoad {
  Vec3 force = Vec3::Zero();   // eq. (7): sum p A n over the surface particles
  Vec3 moment = Vec3::Zero();  // eq. (8): about the centre of mass
};

// eq. (9)-(10): positions x = c + R offset, velocities u = v + w x (x - c) and normals R n of
// the body particles in `solids` (those with source >= 0), and their accelerations
// a_s = a + alpha x r + w x (w x r) at their proxy surface particle, with |a_s| capped at
// `acceleration_cap` (METHOD.md section 3: SPHERA's 10|g| guard against impact spikes).
// Returns how many particles had their acceleration capped.
long place_body_particles(const BodyParticleModel& model, const std::vector<BodyKinematics>& kin,
                          double acceleration_cap, SolidParticles& solids);

// eq. (7)-(8) from the pressures p_s of eq. (14). A surface particle sits half a spacing inside
// the surface while its pressure acts on the surface, so p_s is carried to the surface point
// with the same free-slip extrapolation as eq. (14):
//   p_surface = p_s + rho_ref [(g - a_s) . n_s] [(x_surface - x_s) . n_s];
// without it a floating body would lose the buoyancy of a layer dx_s/2 thick on every face.
std::vector<BodyLoad> body_loads(const FluidConstants& k, const BodyParticleModel& model,
                                 const std::vector<BodyKinematics>& kin,
                                 const SolidParticles& solids);

// SPHERA's elastic safety reaction (as at semi-analytic walls), at body surfaces: a fluid
// particle closer than dx/4 to a body's surface and still approaching it is pushed back along
// the surface normal with -c^2 ln((h + d - dx/4)/h)/h, and the body takes the opposite force and
// its moment. It never acts in a resolved flow; near a free surface, where the pressures that keep
// fluid out of a body vanish, it keeps a particle from slipping into a body's edge. d is measured
// to the surface point of the nearest surface particle within the support.
struct SafetyScratch {  // per fluid particle, kept between steps to avoid allocating in the step
  std::vector<Vec3> push;                // the reaction's acceleration
  std::vector<std::int32_t> pushed_by;   // the solid particle that pushed, or -1
};
void add_body_safety_reaction(const FluidConstants& k, const BodyParticleModel& model,
                              const std::vector<BodyKinematics>& kin, const SolidParticles& solids,
                              const NeighbourGrid& solid_grid, const NeighbourGrid& fluid_grid,
                              FluidParticles& fluid, std::vector<BodyLoad>& loads,
                              SafetyScratch& scratch);

}  // namespace flotsam
