#include "flotsam/impact/boundary_force_Monaghan2005.hpp"

#include "flotsam/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace flotsam {
namespace {

Box empty_box() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {Vec3::Constant(inf), Vec3::Constant(-inf)};
}

void grow(Box& b, const Vec3& p) {
  b.min = b.min.cwiseMin(p);
  b.max = b.max.cwiseMax(p);
}

bool within(const Box& a, const Box& b, double gap) {
  return (a.min.array() <= b.max.array() + gap).all() && (b.min.array() <= a.max.array() + gap).all();
}

// Whether p (on the triangle's plane) lies in triangle abc, edges included.
bool in_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double tol = -1e-12 * n.squaredNorm();
  return (b - a).cross(p - a).dot(n) >= tol && (c - b).cross(p - b).dot(n) >= tol &&
         (a - c).cross(p - c).dot(n) >= tol;
}

}  // namespace

double monaghan_gamma(double q) {
  if (q <= 2.0 / 3.0) return 2.0 / 3.0;
  if (q <= 1.0) return 2.0 * q - 1.5 * q * q;
  if (q <= 2.0) return 0.5 * (2.0 - q) * (2.0 - q);
  return 0.0;
}

bool ContactFace::covers(const Vec3& x) const {
  const Vec3 foot = x - (x - point).dot(normal) * normal;
  for (const WallFace& f : pieces) {
    if (f.c == f.b) {  // 2D: a segment
      const Vec3 ab = f.b - f.a;
      const double t = (foot - f.a).dot(ab) / ab.squaredNorm();
      if (t >= -1e-12 && t <= 1.0 + 1e-12) return true;
    } else if (in_triangle(foot, f.a, f.b, f.c)) {
      return true;
    }
  }
  return false;
}

std::vector<ContactFace> contact_faces(const WallGeometry& walls) {
  const Box all = walls.faces.empty() ? Box{} : walls.bounds();
  const double tol = 1e-9 * std::max(1.0, (all.max - all.min).norm());
  std::vector<ContactFace> faces;
  for (const WallFace& f : walls.faces) {
    auto same_plane = [&](const ContactFace& g) {
      return g.frontier == f.frontier && (g.normal - f.normal).norm() < 1e-9 &&
             std::abs((f.a - g.point).dot(g.normal)) < tol;
    };
    auto it = std::find_if(faces.begin(), faces.end(), same_plane);
    if (it == faces.end()) {
      ContactFace g;
      g.normal = f.normal;
      g.point = f.a;
      g.frontier = f.frontier;
      g.bounds = empty_box();
      faces.push_back(g);
      it = faces.end() - 1;
    }
    it->pieces.push_back(f);
    for (const Vec3& p : {f.a, f.b, f.c}) grow(it->bounds, p);
  }
  return faces;
}

BoundaryForceContacts::BoundaryForceContacts(const BodySetup& setup, const WallGeometry& walls,
                                             double h, double dx_s, int dim,
                                             std::vector<std::string> frontier_names,
                                             double friction, double gravity)
    : faces_(contact_faces(walls)),
      h_(h),
      dx_s_(dx_s),
      friction_(friction),
      unpumped_energy_per_kg_(0.5 * gravity * dx_s),
      dim_(dim),
      frontier_names_(std::move(frontier_names)) {
  const BodyParticleModel& pm = setup.particles;
  for (const BodyModel& b : setup.bodies) {
    Surface s;
    s.mass = b.kinematic ? 0.0 : b.mass;
    s.particle_mass = b.kinematic ? 0.0 : b.mass / b.count;  // m_j, eq. (15)
    s.bounds = b.bounds;
    s.centre = b.centre;
    for (std::uint32_t m = b.first; m < b.first + b.count; ++m)
      if (pm.area[m] > 0.0) s.offset.push_back(pm.offset[m]), s.normal.push_back(pm.normal[m]);
    surfaces_.push_back(std::move(s));
    body_names_.push_back(b.name);
  }
  const std::size_t nb = surfaces_.size();
  face_speed_.assign(nb * faces_.size(), 0.0);
  body_speed_.assign(nb * nb, 0.0);
  face_work_.assign(face_speed_.size(), Work{});
  body_work_.assign(body_speed_.size(), Work{});
  now_.resize(nb);
  int dynamic = 0;
  for (const Surface& s : surfaces_) dynamic += s.mass > 0.0;
  // Kinematic bodies do not bounce off frontiers (their script moves them); two bodies touch when
  // at least one of them is dynamic.
  any_pair_ = (dynamic > 0 && !faces_.empty()) || (dynamic > 0 && nb >= 2);
}

double BoundaryForceContacts::held_face_speed(int body, int face) const {
  return face_speed_[static_cast<std::size_t>(body) * faces_.size() + face];
}

double BoundaryForceContacts::held_body_speed(int a, int b) const {
  return body_speed_[static_cast<std::size_t>(std::min(a, b)) * surfaces_.size() + std::max(a, b)];
}

std::vector<double> BoundaryForceContacts::held_speeds() const {
  std::vector<double> all = face_speed_;
  all.insert(all.end(), body_speed_.begin(), body_speed_.end());
  for (const std::vector<Work>* works : {&face_work_, &body_work_})
    for (const Work& w : *works) all.insert(all.end(), {w.done, w.last_power});
  return all;
}

void BoundaryForceContacts::restore_held_speeds(const std::vector<double>& speeds) {
  const std::size_t held = face_speed_.size() + body_speed_.size();
  if (speeds.size() != 3 * held)
    throw std::invalid_argument("held impact velocities: " + std::to_string(speeds.size()) +
                                " values for a model that holds " + std::to_string(3 * held));
  std::copy(speeds.begin(), speeds.begin() + face_speed_.size(), face_speed_.begin());
  std::copy(speeds.begin() + face_speed_.size(), speeds.begin() + held, body_speed_.begin());
  std::size_t k = held;
  for (std::vector<Work>* works : {&face_work_, &body_work_})
    for (Work& w : *works) w.done = speeds[k++], w.last_power = speeds[k++];
}

Box BoundaryForceContacts::world_box(int body, const BodyKinematics& kin) const {
  const Surface& s = surfaces_[body];
  Box box = empty_box();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1 ? s.bounds.max : s.bounds.min).x(),
                 (corner & 2 ? s.bounds.max : s.bounds.min).y(),
                 (corner & 4 ? s.bounds.max : s.bounds.min).z());
    grow(box, kin.centre + kin.rotation * (p - s.centre));
  }
  if (dim_ == 2) box.min.y() = box.max.y() = 0.0;
  return box;
}

void BoundaryForceContacts::place(int body, const BodyKinematics& kin) {
  const Surface& s = surfaces_[body];
  std::vector<Particle>& now = now_[body];
  if (!now.empty()) return;  // placed already this evaluation
  now.resize(s.offset.size());
  for (std::size_t j = 0; j < now.size(); ++j) {
    const Vec3 r = kin.rotation * s.offset[j];
    now[j] = {kin.centre + r, kin.velocity + kin.angular_velocity.cross(r), kin.rotation * s.normal[j]};
  }
}

// Once the contact has given back twice what the approach took: a dry elastic impact returns its
// work to within a few percent (2-10 % at the dry cases' resolutions, falling with dx_s), one in
// a flow at a coarse resolution (a cube smaller than 2h, dam break at dx = 0.025 m) to within
// 25 %, while a pumping contact grows without bound.
// Below the energy of a fall through half a body-particle spacing nothing is a pump: a body set
// down deep in the 2h band, which then creeps towards the face at mm/s, is pushed back out with
// a few times 1/2 m u^2 (the potential of the held force from where it was set down), harmless.
constexpr double kPumpedEnergy = 1.0;

// The nearest particles of a body to a face: within this many dx_s of the smallest distance (a
// flat face of particles lands as one, wherever rounding puts its smallest).
constexpr double kNearest = 0.25;

void BoundaryForceContacts::account(Work& w, double power, double held, double mass,
                                    const std::string& pair) {
  w.done += 0.5 * (w.last_power + power) * dt_;
  w.last_power = power;
  const double approach_energy = 0.5 * mass * held * held;
  const double allowed = kPumpedEnergy * std::max(approach_energy, mass * unpumped_energy_per_kg_);
  if (held > 0.0 && w.done > allowed) {
    std::ostringstream m;
    m << "the boundary-force contact " << pair << " gave back " << w.done
      << " J more than it took (approach energy " << approach_energy << " J, held impact velocity "
      << held << " m/s): the bodies are pressed into the contact (resting, stacked, or pushed by "
         "the flow), which the paper's elastic model cannot hold and would eject them. Use "
         "impact.model: bullet for resting and pressed contacts";
    throw UnstableRun(m.str());
  }
}

void BoundaryForceContacts::evaluate(const std::vector<BodyKinematics>& kin,
                                     std::vector<BodyLoad>& loads, double dt,
                                     const std::vector<BodyLoad>* pressing) {
  dt_ = dt;
  const int nb = static_cast<int>(surfaces_.size());
  loads.assign(nb, BodyLoad{});
  pairs_in_reach_ = 0;
  for (std::vector<Particle>& p : now_) p.clear();
  for (int b = 0; b < nb; ++b)
    if (surfaces_[b].mass > 0.0)
      body_and_faces(b, kin[b], pressing ? (*pressing)[b] : BodyLoad{}, loads[b]);
  for (int a = 0; a < nb; ++a)
    for (int b = a + 1; b < nb; ++b)
      if (surfaces_[a].mass > 0.0 || surfaces_[b].mass > 0.0)
        body_and_body(a, b, kin, loads[a], loads[b]);
}

// eq. (18): the frontier is a body of infinite mass (m_j m_k/(m_j + m_k) -> m_j), no (1 -
// r_par/dx_s) factor; only particles in front of the face, 0 < r_per <= 2h, whose foot falls on
// the face; the whole divided by the number of faces one particle of the body sees at once.
void BoundaryForceContacts::body_and_faces(int body, const BodyKinematics& kin,
                                           const BodyLoad& pressing, BodyLoad& load) {
  const Surface& s = surfaces_[body];
  const Box box = world_box(body, kin);
  const double reach = 2.0 * h_;
  struct InReach {
    int face;
    double r_min = std::numeric_limits<double>::infinity(), weights = 0.0, approach = 0.0;
    Vec3 sum_force = Vec3::Zero();     // of weight-times-normal, unscaled
    Vec3 sum_position = Vec3::Zero();  // of the particles in reach (the patch's centre)
    Vec3 nearest = Vec3::Zero();       // the mean of the nearest particles (the force's point)
    double spread = 0.0;               // the farthest in-plane distance from the patch's centre
    std::vector<int> members;          // the particles in reach
  };
  std::vector<InReach> touched;
  std::vector<int> faces_seen;  // per particle, when some face is in reach
  const std::size_t nf = faces_.size();
  for (std::size_t f = 0; f < nf; ++f) {
    double& held = face_speed_[body * nf + f];
    const ContactFace& face = faces_[f];
    if (!within(box, face.bounds, reach)) {
      held = 0.0;  // apart by more than 2h: the next approach starts afresh (eq. 16)
      face_work_[body * nf + f] = Work{};
      continue;
    }
    place(body, kin);
    const std::vector<Particle>& now = now_[body];
    if (faces_seen.empty()) faces_seen.assign(now.size(), 0);
    InReach in{static_cast<int>(f)};
    for (std::size_t j = 0; j < now.size(); ++j) {
      const double r = (now[j].x - face.point).dot(face.normal);
      if (!(r > 0.0 && r <= reach) || !face.covers(now[j].x)) continue;
      const double w = s.particle_mass * monaghan_gamma(r / h_) / r;
      ++faces_seen[j];
      in.r_min = std::min(in.r_min, r);
      in.weights += w;
      in.sum_force += w * face.normal;
      in.sum_position += now[j].x;
      in.members.push_back(static_cast<int>(j));
    }
    if (in.weights == 0.0) {
      held = 0.0;
      face_work_[body * nf + f] = Work{};
      continue;
    }
    // How far the patch spreads in the face's plane (where the reaction may act).
    const Vec3 centre = in.sum_position / static_cast<double>(in.members.size());
    for (int j : in.members) {
      const Vec3 d = now[j].x - centre;
      in.spread = std::max(in.spread, (d - d.dot(face.normal) * face.normal).norm());
    }
    // The nearest particles (within kNearest dx_s of the smallest distance): where the force
    // acts. Searched over all the body's particles, not only those in reach: when r_min is
    // within kNearest dx_s of 2h this takes in particles just beyond reach too.
    int nearest_count = 0;
    Vec3 nearest_u = Vec3::Zero();
    for (std::size_t j = 0; j < now.size(); ++j) {
      const double r = (now[j].x - face.point).dot(face.normal);
      if (!(r > 0.0 && r <= in.r_min + kNearest * dx_s_) || !face.covers(now[j].x)) continue;
      in.nearest += now[j].x;
      nearest_u += now[j].u;
      ++nearest_count;
    }
    in.nearest /= nearest_count;
    // eq. (16): the largest approach speed since the approach began. The contact starts with the
    // approach of the nearest particles (a plate's edge as it swings down, a body's face as it
    // lands); afterwards only the centre of mass's approach may raise it. The force turns a body
    // that strikes with a corner, and if that turning raised u_perp the contact would pump: with
    // the fastest particle's speed (or the patch's mean velocity), the dam break's cube striking
    // obstacle 2 at 1.5 m/s gave back more than its approach energy within 0.03 s.
    const double centre_approach = -kin.velocity.dot(face.normal);
    held = held > 0.0 ? std::max(held, centre_approach)
                      : std::max(centre_approach, -(nearest_u / nearest_count).dot(face.normal));
    in.approach = held;
    touched.push_back(in);
  }
  if (touched.empty()) return;
  const int seen_most = *std::max_element(faces_seen.begin(), faces_seen.end());
  BodyLoad others = pressing;  // with the reactions so far (a corner: one per face)
  for (const InReach& in : touched) {
    ++pairs_in_reach_;
    const ContactFace& face = faces_[in.face];
    const Patch patch{in.sum_position / static_cast<double>(in.members.size()), in.spread};
    add_normal_reaction(s.mass, kin, face.normal, patch, others, load);
    const double u = in.approach;
    if (u <= 0.0) continue;  // never approached (a body set down at rest): no impact
    // eq. (17) for a frontier: the pair of the body's whole mass at the smallest distance. The
    // force is a function of that distance alone, so it acts where that distance is measured:
    // at the nearest particles (a face of them when the body lands flat, its corner when it
    // strikes with one); the moments of eq. (18)'s sum over every particle in reach are not
    // those of the distance's potential. Measured on the dam break's cube (0.054 m, dx_s =
    // 0.0075 m) thrown dry at a floor at 1.5 m/s, tilted 10, 20 and 35 deg: energy change +10,
    // -0.5 and +8.5 % this way, -30, -40 and -21 % with the sum's moments and the fastest
    // particle's u_perp.
    const double alpha =
        s.mass * monaghan_gamma(in.r_min / h_) / in.r_min / in.weights / seen_most;
    const Vec3 force = alpha * 2.0 * u * u * in.sum_force;
    const Vec3 moment = (in.nearest - kin.centre).cross(force);
    load.force += force;
    load.moment += moment;
    const int frontier = faces_[in.face].frontier;
    const std::string wall = frontier >= 0 && frontier < static_cast<int>(frontier_names_.size())
                                 ? "frontier '" + frontier_names_[frontier] + "'"
                                 : "a frontier";
    account(face_work_[body * nf + in.face], force.dot(kin.velocity) + moment.dot(kin.angular_velocity),
            u, s.mass, "of body '" + body_names_[body] + "' with " + wall);
  }
}

// The normal reaction of a face in reach (header): N = -(loads . n) where the loads press the body
// in, with Amontons friction mu N against the sliding of the point of contact, at most what stops
// that sliding within the step (m |u_t| / dt). A face holds a body flat as long as the pressure
// under it can shift within the patch: the reaction acts at the point of the patch where it
// cancels the tilting moment of the other loads and of the friction, and only at the patch's edge
// when that is not enough (the body then tips about it).
void BoundaryForceContacts::add_normal_reaction(double mass, const BodyKinematics& kin,
                                                const Vec3& normal, const Patch& patch,
                                                BodyLoad& others, BodyLoad& load) const {
  const double pressed = -others.force.dot(normal);
  if (pressed <= 0.0) return;
  const Vec3 arm = patch.centre - kin.centre;
  const Vec3 u = kin.velocity + kin.angular_velocity.cross(arm);
  const Vec3 sliding = u - u.dot(normal) * normal;
  const double speed = sliding.norm();
  Vec3 friction = Vec3::Zero();
  if (friction_ > 0.0 && speed > 0.0 && dt_ > 0.0)
    friction = -std::min(friction_ * pressed, mass * speed / dt_) / speed * sliding;
  // The tilting moment (about axes in the face) that the reaction's shift d must cancel:
  // (arm + d) x N n + arm x F + M = 0 in the face's plane; with d in the plane,
  // d = n x (d x n) = -n x tilt / N.
  Vec3 tilt = others.moment + arm.cross(friction) + arm.cross(pressed * normal);
  tilt -= tilt.dot(normal) * normal;
  Vec3 shift = -normal.cross(tilt) / pressed;
  if (shift.norm() > patch.radius) shift *= patch.radius / shift.norm();
  const Vec3 reaction = pressed * normal + friction;
  const Vec3 moment = arm.cross(friction) + (arm + shift).cross(pressed * normal);
  others.force += reaction;
  others.moment += moment;
  load.force += reaction;
  load.moment += moment;
}

// eq. (15), (17): surface particles j of body a and k of body b with r_par <= dx_s; the force on
// a is -alpha_I sum (2 u^2/r_per) mu_jk Gamma (1 - r_par/dx_s) n_k, b takes the opposite.
void BoundaryForceContacts::body_and_body(int a, int b, const std::vector<BodyKinematics>& kin,
                                          BodyLoad& load_a, BodyLoad& load_b) {
  double& held = body_speed_[static_cast<std::size_t>(a) * surfaces_.size() + b];
  const double reach = 2.0 * h_;
  const Box box_a = world_box(a, kin[a]), box_b = world_box(b, kin[b]);
  Work& work = body_work_[static_cast<std::size_t>(a) * surfaces_.size() + b];
  if (!within(box_a, box_b, reach)) {
    held = 0.0;
    work = Work{};
    return;
  }
  place(a, kin[a]);
  place(b, kin[b]);
  const std::vector<Particle>& pa = now_[a];
  const std::vector<Particle>& pb = now_[b];
  const Surface& sa = surfaces_[a];
  const Surface& sb = surfaces_[b];
  // Body b's particles near a, hashed in cells of 2h.
  // Exact keys (a hash that merged two cells would count their particles twice): 21 bits per
  // axis covers +-10^6 cells of 2h, kilometres at any spacing a scene can afford.
  auto key = [](const Eigen::Vector3i& c) {
    constexpr std::int64_t bias = 1 << 20;
    return ((c.x() + bias) << 42) | ((c.y() + bias) << 21) | (c.z() + bias);
  };
  auto cell = [&](const Vec3& x) -> Eigen::Vector3i {
    return (x / reach).array().floor().cast<int>();
  };
  std::unordered_map<std::int64_t, std::vector<int>> cells;
  for (std::size_t k = 0; k < pb.size(); ++k)
    if (within(Box{pb[k].x, pb[k].x}, box_a, reach)) cells[key(cell(pb[k].x))].push_back(static_cast<int>(k));
  // A kinematic body is infinitely heavy: mu -> the other's mass.
  auto reduced = [](double m1, double m2) {
    if (m1 == 0.0) return m2;
    if (m2 == 0.0) return m1;
    return m1 * m2 / (m1 + m2);
  };
  const double mu_jk = reduced(sa.particle_mass, sb.particle_mass);
  const double mu_ab = reduced(sa.mass, sb.mass);
  double r_min = std::numeric_limits<double>::infinity(), weights = 0.0, approach = 0.0;
  Vec3 force = Vec3::Zero(), moment_a = Vec3::Zero(), moment_b = Vec3::Zero();
  const int span_y = dim_ == 2 ? 0 : 1;
  for (std::size_t j = 0; j < pa.size(); ++j) {
    if (!within(Box{pa[j].x, pa[j].x}, box_b, reach)) continue;
    const Eigen::Vector3i c = cell(pa[j].x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -span_y; dy <= span_y; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (int k : it->second) {
            const Vec3 d = pb[k].x - pa[j].x;
            const Vec3& n_k = pb[k].n;
            const double along = d.dot(n_k);
            const double r_per = std::abs(along);
            const double r_par = (d - along * n_k).norm();
            if (!(r_per > 0.0 && r_per <= reach) || r_par > dx_s_) continue;
            const double w = mu_jk * monaghan_gamma(r_per / h_) * (1.0 - r_par / dx_s_) / r_per;
            if (w == 0.0) continue;
            r_min = std::min(r_min, r_per);
            weights += w;
            approach = std::max(approach, (pa[j].u - pb[k].u).dot(n_k));
            const Vec3 f = -w * n_k;  // on a, away from b
            force += f;
            moment_a += (pa[j].x - kin[a].centre).cross(f);
            moment_b -= (pb[k].x - kin[b].centre).cross(f);
          }
        }
  }
  if (weights == 0.0) {
    held = 0.0;
    work = Work{};
    return;
  }
  ++pairs_in_reach_;
  held = std::max(held, approach);  // eq. (16)
  if (held <= 0.0) return;
  const double alpha = mu_ab * monaghan_gamma(r_min / h_) / r_min / weights;  // eq. (17)
  const double scale = alpha * 2.0 * held * held;
  load_a.force += scale * force;
  load_a.moment += scale * moment_a;
  load_b.force -= scale * force;
  load_b.moment += scale * moment_b;
  const double power = scale * (force.dot(kin[a].velocity - kin[b].velocity) +
                                moment_a.dot(kin[a].angular_velocity) +
                                moment_b.dot(kin[b].angular_velocity));
  account(work, power, held, mu_ab,
          "between bodies '" + body_names_[a] + "' and '" + body_names_[b] + "'");
}

}  // namespace flotsam
