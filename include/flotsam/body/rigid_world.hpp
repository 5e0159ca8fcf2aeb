// The rigid bodies of one simulation, advanced by Bullet 3.24 in double precision (METHOD.md
// section 5, METHOD_NOTES.md 5.1-5.6).
//
// Why a wrapper: Bullet is a game engine whose defaults are wrong for us (sub-stepping with
// interpolated motion states, sleeping bodies, bounding-box inertias). Everything that matters is
// fixed here, once:
//  - step(dt) is exactly one Bullet step of dt: stepSimulation(dt, 0). Bullet integrates by
//    semi-implicit Euler, v += dt F/m, w += dt I_w^-1 T, then x += dt v, R = exp(dt [w]x) R, so
//    for a constant load the position error is O(dt) (kick-drift, as SPHERA's leapfrog);
//  - the state is read from the centre-of-mass transform, never from a motion state;
//  - bodies never sleep (DISABLE_DEACTIVATION), damping is 0, the gyroscopic term is Bullet's
//    implicit body-frame step (its default);
//  - mass properties are the caller's (from the closed mesh or the scene): Bullet's
//    calculateLocalInertia is never called;
//  - contacts are Bullet's own only when asked (ContactSettings, impact.model: bullet): then each
//    body collides through its mesh and the frontiers are static triangle meshes; otherwise every
//    body has an empty shape with collision mask 0 and the broadphase never pairs anything (the
//    paper's impact model, impact/boundary_force_Monaghan2005, then gives its forces as loads);
//  - deterministic: same inputs, same binary, one thread -> bit-identical results; no global
//    state of ours, so several worlds can coexist.
//
// Bullet's headers stay out of this one (pimpl): including it needs neither the Bullet include
// path nor BT_USE_DOUBLE_PRECISION, whose absence would silently break Bullet's ABI.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <vector>
#include <memory>
#include <string>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {

// A body as set up. Mass properties are the caller's; for 2D scenes they are per metre in y.
struct RigidBodySpec {
  std::string name;
  bool kinematic = false;      // scripted: mass, inertia and factors are ignored
  double mass = 0.0;           // kg (2D: kg/m); > 0 for dynamic bodies
  Vec3 centre = Vec3::Zero();  // centre of mass, world, at set-up
  Mat3 inertia =
      Mat3::Zero();  // about the centre, world axes, at set-up; symmetric positive definite
  Vec3 velocity = Vec3::Zero();          // initial, world (kinematic: until the first target)
  Vec3 angular_velocity = Vec3::Zero();  // initial, world, about the centre
  // Which motions are free, world axes, each component 0 or 1. 2D (x-z plane): (1,0,1) and
  // (0,1,0); a drop test constrained to vertical: (0,0,1) and (0,0,0). The angular factor is
  // either all ones or has at most one free axis (rotation about two axes alone is not a rigid
  // motion). Initial velocities must be 0 along locked axes.
  Vec3 linear_factor = Vec3::Ones();
  Vec3 angular_factor = Vec3::Ones();
  // Its surface, world coordinates at set-up, closed and outward; used only with contacts. 2D: the
  // prism as given (any thickness along y).
  TriangleMesh surface;
};

// Bullet's own contacts (impact.model: bullet, METHOD.md section 4 and METHOD_NOTES.md 5.1, 5.3).
// Bullet's defaults are sized for metre-scale game objects; these are ours.
struct ContactSettings {
  bool enabled = false;
  double restitution = 1.0;  // of every contact (1: elastic, the paper's model)
  double friction = 0.0;     // Coulomb coefficient of every contact (0: frictionless)
  double margin = 0.0;       // collision margin (m) of every shape, > 0: a small part of dx_s
};

// All world frame; angular quantities about the centre of mass.
struct RigidBodyState {
  Vec3 centre = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // from the set-up attitude to now
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

// Exactly what Bullet holds of a body between steps (loads are cleared by each step): its
// centre-of-mass transform (basis rows, then origin) and velocities. Restoring it into a world
// built from the same specs continues the run bit for bit (checkpoints). With Bullet's contacts,
// the contact caches (warm starting) are not part of it: a restart during a contact differs at
// the solver's tolerance.
struct RigidBodyRaw {
  std::array<double, 12> transform{};
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
};

// One btDiscreteDynamicsWorld and every Bullet object it uses. Movable, not copyable; a moved-from
// world may only be destroyed or assigned to. Body indices are 0, 1, ... in the order of add_body.
// Misuse (bad index, a load on a kinematic body) throws std::out_of_range / std::logic_error; a bad
// spec throws InputError naming the body; a non-finite load or target, or a spin Bullet would
// clip, throws UnstableRun naming the body.
class RigidWorld {
 public:
  // Bullet adds m g to every dynamic body itself.
  explicit RigidWorld(const Vec3& gravity, const ContactSettings& contacts = {});
  ~RigidWorld();
  RigidWorld(RigidWorld&&) noexcept;
  RigidWorld& operator=(RigidWorld&&) noexcept;
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;

  int add_body(const RigidBodySpec& spec);  // returns its index

  // With contacts: one planar face of a fixed frontier (its polygon, world coordinates, and its
  // unit normal out of the wall), collided as a slab `thickness` deep behind the face. 2D faces
  // are given as their quad across the bodies' thickness along y.
  void add_frontier_face(const std::vector<Vec3>& polygon, const Vec3& normal, double thickness);

  // Dynamic bodies: the fluid's force and torque (about the centre of mass, world) for the coming
  // step, replacing any load set since the last step. Gravity is not part of it. Cleared by step().
  void set_load(int body, const Vec3& force, const Vec3& torque);

  // Kinematic bodies: the pose and velocities they must have at the END of the coming step (set
  // before step()). It holds until replaced: with no new target the body stays where it is.
  void set_kinematic_target(int body, const RigidBodyState& target);

  // Exactly one Bullet step of dt > 0 (stepSimulation(dt, 0)); dt may change between calls.
  void step(double dt);

  // Dynamic: Bullet's state. Kinematic: the last target, with the velocities given with it.
  RigidBodyState state(int body) const;

  // What Bullet itself holds. Dynamic: the same as state(). Kinematic: Bullet's pose (which must be
  // the target's) and the velocities it derives by finite differences over the last step, which
  // its contact solver would use. For checks and diagnostics.
  RigidBodyState bullet_state(int body) const;

  // Checkpoints: Bullet's own state of a body, and its restoration (dynamic: pose and velocities;
  // kinematic: the target, which is also where Bullet puts it).
  RigidBodyRaw raw_state(int body) const;
  void restore_raw_state(int body, const RigidBodyRaw& raw, const RigidBodyState& target);

  // Bullet's isActive(): true for every body, always (bodies never sleep).
  bool is_active(int body) const;

  std::size_t size() const;
  const std::string& name(int body) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flotsam
