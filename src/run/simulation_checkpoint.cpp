// Simulation::snapshot / restore: the whole mutable state as named arrays (checkpoint.h5).
//
// What must be saved for a bit-identical continuation, and why:
//  - the fluid arrays in their current order, rates included: the next step's first half kick
//    uses the last rates, and every sum runs in particle order;
//  - the solid particles in their current order (the solid grid's counting sort is stable, so
//    the order of the next step depends on this one's);
//  - the bodies' kinematics, Bullet's own transform and velocities (not the quaternion we report:
//    Bullet keeps a basis matrix), the last fluid and contact loads, and the held impact
//    velocities (eq. 16);
//  - the clock and counters.
// Everything else is rebuilt from the scene, which is deterministic.
#include <Eigen/Geometry>
#include <array>
#include <utility>

#include "flotsam/core/errors.hpp"
#include "flotsam/run/simulation.hpp"

namespace flotsam {
namespace {

void put(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
Vec3 take(const std::vector<double>& in, std::size_t& k) {
  const Vec3 v(in[k], in[k + 1], in[k + 2]);
  k += 3;
  return v;
}

template <class T>
std::vector<std::int64_t> widened(const std::vector<T>& v) {
  return std::vector<std::int64_t>(v.begin(), v.end());
}
template <class T>
void narrowed(const std::vector<std::int64_t>& from, std::vector<T>& to) {
  to.assign(from.begin(), from.end());
}

// The saved arrays of the fluid and of the solid particles, by name; F is the particle set or its
// const view, so that snapshot and restore read one list.
template <class F>
auto fluid_fields(F& f) {
  using V = decltype(&f.x);
  return std::array<std::pair<const char*, V>, 11>{{{"x", &f.x}, {"y", &f.y}, {"z", &f.z},
                                                    {"vx", &f.vx}, {"vy", &f.vy}, {"vz", &f.vz},
                                                    {"rho", &f.rho}, {"ax", &f.ax}, {"ay", &f.ay},
                                                    {"az", &f.az}, {"drho", &f.drho}}};
}

template <class S>
auto solid_fields(S& p) {
  using V = decltype(&p.x);
  return std::array<std::pair<const char*, V>, 18>{
      {{"x", &p.x},   {"y", &p.y},   {"z", &p.z},   {"vx", &p.vx},         {"vy", &p.vy},
       {"vz", &p.vz}, {"ax", &p.ax}, {"ay", &p.ay}, {"az", &p.az},         {"nx", &p.nx},
       {"ny", &p.ny}, {"nz", &p.nz}, {"volume", &p.volume}, {"p", &p.p},  {"depth", &p.depth},
       {"gx", &p.gx}, {"gy", &p.gy}, {"gz", &p.gz}}};
}

}  // namespace

Checkpoint Simulation::snapshot() const {
  Checkpoint c;
  c.scene = model_.scene.file.string();
  const State& s = state_;
  c.reals["clock"] = {s.t, s.dt, s.dt_first};
  c.integers["counters"] = {s.steps, s.capped_accelerations, s.fluid_left, s.spray_removed};
  const FluidParticles& f = s.fluid;
  for (const auto& [name, v] : fluid_fields(f)) c.reals[std::string("fluid_") + name] = *v;
  c.integers["fluid_id"] = widened(f.id);
  const SolidParticles& p = s.solids;
  for (const auto& [name, v] : solid_fields(p)) c.reals[std::string("solid_") + name] = *v;
  c.integers["solid_kind"] = widened(p.kind);
  c.integers["solid_body"] = widened(p.body);
  c.integers["solid_source"] = widened(p.source);
  std::vector<double>& kin = c.reals["body_kinematics"];
  std::vector<double>& bullet = c.reals["body_bullet"];
  std::vector<double>& loads = c.reals["body_loads"];
  for (std::size_t b = 0; b < s.body_kinematics.size(); ++b) {
    const BodyKinematics& k = s.body_kinematics[b];
    put(kin, k.centre);
    kin.insert(kin.end(), k.rotation.data(), k.rotation.data() + 9);
    for (const Vec3* v : {&k.velocity, &k.angular_velocity, &k.acceleration, &k.angular_acceleration})
      put(kin, *v);
    const RigidBodyState& st = s.bullet_states[b];
    put(bullet, st.centre);
    bullet.insert(bullet.end(), {st.rotation.w(), st.rotation.x(), st.rotation.y(), st.rotation.z()});
    put(bullet, st.velocity);
    put(bullet, st.angular_velocity);
    const RigidBodyRaw raw = s.world->raw_state(static_cast<int>(b));
    bullet.insert(bullet.end(), raw.transform.begin(), raw.transform.end());
    put(bullet, raw.velocity);
    put(bullet, raw.angular_velocity);
    for (const BodyLoad* l : {&s.body_loads[b], &s.contact_loads[b]}) {
      put(loads, l->force);
      put(loads, l->moment);
    }
    put(loads, b < s.contact_impulses.size() ? s.contact_impulses[b] : Vec3::Zero());
  }
  if (s.contacts) c.reals["held_impact_speeds"] = s.contacts->held_speeds();
  return c;
}

void Simulation::restore(const Checkpoint& c) {
  State& s = state_;
  const std::vector<double>& clock = c.real("clock", 3);
  s.t = clock[0], s.dt = clock[1], s.dt_first = clock[2];
  // Checkpoints written before the spray count hold three counters.
  const std::vector<std::int64_t>& counters = c.integer("counters", 0);
  if (counters.size() != 3 && counters.size() != 4)
    throw InputError("--restart " + c.file.string() + ": its 'counters' hold " +
                     std::to_string(counters.size()) +
                     " values, not 3 or 4: the checkpoint was written for another scene or by "
                     "another program; restart with the checkpoint.h5 of an earlier run of this scene");
  s.steps = counters[0], s.capped_accelerations = counters[1], s.fluid_left = counters[2];
  s.spray_removed = counters.size() == 4 ? counters[3] : 0;
  FluidParticles& f = s.fluid;
  // The particles still in: the scene's, less those that left through its openings and the
  // spray taken out.
  const std::int64_t gone = s.fluid_left + s.spray_removed;
  if (s.fluid_left < 0 || s.spray_removed < 0 || static_cast<std::size_t>(gone) > f.size())
    throw InputError("--restart " + c.file.string() +
                     ": its count of fluid particles that left does not fit this scene: the "
                     "checkpoint was written for another scene or resolution; restart with the "
                     "scene and --set options that wrote it");
  const std::size_t n = f.size() - static_cast<std::size_t>(gone);
  for (const auto& [name, v] : fluid_fields(f)) *v = c.real(std::string("fluid_") + name, n);
  if (n == 0)  // (a size of 0 reads as "any" above)
    for (const auto& [name, v] : fluid_fields(f)) v->clear();
  narrowed(c.integer("fluid_id", n), f.id);
  SolidParticles& p = s.solids;
  const std::size_t m = p.size();
  if (m > 0) {
    for (const auto& [name, v] : solid_fields(p)) *v = c.real(std::string("solid_") + name, m);
    narrowed(c.integer("solid_kind", m), p.kind);
    narrowed(c.integer("solid_body", m), p.body);
    narrowed(c.integer("solid_source", m), p.source);
  }
  const std::size_t nb = s.body_kinematics.size();
  if (nb > 0) {
    const std::vector<double>& kin = c.real("body_kinematics", 24 * nb);
    const std::vector<double>& bullet = c.real("body_bullet", 31 * nb);
    const std::vector<double>& loads = c.real("body_loads", 15 * nb);
    s.contact_impulses.assign(nb, Vec3::Zero());
    std::size_t i = 0, j = 0, l = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      BodyKinematics& k = s.body_kinematics[b];
      k.centre = take(kin, i);
      k.rotation = Eigen::Map<const Mat3>(kin.data() + i);
      i += 9;
      for (Vec3* v : {&k.velocity, &k.angular_velocity, &k.acceleration, &k.angular_acceleration})
        *v = take(kin, i);
      RigidBodyState& st = s.bullet_states[b];
      st.centre = take(bullet, j);
      st.rotation = Eigen::Quaterniond(bullet[j], bullet[j + 1], bullet[j + 2], bullet[j + 3]);
      j += 4;
      st.velocity = take(bullet, j);
      st.angular_velocity = take(bullet, j);
      RigidBodyRaw raw;
      std::copy(bullet.begin() + j, bullet.begin() + j + 12, raw.transform.begin());
      j += 12;
      raw.velocity = take(bullet, j);
      raw.angular_velocity = take(bullet, j);
      const RigidBodyState target{k.centre, Eigen::Quaterniond(k.rotation), k.velocity,
                                  k.angular_velocity};
      s.world->restore_raw_state(static_cast<int>(b), raw, target);
      for (BodyLoad* ld : {&s.body_loads[b], &s.contact_loads[b]}) {
        ld->force = take(loads, l);
        ld->moment = take(loads, l);
      }
      s.contact_impulses[b] = take(loads, l);
    }
  }
  if (s.contacts) {
    const std::vector<double>& held = c.real("held_impact_speeds");
    try {
      s.contacts->restore_held_speeds(held);
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{c.file.string(), 0, 0, ""},
                       std::string(e.what()) +
                           ": the checkpoint was written for another scene; restart with the "
                           "scene and --set options that wrote it");
    }
  }
  s.stage_seconds.clear();
}

}  // namespace flotsam
