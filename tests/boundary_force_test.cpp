// The paper's boundary-force impact model (impact/boundary_force_Monaghan2005): Monaghan's Gamma,
// the alpha_I normalisation on flat faces, and the impact velocity held through approach and
// recession (eq. 15-18).
#include <gtest/gtest.h>

#include <cmath>

#include "flotsam/impact/boundary_force_Monaghan2005.hpp"

namespace flotsam {
namespace {

TEST(MonaghanGamma, PiecewiseValuesContinuousAndBounded) {
  EXPECT_DOUBLE_EQ(monaghan_gamma(0.0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(monaghan_gamma(0.5), 2.0 / 3.0);
  EXPECT_NEAR(monaghan_gamma(2.0 / 3.0 + 1e-12), 2.0 / 3.0, 1e-11);  // continuous at 2/3
  EXPECT_DOUBLE_EQ(monaghan_gamma(1.0), 0.5);
  EXPECT_NEAR(monaghan_gamma(1.0 + 1e-12), 0.5, 1e-11);  // continuous at 1
  EXPECT_DOUBLE_EQ(monaghan_gamma(1.5), 0.125);
  EXPECT_DOUBLE_EQ(monaghan_gamma(2.0), 0.0);
  EXPECT_DOUBLE_EQ(monaghan_gamma(2.5), 0.0);
  for (double q = 0.0; q < 2.5; q += 0.01) EXPECT_LE(monaghan_gamma(q), 2.0 / 3.0 + 1e-15);
}

// With u held, a body of any mass approaching a wall decelerates as a = 2 u^2 Gamma(r/h)/r, whose
// potential stops it where the integral of 2 Gamma(q)/q dq from q* to 2 is 1/2: q* = 0.82, the
// same for every speed (the header's claim, checked by quadrature).
TEST(MonaghanGamma, StopsAnApproachAtTheSameDistanceWhateverTheSpeed) {
  double integral = 0.0, q = 2.0;
  const double dq = 1e-6;
  while (integral < 0.5) {
    integral += 2.0 * monaghan_gamma(q - 0.5 * dq) / (q - 0.5 * dq) * dq;
    q -= dq;
  }
  EXPECT_NEAR(q, 0.82, 0.005);
}

// A square plate of n x n surface particles (spacing dx_s, normals +z into the plate) as one body
// of mass `mass`, its lowest face at height z0, and nothing else in it.
BodySetup plate(double mass, int n, double dx_s, double z0, double extra_z = 0.0,
                const Vec3& normal = Vec3::UnitZ(), const std::string& name = "plate",
                BodySetup setup = {}) {
  BodyModel b;
  b.name = name;
  b.mass = mass;
  b.first = static_cast<std::uint32_t>(setup.particles.size());
  b.count = static_cast<std::uint32_t>(n * n);
  b.centre = Vec3(0, 0, z0 + extra_z);
  const double half = 0.5 * (n - 1) * dx_s;
  b.bounds = {Vec3(-half, -half, std::min(z0, z0 + extra_z)), Vec3(half, half, std::max(z0, z0 + extra_z))};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      setup.particles.offset.push_back(Vec3(-half + i * dx_s, -half + j * dx_s, z0) - b.centre);
      setup.particles.normal.push_back(normal);
      setup.particles.area.push_back(dx_s * dx_s);
      setup.particles.body.push_back(static_cast<std::int32_t>(setup.bodies.size()));
    }
  setup.bodies.push_back(b);
  return setup;
}

WallGeometry floor_at_zero() {  // two triangles, normal +z into the fluid
  WallGeometry w;
  w.dim = 3;
  const Vec3 a(-1, -1, 0), b(1, -1, 0), c(1, 1, 0), d(-1, 1, 0);
  w.faces.push_back({a, b, c, Vec3::UnitZ(), 0});
  w.faces.push_back({a, c, d, Vec3::UnitZ(), 0});
  return w;
}

BodyKinematics moving(const Vec3& centre, const Vec3& velocity) {
  BodyKinematics k;
  k.centre = centre;
  k.velocity = velocity;
  return k;
}

TEST(ContactFaces, CoplanarTrianglesOfAFrontierAreOneFace) {
  const std::vector<ContactFace> faces = contact_faces(floor_at_zero());
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(faces[0].pieces.size(), 2u);
  EXPECT_TRUE(faces[0].covers(Vec3(0.0, 0.0, 0.3)));  // on the diagonal: covered once
  EXPECT_FALSE(faces[0].covers(Vec3(1.5, 0.0, 0.01)));
}

// alpha_I (eq. 17): the force on the whole face is the single-pair force of the body's own mass
// at the smallest distance, 2 u^2 M Gamma(r/h)/r, however many particles face the wall.
TEST(BoundaryForce, AlphaMakesAWholeFaceActAsOnePairOfTheBodysMass) {
  const double h = 0.01, dx_s = 0.004, mass = 0.3, r = 0.012;
  for (int n : {3, 8}) {
    const BodySetup setup = plate(mass, n, dx_s, r);
    BoundaryForceContacts contacts(setup, floor_at_zero(), h, dx_s, 3);
    ASSERT_TRUE(contacts.any_pair());
    std::vector<BodyLoad> loads;
    contacts.evaluate({moving(setup.bodies[0].centre, Vec3(0, 0, -1.5))}, loads);
    const double expected = 2.0 * 1.5 * 1.5 * mass * monaghan_gamma(r / h) / r;
    EXPECT_NEAR(loads[0].force.z(), expected, 1e-12 * expected) << n << " x " << n;
    EXPECT_NEAR(loads[0].force.head<2>().norm(), 0.0, 1e-12 * expected);
    EXPECT_NEAR(loads[0].moment.norm(), 0.0, 1e-12 * expected);  // symmetric about the centre
  }
}

// eq. (16): u_perp is the largest approach speed since the approach began, held while the body
// recedes (so the rebound gives back what the approach took) and forgotten beyond 2h.
TEST(BoundaryForce, HoldsTheImpactVelocityThroughRecessionAndResetsBeyondTwoH) {
  const double h = 0.01, dx_s = 0.004, mass = 0.3, r = 0.012;
  const BodySetup setup = plate(mass, 4, dx_s, r);
  BoundaryForceContacts contacts(setup, floor_at_zero(), h, dx_s, 3);
  std::vector<BodyLoad> loads;
  const Vec3 c = setup.bodies[0].centre;
  auto force_at = [&](const Vec3& centre, double vz) {
    contacts.evaluate({moving(centre, Vec3(0, 0, vz))}, loads);
    return loads[0].force.z();
  };
  const double f1 = force_at(c, -1.0);  // approach at 1 m/s
  EXPECT_DOUBLE_EQ(contacts.held_face_speed(0, 0), 1.0);
  const double f2 = force_at(c, -0.4);  // slowed down by the contact: 1 is held
  EXPECT_DOUBLE_EQ(contacts.held_face_speed(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(f2, f1);
  const double f3 = force_at(c, +0.7);  // receding: still 1, the same force at the same distance
  EXPECT_DOUBLE_EQ(f3, f1);
  force_at(c, -2.0);                     // a faster approach raises it
  EXPECT_DOUBLE_EQ(contacts.held_face_speed(0, 0), 2.0);
  EXPECT_EQ(force_at(c + Vec3(0, 0, 2.0 * h + 0.001), 0.5), 0.0);  // apart: forgotten
  EXPECT_DOUBLE_EQ(contacts.held_face_speed(0, 0), 0.0);
  force_at(c, -0.3);  // the next approach starts afresh, not from a stale 2
  EXPECT_DOUBLE_EQ(contacts.held_face_speed(0, 0), 0.3);
  EXPECT_EQ(contacts.pairs_in_reach(), 1);
}

TEST(BoundaryForce, ABodySetDownAtRestFeelsNoImpact) {
  const BodySetup setup = plate(0.3, 4, 0.004, 0.005);
  BoundaryForceContacts contacts(setup, floor_at_zero(), 0.01, 0.004, 3);
  std::vector<BodyLoad> loads;
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3::Zero())}, loads);
  EXPECT_EQ(loads[0].force, Vec3::Zero());
}

// The normal reaction (header): a body in reach of a face, pressed into it by the other loads, is
// held by the opposite of their normal part; loads that pull it away meet no reaction.
TEST(BoundaryForce, NormalReactionCancelsOnlyWhatPressesABodyIntoAFace) {
  const double mass = 0.3, g = 9.81;
  const BodySetup setup = plate(mass, 4, 0.004, 0.002);
  BoundaryForceContacts contacts(setup, floor_at_zero(), 0.01, 0.004, 3);
  std::vector<BodyLoad> loads;
  const std::vector<BodyLoad> weight{{Vec3(0.2, 0.0, -mass * g), Vec3::Zero()}},
      lift{{Vec3(0.0, 0.0, 1.0), Vec3::Zero()}};
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3::Zero())}, loads, 1e-4, &weight);
  EXPECT_NEAR(loads[0].force.z(), mass * g, 1e-12);
  EXPECT_EQ(loads[0].force.x(), 0.0);               // frictionless: the sideways push is the body's
  EXPECT_NEAR(loads[0].moment.norm(), 0.0, 1e-12);  // under the centre of a flat body
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3::Zero())}, loads, 1e-4, &lift);
  EXPECT_EQ(loads[0].force, Vec3::Zero());
}

// Amontons friction with the reaction: mu |N| against the sliding, but never more than what stops
// the sliding within the step; acting below the centre, it would tip the body, which the
// reaction's shift within the patch prevents (the total moment has no part about the face's axes).
TEST(BoundaryForce, FrictionOpposesSlidingNeverReversesItAndDoesNotTipTheBody) {
  const double mass = 0.3, g = 9.81, mu = 0.4;
  const BodySetup setup = plate(mass, 4, 0.004, 0.002, /*extra_z=*/0.005);
  BoundaryForceContacts contacts(setup, floor_at_zero(), 0.01, 0.004, 3, {}, mu);
  std::vector<BodyLoad> loads;
  const std::vector<BodyLoad> weight{{Vec3(0.0, 0.0, -mass * g), Vec3::Zero()}};
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3(0.5, 0, 0))}, loads, 1e-4, &weight);
  EXPECT_NEAR(loads[0].force.x(), -mu * mass * g, 1e-12);
  EXPECT_NEAR(loads[0].force.z(), mass * g, 1e-12);
  EXPECT_NEAR(loads[0].moment.norm(), 0.0, 1e-12);
  const double slow = 1e-5, dt = 1e-4;  // mu g dt = 4e-4 m/s would overshoot 1e-5 m/s
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3(slow, 0, 0))}, loads, dt, &weight);
  EXPECT_NEAR(loads[0].force.x(), -mass * slow / dt, 1e-12);
}

// Beyond what the patch can hold the body tips: a moment larger than N times the patch's spread
// is cancelled only up to that.
TEST(BoundaryForce, AReactionHoldsATiltingMomentOnlyWithinItsPatch) {
  const double mass = 0.3, g = 9.81;
  const BodySetup setup = plate(mass, 4, 0.004, 0.002);
  BoundaryForceContacts contacts(setup, floor_at_zero(), 0.01, 0.004, 3);
  std::vector<BodyLoad> loads;
  const double spread = std::sqrt(2.0) * 0.006;  // the corner particles from the centre
  const double held = mass * g * spread;
  const std::vector<BodyLoad> small{{Vec3(0, 0, -mass * g), Vec3(0, 0.5 * held, 0)}},
      large{{Vec3(0, 0, -mass * g), Vec3(0, 3.0 * held, 0)}};
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3::Zero())}, loads, 1e-4, &small);
  EXPECT_NEAR(loads[0].moment.y(), -0.5 * held, 1e-12);
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3::Zero())}, loads, 1e-4, &large);
  EXPECT_NEAR(loads[0].moment.y(), -held, 1e-12);
}

// eq. (15): two plates face to face, closing at 2 m/s: equal and opposite forces, of the pair of
// the bodies' reduced mass at the smallest distance.
TEST(BoundaryForce, BodyPairForcesAreEqualOppositeAndNormalisedToTheReducedMass) {
  const double h = 0.01, dx_s = 0.004, r = 0.012;
  const double m_low = 0.2, m_high = 0.6;
  // Lower plate: its top face at z = 0 (normals -z into it); upper plate: bottom face at r.
  BodySetup setup = plate(m_low, 5, dx_s, 0.0, -0.01, -Vec3::UnitZ(), "low");
  setup = plate(m_high, 5, dx_s, r, 0.01, Vec3::UnitZ(), "high", setup);
  BoundaryForceContacts contacts(setup, WallGeometry{}, h, dx_s, 3);
  std::vector<BodyLoad> loads;
  contacts.evaluate({moving(setup.bodies[0].centre, Vec3(0, 0, 1.0)),
                     moving(setup.bodies[1].centre, Vec3(0, 0, -1.0))},
                    loads);
  const double mu = m_low * m_high / (m_low + m_high);
  const double expected = 2.0 * 2.0 * 2.0 * mu * monaghan_gamma(r / h) / r;
  EXPECT_NEAR(loads[1].force.z(), expected, 1e-12 * expected);  // the upper plate pushed up
  EXPECT_NEAR((loads[0].force + loads[1].force).norm(), 0.0, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(contacts.held_body_speed(0, 1), 2.0);
}

}  // namespace
}  // namespace flotsam
