#include "flotsam/body/kinematic_script.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace flotsam {

namespace {

using Eigen::Quaterniond;

// Below this angle sin(a/2)/a uses its series 1/2 - a^2/48 (next term a^4/3840 < 1e-19).
constexpr double kSmallAngle = 1e-4;
// w_k and w_k+1 count as parallel (fixed axis) when |w_k x w_k+1| <= this * |w_k| |w_k+1|; the
// perpendicular part dropped by projecting on the axis is then below 1e-12 of the spin.
constexpr double kParallel = 1e-12;

template <std::size_t N>
void check_rows(const std::vector<std::array<double, N>>& rows, const SourceLocation& where,
                const char* form, const char* columns) {
  if (rows.empty()) {
    throw InputError(where, std::string(form) + ": needs at least 1 row [" + columns + "]");
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t c = 0; c < N; ++c) {
      if (!std::isfinite(rows[i][c])) {
        std::ostringstream m;
        m << form << " row " << i + 1 << ": value " << c + 1 << " is not a finite number; give"
          << " finite numbers [" << columns << "]";
        throw InputError(where, m.str());
      }
    }
    if (i > 0 && rows[i][0] < rows[i - 1][0]) {
      std::ostringstream m;
      m << form << " row " << i + 1 << ": time " << rows[i][0] << " is before the previous row's "
        << rows[i - 1][0] << "; times must not decrease (repeat a time to make a jump)";
      throw InputError(where, m.str());
    }
  }
}

// Quaternion product, renormalised: successive products of unit quaternions drift off the
// unit sphere by rounding; keeping them on it keeps the rotation a rotation.
Quaterniond compose(const Quaterniond& a, const Quaterniond& b) { return (a * b).normalized(); }

}  // namespace

Quaterniond rotation_from_vector(const Vec3& phi) {
  const double a = phi.norm();
  const double s = a > kSmallAngle ? std::sin(0.5 * a) / a : 0.5 - a * a / 48.0;
  return Quaterniond(std::cos(0.5 * a), s * phi.x(), s * phi.y(), s * phi.z());
}

Vec3 rotation_vector_from(const Quaterniond& q_in) {
  // q and -q are the same rotation; w >= 0 picks the angle in [0, pi].
  const Quaterniond q = q_in.w() < 0.0 ? Quaterniond(-q_in.coeffs()) : q_in;
  const double s = q.vec().norm();
  // angle = 2 atan2(s, w); for s -> 0 angle / s -> 2 / w (w -> 1 on the unit sphere).
  const double factor = s > 1e-12 ? 2.0 * std::atan2(s, q.w()) / s : 2.0 / q.w();
  return factor * q.vec();
}

Vec3 linear_spin_rotation_vector(const Vec3& w_start, const Vec3& w_slope, double h) {
  const Vec3 w_mid = w_start + 0.5 * h * w_slope;
  return h * w_mid - (h * h * h / 12.0) * w_start.cross(w_slope);
}

KinematicScript KinematicScript::velocity_table(std::vector<std::array<double, 7>> rows, double t0,
                                                const RigidPose& start,
                                                const SourceLocation& where) {
  check_rows(rows, where, "velocity_table", "t, vx, vy, vz, wx, wy, wz");
  if (!std::isfinite(t0) || !start.centre.allFinite() || !start.rotation.coeffs().allFinite() ||
      start.rotation.norm() == 0.0) {
    throw InputError(where,
                     "velocity_table: the start time and pose must be finite, with a "
                     "non-zero rotation quaternion");
  }
  KinematicScript s;
  s.kind_ = Kind::VelocityTable;
  const std::size_t n = rows.size();
  for (const auto& r : rows) {
    s.times_.push_back(r[0]);
    s.velocity_.emplace_back(r[1], r[2], r[3]);
    s.angular_velocity_.emplace_back(r[4], r[5], r[6]);
  }
  s.displacement_.assign(n, Vec3::Zero());
  s.propagator_.assign(n, Quaterniond::Identity());
  s.spin_.resize(n > 0 ? n - 1 : 0);

  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dt = s.times_[k + 1] - s.times_[k];
    const Vec3& va = s.velocity_[k];
    const Vec3& vb = s.velocity_[k + 1];
    const Vec3& wa = s.angular_velocity_[k];
    const Vec3& wb = s.angular_velocity_[k + 1];
    SpinSegment& seg = s.spin_[k];
    if (dt == 0.0) {  // a jump: no time passes, the pose carries over
      s.displacement_[k + 1] = s.displacement_[k];
      s.propagator_[k + 1] = s.propagator_[k];
      continue;
    }
    // Trapezoid: exact for v linear on the segment.
    s.displacement_[k + 1] = s.displacement_[k] + 0.5 * dt * (va + vb);

    const Vec3 w_slope = (wb - wa) / dt;
    const double na = wa.norm(), nb = wb.norm();
    if (wa.cross(wb).norm() <= kParallel * na * nb) {
      // Fixed axis: rotations about one axis commute, so R = exp(theta n) exactly.
      seg.fixed_axis = true;
      if (na > 0.0 || nb > 0.0) seg.axis = (na >= nb ? wa / na : wb / nb);
      seg.s_start = wa.dot(seg.axis);
      seg.s_slope = (wb.dot(seg.axis) - seg.s_start) / dt;
      const double theta = 0.5 * dt * (seg.s_start + wb.dot(seg.axis));
      s.propagator_[k + 1] =
          compose(Quaterniond(Eigen::AngleAxisd(theta, seg.axis)), s.propagator_[k]);
      continue;
    }
    // Turning axis: sub-steps of the exponential map (linear_spin_rotation_vector, 4th order).
    seg.fixed_axis = false;
    const double angle_bound = dt * std::max(na, nb);
    const int steps = static_cast<int>(
        std::clamp(std::ceil(angle_bound / kMaxSubstepAngle), 1.0, double(kMaxSubstepsPerSegment)));
    seg.substep = dt / steps;
    seg.knots.resize(static_cast<std::size_t>(steps) + 1);
    seg.knots[0] = s.propagator_[k];
    for (int j = 0; j < steps; ++j) {
      const Vec3 w_j = wa + (j * seg.substep) * w_slope;
      seg.knots[j + 1] =
          compose(rotation_from_vector(linear_spin_rotation_vector(w_j, w_slope, seg.substep)),
                  seg.knots[j]);
    }
    s.propagator_[k + 1] = seg.knots.back();
  }

  // Anchor at (t0, start): pose(t) = (start.centre + P(t) - P(t0), Q(t) Q(t0)^-1 start.rotation).
  Vec3 p0;
  Quaterniond q0;
  s.table_propagate(t0, s.row_at_or_before(t0), p0, q0);
  s.centre_offset_ = start.centre - p0;
  s.rotation_offset_ = compose(q0.conjugate(), start.rotation.normalized());
  return s;
}

KinematicScript KinematicScript::keyframes(std::vector<std::array<double, 8>> rows,
                                           const SourceLocation& where) {
  check_rows(rows, where, "keyframes", "t, x, y, z, qw, qx, qy, qz");
  KinematicScript s;
  s.kind_ = Kind::Keyframes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const Quaterniond q(r[4], r[5], r[6], r[7]);
    if (q.norm() == 0.0) {
      std::ostringstream m;
      m << "keyframes row " << i + 1 << ": the quaternion (qw, qx, qy, qz) is zero; give a "
        << "rotation, e.g. 1, 0, 0, 0 for none";
      throw InputError(where, m.str());
    }
    s.times_.push_back(r[0]);
    s.key_position_.emplace_back(r[1], r[2], r[3]);
    s.key_rotation_.push_back(q.normalized());
  }
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    // World rotation vector from row k to row k+1 on the shorter arc: R(t) = exp(s phi) R_k is
    // slerp, with the constant angular velocity phi / dt.
    s.key_turn_.push_back(
        rotation_vector_from(s.key_rotation_[k + 1] * s.key_rotation_[k].conjugate()));
  }
  return s;
}

int KinematicScript::row_at_or_before(double t) const {
  // upper_bound: the last of several rows at the same time wins (a jump takes effect at once).
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<int>(it - times_.begin()) - 1;
}

void KinematicScript::table_propagate(double t, int k, Vec3& displacement,
                                      Quaterniond& propagator) const {
  const int last = static_cast<int>(times_.size()) - 1;
  if (k < 0) {  // before the table: the first row's velocity, constant
    const double tau = t - times_[0];
    displacement = tau * velocity_[0];
    propagator = rotation_from_vector(tau * angular_velocity_[0]);
    return;
  }
  const double tau = t - times_[k];
  if (k == last) {  // after the table: the last row's velocity, constant
    displacement = displacement_[k] + tau * velocity_[k];
    propagator = compose(rotation_from_vector(tau * angular_velocity_[k]), propagator_[k]);
    return;
  }
  // Inside segment k (t_k <= t < t_k+1, so t_k+1 > t_k): v linear, P quadratic.
  const double dt = times_[k + 1] - times_[k];
  const Vec3 slope = (velocity_[k + 1] - velocity_[k]) / dt;
  displacement = displacement_[k] + tau * velocity_[k] + 0.5 * tau * tau * slope;

  const SpinSegment& seg = spin_[k];
  if (seg.fixed_axis) {
    const double theta = tau * seg.s_start + 0.5 * tau * tau * seg.s_slope;
    propagator = compose(Quaterniond(Eigen::AngleAxisd(theta, seg.axis)), propagator_[k]);
    return;
  }
  // From the sub-step knot at or before t, one partial step (the same formula, so at a knot's
  // own time it reproduces that knot).
  const int steps = static_cast<int>(seg.knots.size()) - 1;
  const int j = std::clamp(static_cast<int>(std::floor(tau / seg.substep)), 0, steps - 1);
  const double t_j = j * seg.substep;
  const Vec3 w_slope = (angular_velocity_[k + 1] - angular_velocity_[k]) / dt;
  const Vec3 w_j = angular_velocity_[k] + t_j * w_slope;
  propagator = compose(rotation_from_vector(linear_spin_rotation_vector(w_j, w_slope, tau - t_j)),
                       seg.knots[j]);
}

ScriptedMotion KinematicScript::at(double t) const {
  ScriptedMotion m;
  const int k = row_at_or_before(t);
  const int last = static_cast<int>(times_.size()) - 1;

  if (kind_ == Kind::Keyframes) {
    if (k < 0 || k == last) {  // held outside the table
      const int r = k < 0 ? 0 : last;
      m.pose = {key_position_[r], key_rotation_[r]};
      return m;
    }
    const double dt = times_[k + 1] - times_[k];  // > 0: upper_bound skipped equal times
    const double s = (t - times_[k]) / dt;
    m.velocity = (key_position_[k + 1] - key_position_[k]) / dt;
    m.angular_velocity = key_turn_[k] / dt;
    m.pose.centre = key_position_[k] + s * (key_position_[k + 1] - key_position_[k]);
    m.pose.rotation = compose(rotation_from_vector(s * key_turn_[k]), key_rotation_[k]);
    return m;
  }

  Vec3 displacement;
  Quaterniond propagator;
  table_propagate(t, k, displacement, propagator);
  m.pose.centre = centre_offset_ + displacement;
  m.pose.rotation = compose(propagator, rotation_offset_);
  if (k < 0 || k == last) {
    const int r = k < 0 ? 0 : last;
    m.velocity = velocity_[r];
    m.angular_velocity = angular_velocity_[r];
    return m;
  }
  const double dt = times_[k + 1] - times_[k];
  const double tau = t - times_[k];
  m.acceleration = (velocity_[k + 1] - velocity_[k]) / dt;
  m.angular_acceleration = (angular_velocity_[k + 1] - angular_velocity_[k]) / dt;
  m.velocity = velocity_[k] + tau * m.acceleration;
  m.angular_velocity = angular_velocity_[k] + tau * m.angular_acceleration;
  return m;
}

}  // namespace flotsam
