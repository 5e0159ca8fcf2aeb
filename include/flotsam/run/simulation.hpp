// A simulation = a constant model (what the scene is, built once) and a mutable state (what
// changes each step), like MuJoCo's mjModel/mjData. No global state: two simulations can run
// side by side.
//
// One step (DESIGN.md "One step, as data flows"), leap-frog in kick-drift-kick form with one
// evaluation of the rates per step (second order for the conservative forces):
//   1. dt from the CFL, the acceleration bound (and dt collapse -> watchdog);
//   2. half kick u += dt/2 a, rho += dt/2 drho; drift x += dt u;
//   3. neighbour grid: counting sort, particles reordered into cell order;
//   4. predicted fields at the new positions: u* = u + dt/2 a, rho* = rho + dt/2 drho,
//      p* from the equation of state eq. (3);
//   5. solid-particle pressures eq. (14) (particle walls); fluid rates eq. (1)-(2) with the
//      frontier terms;
//   6. second half kick with the new rates; equation of state;
//   7. watchdog (NaN, density range, domain, walls, fluid inside bodies).
// With rigid bodies (METHOD.md sections 3 and 5), after the drift: the fluid's force and moment
// of the last evaluation go to Bullet, which advances every dynamic body by exactly dt
// (kinematic bodies take their scripted pose at t + dt); the body particles follow (eq. 9-10)
// and are sorted into the solid grid; the rates then give their pressures (eq. 14), the fluid
// terms (eq. 12-13) and the new loads (eq. 7-8), with SPHERA's elastic safety reaction at body
// surfaces (its push on the fluid and the opposite one on the body).
// Bullet's semi-implicit Euler is a leap-frog whose velocities live at half steps; the first step
// gives the body half a kick so that they do, and the velocity the fluid sees (and bodies.csv
// reports) is carried to the step's end: v(t) = v_bullet + dt/2 a.
// Impacts (METHOD.md section 4): with impact.model boundary-force the paper's contact forces
// (eq. 15-18) are evaluated with the fluid's loads and join them on the way to Bullet; with
// impact.model bullet, Bullet's own contacts act inside its step and the contact force reported
// is what its step did beyond the loads and gravity.
// Stages a scene does not need are not built: the list is in Model::stages.
#pragma once
#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/body/free_slip_Adami2012.hpp"
#include "flotsam/body/rigid_world.hpp"
#include "flotsam/frontier/openings.hpp"
#include "flotsam/body/particle_shifting_Lind2012.hpp"
#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/impact/boundary_force_Monaghan2005.hpp"
#include "flotsam/io/checkpoint_h5.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/neighbour_grid.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

struct Model {
  Scene scene;
  FluidConstants k;
  Box domain;                               // particles outside stop the run
  double floor_z = 0.0;                     // lowest frontier point (dry probes report it)
  std::optional<SemiAnalyticWalls> walls;   // only with semi-analytic frontiers
  // fluid.body_mirror_fill with bodies: a flat face's kernel share (mirror_velocity_Marrone2011)
  std::optional<semi_analytic::PlaneIntegrals> flat_face;
  WallGeometry semi_analytic_walls;         // faces of the `kind: semi-analytic` frontiers
  WallGeometry particle_walls;              // faces of the `kind: particles` frontiers
  WallGeometry all_walls;                   // every frontier's faces (bodies' overlaps, contacts)
  std::vector<FrontierOpening> openings;    // where the fluid may leave (open frontiers' rims)
  BodySetup bodies;                         // rigid bodies and their body particles (may be none)
  double acceleration_cap = 0.0;            // |a_s| <= 10 |g| for body particles (eq. 14)
  bool bullet_contacts = false;             // impact.model: bullet (Bullet's own contacts)
  bool dry = false;                         // no fluid at all: only bodies and contacts
  bool body_shifting = false;               // fluid.body_shifting, with bodies in water
  bool body_pressure_difference = false;   // fluid.body_pressure_gradient, with bodies in water
  std::vector<std::string> stages;          // the stages built, in step order
  std::vector<std::string> setup_notes;     // what set-up did (removed particles, timings)
};

struct State {
  FluidParticles fluid;
  SolidParticles solids;   // wall particles (kind: particles frontiers), then body particles
  NeighbourGrid grid;      // fluid particles
  NeighbourGrid solid_grid;
  RateDiagnostics diagnostics;
  NearBodyMoments near_body;  // of the difference form next to bodies (scratch of the rates)
  double t = 0.0;
  double dt = 0.0;         // of the last step
  double dt_now = 0.0;     // of the step being taken (0 before the first)
  double dt_first = 0.0;
  long steps = 0;
  // Rigid bodies (empty without them).
  std::unique_ptr<RigidWorld> world;
  std::vector<BodyKinematics> body_kinematics;  // at t, what the body particles follow
  std::vector<BodyLoad> body_loads;             // from the fluid, at t (eq. 7-8)
  std::vector<BodyLoad> contact_loads;          // from contacts: at t (boundary-force), or over
                                                // the last step (bullet)
  std::vector<Vec3> contact_impulses;           // running sum of contact force x dt, per body
  // The paper's impact model, with its held impact velocities (eq. 16); only when the scene
  // uses it and something can touch.
  std::unique_ptr<BoundaryForceContacts> contacts;
  std::vector<RigidBodyState> bullet_states;    // Bullet's, after its last step
  long capped_accelerations = 0;                // body-particle steps with |a_s| capped
  long fluid_left = 0;                          // fluid particles taken out through openings
  long spray_removed = 0;                       // spray taken out by the watchdog (remove_spray)
  // The thinnest and densest fluid the watchdog saw after each step (spray taken out not
  // counted), over the steps this process ran: how far the weakly compressible fluid was
  // compressed, and how near the watchdog's range it came.
  double density_min_seen = std::numeric_limits<double>::infinity();
  double density_max_seen = 0.0;
  long settle_steps = 0;                        // steps of time.settle (not in `steps`)
  double settle_residual_speed = 0.0;           // the fastest fluid particle when it ended
  double settle_kinetic = 0.0;                  // sum of v^2 after the last settling step
  long settle_stops = 0;                        // kinetic-energy peaks where the fluid was stopped
  std::vector<Vec3> shift_scratch;              // shift_fluid_near_bodies()' shifts
  SafetyScratch safety;                         // scratch of the bodies' safety reaction
  std::map<std::string, double> stage_seconds;
  // scratch buffers, kept to avoid allocating in the step
  std::vector<std::uint32_t> order;
  std::vector<double> scratch;
  std::vector<std::int32_t> scratch_id;
};

class Simulation {
 public:
  // Builds the model and the initial state (hydrostatic density in each fluid block).
  // Throws InputError for a scene that cannot be built.
  explicit Simulation(const Scene& scene);

  // Advances one step; throws UnstableRun with what diverged, where and when.
  void step();

  // time.settle (simulation_settle.cpp): before the clock starts, the fluid relaxes for that
  // long around bodies held still (damped, and packed into the lattice's gaps over the first
  // half), and is then made still. Does nothing when time.settle is 0 or the clock has passed
  // the start (a restart).
  void settle();

  // Checkpoints (simulation_checkpoint.cpp): the whole mutable state, and its restoration into a
  // simulation built from the same scene (InputError when the checkpoint does not fit it). The
  // restored simulation continues bit for bit as the saved one would have.
  Checkpoint snapshot() const;
  void restore(const Checkpoint& checkpoint);

  // Before a particle frame is written: a dry scene (no fluid) moves its body particles only then.
  void prepare_frame();

  // The dt the next step will take.
  double next_dt() const;

  const Model& model() const { return model_; }
  const State& state() const { return state_; }
  long particle_count() const { return static_cast<long>(state_.fluid.size()); }

 private:
  void build_fluid();
  void build_frontiers();
  void build_bodies();
  void advance_bodies(double dt);
  void sort_solids();
  void sort_particles();
  // The rates the first step's half kick reads, of the state as it is: sorts, predicts with
  // dt = 0 and evaluates (at set-up, and when settling ends).
  void prime_rates();
  void predict(double half_dt);
  void evaluate_rates();
  void check_state();  // stops an unstable run; records the density's extremes
  void remove_fluid_that_left();
  void remove_spray();
  void keep_only(const std::vector<std::uint32_t>& keep);  // fluid particles `keep` lists
  void settle_step();       // after each settling step: damps, and packs over the first half
  void damp_settling();     // kinetic damping while settling (simulation_settle.cpp)
  void shift_into_gaps();   // moves the water next to held bodies into the lattice's gaps (same)
  void shift_near_bodies(const ShiftRule& rule);  // particle_shifting_Lind2012.hpp
  std::pair<double, double> density_range() const;      // the watchdog's, in kg/m3
  const char* rigid_stage() const;  // the Bullet step's stage name
  void check_bodies_in_domain() const;
  void evaluate_contacts();
  void add_contact_impulses(double dt);

  Model model_;
  State state_;
  bool holding_bodies_ = false;  // during settle(): the bodies stay where they are, at rest
};

}  // namespace flotsam
