// Scripted motion of kinematic bodies (METHOD.md section 5): every case has a closed form or an
// independent fine integration to compare with.
#include "flotsam/body/kinematic_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace flotsam {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Row7 = std::array<double, 7>;
using Row8 = std::array<double, 8>;

const SourceLocation kWhere{"scene.yaml", 34, 7, "bodies.0.script"};

RigidPose pose(const Vec3& c, const Quaterniond& q = Quaterniond::Identity()) { return {c, q}; }

// Angle of the rotation between two quaternions (sign-blind: q and -q are one rotation).
double angle_between(const Quaterniond& a, const Quaterniond& b) { return a.angularDistance(b); }

// Independent reference for dR/dt = [w(t)]x R: classical RK4 on q' = (1/2) (0, w) q with a step
// small enough that its O(h^4) error is below rounding.
template <class Spin>
Quaterniond rk4_reference(Spin w, double t_from, double t_to, Quaterniond q, int steps) {
  auto rate = [&](double t, const Eigen::Vector4d& c) {
    const Quaterniond qq(c[3], c[0], c[1], c[2]);
    const Vec3 wt = w(t);
    const Quaterniond dq = Quaterniond(0.0, wt.x(), wt.y(), wt.z()) * qq;
    return Eigen::Vector4d(0.5 * dq.coeffs());
  };
  const double h = (t_to - t_from) / steps;
  Eigen::Vector4d c = q.coeffs();
  for (int i = 0; i < steps; ++i) {
    const double t = t_from + i * h;
    const Eigen::Vector4d k1 = rate(t, c);
    const Eigen::Vector4d k2 = rate(t + 0.5 * h, c + 0.5 * h * k1);
    const Eigen::Vector4d k3 = rate(t + 0.5 * h, c + 0.5 * h * k2);
    const Eigen::Vector4d k4 = rate(t + h, c + h * k3);
    c += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return Quaterniond(c[3], c[0], c[1], c[2]).normalized();
}

TEST(KinematicScriptTable, ConstantVelocityGateMovesLinearly) {
  const Vec3 v(0.1, 0.0, -0.25);
  const Vec3 c0(0.519, 0.25, 0.2);
  const double t0 = 1.5;  // not a row time: the anchor is found inside a segment
  const auto s = KinematicScript::velocity_table(
      {{0.0, v.x(), v.y(), v.z(), 0, 0, 0}, {10.0, v.x(), v.y(), v.z(), 0, 0, 0}}, t0, pose(c0),
      kWhere);
  // Inside, before (the first row's velocity holds) and after (the last row's holds).
  for (double t : {-3.0, 0.0, 1.5, 2.25, 7.0, 10.0, 13.5}) {
    const ScriptedMotion m = s.at(t);
    const Vec3 expected = c0 + (t - t0) * v;
    // The position is a sum of a few exactly-representable products: a few ulps of |c|.
    EXPECT_LE((m.pose.centre - expected).norm(), 1e-14 * expected.norm()) << "t = " << t;
    EXPECT_EQ(m.velocity, v);
    EXPECT_EQ(m.acceleration, Vec3::Zero());
    EXPECT_LE(angle_between(m.pose.rotation, Quaterniond::Identity()), 1e-15);
  }
}

TEST(KinematicScriptTable, DesignGateLiftsAt011AndStops) {
  // DESIGN.md's gate (Amicarelli et al. 2015): lifted at 0.11 m/s from t = 2 to 5, then still.
  const Vec3 c0(0.519, 0.25, 0.2);
  const auto s = KinematicScript::velocity_table(
      {{2.0, 0, 0, 0.11, 0, 0, 0}, {5.0, 0, 0, 0.11, 0, 0, 0}, {5.0, 0, 0, 0, 0, 0, 0}}, 2.0,
      pose(c0), kWhere);
  const double tol = 1e-14;  // O(1) values, a handful of roundings
  EXPECT_NEAR(s.at(2.0).pose.centre.z(), 0.2, tol);
  EXPECT_NEAR(s.at(4.0).pose.centre.z(), 0.2 + 0.22, tol);
  EXPECT_NEAR(s.at(4.0).velocity.z(), 0.11, tol);
  EXPECT_NEAR(s.at(std::nextafter(5.0, 0.0)).velocity.z(), 0.11, tol);
  for (double t : {5.0, 5.5, 6.5, 100.0}) {
    const ScriptedMotion m = s.at(t);
    EXPECT_NEAR(m.pose.centre.z(), 0.2 + 0.33, tol) << "t = " << t;
    EXPECT_EQ(m.velocity, Vec3::Zero()) << "the later row of a jump wins at its time";
    EXPECT_EQ(m.acceleration, Vec3::Zero());
    EXPECT_NEAR(m.pose.centre.x(), c0.x(), tol);
    EXPECT_NEAR(m.pose.centre.y(), c0.y(), tol);
  }
}

TEST(KinematicScriptTable, LinearRampGivesQuadraticPosition) {
  // v = a (t - 1) on [1, 3], 0 before, 2a after: x = a (t-1)^2 / 2, then linear.
  const double a = 0.4;
  const Vec3 c0(1.0, -2.0, 0.5);
  const auto s = KinematicScript::velocity_table(
      {{1.0, 0, 0, 0, 0, 0, 0}, {3.0, 2 * a, 0, -2 * a, 0, 0, 0}}, 0.0, pose(c0), kWhere);
  auto exact = [&](double t) {
    if (t <= 1.0) return 0.0;
    if (t <= 3.0) return 0.5 * a * (t - 1.0) * (t - 1.0);
    return 2.0 * a + 2.0 * a * (t - 3.0);
  };
  for (double t : {0.0, 0.5, 1.0, 1.3, 2.0, 2.9, 3.0, 4.7}) {
    const ScriptedMotion m = s.at(t);
    // Piecewise quadratic integrated in closed form: rounding only.
    EXPECT_NEAR(m.pose.centre.x(), c0.x() + exact(t), 1e-14) << "t = " << t;
    EXPECT_NEAR(m.pose.centre.z(), c0.z() - exact(t), 1e-14) << "t = " << t;
    EXPECT_NEAR(m.pose.centre.y(), c0.y(), 0.0);
    const bool inside = t >= 1.0 && t < 3.0;
    EXPECT_NEAR(m.acceleration.x(), inside ? a : 0.0, 1e-15) << "t = " << t;
    EXPECT_NEAR(m.acceleration.z(), inside ? -a : 0.0, 1e-15) << "t = " << t;
    EXPECT_NEAR(m.velocity.x(), t <= 1.0 ? 0.0 : (t >= 3.0 ? 2 * a : a * (t - 1.0)), 1e-15);
  }
}

TEST(KinematicScriptTable, JumpRowReversesVelocityWithContinuousPosition) {
  // +1 m/s until t = 2, then at once -1 m/s, with a ramp after: a jump is an impulse.
  const auto s = KinematicScript::velocity_table(
      {{0, 1, 0, 0, 0, 0, 0}, {2, 1, 0, 0, 0, 0, 0}, {2, -1, 0, 0, 0, 0, 0}, {4, 1, 0, 0, 0, 0, 0}},
      0.0, pose(Vec3::Zero()), kWhere);
  const double before = std::nextafter(2.0, 0.0);
  EXPECT_NEAR(s.at(before).velocity.x(), 1.0, 1e-15);
  EXPECT_NEAR(s.at(2.0).velocity.x(), -1.0, 1e-15);
  EXPECT_NEAR(s.at(before).pose.centre.x(), 2.0, 1e-15);  // position is continuous
  EXPECT_NEAR(s.at(2.0).pose.centre.x(), 2.0, 1e-15);
  EXPECT_EQ(s.at(before).acceleration, Vec3::Zero());
  // After the jump: v = -1 + (t - 2), x = 2 - (t-2) + (t-2)^2 / 2, acceleration the slope 1.
  for (double t : {2.0, 2.5, 3.0, 3.99}) {
    const double tau = t - 2.0;
    EXPECT_NEAR(s.at(t).pose.centre.x(), 2.0 - tau + 0.5 * tau * tau, 1e-14) << "t = " << t;
    EXPECT_NEAR(s.at(t).acceleration.x(), 1.0, 1e-15);
  }
  EXPECT_EQ(s.at(4.0).acceleration, Vec3::Zero());  // after the table
  EXPECT_NEAR(s.at(5.0).pose.centre.x(), 2.0 - 2.0 + 2.0 + 1.0, 1e-14);
}

TEST(KinematicScriptTable, ConstantSpinAboutZTurnsByOmegaT) {
  const double w = 0.7;
  const Quaterniond q0(AngleAxisd(0.3, Vec3(1, 1, 0).normalized()));
  const auto s = KinematicScript::velocity_table({{0, 0, 0, 0, 0, 0, w}, {10, 0, 0, 0, 0, 0, w}},
                                                 0.0, pose(Vec3::Zero(), q0), kWhere);
  // Up to 14 rad (well past pi), inside and after the table.
  for (double t : {0.5, 2.0, 4.4, 6.0, 9.0, 10.0, 20.0}) {
    const ScriptedMotion m = s.at(t);
    const double theta = w * t;
    const Quaterniond expected = Quaterniond(AngleAxisd(theta, Vec3::UnitZ())) * q0;
    // Closed form exp(theta z): rounding in theta (a few ulps of 14) and in sin/cos.
    EXPECT_LE(angle_between(m.pose.rotation, expected), 1e-14) << "t = " << t;
    const Vec3 ex = m.pose.rotation * (q0.conjugate() * Vec3::UnitX());
    EXPECT_NEAR(ex.x(), std::cos(theta), 1e-14);
    EXPECT_NEAR(ex.y(), std::sin(theta), 1e-14);
    EXPECT_EQ(m.angular_velocity, Vec3(0, 0, w));
    EXPECT_EQ(m.angular_acceleration, Vec3::Zero());
  }
}

TEST(KinematicScriptTable, SpinRampAboutFixedAxisIsExactEvenThroughZero) {
  // w = (1 - t) n on [0, 2]: reverses through zero (antiparallel rows), angle t - t^2/2.
  const Vec3 n = Vec3(1, -2, 2).normalized();
  const auto s = KinematicScript::velocity_table(
      {{0, 0, 0, 0, n.x(), n.y(), n.z()}, {2, 0, 0, 0, -n.x(), -n.y(), -n.z()}}, 0.0,
      pose(Vec3::Zero()), kWhere);
  for (double t : {0.3, 1.0, 1.7, 2.0}) {
    const Quaterniond expected(AngleAxisd(t - 0.5 * t * t, n));
    EXPECT_LE(angle_between(s.at(t).pose.rotation, expected), 1e-15) << "t = " << t;
    // The slope inside the table, 0 from its last row on.
    EXPECT_LE((s.at(t).angular_acceleration - (t < 2.0 ? Vec3(-n) : Vec3::Zero().eval())).norm(),
              1e-15);
  }
}

// A spin whose axis turns on every segment: rows of w, linear between.
const std::vector<Row7> kTurningRows = {{0.0, 0, 0, 0, 1.0, 0.0, 0.0},
                                        {1.0, 0, 0, 0, 0.0, 2.0, 0.0},
                                        {1.5, 0, 0, 0, 0.0, 1.0, 3.0},
                                        {3.0, 0, 0, 0, -1.0, 0.5, 0.0}};

Vec3 turning_spin(double t) {
  const auto& r = kTurningRows;
  std::size_t k = 0;
  while (k + 2 < r.size() && t >= r[k + 1][0]) ++k;
  const double u = std::clamp((t - r[k][0]) / (r[k + 1][0] - r[k][0]), 0.0, 1.0);
  return (1 - u) * Vec3(r[k][4], r[k][5], r[k][6]) +
         u * Vec3(r[k + 1][4], r[k + 1][5], r[k + 1][6]);
}

TEST(KinematicScriptTable, TurningAxisMatchesFineReferenceIntegration) {
  const Quaterniond q0(AngleAxisd(0.8, Vec3(0, 1, 1).normalized()));
  const auto s = KinematicScript::velocity_table(kTurningRows, 0.0, pose(Vec3::Zero(), q0), kWhere);
  // Reference: RK4 with 2e5 steps between the checked times, which include the row times, so
  // no RK4 step straddles a kink of w; h |w| < 3e-5 rad makes its O(h^4) error negligible.
  // The script: MagnusStepConvergesAtFourthOrder measures an error ~0.02 (h|w|)^4 per unit-time
  // segment at |w| ~ 1-2; with sub-steps of <= 4e-3 rad that is ~1e-12 per segment, so 1e-11
  // over three segments leaves a margin for rounding in ~2000 quaternion products.
  Quaterniond q = q0;
  double t_prev = 0.0;
  for (double t : {0.37, 1.0, 1.23, 1.5, 2.71, 3.0}) {
    q = rk4_reference(turning_spin, t_prev, t, q, 200000);
    t_prev = t;
    EXPECT_LE(angle_between(s.at(t).pose.rotation, q), 1e-11) << "t = " << t;
  }
  // Continuous across a row time and a sub-step knot: a jump of at most |w| dt.
  const double eps = 1e-9;
  EXPECT_LE(angle_between(s.at(1.5 - eps).pose.rotation, s.at(1.5).pose.rotation), 4 * eps);
  EXPECT_LE(angle_between(s.at(0.5 - eps).pose.rotation, s.at(0.5).pose.rotation), 4 * eps);
}

TEST(KinematicScriptTable, MagnusStepConvergesAtFourthOrder) {
  // One segment, w from (1, 0, 0) to (0, 2, 0) over 1 s, in n steps of the exponential map.
  const Vec3 wa(1, 0, 0), wb(0, 2, 0);
  auto spin = [&](double t) { return Vec3((1 - t) * wa + t * wb); };
  const Quaterniond ref = rk4_reference(spin, 0.0, 1.0, Quaterniond::Identity(), 200000);
  auto error = [&](int n, bool with_commutator) {
    Quaterniond q = Quaterniond::Identity();
    const double h = 1.0 / n;
    for (int j = 0; j < n; ++j) {
      const Vec3 w_j = spin(j * h);
      const Vec3 phi = with_commutator ? linear_spin_rotation_vector(w_j, wb - wa, h)
                                       : Vec3(h * spin((j + 0.5) * h));
      q = rotation_from_vector(phi) * q;
    }
    return angle_between(q, ref);
  };
  // Halving h divides the error by 2^4 with the commutator term, by 2^2 for plain midpoint.
  for (int n : {4, 8, 16}) {
    const double ratio4 = error(n, true) / error(2 * n, true);
    const double ratio2 = error(n, false) / error(2 * n, false);
    EXPECT_NEAR(std::log2(ratio4), 4.0, 0.3) << "n = " << n;
    EXPECT_NEAR(std::log2(ratio2), 2.0, 0.3) << "n = " << n;
  }
}

TEST(KinematicScriptTable, RepeatedCallsGiveTheSamePose) {
  const auto s = KinematicScript::velocity_table(kTurningRows, 0.4, pose(Vec3(1, 2, 3)), kWhere);
  const ScriptedMotion first = s.at(2.2);
  for (int i = 0; i < 1000; ++i) s.at(0.001 * i);
  const ScriptedMotion again = s.at(2.2);
  EXPECT_EQ(first.pose.rotation.coeffs(), again.pose.rotation.coeffs());
  EXPECT_EQ(first.pose.centre, again.pose.centre);
  // The anchor: at t0 the pose is the start pose.
  EXPECT_LE(angle_between(s.at(0.4).pose.rotation, Quaterniond::Identity()), 1e-15);
}

TEST(KinematicScriptKeyframes, LinearPositionSlerpRotationConstantVelocity) {
  const Quaterniond qa(AngleAxisd(0.4, Vec3(1, 0, 0)));
  const Quaterniond qb = Quaterniond(AngleAxisd(2.0, Vec3(0, 1, 1).normalized())) * qa;
  const double k = 3.0;  // rows are normalised, so a scaled quaternion is the same rotation
  const auto s = KinematicScript::keyframes(
      {{1.0, 0, 0, 0, qa.w(), qa.x(), qa.y(), qa.z()},
       {3.0, 2, 4, -2, k * qb.w(), k * qb.x(), k * qb.y(), k * qb.z()},
       {4.0, 2, 4, -2, -qb.w(), -qb.x(), -qb.y(), -qb.z()}},  // -q: the same rotation
      kWhere);
  // Midpoint: half-way in position, Eigen's slerp half-way in rotation (closed forms: rounding).
  const ScriptedMotion mid = s.at(2.0);
  EXPECT_LE((mid.pose.centre - Vec3(1, 2, -1)).norm(), 1e-15);
  EXPECT_LE(angle_between(mid.pose.rotation, qa.slerp(0.5, qb)), 1e-15);
  for (double t : {1.0, 1.25, 2.0, 2.9}) {
    const ScriptedMotion m = s.at(t);
    EXPECT_LE(angle_between(m.pose.rotation, qa.slerp((t - 1.0) / 2.0, qb)), 1e-14);
    EXPECT_LE((m.pose.centre - (t - 1.0) * Vec3(1, 2, -1)).norm(), 1e-14);
    EXPECT_LE((m.velocity - Vec3(1, 2, -1)).norm(), 1e-15);  // the slope
    // Angular velocity: 2 rad over 2 s about the relative rotation's axis.
    EXPECT_LE((m.angular_velocity - Vec3(0, 1, 1).normalized()).norm(), 1e-14);
    EXPECT_EQ(m.acceleration, Vec3::Zero());
  }
  // At row 2's exact time the following segment's velocity: still, and -q is no turn.
  EXPECT_EQ(s.at(3.0).velocity, Vec3::Zero());
  EXPECT_LE(s.at(3.5).angular_velocity.norm(), 1e-15);
  // Held outside.
  for (double t : {-1.0, 0.999}) {
    EXPECT_EQ(s.at(t).pose.centre, Vec3::Zero());
    EXPECT_LE(angle_between(s.at(t).pose.rotation, qa), 1e-15);
    EXPECT_EQ(s.at(t).velocity, Vec3::Zero());
  }
  for (double t : {4.0, 9.0}) {
    EXPECT_EQ(s.at(t).pose.centre, Vec3(2, 4, -2));
    EXPECT_LE(angle_between(s.at(t).pose.rotation, qb), 1e-15);
    EXPECT_EQ(s.at(t).angular_velocity, Vec3::Zero());
  }
}

TEST(KinematicScriptKeyframes, RepeatedTimeJumpsPose) {
  const auto s = KinematicScript::keyframes({{0, 0, 0, 0, 1, 0, 0, 0},
                                             {1, 1, 0, 0, 1, 0, 0, 0},
                                             {1, 5, 0, 0, 1, 0, 0, 0},
                                             {2, 6, 0, 0, 1, 0, 0, 0}},
                                            kWhere);
  EXPECT_NEAR(s.at(std::nextafter(1.0, 0.0)).pose.centre.x(), 1.0, 1e-15);
  EXPECT_EQ(s.at(1.0).pose.centre.x(), 5.0);
  EXPECT_EQ(s.at(1.5).pose.centre.x(), 5.5);
  EXPECT_EQ(s.at(1.0).velocity.x(), 1.0);
}

// Expect an InputError whose message names the file and the given text.
template <class F>
void expect_input_error(F make, const std::string& text) {
  try {
    make();
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:34"), std::string::npos) << what;
    EXPECT_NE(what.find(text), std::string::npos) << what;
    EXPECT_EQ(e.where().key, kWhere.key);
  }
}

TEST(KinematicScriptErrors, EveryBadRowIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const RigidPose p = pose(Vec3::Zero());
  expect_input_error([&] { KinematicScript::velocity_table({}, 0.0, p, kWhere); },
                     "at least 1 row");
  expect_input_error([&] { KinematicScript::keyframes({}, kWhere); }, "at least 1 row");
  expect_input_error(
      [&] {
        KinematicScript::velocity_table(
            {{0, 0, 0, 0, 0, 0, 0}, {2, 0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0}}, 0.0, p, kWhere);
      },
      "row 3: time 1 is before");
  expect_input_error(
      [&] {
        KinematicScript::keyframes({{0, 0, 0, 0, 1, 0, 0, 0}, {-1, 0, 0, 0, 1, 0, 0, 0}}, kWhere);
      },
      "row 2: time -1 is before");
  expect_input_error(
      [&] {
        KinematicScript::velocity_table({{0, 0, 0, 0, 0, 0, 0}, {1, 0, nan, 0, 0, 0, 0}}, 0.0, p,
                                        kWhere);
      },
      "row 2: value 3 is not a finite number");
  expect_input_error(
      [&] {
        KinematicScript::keyframes({{inf, 0, 0, 0, 1, 0, 0, 0}}, kWhere);
      },
      "row 1: value 1 is not a finite number");
  expect_input_error(
      [&] {
        KinematicScript::keyframes({{0, 0, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0}}, kWhere);
      },
      "row 2: the quaternion (qw, qx, qy, qz) is zero");
  expect_input_error(
      [&] {
        KinematicScript::velocity_table({{0, 0, 0, 0, 0, 0, 0}}, nan, p, kWhere);
      },
      "start time and pose must be finite");
}

}  // namespace
}  // namespace flotsam
