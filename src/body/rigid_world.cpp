// Bullet 3.24 (double precision) behind RigidWorld: METHOD.md section 5, METHOD_NOTES.md 5.1-5.6.
//
// What one step() does inside Bullet (btDiscreteDynamicsWorld::stepSimulation(dt, 0), 5.1):
//   saveKinematicState(dt)   kinematic bodies read their pose from their motion state (our target)
//                            and get finite-difference velocities over dt;
//   applyGravity()           total force += m g on every dynamic body;
//   one internal step of dt  the solver turns the accumulated force and torque into velocity
//                            increments dt F/m and dt I_w^-1 T (I_w at the start of the step), adds
//                            the implicit gyroscopic impulse, then positions and attitudes advance
//                            with the NEW velocities: x += dt v, R = exp(dt [w]x) R;
//   clearForces()            so loads are given again before every step (set_load).
// maxSubSteps = 0 means exactly one internal step and no motion-state interpolation.
#include "flotsam/body/rigid_world.hpp"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <LinearMath/btTransformUtil.h>  // ANGULAR_MOTION_THRESHOLD
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "flotsam/core/errors.hpp"

// The Debian -float64 libraries are built with BT_USE_DOUBLE_PRECISION; compiling this file without
// it links fine and then corrupts memory (every btVector3 has the wrong size). Stop it here.
static_assert(std::is_same_v<btScalar, double>,
              "compile rigid_world.cpp with -DBT_USE_DOUBLE_PRECISION and link the Bullet "
              "*-float64 libraries");

namespace flotsam {
namespace {

btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 to_eigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btMatrix3x3 to_bt(const Mat3& m) {  // btMatrix3x3's constructor takes rows
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                     m(2, 2));
}
Mat3 to_eigen(const btMatrix3x3& m) {
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m[i][j];
  return out;
}

btTransform to_bt_pose(const Vec3& centre, const Eigen::Quaterniond& rotation) {
  return btTransform(btQuaternion(rotation.x(), rotation.y(), rotation.z(), rotation.w()),
                     to_bt(centre));
}

// A kinematic body's motion state: Bullet reads the target pose from it at the start of every
// stepSimulation (saveKinematicState) and never writes to it (synchronizeMotionStates skips
// kinematic bodies). Dynamic bodies have no motion state at all: their pose is read from the
// centre-of-mass transform, so nothing interpolated can ever be read by mistake.
class TargetMotionState final : public btMotionState {
 public:
  explicit TargetMotionState(const btTransform& pose) : pose_(pose) {}
  void getWorldTransform(btTransform& pose) const override { pose = pose_; }
  void setWorldTransform(const btTransform&) override {}
  void set(const btTransform& pose) { pose_ = pose; }

 private:
  btTransform pose_;
};

std::string describe(const std::string& name) { return "rigid body '" + name + "': "; }

bool finite(const Vec3& v) { return v.allFinite(); }
bool zeros_and_ones(const Vec3& v) { return ((v.array() == 0.0) || (v.array() == 1.0)).all(); }

// Bad input is the scene's fault: InputError naming the body.
void check_spec(const RigidBodySpec& spec) {
  const std::string who = describe(spec.name);
  if (!finite(spec.centre) || !finite(spec.velocity) || !finite(spec.angular_velocity))
    throw InputError(who + "centre and initial velocities must be finite");
  if (spec.kinematic) return;  // mass, inertia and factors are not used
  if (!(spec.mass > 0.0) || !std::isfinite(spec.mass))
    throw InputError(who + "mass must be positive and finite, got " + std::to_string(spec.mass));
  if (!spec.inertia.allFinite()) throw InputError(who + "inertia must be finite");
  const double scale = spec.inertia.cwiseAbs().maxCoeff();
  // A tensor built by summing products is symmetric to rounding (about 1e-16 relative); anything
  // beyond 1e-12 is a wrong input, not rounding.
  if (!((spec.inertia - spec.inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale))
    throw InputError(who + "inertia tensor must be symmetric");
  if (!(Eigen::SelfAdjointEigenSolver<Mat3>(spec.inertia, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .minCoeff() > 0.0))
    throw InputError(who + "inertia tensor must be positive definite");
  if (!zeros_and_ones(spec.linear_factor) || !zeros_and_ones(spec.angular_factor))
    throw InputError(who + "linear and angular factors must have components 0 or 1");
  if (spec.angular_factor != Vec3::Ones() && spec.angular_factor.sum() > 1.0)
    throw InputError(who +
                     "angular factor must be (1,1,1) or free at most one axis: rotation about "
                     "two axes alone is not a rigid motion");
  // Bullet applies the factors to forces and impulses, not to a velocity it is given: an initial
  // velocity along a locked axis would move the body there for ever.
  if ((spec.velocity.array() * (1.0 - spec.linear_factor.array()) != 0.0).any() ||
      (spec.angular_velocity.array() * (1.0 - spec.angular_factor.array()) != 0.0).any())
    throw InputError(who + "initial velocity along a locked axis");
}

// The Bullet body frame of a dynamic body: its axes at set-up (columns, world components) and the
// moments of inertia about them, for setMassProps (Bullet keeps the inertia diagonal in the body
// frame).
struct BodyFrame {
  Mat3 axes = Mat3::Identity();
  Vec3 moments = Vec3::Zero();
};

BodyFrame body_frame(const RigidBodySpec& spec) {
  const Mat3 inertia = 0.5 * (spec.inertia + spec.inertia.transpose());
  BodyFrame frame;
  if (spec.angular_factor == Vec3::Ones()) {
    // Free rotation: the principal frame, I = P diag(moments) P^T, P a proper rotation (det +1).
    const Eigen::SelfAdjointEigenSolver<Mat3> principal(inertia);
    frame.axes = principal.eigenvectors();
    if (frame.axes.determinant() < 0.0) frame.axes.col(2) *= -1.0;
    frame.moments = principal.eigenvalues();
    return frame;
  }
  // At most one free axis k (2D: y; fixed attitude: none). Bullet multiplies the torque by the
  // factor componentwise in WORLD axes and then by I_w^-1 (initSolverBody): with the principal
  // frame, an I_w that mixes axis k with the others would turn a torque about k into spin about
  // the locked axes. The motion allowed is w = w_k e_k, whose law is e_k.(I dw/dt) = T_k, i.e.
  // I_kk dw_k/dt = T_k: only the component I_kk matters. An isotropic tensor I_kk 1 in the
  // identity frame gives exactly that, and its gyroscopic term w x (I_kk w) is 0 (Bullet adds that
  // impulse without the factor). Used whether or not the principal frame would mix axes: the
  // dynamics are the same and the locked components then stay exactly 0, not rounding-small.
  frame.axes = Mat3::Identity();
  double moment = inertia.trace() / 3.0;  // no free axis: any positive value, it never acts
  for (int k = 0; k < 3; ++k)
    if (spec.angular_factor[k] == 1.0) moment = inertia(k, k);
  frame.moments = Vec3::Constant(moment);
  return frame;
}

// Whether every vertex lies behind (or on) the plane of every triangle: a closed outward mesh is
// then convex, and Bullet may collide it as a hull.
bool is_convex(const TriangleMesh& mesh) {
  const Box b = mesh.bounds();
  const double tol = 1e-9 * (b.max - b.min).norm();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 n = mesh.normal(static_cast<int>(t));
    const Vec3 a = mesh.corner(static_cast<int>(t), 0);
    for (const Vec3& v : mesh.vertices)
      if ((v - a).dot(n) > tol) return false;
  }
  return true;
}

// Bullet collides hulls against hulls by separating axes and polygon clipping on the polyhedron
// itself (m_enableSatConvex with polyhedral features): a face landing flat on a face gets its
// whole contact patch in the step it touches. (With GJK alone, one point per step: the first
// corner to touch takes the whole impulse and a flat impact turns into a spin.) The margin only
// pads GJK's distance queries, outward; its default (0.04 m) is sized for game objects.
// `points` are in the Bullet body frame.
std::unique_ptr<btConvexHullShape> hull_shape(const std::vector<Vec3>& points, double margin,
                                              const std::string& who) {
  auto shape = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) shape->addPoint(to_bt(p), false);
  shape->recalcLocalAabb();
  shape->setMargin(margin);
  if (!shape->initializePolyhedralFeatures())
    throw InputError(who + ": its mesh has no volume that Bullet can collide (flat or degenerate)");
  return shape;
}

// The contact materials combine by the smaller value, so that a frontier (given 1) leaves the
// scene's restitution and friction as they are and two bodies keep them too (Bullet's default
// product would square them). These callbacks are global in Bullet; every world of flotsam sets
// the same stateless functions.
btScalar smaller_restitution(const btCollisionObject* a, const btCollisionObject* b) {
  return std::min(a->getRestitution(), b->getRestitution());
}
btScalar smaller_friction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::min(a->getFriction(), b->getFriction());
}

}  // namespace

struct RigidWorld::Impl {
  struct Body {
    std::string name;
    bool kinematic = false;
    Mat3 setup_axes = Mat3::Identity();  // P0: the Bullet body axes at set-up (columns, world)
    std::unique_ptr<btTriangleMesh> triangles;   // for a concave shape (GImpact) only
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<TargetMotionState> motion_state;  // kinematic bodies only
    std::unique_ptr<btRigidBody> rigid;
    Vec3 force = Vec3::Zero();  // the load for the coming step (dynamic)
    Vec3 torque = Vec3::Zero();
    RigidBodyState target;  // the pose and velocities given (kinematic)
  };

  // Declaration order is construction order; the world needs the four before it.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<Body> bodies;
  ContactSettings contacts;
  struct Frontier {
    std::unique_ptr<btConvexHullShape> shape;
    std::unique_ptr<btCollisionObject> object;
  };
  std::vector<Frontier> frontiers;

  explicit Impl(const Vec3& gravity, const ContactSettings& contact_settings)
      : configuration(std::make_unique<btDefaultCollisionConfiguration>()),
        dispatcher(std::make_unique<btCollisionDispatcher>(configuration.get())),
        broadphase(std::make_unique<btDbvtBroadphase>()),
        solver(std::make_unique<btSequentialImpulseConstraintSolver>()),
        world(std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                        solver.get(), configuration.get())),
        contacts(contact_settings) {
    world->setGravity(to_bt(gravity));  // before any body: addRigidBody copies it into each
    // Determinism (5.6): no random constraint order, a fixed seed, overlapping pairs sorted.
    world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    solver->setRandSeed(0);
    world->getDispatchInfo().m_deterministicOverlappingPairs = true;
    // Irrelevant with maxSubSteps = 0, stated so that no interpolated pose can appear.
    world->setLatencyMotionStateInterpolation(false);
    if (contacts.enabled) {
      btContactSolverInfo& info = world->getSolverInfo();
      // Bullet applies restitution only above 0.2 m/s of approach: slow impacts (the paper's
      // 0.1 m/s) would stick. Below 1 mm/s a body is resting, not impacting.
      info.m_restitutionVelocityThreshold = 1e-3;
      // Penetration is always undone by split impulses (position only), never by Baumgarte's
      // velocity bias, which would add energy to an elastic rebound.
      info.m_splitImpulse = 1;
      info.m_splitImpulsePenetrationThreshold = 0.0;
      // Separating-axis tests and polygon clipping for hulls (with their polyhedral features, see
      // hull_shape) against hulls and triangles: whole contact patches in one step.
      world->getDispatchInfo().m_enableSatConvex = true;
      btGImpactCollisionAlgorithm::registerAlgorithm(dispatcher.get());
      gCalculateCombinedRestitutionCallback = &smaller_restitution;
      gCalculateCombinedFrictionCallback = &smaller_friction;
    }
  }

  // The world's destructor walks its collision objects: take them out while they still exist.
  ~Impl() {
    for (Body& body : bodies) world->removeRigidBody(body.rigid.get());
    for (Frontier& f : frontiers) world->removeCollisionObject(f.object.get());
  }

  Body& at(int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= bodies.size())
      throw std::out_of_range("RigidWorld: no body " + std::to_string(index) + " (there are " +
                              std::to_string(bodies.size()) + ")");
    return bodies[static_cast<std::size_t>(index)];
  }
  const Body& at(int index) const { return const_cast<Impl*>(this)->at(index); }
};

namespace {
const Vec3& checked_gravity(const Vec3& gravity) {
  if (!finite(gravity)) throw InputError("rigid world: gravity must be finite");
  return gravity;
}
}  // namespace

RigidWorld::RigidWorld(const Vec3& gravity, const ContactSettings& contacts)
    : impl_(std::make_unique<Impl>(checked_gravity(gravity), contacts)) {
  if (contacts.enabled && !(contacts.margin > 0.0 && std::isfinite(contacts.margin)))
    throw std::invalid_argument("RigidWorld: the collision margin must be positive");
}
RigidWorld::~RigidWorld() = default;
RigidWorld::RigidWorld(RigidWorld&&) noexcept = default;
RigidWorld& RigidWorld::operator=(RigidWorld&&) noexcept = default;

int RigidWorld::add_body(const RigidBodySpec& spec) {
  check_spec(spec);
  Impl::Body body;
  body.name = spec.name;
  body.kinematic = spec.kinematic;

  // The Bullet body frame: the principal frame for dynamic bodies, the set-up attitude itself for
  // kinematic ones (their targets are given in those terms).
  const BodyFrame frame = spec.kinematic ? BodyFrame{} : body_frame(spec);
  body.setup_axes = frame.axes;

  // Collision shape. Without contacts, a shape with nothing to collide and a collision mask of 0,
  // so the broadphase never forms a pair and no narrow phase runs. With them, the body's mesh in
  // the Bullet body frame (origin at the centre of mass, axes P0): a hull when it is convex,
  // otherwise a GImpact mesh (Debian's Bullet has no convex decomposition).
  int group = spec.kinematic ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter;
  int mask = 0;
  const ContactSettings& contacts = impl_->contacts;
  if (!contacts.enabled) {
    body.shape = std::make_unique<btEmptyShape>();
  } else {
    if (spec.surface.triangles.empty())
      throw std::invalid_argument(describe(spec.name) + "contacts need the body's surface");
    std::vector<Vec3> points;
    for (const Vec3& v : spec.surface.vertices)
      points.push_back(frame.axes.transpose() * (v - spec.centre));
    if (is_convex(spec.surface)) {
      body.shape = hull_shape(points, contacts.margin, describe(spec.name));
    } else {
      body.triangles = std::make_unique<btTriangleMesh>(/*32-bit indices*/ true, false);
      for (const Eigen::Vector3i& t : spec.surface.triangles)
        body.triangles->addTriangle(to_bt(points[t[0]]), to_bt(points[t[1]]), to_bt(points[t[2]]));
      auto mesh = std::make_unique<btGImpactMeshShape>(body.triangles.get());
      mesh->setMargin(contacts.margin);
      mesh->updateBound();
      body.shape = std::move(mesh);
    }
    // Dynamic bodies meet everything; kinematic ones (gates, pistons) meet dynamic bodies only.
    group = spec.kinematic ? btBroadphaseProxy::KinematicFilter : btBroadphaseProxy::DefaultFilter;
    mask = spec.kinematic ? btBroadphaseProxy::DefaultFilter : btBroadphaseProxy::AllFilter;
  }

  if (spec.kinematic) {
    // Mass 0 and CF_KINEMATIC_OBJECT (5.4): Bullet moves it to the motion state's pose at each
    // step. Its frame is the set-up attitude itself (P0 = 1): the target is given in those terms.
    const btTransform pose = to_bt_pose(spec.centre, Eigen::Quaterniond::Identity());
    body.motion_state = std::make_unique<TargetMotionState>(pose);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, body.motion_state.get(), body.shape.get(),
                                                  btVector3(0, 0, 0));
    body.rigid = std::make_unique<btRigidBody>(info);
    body.rigid->setCollisionFlags(body.rigid->getCollisionFlags() |
                                  btCollisionObject::CF_KINEMATIC_OBJECT);
    // Before addRigidBody, which puts a mass-0 body to sleep; DISABLE_DEACTIVATION is sticky, and
    // a sleeping kinematic body would no longer read its targets.
    body.rigid->setActivationState(DISABLE_DEACTIVATION);
    body.target = RigidBodyState{spec.centre, Eigen::Quaterniond::Identity(), spec.velocity,
                                 spec.angular_velocity};
    impl_->world->addRigidBody(body.rigid.get(), group, mask);
  } else {
    btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, body.shape.get(),
                                                  to_bt(frame.moments));
    info.m_startWorldTransform = btTransform(to_bt(frame.axes), to_bt(spec.centre));
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    body.rigid = std::make_unique<btRigidBody>(info);
    btRigidBody& rigid = *body.rigid;
    // The constructor already did this with the same values; repeated so the mass properties are
    // visibly ours (never calculateLocalInertia), with I_w = P0 diag(moments) P0^T recomputed.
    rigid.setMassProps(spec.mass, to_bt(frame.moments));
    rigid.updateInertiaTensor();
    rigid.setLinearFactor(to_bt(spec.linear_factor));
    rigid.setAngularFactor(to_bt(spec.angular_factor));
    rigid.setLinearVelocity(to_bt(spec.velocity));
    rigid.setAngularVelocity(to_bt(spec.angular_velocity));
    // Bullet 3.24's default, stated so that an upgrade cannot silently change the integrator.
    rigid.setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    // Otherwise it sleeps after 2 s below 0.8 m/s and 1 rad/s and ignores every load (5.2).
    rigid.setActivationState(DISABLE_DEACTIVATION);
    impl_->world->addRigidBody(body.rigid.get(), group, mask);
  }
  body.rigid->setRestitution(contacts.restitution);
  body.rigid->setFriction(contacts.friction);
  body.rigid->setRollingFriction(0.0);
  body.rigid->setSpinningFriction(0.0);
  impl_->bodies.push_back(std::move(body));
  return static_cast<int>(impl_->bodies.size() - 1);
}

void RigidWorld::add_frontier_face(const std::vector<Vec3>& polygon, const Vec3& normal,
                                   double thickness) {
  if (!impl_->contacts.enabled) return;  // nothing collides without contacts
  if (polygon.size() < 3) throw std::invalid_argument("RigidWorld: a frontier face needs 3 points");
  // A slab behind the face: the face and its copy `thickness` deeper into the wall. Bullet collides
  // hulls with hulls by separating axes and polygon clipping, which knows which side is solid; a
  // bare triangle does not, and a body that dips into one can be pushed out through its far side.
  std::vector<Vec3> points = polygon;
  for (const Vec3& p : polygon) points.push_back(p - thickness * normal);
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : points) centre += p / static_cast<double>(points.size());
  for (Vec3& p : points) p -= centre;
  Impl::Frontier f;
  f.shape = hull_shape(points, impl_->contacts.margin, "frontier face");
  f.object = std::make_unique<btCollisionObject>();
  f.object->setCollisionShape(f.shape.get());
  f.object->setWorldTransform(btTransform(btQuaternion::getIdentity(), to_bt(centre)));
  f.object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  // Given 1: the combination by the smaller value leaves the scene's values (see above).
  f.object->setRestitution(1.0);
  f.object->setFriction(1.0);
  impl_->world->addCollisionObject(f.object.get(), btBroadphaseProxy::StaticFilter,
                                   btBroadphaseProxy::DefaultFilter);
  impl_->frontiers.push_back(std::move(f));
}

void RigidWorld::set_load(int index, const Vec3& force, const Vec3& torque) {
  Impl::Body& body = impl_->at(index);
  if (body.kinematic)
    throw std::logic_error(describe(body.name) + "a kinematic body takes targets, not loads");
  if (!finite(force) || !finite(torque))
    throw UnstableRun(describe(body.name) + "non-finite force or torque");
  body.force = force;
  body.torque = torque;
}

void RigidWorld::set_kinematic_target(int index, const RigidBodyState& target) {
  Impl::Body& body = impl_->at(index);
  if (!body.kinematic)
    throw std::logic_error(describe(body.name) + "a dynamic body takes loads, not targets");
  const double norm = target.rotation.norm();
  if (!finite(target.centre) || !finite(target.velocity) || !finite(target.angular_velocity) ||
      !std::isfinite(norm) || !(norm > 0.0))
    throw UnstableRun(describe(body.name) + "non-finite kinematic target");
  body.target = target;
  body.target.rotation.normalize();
  body.motion_state->set(to_bt_pose(body.target.centre, body.target.rotation));
}

void RigidWorld::step(double dt) {
  // Bullet takes |dt| < SIMD_EPSILON as "no step" without saying so.
  if (!std::isfinite(dt) || !(dt > SIMD_EPSILON))
    throw std::invalid_argument("RigidWorld::step: dt must be positive and finite, got " +
                                std::to_string(dt));
  for (Impl::Body& body : impl_->bodies) {
    if (body.kinematic) continue;
    body.rigid->clearForces();  // already clear after the last step; replace semantics, certainly
    body.rigid->applyCentralForce(to_bt(body.force));  // Bullet multiplies by the linear factor
    body.rigid->applyTorque(to_bt(body.torque));       // and by the angular factor
  }
  const int steps = impl_->world->stepSimulation(dt, 0, dt);
  if (steps != 1)
    throw std::logic_error("RigidWorld::step: Bullet took " + std::to_string(steps) +
                           " internal steps instead of 1");
  for (Impl::Body& body : impl_->bodies) {
    if (body.kinematic) continue;
    body.force.setZero();
    body.torque.setZero();
    // btTransformUtil::integrateTransform silently limits the rotation of one step to
    // ANGULAR_MOTION_THRESHOLD (pi/4): beyond it the attitude no longer follows w.
    if (body.rigid->getAngularVelocity().length() * dt > ANGULAR_MOTION_THRESHOLD)
      throw UnstableRun(describe(body.name) + "rotates more than pi/4 in one step (|w| dt = " +
                        std::to_string(body.rigid->getAngularVelocity().length() * dt) +
                        "); Bullet clips it: reduce dt");
  }
}

RigidBodyState RigidWorld::bullet_state(int index) const {
  const Impl::Body& body = impl_->at(index);
  const btRigidBody& rigid = *body.rigid;
  // The centre-of-mass transform is the body's own pose after the step (5.2, step 5).
  const btTransform& pose = rigid.getCenterOfMassTransform();
  RigidBodyState state;
  state.centre = to_eigen(pose.getOrigin());
  // Bullet's attitude maps body axes to world; the set-up attitude is P0, so the rotation from the
  // set-up attitude is R_bullet P0^T.
  state.rotation = Eigen::Quaterniond(to_eigen(pose.getBasis()) * body.setup_axes.transpose());
  state.rotation.normalize();
  state.velocity = to_eigen(rigid.getLinearVelocity());
  state.angular_velocity = to_eigen(rigid.getAngularVelocity());
  return state;
}

RigidBodyState RigidWorld::state(int index) const {
  const Impl::Body& body = impl_->at(index);
  // A kinematic body is where its script says, with the script's velocities: Bullet's finite
  // differences are a one-step average, not the velocity the fluid must see (5.4).
  return body.kinematic ? body.target : bullet_state(index);
}

RigidBodyRaw RigidWorld::raw_state(int index) const {
  const btRigidBody& rigid = *impl_->at(index).rigid;
  const btTransform& pose = rigid.getCenterOfMassTransform();
  RigidBodyRaw raw;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) raw.transform[3 * i + j] = pose.getBasis()[i][j];
  for (int i = 0; i < 3; ++i) raw.transform[9 + i] = pose.getOrigin()[i];
  raw.velocity = to_eigen(rigid.getLinearVelocity());
  raw.angular_velocity = to_eigen(rigid.getAngularVelocity());
  return raw;
}

void RigidWorld::restore_raw_state(int index, const RigidBodyRaw& raw,
                                   const RigidBodyState& target) {
  Impl::Body& body = impl_->at(index);
  const std::array<double, 12>& m = raw.transform;
  const btTransform pose(btMatrix3x3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]),
                         btVector3(m[9], m[10], m[11]));
  btRigidBody& rigid = *body.rigid;
  if (body.kinematic) {
    body.target = target;
    body.motion_state->set(pose);
  }
  rigid.setCenterOfMassTransform(pose);  // also the interpolation transform
  rigid.setLinearVelocity(to_bt(raw.velocity));
  rigid.setAngularVelocity(to_bt(raw.angular_velocity));
  rigid.updateInertiaTensor();
  rigid.clearForces();
  body.force.setZero();
  body.torque.setZero();
}

bool RigidWorld::is_active(int index) const { return impl_->at(index).rigid->isActive(); }

std::size_t RigidWorld::size() const { return impl_->bodies.size(); }

const std::string& RigidWorld::name(int index) const { return impl_->at(index).name; }

}  // namespace flotsam
