#include "flotsam/run/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "flotsam/body/displaced_fluid.hpp"
#include "flotsam/frontier/particle_wall_Adami2012.hpp"
#include "flotsam/geometry/lattice_fill.hpp"
#include "flotsam/geometry/mesh_import.hpp"
#include "flotsam/run/setup_limits.hpp"
#include "flotsam/sph/mirror_velocity_Marrone2011.hpp"

namespace flotsam {
namespace {

// Whether p lies in the domain box (2D: in its x-z rectangle, whatever y).
bool in_domain(const Box& d, const Vec3& p, int dim) {
  const bool xz =
      p.x() >= d.min.x() && p.x() <= d.max.x() && p.z() >= d.min.z() && p.z() <= d.max.z();
  return xz && (dim == 2 || (p.y() >= d.min.y() && p.y() <= d.max.y()));
}

using Clock = std::chrono::steady_clock;

// Adds the seconds since `start` to a stage's total.
struct StageTimer {
  std::map<std::string, double>& totals;
  const char* name;
  Clock::time_point start = Clock::now();
  ~StageTimer() { totals[name] += std::chrono::duration<double>(Clock::now() - start).count(); }
};

KernelShape base_shape(KernelKind k) {
  return k == KernelKind::WendlandC2 ? KernelShape::WendlandC2 : KernelShape::CubicSpline;
}

// A kinematic body's motion at one time, as the body particles follow it.
BodyKinematics kinematics_of(const ScriptedMotion& m) {
  BodyKinematics kin;
  kin.centre = m.pose.centre;
  kin.rotation = m.pose.rotation.toRotationMatrix();
  kin.velocity = m.velocity, kin.angular_velocity = m.angular_velocity;
  kin.acceleration = m.acceleration, kin.angular_acceleration = m.angular_acceleration;
  return kin;
}

BodyContinuity body_continuity(BodyContinuityKind k) {
  switch (k) {
    case BodyContinuityKind::MirroredFlowShepard: return BodyContinuity::MirrorShepard;
    case BodyContinuityKind::OwnVelocity: return BodyContinuity::OwnVelocity;
    case BodyContinuityKind::BodyVelocity: return BodyContinuity::BodyVelocity;
    case BodyContinuityKind::MirroredFlow: break;
  }
  return BodyContinuity::MirrorLinear;
}

Box grown(Box b, double margin, int dim) {
  b.min -= Vec3::Constant(margin);
  b.max += Vec3::Constant(margin);
  if (dim == 2) b.min.y() = b.max.y() = 0.0;
  return b;
}

Box merged(const Box& a, const Box& b) {
  return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)};
}

}  // namespace

Simulation::Simulation(const Scene& scene) {
  model_.scene = scene;
  FluidConstants& k = model_.k;
  k.dim = scene.dimensions;
  k.rho_ref = scene.fluid.density;
  k.c = scene.fluid.sound_speed;
  k.dx = scene.resolution.dx;
  k.h = scene.h();
  k.mass = k.rho_ref * std::pow(k.dx, k.dim);
  k.alpha = scene.fluid.artificial_viscosity;
  k.delta = scene.fluid.density_diffusion;
  k.g = scene.gravity;
  k.base = base_shape(scene.fluid.kernel);
  k.pressure = scene.fluid.pressure_kernel == PressureKernelKind::AntiClustering
                   ? KernelShape::AntiClustering
                   : k.base;
  k.pressure_gradient_scale = 1.0 / lattice_gradient_consistency(k.pressure, k.dim, k.h, k.dx);
  state_.t = scene.time.start;
  k.body_continuity = body_continuity(scene.fluid.body_continuity);
  k.body_pressure = scene.fluid.body_pressure == BodyPressureKind::Difference
                        ? BodyPressureGradient::Difference
                        : BodyPressureGradient::Symmetric;

  build_frontiers();
  build_bodies();
  build_fluid();
  // The stages built, in step order (DESIGN.md "One step"): only what the scene needs. A dry
  // scene (bodies and frontiers, no fluid: the impact tests) has no fluid stage at all.
  const bool bodies = !model_.bodies.bodies.empty();
  model_.dry = state_.fluid.size() == 0;
  const bool wet = !model_.dry;
  std::vector<std::string>& st = model_.stages;
  if (wet) st.push_back("neighbour-grid");
  if (bodies) st.push_back(rigid_stage());
  if (bodies && wet) st.insert(st.end(), {"body-particles", "body-pressure"});
  else if (wet && state_.solids.size() > 0)
    st.push_back("particle-wall-pressure");
  if (wet) st.push_back("fluid-rates");
  if (wet && model_.walls) st.push_back("semi-analytic-frontiers");
  model_.body_pressure_difference =
      bodies && wet && model_.k.body_pressure == BodyPressureGradient::Difference;
  if (model_.body_pressure_difference) st.push_back("body-pressure-difference");
  if (bodies && wet) st.push_back("body-loads");
  if (state_.contacts) st.push_back("impact-boundary-force");
  st.push_back("integrate");
  model_.body_shifting = bodies && wet && scene.fluid.body_shifting;
  if (model_.body_shifting) st.push_back("body-shifting");
  st.push_back("watchdog");

  if (bodies && wet && scene.fluid.body_mirror_fill) model_.flat_face = flat_face_integrals(k);
  if (bodies && wet) sort_solids();
  prime_rates();
  check_clock_advances(scene, next_dt());
  state_.stage_seconds.clear();
}

void Simulation::build_bodies() {
  const Scene& scene = model_.scene;
  if (scene.bodies.empty()) return;
  const FluidConstants& k = model_.k;
  const WallGeometry& all_walls = model_.all_walls;  // for the overlap check and the contacts
  // Body particles reach 2h under the surface: every fluid particle in the support of a
  // surface particle then sees a full solid (METHOD.md section 3).
  model_.bodies = flotsam::build_bodies(scene, all_walls, 2.0 * k.h);
  // Without gravity (dry impact tests) there is no scale for a cap, and no fluid to need one.
  model_.acceleration_cap =
      k.g.norm() > 0.0 ? 10.0 * k.g.norm() : std::numeric_limits<double>::infinity();
  const BodySetup& setup = model_.bodies;
  const BodyParticleModel& pm = setup.particles;

  ContactSettings contacts;
  if (scene.impact.model == ImpactModel::Bullet) {
    contacts.enabled = model_.bullet_contacts = true;
    contacts.restitution = scene.impact.restitution;
    contacts.friction = scene.impact.friction;
    // Hulls collide by polygon clipping on their own faces; the margin only pads Bullet's
    // distance queries: a hundredth of the body-particle spacing.
    contacts.margin = 0.01 * scene.body_dx();
  }
  state_.world = std::make_unique<RigidWorld>(k.g, contacts);
  for (const BodyModel& b : setup.bodies) {
    RigidBodySpec spec;
    spec.name = b.name;
    spec.kinematic = b.kinematic;
    spec.mass = b.mass;
    spec.centre = b.centre;
    spec.inertia = b.inertia;
    spec.velocity = b.velocity;
    spec.angular_velocity = b.angular_velocity;
    spec.linear_factor = b.linear_free;
    spec.angular_factor = b.angular_free;
    if (contacts.enabled) spec.surface = b.mesh;
    state_.world->add_body(spec);
    BodyKinematics kin;
    kin.centre = b.centre;
    kin.velocity = b.velocity;
    kin.angular_velocity = b.angular_velocity;
    state_.body_kinematics.push_back(b.script ? kinematics_of(b.script->at(state_.t)) : kin);
    state_.bullet_states.push_back(state_.world->state(static_cast<int>(&b - setup.bodies.data())));
    std::ostringstream note;
    note << "body '" << b.name << "': " << (b.kinematic ? "kinematic" : "dynamic") << ", "
         << b.count << " body particles (" << b.surface_count << " on the surface), dx_s = "
         << scene.body_dx() << " m";
    if (!b.kinematic)
      note << ", mass " << b.mass << (k.dim == 2 ? " kg/m" : " kg") << ", volume " << b.volume
           << (k.dim == 2 ? " m2" : " m3");
    model_.setup_notes.push_back(note.str());
  }
  if (contacts.enabled) {
    // 2D frontiers (segments) become quads across the bodies' prisms, with room to spare.
    double y_min = 0.0, y_max = 0.0;
    for (const BodyModel& b : setup.bodies)
      y_min = std::min(y_min, b.bounds.min.y() - 1.0), y_max = std::max(y_max, b.bounds.max.y() + 1.0);
    for (const ContactFace& face : contact_faces(all_walls)) {
      std::vector<Vec3> polygon;
      for (const WallFace& piece : face.pieces) {
        if (piece.c == piece.b) {
          for (const Vec3& p : {piece.a, piece.b})
            polygon.insert(polygon.end(), {Vec3(p.x(), y_min, p.z()), Vec3(p.x(), y_max, p.z())});
        } else {
          polygon.insert(polygon.end(), {piece.a, piece.b, piece.c});
        }
      }
      // 2h deep: far more than a body moves in a step, and no deeper than the thinnest
      // obstacle a scene resolves (a slab must not come out of the other side of a wall).
      state_.world->add_frontier_face(polygon, face.normal, 2.0 * k.h);
    }
  }
  if (scene.impact.model == ImpactModel::BoundaryForce) {
    std::vector<std::string> frontier_names;
    for (const FrontierSpec& f : scene.frontiers) frontier_names.push_back(f.name);
    auto model =
        std::make_unique<BoundaryForceContacts>(setup, all_walls, k.h, scene.body_dx(), k.dim,
                                                frontier_names, scene.impact.friction, k.g.norm());
    if (model->any_pair()) state_.contacts = std::move(model);
  }
  state_.body_loads.assign(setup.bodies.size(), BodyLoad{});
  state_.contact_loads.assign(setup.bodies.size(), BodyLoad{});
  for (std::size_t m = 0; m < pm.size(); ++m) {
    const BodyModel& b = setup.bodies[pm.body[m]];
    state_.solids.push_back(b.centre + pm.offset[m], pm.normal[m], pm.volume, 1, pm.body[m],
                            static_cast<std::int32_t>(m));
  }
  state_.capped_accelerations +=
      place_body_particles(pm, state_.body_kinematics, model_.acceleration_cap, state_.solids);
  std::ostringstream cap;
  cap << "body-particle accelerations a_s in eq. (14) are capped at 10 |g| = "
      << model_.acceleration_cap << " m/s2 (SPHERA's guard against impact spikes)";
  model_.setup_notes.push_back(cap.str());
}

void Simulation::advance_bodies(double dt) {
  RigidWorld& world = *state_.world;
  const std::vector<BodyModel>& bodies = model_.bodies.bodies;
  const double t_next = state_.t + dt;
  const bool first = state_.steps == 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const int id = static_cast<int>(i);
    if (bodies[i].script) {
      const ScriptedMotion m = bodies[i].script->at(t_next);
      world.set_kinematic_target(id, {m.pose.centre, m.pose.rotation, m.velocity,
                                      m.angular_velocity});
      state_.body_kinematics[i] = kinematics_of(m);
    } else {
      BodyLoad load = state_.body_loads[i];
      if (state_.contacts) {
        load.force += state_.contact_loads[i].force;
        load.moment += state_.contact_loads[i].moment;
      }
      // The first step is a half kick (Bullet adds the whole m g, so take half of it back),
      // which puts Bullet's velocities at half steps: a leap-frog, second order.
      if (first)
        world.set_load(id, 0.5 * load.force - 0.5 * bodies[i].mass * model_.k.g,
                       0.5 * load.moment);
      else
        world.set_load(id, load.force, load.moment);
    }
  }
  world.step(dt);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].script) continue;
    const RigidBodyState now = world.state(static_cast<int>(i));
    RigidBodyState& before = state_.bullet_states[i];
    const double kick = first ? 0.5 * dt : dt;
    BodyKinematics& kin = state_.body_kinematics[i];
    kin.acceleration = (now.velocity - before.velocity) / kick;
    if (model_.bullet_contacts) {
      // What Bullet's contacts did: the momentum change beyond the load and gravity, along the
      // free axes.
      const Vec3 applied = state_.body_loads[i].force + bodies[i].mass * model_.k.g;
      state_.contact_loads[i].force =
          bodies[i].mass * kin.acceleration - bodies[i].linear_free.cwiseProduct(applied);
    }
    kin.angular_acceleration = (now.angular_velocity - before.angular_velocity) / kick;
    kin.centre = now.centre;
    kin.rotation = now.rotation.toRotationMatrix();
    kin.velocity = now.velocity + 0.5 * dt * kin.acceleration;
    kin.angular_velocity = now.angular_velocity + 0.5 * dt * kin.angular_acceleration;
    before = now;
    if (!(kin.centre.allFinite() && kin.velocity.allFinite() && kin.angular_velocity.allFinite())) {
      std::ostringstream s;
      s << "body '" << bodies[i].name << "' reached a non-finite state at t = " << t_next
        << " s (step " << state_.steps << "); the fluid force on it was "
        << point_text(state_.body_loads[i].force)
        << " N. Lower time.cfl, or refine resolution.dx";
      throw UnstableRun(s.str());
    }
  }
}

// Without fluid no body particle is sorted (which is where a body leaving the domain is caught):
// the centres are checked instead.
void Simulation::check_bodies_in_domain() const {
  const Box& d = model_.domain;
  for (std::size_t b = 0; b < state_.body_kinematics.size(); ++b) {
    const Vec3& c = state_.body_kinematics[b].centre;
    if (in_domain(d, c, model_.k.dim)) continue;
    std::ostringstream m;
    m << "body '" << model_.bodies.bodies[b].name << "' left the domain: its centre reached "
      << point_text(c) << " at t = " << state_.t << " s (step " << state_.steps << "); the domain is "
      << point_text(d.min) << " - " << point_text(d.max) << ". Enlarge 'domain' if it really goes there";
    throw UnstableRun(m.str());
  }
}

void Simulation::prepare_frame() {
  if (!model_.dry || model_.bodies.bodies.empty()) return;
  StageTimer timer{state_.stage_seconds, "output"};
  place_body_particles(model_.bodies.particles, state_.body_kinematics, model_.acceleration_cap,
                       state_.solids);
}

// The paper's impact forces at t; a contact that pumps energy stops the run, said with when.
// The fluid's loads and gravity are what a face's normal reaction may cancel.
void Simulation::evaluate_contacts() {
  const std::vector<BodyModel>& bodies = model_.bodies.bodies;
  std::vector<BodyLoad> pressing(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    pressing[i].force = bodies[i].linear_free.cwiseProduct(state_.body_loads[i].force +
                                                           bodies[i].mass * model_.k.g);
    pressing[i].moment = bodies[i].angular_free.cwiseProduct(state_.body_loads[i].moment);
  }
  try {
    state_.contacts->evaluate(state_.body_kinematics, state_.contact_loads, state_.dt_now,
                              &pressing);
  } catch (const UnstableRun& e) {
    std::ostringstream m;
    m << e.what() << " (at t = " << state_.t << " s, step " << state_.steps << ")";
    throw UnstableRun(m.str());
  }
}

const char* Simulation::rigid_stage() const {
  return model_.bullet_contacts ? "rigid-step-bullet-contacts" : "rigid-step-bullet";
}

void Simulation::sort_solids() {
  SolidParticles& s = state_.solids;
  std::vector<std::uint32_t>& order = state_.order;
  const long outside = state_.solid_grid.sort(s.x.data(), s.y.data(), s.z.data(), s.size(), order);
  if (outside >= 0) {
    const Vec3 p(s.x[outside], s.y[outside], s.z[outside]);
    std::ostringstream m;
    if (s.body[outside] >= 0) {
      m << "body '" << model_.bodies.bodies[s.body[outside]].name
        << "' left the domain: its particle reached " << point_text(p) << " at t = " << state_.t
        << " s (step " << state_.steps << "); the domain is " << point_text(model_.domain.min)
        << " - " << point_text(model_.domain.max) << ". Enlarge 'domain' if it really goes there";
      throw UnstableRun(m.str());
    }
    m << "a wall particle at " << point_text(p) << " lies outside the domain: enlarge 'domain'";
    throw InputError(SourceLocation{model_.scene.file.string(), 0, 0, "domain"}, m.str());
  }
  s.permute(order);
}

void Simulation::build_frontiers() {
  const Scene& scene = model_.scene;
  const int dim = scene.dimensions;
  model_.semi_analytic_walls = build_wall_geometry(scene, FrontierKind::SemiAnalytic);
  model_.particle_walls = build_wall_geometry(scene, FrontierKind::Particles);
  const WallGeometry& sa = model_.semi_analytic_walls;
  const WallGeometry& pw = model_.particle_walls;
  model_.all_walls = joined(sa, pw);
  std::optional<Box> bounds;
  for (const WallGeometry* g : {&sa, &pw})
    if (!g->faces.empty()) bounds = bounds ? merged(*bounds, g->bounds()) : g->bounds();
  if (scene.domain) {
    model_.domain = *scene.domain;
  } else if (bounds) {
    model_.domain = grown(*bounds, 4.0 * model_.k.h, dim);
  } else {
    throw InputError(SourceLocation{scene.file.string(), 0, 0, "domain"},
                     "the scene has no frontiers, so nothing bounds the fluid or the bodies: add "
                     "a frontier (a tank) or a 'domain: {min, max}' box");
  }
  model_.floor_z = bounds ? bounds->min.z() : model_.domain.min.z();
  if (!scene.fluid_blocks.empty()) model_.openings = frontier_openings(scene, model_.setup_notes);
  for (const FrontierOpening& o : model_.openings)
    model_.setup_notes.push_back("frontier '" + scene.frontiers[o.frontier].name +
                                 "' is open (its rim's plane passes " + point_text(o.point) +
                                 ", facing " + point_text(o.normal) +
                                 "): fluid thrown over the rim leaves the run");
  check_grid_fits(scene, model_.domain, 2.0 * model_.k.h);
  state_.grid = NeighbourGrid(model_.domain, 2.0 * model_.k.h, dim);
  state_.solid_grid = NeighbourGrid(model_.domain, 2.0 * model_.k.h, dim);

  if (!sa.faces.empty()) {
    const Kernel base{model_.k.base, dim, model_.k.h};
    const Kernel pressure{model_.k.pressure, dim, model_.k.h};
    try {
      model_.walls.emplace(sa, base, pressure);
    } catch (const std::length_error& e) {  // its dense grid of cells ~h over the walls
      throw InputError(SourceLocation{scene.file.string(), 0, 0, "resolution.dx"},
                       std::string(e.what()) +
                           "; raise resolution.dx, or use kind: particles for frontiers this "
                           "large");
    }
    std::ostringstream s;
    s << "semi-analytic frontiers: " << sa.faces.size() << " faces, set-up "
      << model_.walls->setup_seconds() << " s, " << model_.walls->memory_bytes() / 1024
      << " KiB";
    model_.setup_notes.push_back(s.str());
  }
  if (!pw.faces.empty()) {
    // Wall particles sit on the fluid lattice continued behind the wall.
    const Vec3 anchor = scene.fluid_blocks.empty() || !scene.fluid_blocks[0].box
                            ? pw.bounds().min
                            : scene.fluid_blocks[0].box->min;
    state_.solids = make_wall_particles(pw, model_.k.dx, model_.k.h, anchor);
    std::vector<std::uint32_t> order;
    const long outside = state_.solid_grid.sort(state_.solids.x.data(), state_.solids.y.data(),
                                                state_.solids.z.data(), state_.solids.size(),
                                                order);
    if (outside >= 0)
      throw InputError(SourceLocation{scene.file.string(), 0, 0, "domain"},
                       "a wall particle at " +
                           point_text({state_.solids.x[outside], state_.solids.y[outside],
                                       state_.solids.z[outside]}) +
                           " lies outside the domain: enlarge 'domain'");
    state_.solids.permute(order);
    model_.setup_notes.push_back("particle frontiers: " + std::to_string(state_.solids.size()) +
                                 " wall particles");
  }
}

void Simulation::build_fluid() {
  const Scene& scene = model_.scene;
  const FluidConstants& k = model_.k;
  const WallGeometry& pw = model_.particle_walls;
  // terms() knows the side of a semi-analytic wall only within 2h of it; farther away (a block
  // reaching past the tank) the nearest face's side says whether a particle is in the fluid.
  const WallGeometry& sa = model_.semi_analytic_walls;
  long removed = 0, displaced = 0;
  std::vector<WaterClearance> clearance(model_.bodies.bodies.size());
  std::int32_t next_id = 0;
  for (const FluidBlockSpec& block : scene.fluid_blocks) {
    std::vector<Vec3> points;
    if (block.box) {
      check_lattice_fits(*block.box, k.dx, k.dim, next_id, block.where);
      points = fill_box(*block.box, k.dx, k.dim);
      if (std::string note = block_shortfall_note(*block.box, k.dx, k.dim, k.g, block.where);
          !note.empty())
        model_.setup_notes.push_back(std::move(note));
    } else {
      TriangleMesh mesh = import_checked_mesh(*block.mesh, block.where, /*allow_open=*/false);
      place_mesh(mesh, block.scale, block.orientation, block.position);
      check_lattice_fits(mesh.bounds(), k.dx, k.dim, next_id, block.where);
      points = fill_mesh(mesh, k.dx, k.dim);
    }
    // Keep only particles inside the fluid region: a block may overlap a wall or an obstacle.
    auto in_fluid_region = [&](const Vec3& p) {
      bool inside = true;
      WallTerms t;
      if (model_.walls && model_.walls->terms(p, t))
        inside = t.distance > 0.25 * k.dx;
      else if (model_.walls)
        inside = nearest_wall(sa, p).distance > 0.0;
      if (inside && !pw.faces.empty()) inside = nearest_wall(pw, p).distance > 0.25 * k.dx;
      return inside;
    };
    std::vector<Vec3> in_region;
    in_region.reserve(points.size());
    for (const Vec3& p : points)
      if (in_fluid_region(p)) in_region.push_back(p);
    // Each body takes out as much water as its volume in the block, and moves the rows it keeps
    // nearer than dx/2 out to dx/2 (displaced_fluid.hpp); one moved towards a wall may have to
    // go.
    std::vector<Fate> fate(in_region.size(), Fate::kept);
    for (const BodyModel& b : model_.bodies.bodies)
      displace_fluid(b, in_region, k.dx, k.dim, fate);
    std::vector<Vec3> kept;
    kept.reserve(in_region.size());
    long off_region = 0;
    for (std::size_t i = 0; i < in_region.size(); ++i) {
      if (fate[i] == Fate::taken) continue;
      if (fate[i] == Fate::moved && !in_fluid_region(in_region[i])) {
        ++off_region;
        continue;
      }
      kept.push_back(in_region[i]);
    }
    displaced += static_cast<long>(in_region.size() - kept.size()) - off_region;
    removed += static_cast<long>(points.size() - kept.size());
    if (kept.empty())
      throw InputError(block.where,
                       "this fluid block holds no particle at dx = " + number_text(k.dx) +
                           " m inside the frontiers: check its size and position");
    // Only a `domain` given in the scene can be smaller than the fluid (the default one holds
    // every frontier); a particle outside it would stop the run at its first step.
    for (const Vec3& p : kept)
      if (state_.grid.cell_of(p.x(), p.y(), p.z()) < 0)
        throw InputError(block.where, "this fluid block reaches outside the domain " +
                                          point_text(model_.domain.min) + " - " +
                                          point_text(model_.domain.max) + " (its particle at " +
                                          point_text(p) + "); enlarge 'domain' or move the block");
    // Hydrostatic start: p = rho_ref g.(x - x_s), x_s on the block's free surface, half a
    // spacing above its top particles; rho from the equation of state eq. (3).
    double top = std::numeric_limits<double>::infinity();
    for (const Vec3& p : kept) top = std::min(top, k.g.dot(p));
    top -= k.g.norm() * 0.5 * k.dx;
    for (std::size_t b = 0; b < clearance.size(); ++b)
      for (const Vec3& p : kept)
        add_to_clearance(model_.bodies.bodies[b], p, k.dx, k.dim, {k.g, top}, clearance[b]);
    for (const Vec3& p : kept) {
      const double pressure = k.rho_ref * (k.g.dot(p) - top);
      state_.fluid.push_back(p, block.velocity, k.rho_ref + pressure / (k.c * k.c), next_id++);
    }
  }
  if (removed > displaced)
    model_.setup_notes.push_back(std::to_string(removed - displaced) +
                                 " fluid particles removed: inside or too close to a frontier");
  if (displaced > 0)
    model_.setup_notes.push_back(std::to_string(displaced) +
                                 " fluid particles taken out for the bodies: the water of their "
                                 "volume");
  const bool settles = scene.time.settle > 0.0;
  for (std::size_t b = 0; b < clearance.size(); ++b)
    if (clearance[b].first_row > 0)
      model_.setup_notes.push_back(
          clearance_note(model_.bodies.bodies[b], clearance[b], settles));
}

void Simulation::sort_particles() {
  StageTimer timer{state_.stage_seconds, "neighbour-grid"};
  FluidParticles& f = state_.fluid;
  const long outside = state_.grid.sort(f.x.data(), f.y.data(), f.z.data(), f.size(), state_.order);
  if (outside >= 0) {
    std::ostringstream s;
    // A NaN position is "outside" too, but it is a blow-up, not a particle leaving the domain.
    if (!f.position(outside).allFinite()) {
      s << "fluid particle " << f.id[outside] << " reached a non-finite position "
        << point_text(f.position(outside)) << " at t = " << state_.t << " s (step " << state_.steps
        << "): the step blew up; lower time.cfl, or check the scene's "
        << "sound_speed (" << model_.k.c << " m/s) and gravity";
      throw UnstableRun(s.str());
    }
    s << "fluid particle " << f.id[outside] << " left the domain at "
      << point_text(f.position(outside)) << " at t = " << state_.t << " s (step "
      << state_.steps << ") with velocity " << point_text(f.velocity(outside))
      << "; the domain is " << point_text(model_.domain.min) << " - "
      << point_text(model_.domain.max)
      << ". If the flow really leaves it, enlarge 'domain'; if the particle went through a "
         "wall, lower time.cfl or refine resolution.dx";
    throw UnstableRun(s.str());
  }
  f.permute(state_.order, state_.scratch, state_.scratch_id);
}

void Simulation::prime_rates() {
  sort_particles();
  predict(0.0);
  evaluate_rates();
}

void Simulation::predict(double half_dt) {
  FluidParticles& f = state_.fluid;
  const FluidConstants& k = model_.k;
  const std::size_t n = f.size();
  for (auto* a : {&f.pvx, &f.pvy, &f.pvz, &f.prho, &f.p}) a->resize(n);
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::size_t i = 0; i < n; ++i) {
    f.pvx[i] = f.vx[i] + half_dt * f.ax[i];
    f.pvy[i] = f.vy[i] + half_dt * f.ay[i];
    f.pvz[i] = f.vz[i] + half_dt * f.az[i];
    f.prho[i] = f.rho[i] + half_dt * f.drho[i];
    f.p[i] = k.pressure_of(f.prho[i]);
  }
}

void Simulation::evaluate_rates() {
  const bool bodies = !model_.bodies.bodies.empty();
  if (model_.dry) {  // no fluid: no fluid loads, only contacts
    if (state_.contacts) {
      StageTimer timer{state_.stage_seconds, "impact-boundary-force"};
      evaluate_contacts();
    }
    return;
  }
  if (state_.solids.size() > 0) {
    StageTimer timer{state_.stage_seconds, bodies ? "body-pressure" : "particle-wall-pressure"};
    compute_solid_pressures(model_.k, state_.fluid, state_.grid, state_.solids);
    if (bodies && mirrors_the_flow(model_.k.body_continuity))
      compute_mirror_velocities(model_.k, state_.fluid, state_.grid, state_.solid_grid,
                                model_.semi_analytic_walls,
                                model_.flat_face ? &*model_.flat_face : nullptr, state_.solids);
  }
  {
    StageTimer timer{state_.stage_seconds, "fluid-rates"};
    RateSources sources;
    if (state_.solids.size() > 0) {
      sources.solids = &state_.solids;
      sources.solid_grid = &state_.solid_grid;
    }
    if (model_.body_pressure_difference) sources.near_body = &state_.near_body;
    compute_fluid_rates(model_.k, state_.fluid, state_.grid, sources);
  }
  if (model_.walls) {
    StageTimer timer{state_.stage_seconds, "semi-analytic-frontiers"};
    add_semi_analytic_terms(model_.k, state_.fluid, *model_.walls, state_.diagnostics,
                            model_.body_pressure_difference ? &state_.near_body : nullptr);
  }
  if (model_.body_pressure_difference) {
    StageTimer timer{state_.stage_seconds, "body-pressure-difference"};
    apply_difference_form_near_bodies(model_.k, state_.near_body, state_.fluid);
  }
  if (bodies) {
    StageTimer timer{state_.stage_seconds, "body-loads"};
    state_.body_loads =
        body_loads(model_.k, model_.bodies.particles, state_.body_kinematics, state_.solids);
    add_body_safety_reaction(model_.k, model_.bodies.particles, state_.body_kinematics,
                             state_.solids, state_.solid_grid, state_.grid, state_.fluid,
                             state_.body_loads, state_.safety);
  }
  if (state_.contacts && !holding_bodies_) {
    StageTimer timer{state_.stage_seconds, "impact-boundary-force"};
    evaluate_contacts();
  }
}

double Simulation::next_dt() const {
  const FluidParticles& f = state_.fluid;
  double u2 = 0.0, a2 = 0.0;
  const std::size_t n = f.size();
#pragma omp parallel for schedule(static) if (n > 8192) reduction(max : u2, a2)
  for (std::size_t i = 0; i < n; ++i) {
    u2 = std::max(u2, f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]);
    a2 = std::max(a2, f.ax[i] * f.ax[i] + f.ay[i] * f.ay[i] + f.az[i] * f.az[i]);
  }
  // A body moving faster than the fluid around it (a wedge at first contact) bounds dt too.
  const SolidParticles& s = state_.solids;
  if (state_.world)
    for (std::size_t j = 0; j < s.size(); ++j)
      u2 = std::max(u2, s.vx[j] * s.vx[j] + s.vy[j] * s.vy[j] + s.vz[j] * s.vz[j]);
  const FluidConstants& k = model_.k;
  // METHOD.md section 1: the paper's CFL is defined on 2h (SPHERA's definition).
  const double acoustic = model_.scene.time.cfl * 2.0 * k.h / (k.c + std::sqrt(u2));
  const double force = a2 > 0.0 ? 0.25 * std::sqrt(k.h / std::sqrt(a2)) : acoustic;
  return std::min(acoustic, force);
}

void Simulation::step() {
  FluidParticles& f = state_.fluid;
  const std::size_t n = f.size();
  // While settling, the step lands on the start instead (settle()).
  const double t_end = holding_bodies_ ? model_.scene.time.start : model_.scene.time.end;
  double dt = next_dt();
  if (state_.dt_first == 0.0) state_.dt_first = dt;
  if (!(dt >= model_.scene.watchdog.min_dt_ratio * state_.dt_first)) {
    std::ostringstream s;
    s << "the time step collapsed to " << dt << " s (first step: " << state_.dt_first
      << " s) at t = " << state_.t << " s, step " << state_.steps
      << ": accelerations or velocities grew without bound";
    throw UnstableRun(s.str());
  }
  // Land exactly on the end time rather than overshooting it.
  if (state_.t + dt > t_end) dt = std::max(t_end - state_.t, 1e-12 * dt);
  state_.dt_now = dt;
  const double half = 0.5 * dt;
  {
    StageTimer timer{state_.stage_seconds, "integrate"};
#pragma omp parallel for schedule(static) if (n > 8192)
    for (std::size_t i = 0; i < n; ++i) {
      f.vx[i] += half * f.ax[i], f.vy[i] += half * f.ay[i], f.vz[i] += half * f.az[i];
      f.rho[i] += half * f.drho[i];
      f.x[i] += dt * f.vx[i], f.y[i] += dt * f.vy[i], f.z[i] += dt * f.vz[i];
    }
  }
  const bool bodies_move = state_.world && !holding_bodies_;  // held while settling
  if (bodies_move) {
    {
      StageTimer timer{state_.stage_seconds, rigid_stage()};
      advance_bodies(dt);
    }
    if (model_.dry) {  // no fluid reads the body particles: placed for frames only (prepare_frame)
      state_.t += dt;
      {
        StageTimer watch{state_.stage_seconds, "watchdog"};
        check_bodies_in_domain();
      }
      evaluate_rates();
      add_contact_impulses(dt);
      state_.dt = dt;
      ++state_.steps;
      return;
    }
    StageTimer timer{state_.stage_seconds, "body-particles"};
    state_.capped_accelerations += place_body_particles(
        model_.bodies.particles, state_.body_kinematics, model_.acceleration_cap, state_.solids);
    const double t = state_.t;
    state_.t += dt;  // for the message, should a body leave the domain
    sort_solids();
    state_.t = t;
  }
  state_.t += dt;
  remove_fluid_that_left();  // after the drift, before the sort would find them out of the domain
  sort_particles();
  {
    StageTimer timer{state_.stage_seconds, "integrate"};
    predict(half);
  }
  evaluate_rates();
  {
    StageTimer timer{state_.stage_seconds, "integrate"};
    const std::size_t still_in = f.size();
#pragma omp parallel for schedule(static) if (still_in > 8192)
    for (std::size_t i = 0; i < still_in; ++i) {
      f.vx[i] += half * f.ax[i], f.vy[i] += half * f.ay[i], f.vz[i] += half * f.az[i];
      f.rho[i] += half * f.drho[i];
    }
  }
  if (bodies_move) add_contact_impulses(dt);
  if (holding_bodies_) {
    settle_step();
  } else if (model_.body_shifting) {
    // -2 c h grad C per unit time, a rate so that the shift over a given time does not depend on
    // the time step: at CFL 0.1 (dt = 0.2 h / c) 0.4 h^2 grad C a step, twice the settling's
    // packing. A free surface in motion is left to the flow (particle_shifting_Lind2012.hpp).
    StageTimer timer{state_.stage_seconds, "body-shifting"};
    shift_near_bodies({2.0 * model_.k.c * dt / model_.k.h, 0.02, false});
  }
  state_.dt = dt;
  ++(holding_bodies_ ? state_.settle_steps : state_.steps);
  StageTimer timer{state_.stage_seconds, "watchdog"};
  remove_spray();
  check_state();
}

// Fluid over the rim of an open frontier has left the flume, and fluid thrown out of the domain
// beyond an opening has left it: it is taken out (its arrays shortened; outputs and checkpoints
// hold the particles still in), not stopped for as a particle through a wall.
void Simulation::remove_fluid_that_left() {
  if (model_.openings.empty()) return;
  FluidParticles& f = state_.fluid;
  const std::size_t n = f.size();
  std::vector<std::uint32_t>& keep = state_.order;
  keep.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p = f.position(i);
    const bool inside = in_domain(model_.domain, p, model_.k.dim);
    const bool left = std::any_of(
        model_.openings.begin(), model_.openings.end(),
        [&](const FrontierOpening& o) { return o.left_through(p) || (!inside && o.beyond(p)); });
    if (!left) keep.push_back(static_cast<std::uint32_t>(i));
  }
  if (keep.size() == n) return;
  state_.fluid_left += static_cast<long>(n - keep.size());
  keep_only(keep);
}

// Shortens the fluid arrays to the particles `keep` lists (in order); the predicted fields are
// recomputed each step, so they are only cut to length.
void Simulation::keep_only(const std::vector<std::uint32_t>& keep) {
  FluidParticles& f = state_.fluid;
  f.permute(keep, state_.scratch, state_.scratch_id);
  for (auto* a : {&f.pvx, &f.pvy, &f.pvz, &f.prho, &f.p}) a->resize(keep.size());
}

std::pair<double, double> Simulation::density_range() const {
  const double rho_ref = model_.k.rho_ref;
  return {model_.scene.watchdog.min_density_ratio * rho_ref,
          model_.scene.watchdog.max_density_ratio * rho_ref};
}

// Spray: a fluid particle whose density left the watchdog's range while fewer than a quarter of
// a full support's particles surround it (a droplet of a few particles thrown off a jet or a
// splash). Its density then says nothing of the flow's compression: a droplet below the
// resolution keeps no consistent density (the Yettou wedge's jet root shed three-particle
// droplets that, at -1.5 MPa, pulled themselves to half density while the flow stayed within
// 3%), and stopping the run for it, as for a compressed bulk, would end runs whose flow is sound.
// Such particles are taken out, as DualSPHysics excludes particles out of its density range,
// and counted (summary.json spray_particles_removed). Spray beyond a thousandth of the fluid
// (and 10 particles), or a particle with a quarter of a support or more around it, is an
// instability of the flow: check_state stops the run then. (In a step that takes spray out,
// check_state's wall-leak test is skipped: its distances were for the particles before.)
void Simulation::remove_spray() {
  FluidParticles& f = state_.fluid;
  const std::size_t n = f.size();
  const auto [lo, hi] = density_range();
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(f.rho[i]) && !(f.rho[i] >= lo && f.rho[i] <= hi))
      out.push_back(static_cast<std::uint32_t>(i));
  if (out.empty()) return;
  const FluidConstants& k = model_.k;
  const double reach = 2.0 * k.h / k.dx;  // the support's radius in spacings
  const double full = k.dim == 2 ? std::numbers::pi * reach * reach
                                 : 4.0 / 3.0 * std::numbers::pi * reach * reach * reach;
  const long total = static_cast<long>(n) + state_.fluid_left + state_.spray_removed;
  const long allowed = std::max(10L, total / 1000);
  std::vector<char> spray(n, 0);
  long found = 0;
  // The grid was sorted this step and the particles have not moved since (the last half-kick
  // changes only velocities and densities): its rows hold every neighbour within 2h.
  const double support2 = 4.0 * k.h * k.h;
  std::array<NeighbourGrid::Range, 9> rows;
  for (const std::uint32_t i : out) {
    if (state_.spray_removed + found >= allowed) break;  // check_state stops on the rest
    const Vec3 x = f.position(i);
    long around = 0;
    const int nrows = state_.grid.neighbour_rows_within(x.x(), x.y(), x.z(), 2.0 * k.h, rows);
    for (int r = 0; r < nrows; ++r)
      for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j)
        if ((f.position(j) - x).squaredNorm() < support2) ++around;
    if (around < 0.25 * full) spray[i] = 1, ++found;
  }
  if (found == 0) return;
  std::vector<std::uint32_t>& keep = state_.order;
  keep.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!spray[i]) keep.push_back(static_cast<std::uint32_t>(i));
  state_.spray_removed += found;
  keep_only(keep);
}

// Bullet's contact impulses act within single steps, which output rows rarely fall on: what
// bodies.csv reports is the mean contact force since the previous row, from this running sum
// (the paper's force at the step's end, or what Bullet's step did, times dt).
void Simulation::add_contact_impulses(double dt) {
  state_.contact_impulses.resize(state_.contact_loads.size(), Vec3::Zero());
  for (std::size_t b = 0; b < state_.contact_loads.size(); ++b)
    state_.contact_impulses[b] += dt * state_.contact_loads[b].force;
}

void Simulation::check_state() {
  const FluidParticles& f = state_.fluid;
  const std::size_t n = f.size();
  const auto [lo, hi] = density_range();
  const double leak = -model_.k.dx;  // deeper than one spacing behind a semi-analytic wall
  const bool has_distances = model_.walls.has_value() && state_.diagnostics.wall_distance.size() == n;
  long bad_finite = -1, bad_density = -1, bad_wall = -1;
  double rho_min = state_.density_min_seen, rho_max = state_.density_max_seen;
#pragma omp parallel for schedule(static) if (n > 8192) \
    reduction(max : bad_finite, bad_density, bad_wall, rho_max) reduction(min : rho_min)
  for (std::size_t i = 0; i < n; ++i) {
    const double sum = f.x[i] + f.y[i] + f.z[i] + f.vx[i] + f.vy[i] + f.vz[i] + f.rho[i];
    if (!std::isfinite(sum)) {
      bad_finite = std::max(bad_finite, static_cast<long>(i));
      continue;
    }
    rho_min = std::min(rho_min, f.rho[i]), rho_max = std::max(rho_max, f.rho[i]);
    if (!(f.rho[i] >= lo && f.rho[i] <= hi))
      bad_density = std::max(bad_density, static_cast<long>(i));
    if (has_distances && state_.diagnostics.wall_distance[i] < leak)
      bad_wall = std::max(bad_wall, static_cast<long>(i));
  }
  state_.density_min_seen = rho_min, state_.density_max_seen = rho_max;
  auto report = [&](long i, const std::string& what, const std::string& advice) {
    std::ostringstream s;
    s << what << " at fluid particle " << f.id[i] << ", position " << point_text(f.position(i))
      << ", velocity " << point_text(f.velocity(i)) << ", density " << f.rho[i] << " kg/m3, at t = "
      << state_.t << " s (step " << state_.steps << ", dt = " << state_.dt << " s). " << advice;
    throw UnstableRun(s.str());
  };
  if (bad_finite >= 0)
    report(bad_finite, "a non-finite value (NaN or infinity) appeared",
           "Lower time.cfl, or raise fluid.artificial_viscosity.");
  if (bad_density >= 0) {
    // The pressure is there so that the user can tell a compression the flow itself demands (an
    // impact's, about rho U^2 / 2 for a speed U, which with a soft bulk modulus needs a wider
    // range) from a numerical one.
    std::ostringstream advice;
    advice << "Its pressure c^2 (rho - rho0) is " << model_.k.pressure_of(f.rho[bad_density])
           << " Pa. Raise fluid.bulk_modulus (a stiffer fluid compresses less) or lower time.cfl; "
              "if that pressure is the flow's own (an impact's, about rho U^2 / 2 for a speed U), "
              "widen the range instead: watchdog.min_density_ratio / max_density_ratio.";
    report(bad_density, "the density left the allowed range [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "] kg/m3", advice.str());
  }
  // A fluid particle deeper than one spacing inside a body went through its surface. Tested in
  // each body's set-up frame, where its mesh is.
  const std::vector<BodyModel>& bodies = model_.bodies.bodies;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyKinematics& kin = state_.body_kinematics[b];
    long inside = -1;
#pragma omp parallel for schedule(static) if (n > 8192) reduction(max : inside)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p = bodies[b].centre + kin.rotation.transpose() * (f.position(i) - kin.centre);
      if (depth_inside(bodies[b], p, model_.k.dim) > model_.k.dx)
        inside = std::max(inside, static_cast<long>(i));
    }
    if (inside >= 0)
      report(inside, "a fluid particle went through body '" + bodies[b].name + "'",
             "Lower time.cfl or refine resolution.dx (the body needs several fluid spacings "
             "across).");
  }
  if (bad_wall >= 0)
    report(bad_wall, "a particle went through a semi-analytic frontier (" +
                         std::to_string(state_.diagnostics.wall_distance[bad_wall]) +
                         " m behind it)",
           "Lower time.cfl or refine resolution.dx.");
}

}  // namespace flotsam
