// RigidWorld (Bullet 3.24, double precision) against analytic mechanics, METHOD.md section 5.
//
// Bullet's integrator is semi-implicit Euler: v_{n+1} = v_n + dt a_n, x_{n+1} = x_n + dt v_{n+1},
// R_{n+1} = exp(dt [w_{n+1}]x) R_n, plus an implicit (backward Euler, one Newton iteration)
// gyroscopic step in the body frame. So:
//  - where the discrete solution is known in closed form (constant force, rotation about a fixed
//    axis) it is compared to rounding: a few ulps per step times the number of steps;
//  - the continuous solution is then within the integrator's O(dt) error, checked against the
//    derived error itself or a derived bound, and by the error halving when dt is halved.
#include "flotsam/body/rigid_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "flotsam/core/errors.hpp"

namespace flotsam {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Inertia of a homogeneous box of mass m and edges a, b, c along its own axes, about its centre.
Mat3 box_inertia(double m, double a, double b, double c) {
  return (m / 12.0 * Vec3(b * b + c * c, a * a + c * c, a * a + b * b)).asDiagonal();
}

// A rotation that mixes all three axes, so the box's world inertia has every off-diagonal term.
Mat3 tilt() { return Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(); }

// Box 0.3 x 0.2 x 0.1 m of 2 kg, tilted: principal moments 0.0083, 0.0167, 0.0217 kg m^2.
constexpr double kBoxMass = 2.0;
Mat3 tilted_box_inertia() {
  return tilt() * box_inertia(kBoxMass, 0.3, 0.2, 0.1) * tilt().transpose();
}

// World inertia now, from the one at set-up and the rotation since: I(t) = R I0 R^T.
Mat3 inertia_now(const RigidBodyState& s, const Mat3& setup_inertia) {
  const Mat3 r = s.rotation.toRotationMatrix();
  return r * setup_inertia * r.transpose();
}

RigidBodySpec dynamic_spec(const std::string& name, const Mat3& inertia, double mass = kBoxMass) {
  RigidBodySpec spec;
  spec.name = name;
  spec.mass = mass;
  spec.centre = Vec3(0.4, -0.3, 1.5);
  spec.inertia = inertia;
  return spec;
}

// Discrete semi-implicit Euler under constant acceleration a from (x0, v0) after n steps:
// v_n = v0 + n dt a, x_n = x0 + n dt v0 + dt^2 a n(n+1)/2.
Vec3 discrete_position(const Vec3& x0, const Vec3& v0, const Vec3& a, double dt, int n) {
  return x0 + n * dt * v0 + dt * dt * a * (0.5 * n * (n + 1.0));
}

TEST(RigidWorldFreeFall, MatchesTheDiscreteSolutionAndTheContinuousOneWithinDt) {
  const Vec3 g(0, 0, -9.81);
  const double dt = 1e-3;
  const int n = 1000;
  RigidWorld world(g);
  const RigidBodySpec spec = dynamic_spec("ball", tilted_box_inertia());
  const int ball = world.add_body(spec);
  for (int i = 0; i < n; ++i) world.step(dt);
  const RigidBodyState s = world.state(ball);

  // Discrete solution: each step rounds v and x once (and m g / m is g to an ulp), so n steps
  // carry at most ~n * 4 eps relative to the magnitudes involved.
  const double t = n * dt;
  const double v_tol = n * 4 * kEps * g.norm() * t;
  const double x_tol = n * 4 * kEps * (spec.centre.norm() + 0.5 * g.norm() * t * t);
  EXPECT_NEAR(s.velocity.z(), n * dt * g.z(), v_tol);
  EXPECT_EQ(s.velocity.x(), 0.0);
  EXPECT_EQ(s.velocity.y(), 0.0);
  const Vec3 x_discrete = discrete_position(spec.centre, Vec3::Zero(), g, dt, n);
  EXPECT_NEAR(s.centre.z(), x_discrete.z(), x_tol);
  EXPECT_EQ(s.centre.x(), spec.centre.x());
  EXPECT_EQ(s.centre.y(), spec.centre.y());

  // Continuous z0 + g t^2/2: the discrete one is lower by exactly |g| t dt / 2 (first order).
  const double z_continuous = spec.centre.z() + 0.5 * g.z() * t * t;
  EXPECT_NEAR(z_continuous - s.centre.z(), 0.5 * g.norm() * t * dt, x_tol);
  EXPECT_NEAR(s.velocity.z(), g.z() * t, v_tol);  // the velocity is exact for constant force
  // No load and no torque: the attitude does not change (a few ulps from the principal frame).
  EXPECT_LT(s.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-14);
  EXPECT_EQ(s.angular_velocity, Vec3::Zero());
}

// Angular momentum after a constant torque from rest is tau t exactly in continuous mechanics
// (dL/dt = tau in world axes, however the body turns). Returns |L - tau t| after t = 1 s.
double angular_impulse_error(double dt, const Vec3& torque, double* max_spin) {
  const Mat3 inertia = tilted_box_inertia();
  RigidWorld world(Vec3::Zero());
  const int box = world.add_body(dynamic_spec("box", inertia));
  const int n = static_cast<int>(std::lround(1.0 / dt));
  *max_spin = 0.0;
  for (int i = 0; i < n; ++i) {
    world.set_load(box, Vec3::Zero(), torque);
    world.step(dt);
    *max_spin = std::max(*max_spin, world.state(box).angular_velocity.norm());
  }
  const RigidBodyState s = world.state(box);
  return (inertia_now(s, inertia) * s.angular_velocity - torque * (n * dt)).norm();
}

TEST(RigidWorldLoads, ConstantForceAndTorqueOnATiltedBox) {
  const Vec3 g(0, 0, -9.81);
  const Vec3 force(0.3, -0.4, 0.5);
  const Vec3 torque(0.01, -0.02, 0.015);
  const Mat3 inertia = tilted_box_inertia();
  const double dt = 1e-3;

  // One step from rest: w_1 = dt I^-1 tau exactly (the gyroscopic impulse of w = 0 is 0), and the
  // attitude turns by exp(dt [w_1]x). Tolerance: I^-1 is rebuilt from its eigen-decomposition
  // (condition number 2.6), a few 1e-16.
  {
    RigidWorld world(g);
    const RigidBodySpec spec = dynamic_spec("box", inertia);
    const int box = world.add_body(spec);
    world.set_load(box, force, torque);
    world.step(dt);
    const RigidBodyState s = world.state(box);
    const Vec3 w1 = dt * inertia.inverse() * torque;
    EXPECT_LT((s.angular_velocity - w1).norm(), 1e-13 * w1.norm());
    const Eigen::Quaterniond r1(Eigen::AngleAxisd(w1.norm() * dt, w1.normalized()));
    EXPECT_LT(s.rotation.angularDistance(r1), 1e-14);
    const Vec3 a = force / kBoxMass + g;
    EXPECT_LT((s.velocity - dt * a).norm(), 4 * kEps * a.norm() * dt);
    EXPECT_LT((s.centre - (spec.centre + dt * dt * a)).norm(), 4 * kEps * spec.centre.norm());
  }

  // Linear impulse over n steps: exact discrete solution, to n steps of rounding.
  {
    RigidWorld world(g);
    const RigidBodySpec spec = dynamic_spec("box", inertia);
    const int box = world.add_body(spec);
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      world.set_load(box, force, torque);
      world.step(dt);
    }
    const RigidBodyState s = world.state(box);
    const Vec3 a = force / kBoxMass + g;
    const double t = n * dt;
    EXPECT_LT((s.velocity - t * a).norm(), n * 4 * kEps * a.norm() * t);
    const Vec3 x = discrete_position(spec.centre, Vec3::Zero(), a, dt, n);
    EXPECT_LT((s.centre - x).norm(), n * 4 * kEps * x.norm());
  }

  // Angular impulse over 1 s: the split (kick with I_w at the start of the step, gyroscopic
  // backward Euler, then rotation) errs by O(dt^2) per step, so O(dt) in total. Per step the
  // terms left over are at most dt^2 (|w| |tau| + |w|^2 |L|) (the rotation of the kick dt tau,
  // and the mismatch between exp(dt [w]x) L and the gyroscopic step), hence over t = 1 s:
  //   |L - tau t| <= dt t (w_max |tau| + w_max^2 |tau| t).
  double w_max = 0.0;
  const double error = angular_impulse_error(dt, torque, &w_max);
  EXPECT_LT(error, dt * (w_max * torque.norm() + w_max * w_max * torque.norm()));
  double w_max_half = 0.0;
  const double error_half = angular_impulse_error(dt / 2, torque, &w_max_half);
  // First order: halving dt halves the error (to O(dt) relative).
  EXPECT_NEAR(error / error_half, 2.0, 0.05);
}

TEST(RigidWorldLoads, LoadActsForOneStepOnly) {
  RigidWorld world(Vec3::Zero());
  const int box = world.add_body(dynamic_spec("box", tilted_box_inertia()));
  const Vec3 force(1.0, 2.0, -3.0);
  const double dt = 1e-3;
  world.set_load(box, 10 * force, Vec3::Zero());
  world.set_load(box, force, Vec3::Zero());  // replaces, does not add
  world.step(dt);
  world.step(dt);  // no load given: none acts
  EXPECT_LT((world.state(box).velocity - dt * force / kBoxMass).norm(),
            4 * kEps * force.norm() * dt / kBoxMass);
}

struct SpinRecord {
  double kinetic_energy;
  Vec3 angular_momentum;
};
SpinRecord spin_record(const RigidBodyState& s, const Mat3& setup_inertia) {
  const Vec3 l = inertia_now(s, setup_inertia) * s.angular_velocity;
  return {0.5 * s.angular_velocity.dot(l), l};
}

TEST(RigidWorldSpin, SpinAboutAStablePrincipalAxisIsSteady) {
  // The box's principal axes in world are the tilt's columns; 0 has the smallest moment, 2 the
  // largest (stable). The intermediate axis is left out: it is unstable, and rounding would grow
  // as exp(0.6 w t).
  const Mat3 inertia = tilted_box_inertia();
  const double dt = 1e-3, spin = 5.0;
  const int n = 1000;
  for (int k : {0, 2}) {
    const Vec3 axis = tilt().col(k);
    RigidWorld world(Vec3::Zero());
    RigidBodySpec spec = dynamic_spec("spinner", inertia);
    spec.angular_velocity = spin * axis;
    const int body = world.add_body(spec);
    const SpinRecord start{0.5 * spec.angular_velocity.dot(inertia * spec.angular_velocity),
                           inertia * spec.angular_velocity};
    for (int i = 1; i <= n; ++i) {
      world.step(dt);
      const RigidBodyState s = world.state(body);
      // w x I w = 0 about a principal axis: no gyroscopic impulse, w constant, and
      // R = exp(t [w]x) exactly for the discrete scheme too. What remains is rounding: about ten
      // operations of relative error eps per step, 1000 steps: 2e-12; tolerance 1e-11.
      const SpinRecord now = spin_record(s, inertia);
      ASSERT_NEAR(now.kinetic_energy, start.kinetic_energy, 1e-11 * start.kinetic_energy);
      ASSERT_LT((now.angular_momentum - start.angular_momentum).norm(),
                1e-11 * start.angular_momentum.norm());
      ASSERT_LT((s.angular_velocity - spec.angular_velocity).norm(), 1e-11 * spin);
      const Eigen::Quaterniond expected(Eigen::AngleAxisd(spin * i * dt, axis));
      ASSERT_LT(s.rotation.angularDistance(expected), 1e-11) << "axis " << k << " step " << i;
    }
  }
}

// Torque-free tumbling with a general w. The gyroscopic step is backward Euler on the body-frame
// Euler equations, L' + dt w' x L' = L: taking the dot product with L' and with w' shows that it
// can only lose |L| and energy, per step
//   |L|^2 - |L'|^2 = dt^2 |w x L|^2,   E - E' = dt^2 (w x L).I^-1(w x L) / 2   (to O(dt^3)),
// and the rotation that follows changes neither (|L| and E are frame-invariant). Summed over the
// run these predict the loss, which is first order in dt over a fixed time.
struct TumbleLoss {
  double momentum;  // 1 - |L|/|L0|
  double energy;    // 1 - E/E0
  double predicted_momentum, predicted_energy;
  double max_gain;  // largest step-to-step increase of |L| (relative)
};
TumbleLoss tumble(double dt, double duration) {
  const Mat3 inertia = tilted_box_inertia();
  RigidWorld world(Vec3::Zero());
  RigidBodySpec spec = dynamic_spec("tumbler", inertia);
  spec.angular_velocity = Vec3(3, -4, 5);
  const int body = world.add_body(spec);
  const SpinRecord start = spin_record(world.state(body), inertia);
  TumbleLoss loss{0, 0, 0, 0, 0};
  SpinRecord before = start;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < n; ++i) {
    const RigidBodyState s = world.state(body);
    const Vec3 wxl = s.angular_velocity.cross(before.angular_momentum);
    loss.predicted_momentum +=
        0.5 * dt * dt * wxl.squaredNorm() / start.angular_momentum.squaredNorm();
    loss.predicted_energy +=
        0.5 * dt * dt * wxl.dot(inertia_now(s, inertia).inverse() * wxl) / start.kinetic_energy;
    world.step(dt);
    const SpinRecord after = spin_record(world.state(body), inertia);
    loss.max_gain =
        std::max(loss.max_gain, (after.angular_momentum.norm() - before.angular_momentum.norm()) /
                                    start.angular_momentum.norm());
    before = after;
  }
  loss.momentum = 1.0 - before.angular_momentum.norm() / start.angular_momentum.norm();
  loss.energy = 1.0 - before.kinetic_energy / start.kinetic_energy;
  return loss;
}

TEST(RigidWorldSpin, GeneralSpinLosesMomentumAndEnergyAsTheImplicitGyroscopicStepPredicts) {
  // |w| = 7.1 rad/s, dt = 1e-3 s, 1 s: |w| dt = 7e-3, about a thousandth of |L| is lost.
  const double dt = 1e-3, duration = 1.0;
  const TumbleLoss loss = tumble(dt, duration);
  // The leading-order prediction holds to O(|w| dt) relative (the O(dt^3) terms, and w, L taken
  // at the start of each step): 7e-3, tolerance 1e-2.
  EXPECT_GT(loss.momentum, 0.0);
  EXPECT_NEAR(loss.momentum / loss.predicted_momentum, 1.0, 1e-2);
  EXPECT_NEAR(loss.energy / loss.predicted_energy, 1.0, 1e-2);
  // Never a gain beyond rounding (the single Newton iteration errs by O((|w| dt)^3) per step,
  // 3e-7 relative at most, and in practice none is seen).
  EXPECT_LT(loss.max_gain, 1e-12);
  // First order: halving dt halves the loss over the same time.
  const TumbleLoss half = tumble(dt / 2, duration);
  EXPECT_NEAR(loss.momentum / half.momentum, 2.0, 0.05);
  EXPECT_NEAR(loss.energy / half.energy, 2.0, 0.05);
}

TEST(RigidWorldFactors, PlanarBodyStaysExactlyInTheXzPlane) {
  // 2D: linear (1,0,1), angular (0,1,0), with an inertia that mixes y with x and z. A force with a
  // y component and a torque about x and z must move nothing out of plane, not even by rounding.
  const Vec3 g(0, 0, -9.81);
  const Mat3 inertia = tilted_box_inertia();
  RigidWorld world(g);
  RigidBodySpec spec = dynamic_spec("slab", inertia);
  spec.linear_factor = Vec3(1, 0, 1);
  spec.angular_factor = Vec3(0, 1, 0);
  spec.velocity = Vec3(0.1, 0, 0.2);
  spec.angular_velocity = Vec3(0, 0.5, 0);
  const int slab = world.add_body(spec);
  const Vec3 force(0.3, 0.7, 0.5), torque(0.2, 0.03, -0.1);
  const double dt = 1e-3;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    world.set_load(slab, force, torque);
    world.step(dt);
    const RigidBodyState s = world.state(slab);
    ASSERT_EQ(s.centre.y(), spec.centre.y());
    ASSERT_EQ(s.velocity.y(), 0.0);
    ASSERT_EQ(s.angular_velocity.x(), 0.0);
    ASSERT_EQ(s.angular_velocity.z(), 0.0);
    ASSERT_EQ(s.rotation.x(), 0.0);
    ASSERT_EQ(s.rotation.z(), 0.0);
  }
  const RigidBodyState s = world.state(slab);
  // In plane: rotation about the fixed axis y obeys I_yy dw/dt = tau_y (the inertia component on
  // the free axis, not a principal moment), so w_n = w0 + n dt tau_y/I_yy and the angle is the
  // sum of dt w_k: dt (n w0 + dt (tau_y/I_yy) n(n+1)/2). Rounding: n steps, tolerance 1e-12.
  const double alpha = torque.y() / inertia(1, 1);
  EXPECT_NEAR(s.angular_velocity.y(), 0.5 + n * dt * alpha, 1e-12);
  const double angle = dt * (n * 0.5 + dt * alpha * 0.5 * n * (n + 1.0));
  EXPECT_LT(s.rotation.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitY()))),
            1e-12);
  const Vec3 a = (force / kBoxMass + g).cwiseProduct(spec.linear_factor);
  EXPECT_LT((s.velocity - (spec.velocity + n * dt * a)).norm(), 1e-12);
  EXPECT_LT((s.centre - discrete_position(spec.centre, spec.velocity, a, dt, n)).norm(), 1e-12);
}

TEST(RigidWorldFactors, VerticalOnlyBodyMovesOnlyInZ) {
  const Vec3 g(0.5, 0.3, -9.81);  // horizontal components too: they must not act
  RigidWorld world(g);
  RigidBodySpec spec = dynamic_spec("dropper", tilted_box_inertia());
  spec.linear_factor = Vec3(0, 0, 1);
  spec.angular_factor = Vec3(0, 0, 0);
  spec.velocity = Vec3(0, 0, -1);
  const int body = world.add_body(spec);
  const Vec3 force(1, 2, 3), torque(0.1, 0.2, 0.3);
  const double dt = 1e-3;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    world.set_load(body, force, torque);
    world.step(dt);
    const RigidBodyState s = world.state(body);
    ASSERT_EQ(s.centre.x(), spec.centre.x());
    ASSERT_EQ(s.centre.y(), spec.centre.y());
    ASSERT_EQ(s.velocity.x(), 0.0);
    ASSERT_EQ(s.velocity.y(), 0.0);
    ASSERT_EQ(s.angular_velocity, Vec3::Zero());
    ASSERT_EQ(s.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  }
  const double a = force.z() / kBoxMass + g.z();
  const RigidBodyState s = world.state(body);
  EXPECT_NEAR(s.velocity.z(), -1 + n * dt * a, 1e-12);  // n steps of rounding on |v| ~ 5
  EXPECT_NEAR(s.centre.z(), discrete_position(spec.centre, spec.velocity, Vec3(0, 0, a), dt, n).z(),
              1e-12);
}

TEST(RigidWorldKinematic, FollowsTheTargetExactly) {
  // A scripted gate: constant velocity u and constant spin W about a fixed axis.
  const Vec3 c0(1.0, 0.2, -0.5), u(0.11, 0.0, 0.02);
  const Vec3 axis = Vec3(0.2, 1.0, -0.3).normalized();
  const double spin = 0.8, dt = 1e-3;
  RigidWorld world(Vec3(0, 0, -9.81));
  RigidBodySpec spec;
  spec.name = "gate";
  spec.kinematic = true;
  spec.centre = c0;
  spec.velocity = u;
  spec.angular_velocity = spin * axis;
  const int gate = world.add_body(spec);
  const RigidBodyState initial = world.state(gate);
  EXPECT_EQ(initial.centre, c0);
  EXPECT_EQ(initial.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(initial.velocity, u);

  // Bullet's finite-difference velocities: positions ~1 m rounded to eps, differenced over dt,
  // err by ~2 eps |x| / dt; the angle comes from acos of cos(W dt / 2), which loses
  // eps / sin(W dt / 2) rad.
  const double velocity_tol = 8 * kEps * 2.0 / dt;
  const double spin_tol = 8 * kEps / std::sin(0.5 * spin * dt) / dt;
  for (int i = 1; i <= 2000; ++i) {
    const double t = i * dt;
    RigidBodyState target;
    target.centre = c0 + u * t;
    target.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(spin * t, axis));
    target.velocity = u;
    target.angular_velocity = spin * axis;
    world.set_kinematic_target(gate, target);
    world.step(dt);
    const RigidBodyState s = world.state(gate);
    ASSERT_EQ(s.centre, target.centre);
    ASSERT_EQ(s.rotation.coeffs(), target.rotation.normalized().coeffs());
    ASSERT_EQ(s.velocity, target.velocity);
    ASSERT_EQ(s.angular_velocity, target.angular_velocity);
    // Bullet itself holds the target pose (quaternion -> matrix -> quaternion: a few ulps) ...
    const RigidBodyState b = world.bullet_state(gate);
    ASSERT_EQ(b.centre, target.centre);
    ASSERT_LT(b.rotation.angularDistance(target.rotation), 1e-15);
    // ... and, the script being consistent, derives the same velocities.
    ASSERT_LT((b.velocity - u).norm(), velocity_tol);
    ASSERT_LT((b.angular_velocity - spin * axis).norm(), spin_tol) << "step " << i;
    ASSERT_TRUE(world.is_active(gate));
  }
}

TEST(RigidWorldSleep, UnloadedBodyStaysPutAndNeverDeactivates) {
  // Bullet puts a body to sleep after 2 s below 0.8 m/s and 1 rad/s; 10^4 steps of 1 ms is 10 s.
  RigidWorld world(Vec3::Zero());
  const RigidBodySpec spec = dynamic_spec("idle", tilted_box_inertia());
  const int body = world.add_body(spec);
  const double dt = 1e-3;
  for (int i = 0; i < 10000; ++i) {
    world.step(dt);
    ASSERT_TRUE(world.is_active(body)) << "step " << i;
  }
  RigidBodyState s = world.state(body);
  EXPECT_EQ(s.centre, spec.centre);  // v = 0 exactly: x + dt 0 = x
  EXPECT_EQ(s.velocity, Vec3::Zero());
  EXPECT_EQ(s.angular_velocity, Vec3::Zero());
  // R_bullet P0^T with R_bullet = P0 renormalised each step: rounding only.
  EXPECT_LT(s.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-14);
  // Still awake: a load acts at once.
  const Vec3 force(0, 0, 4.0);
  world.set_load(body, force, Vec3::Zero());
  world.step(dt);
  s = world.state(body);
  EXPECT_NEAR(s.velocity.z(), dt * force.z() / kBoxMass, 4 * kEps * dt * force.z() / kBoxMass);
}

// A small busy world: a tumbling box under a time-varying load, a planar slab, a gate. Returned by
// value: RigidWorld moves.
RigidWorld busy_world(const Vec3& gravity) {
  RigidWorld world(gravity);
  RigidBodySpec box = dynamic_spec("box", tilted_box_inertia());
  box.angular_velocity = Vec3(3, -4, 5);
  world.add_body(box);
  RigidBodySpec slab = dynamic_spec("slab", tilted_box_inertia(), 1.3);
  slab.linear_factor = Vec3(1, 0, 1);
  slab.angular_factor = Vec3(0, 1, 0);
  world.add_body(slab);
  RigidBodySpec gate;
  gate.name = "gate";
  gate.kinematic = true;
  world.add_body(gate);
  return world;
}

void busy_step(RigidWorld& world, int i, double dt) {
  const double t = i * dt;
  world.set_load(0, Vec3(std::sin(7 * t), std::cos(3 * t), 0.2), Vec3(0.01 * t, -0.02, 0.0));
  world.set_load(1, Vec3(0.5, 0.1, std::sin(t)), Vec3(0.0, 0.03 * std::cos(5 * t), 0.0));
  RigidBodyState target;
  target.centre = Vec3(0.1 * t, 0, 0);
  target.velocity = Vec3(0.1, 0, 0);
  world.set_kinematic_target(2, target);
  world.step(dt);
}

void expect_identical(const RigidWorld& a, const RigidWorld& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int k = 0; k < static_cast<int>(a.size()); ++k) {
    const RigidBodyState sa = a.state(k), sb = b.state(k);
    EXPECT_EQ(sa.centre, sb.centre) << a.name(k);  // bit-identical: operator== on doubles
    EXPECT_EQ(sa.rotation.coeffs(), sb.rotation.coeffs()) << a.name(k);
    EXPECT_EQ(sa.velocity, sb.velocity) << a.name(k);
    EXPECT_EQ(sa.angular_velocity, sb.angular_velocity) << a.name(k);
  }
}

TEST(RigidWorldDeterminism, SameInputsGiveBitIdenticalResultsAndWorldsAreIndependent) {
  const Vec3 g(0, 0, -9.81);
  const double dt = 1e-3;
  // Two worlds stepped in alternation, with a third, different world stepped in between.
  RigidWorld a = busy_world(g), b = busy_world(g), other = busy_world(Vec3(1, 2, 3));
  for (int i = 0; i < 500; ++i) {
    busy_step(a, i, dt);
    busy_step(other, 3 * i, 2 * dt);
    busy_step(b, i, dt);
  }
  expect_identical(a, b);
  // A world run alone later, and moved to a new owner half way, agrees to the bit.
  RigidWorld c = busy_world(g);
  for (int i = 0; i < 250; ++i) busy_step(c, i, dt);
  RigidWorld moved = std::move(c);
  for (int i = 250; i < 500; ++i) busy_step(moved, i, dt);
  expect_identical(a, moved);
  EXPECT_EQ(moved.name(1), "slab");
}

TEST(RigidWorldErrors, BadSpecsAreInputErrorsNamingTheBody) {
  RigidWorld world(Vec3::Zero());
  const Mat3 inertia = tilted_box_inertia();
  auto rejects = [&](RigidBodySpec spec) {
    try {
      world.add_body(spec);
    } catch (const InputError& e) {
      return std::string(e.what()).find("'" + spec.name + "'") != std::string::npos;
    }
    return false;
  };
  RigidBodySpec spec = dynamic_spec("massless", inertia, 0.0);
  EXPECT_TRUE(rejects(spec));
  spec = dynamic_spec("skew", inertia);
  spec.inertia(0, 1) += 1e-3;
  EXPECT_TRUE(rejects(spec));
  spec = dynamic_spec("indefinite", Vec3(1.0, -1.0, 1.0).asDiagonal());
  EXPECT_TRUE(rejects(spec));
  spec = dynamic_spec("half", inertia);
  spec.linear_factor = Vec3(1, 0.5, 1);
  EXPECT_TRUE(rejects(spec));
  spec = dynamic_spec("two-axes", inertia);
  spec.angular_factor = Vec3(1, 1, 0);
  EXPECT_TRUE(rejects(spec));
  spec = dynamic_spec("leaving-the-plane", inertia);
  spec.linear_factor = Vec3(1, 0, 1);
  spec.velocity = Vec3(0, 0.1, 0);
  EXPECT_TRUE(rejects(spec));
  EXPECT_EQ(world.size(), 0u);
}

TEST(RigidWorldErrors, MisuseAndRunawaysThrow) {
  RigidWorld world(Vec3::Zero());
  const int box = world.add_body(dynamic_spec("box", tilted_box_inertia()));
  RigidBodySpec gate_spec;
  gate_spec.name = "gate";
  gate_spec.kinematic = true;
  const int gate = world.add_body(gate_spec);
  EXPECT_THROW(world.set_load(gate, Vec3::Zero(), Vec3::Zero()), std::logic_error);
  EXPECT_THROW(world.set_kinematic_target(box, RigidBodyState{}), std::logic_error);
  EXPECT_THROW(world.state(2), std::out_of_range);
  EXPECT_THROW(world.step(0.0), std::invalid_argument);
  EXPECT_THROW(world.set_load(box, Vec3(NAN, 0, 0), Vec3::Zero()), UnstableRun);
  // Bullet silently limits one step's rotation to pi/4: a spin past it must not pass unnoticed.
  // Smallest moment 1/120 kg m^2, torque 1 N m for 0.1 s: w = 12 rad/s, w dt = 1.2 > pi/4.
  world.set_load(box, Vec3::Zero(), tilt().col(0));
  EXPECT_THROW(world.step(0.1), UnstableRun);
}

}  // namespace
}  // namespace flotsam
