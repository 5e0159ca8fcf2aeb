// Scripted motion of kinematic rigid bodies (gates, pistons), METHOD.md section 5.
//
// A kinematic body does not respond to loads: its pose, velocity and acceleration come from a
// script and the fluid sees it through section 3 (eq. 9-14) with exactly these values. Two forms:
//  - velocity table (the paper's gate, Amicarelli et al. 2015: lifted at 0.11 m/s): rows
//    t, vx, vy, vz, wx, wy, wz, velocity linear in time between rows, a repeated time is a jump;
//  - keyframes: rows t, x, y, z, qw, qx, qy, qz, pose linear (slerp) in between.
//
// at(t) is called every step, so everything that can be is computed once at construction: the
// pose at each row time (and, for a rotation whose axis turns within a segment, at each sub-step).
// at(t) is then a binary search plus one closed-form (or one sub-step) evaluation: O(log n), and
// the same t always gives the same pose however many times it was asked before (no drift).
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "flotsam/core/errors.hpp"
#include "flotsam/core/types.hpp"

namespace flotsam {

struct RigidPose {
  Vec3 centre = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // from the set-up attitude to now
};

// All world frame; angular quantities about the centre.
struct ScriptedMotion {
  RigidPose pose;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 angular_acceleration = Vec3::Zero();
};

class KinematicScript {
 public:
  // Rows t, vx, vy, vz, wx, wy, wz (world frame; angular velocity about the centre), times
  // non-decreasing (equal times = a jump, the later row wins at that instant). Velocity linear in
  // time between rows; before the first row and after the last, the nearest end row's velocity
  // holds. The pose integrates dc/dt = v, dR/dt = [w]x R from (t0, start):
  //  - position exactly (the integral of a piecewise-linear function is piecewise quadratic);
  //  - rotation exactly when w keeps its direction on a segment (then R = exp(theta n) with
  //    theta = integral of w.n); otherwise by sub-steps of the exponential map, see
  //    linear_spin_rotation_vector (4th order; sub-steps of at most kMaxSubstepAngle rad).
  // Acceleration: the slope of the segment containing t; 0 outside the table and across a jump
  // (a jump is an impulse the fluid sees through the velocity only).
  static KinematicScript velocity_table(std::vector<std::array<double, 7>> rows, double t0,
                                        const RigidPose& start, const SourceLocation& where);

  // Rows t, x, y, z, qw, qx, qy, qz: the centre's world position and the rotation from the
  // set-up attitude (normalised here). Linear / slerp (shorter arc, so keep successive rows less
  // than pi apart) in between, held outside. Velocity piecewise constant: the slope of the
  // segment containing t (at a row's exact time, the following segment's; 0 outside). A repeated
  // time is a jump in pose. Acceleration 0: the velocity jumps at rows are impulses.
  static KinematicScript keyframes(std::vector<std::array<double, 8>> rows,
                                   const SourceLocation& where);

  ScriptedMotion at(double t) const;

  // Largest rotation (rad) of one exponential-map sub-step on a segment whose spin axis turns.
  static constexpr double kMaxSubstepAngle = 4e-3;
  // Sub-steps per segment are capped (memory); beyond this the sub-step angle grows.
  static constexpr int kMaxSubstepsPerSegment = 1 << 17;

 private:
  enum class Kind { VelocityTable, Keyframes };

  // Rotation over a velocity-table segment [t_k, t_k+1) with t_k+1 > t_k.
  struct SpinSegment {
    bool fixed_axis = true;  // w = s(t) axis with s linear: exact closed form
    Vec3 axis = Vec3::UnitZ();
    double s_start = 0.0, s_slope = 0.0;
    double substep = 0.0;  // else: uniform sub-steps of this length, propagators at their starts
    std::vector<Eigen::Quaterniond> knots;  // knots[j]: propagator at t_k + j * substep
  };

  // Propagator Q(t) (rotation from the first row time to t) and displacement P(t) = integral of
  // v from the first row time, for the velocity table.
  void table_propagate(double t, int k, Vec3& displacement, Eigen::Quaterniond& propagator) const;
  // Index of the last row with time <= t, or -1 if t is before the first row.
  int row_at_or_before(double t) const;

  Kind kind_ = Kind::VelocityTable;
  std::vector<double> times_;
  // Velocity table: rows' velocities, P and Q at row times, one SpinSegment per segment.
  std::vector<Vec3> velocity_, angular_velocity_;
  std::vector<Vec3> displacement_;
  std::vector<Eigen::Quaterniond> propagator_;
  std::vector<SpinSegment> spin_;
  // Pose = (centre_offset_ + P(t), Q(t) * rotation_offset_), so that the pose at t0 is start.
  Vec3 centre_offset_ = Vec3::Zero();
  Eigen::Quaterniond rotation_offset_ = Eigen::Quaterniond::Identity();
  // Keyframes: rows' poses and, per segment, the world rotation vector from row k to row k+1.
  std::vector<Vec3> key_position_;
  std::vector<Eigen::Quaterniond> key_rotation_;
  std::vector<Vec3> key_turn_;
};

// exp of a rotation vector phi (angle |phi| about phi/|phi|) as a unit quaternion; any angle.
Eigen::Quaterniond rotation_from_vector(const Vec3& phi);
// The inverse on the shorter arc: angle in [0, pi].
Vec3 rotation_vector_from(const Eigen::Quaterniond& q);

// One step of dR/dt = [w(t)]x R over [0, h] for w linear from w_start to w_start + h * w_slope:
// R(h) = exp([Omega]x) R(0) with the Magnus series to its second term,
//   Omega = h w(h/2) - (h^3 / 12) w_start x w_slope
// (the first term is exact for linear w; the second is (1/2) int int [A(t1), A(t2)] with
// [[a]x, [b]x] = [a x b]x). The first neglected term is O(h^5): local error O(h^5), global O(h^4).
// Plain midpoint exp(h w(h/2)) would be O(h^3) local, O(h^2) global; the cross product is free.
Vec3 linear_spin_rotation_vector(const Vec3& w_start, const Vec3& w_slope, double h);

}  // namespace flotsam
