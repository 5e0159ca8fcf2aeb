// The paper's solid-solid impact model (METHOD.md section 4, METHOD_NOTES.md 2.2): Monaghan's
// boundary force between the surface body particles of two bodies (eq. 15, 17) and between the
// surface body particles of a body and the faces of a frontier (eq. 18), with the impact velocity
// held from the start of the approach (eq. 16).
//
// Why it is elastic: with u_perp frozen at the largest approach speed, each pair force is a
// function of the distance alone, hence conservative, and the rebound gives back what the
// approach took. The alpha_I normalisation (eq. 17) turns the sum over the particles in reach
// into the force of ONE pair whose masses are the bodies' own, at the smallest distance, so the
// force does not depend on how many particles happen to face each other: for a body of mass M
// approaching a wall at u the contact acts as a = 2 u^2 Gamma(r/h)/r, which stops it at
// r = 0.82 h whatever u (the integral of 2 Gamma(q)/q dq from 0.82 to 2 is 1/2).
//
// Frontier "faces" are planar polygons: the triangles of one frontier that share a plane are one
// face, so that a particle above the diagonal of a box's wall is counted once.
//
// Resting and pressed contacts with frontiers (SPHERA's normal reaction, METHOD_NOTES.md 2.2,
// added there after 2015): a body pressed into a face by the other loads (gravity, the flow)
// keeps approaching, so u_perp would keep growing and the rebound would give back more than the
// approach took. While a body is within 2h of a face, the component of the other loads that
// presses it into the face is therefore cancelled by a normal reaction, applied at the mean
// position of the particles in reach, shifted within them to hold the body flat (as the pressure
// under a resting box shifts), with Amontons
// friction mu |N| against the sliding there (impact.friction, capped so that it stops, never
// reverses, the sliding within a step). The impact itself stays the paper's elastic force; a body
// set down at rest on a floor stays there, a body pressed against an obstacle by the flow stays
// against it. The price: the normal load no longer acts in the 2h band, so a body that comes to
// rest does so anywhere between touching and 2h from the face.
//
// Where it is not elastic: a body striking a face near the face's edge. Only particles whose foot
// falls on the face feel it (eq. 18), so as the body slides or turns past the edge the force
// appears or vanishes at a finite distance and the impact gains or loses energy: the dam break's
// cube, striking the edge of obstacle 2 at 1.5 m/s, leaves spinning at 63 rad/s with about 75 %
// more kinetic energy than it came with. The impact velocity is the approach of the nearest
// particles when the contact begins, raised afterwards only by the centre of mass's approach, and
// the force acts at the nearest particles (the .cpp says why and what it changed).
//
// Where it still fails, and how that is caught: two bodies pressed together (a resting stack)
// have no such reaction. The work of each contact is integrated over the contact; once it exceeds
// the approach energy (1/2 mu u_perp^2, and at least that of a fall through dx_s/2), the run stops
// (UnstableRun) naming the pair, instead of ejecting the bodies silently. Stacks need impact.model:
// bullet.
//
// Cost: a body pair or a body-face pair is searched only when their bounding boxes come within 2h
// (the set-up bounds of a body carried by its pose); a scene where nothing comes near pays a few
// box tests per step.
#pragma once
#include <vector>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/body/free_slip_Adami2012.hpp"
#include "flotsam/frontier/wall_geometry.hpp"

namespace flotsam {

// Monaghan's weighting function with q = r_per/h (SPHERA's Gamma_boun): 2/3 up to q = 2/3,
// 2q - 1.5 q^2 up to 1, 0.5 (2 - q)^2 up to 2, 0 beyond. Continuous, at most 2/3.
double monaghan_gamma(double q);

// A frontier face for contacts: the coplanar triangles (2D: one segment) of one frontier.
struct ContactFace {
  std::vector<WallFace> pieces;  // sharing `normal` and the plane through `point`
  Vec3 normal = Vec3::UnitZ();   // unit, into the fluid (out of the wall)
  Vec3 point = Vec3::Zero();     // on the plane
  Box bounds;
  int frontier = -1;
  // Whether the foot of the perpendicular from x on the plane lies on the face.
  bool covers(const Vec3& x) const;
};

// Groups the faces of `walls` into planar contact faces (relative tolerance 1e-9 of the size).
std::vector<ContactFace> contact_faces(const WallGeometry& walls);

// The boundary-force model of one simulation: its geometry (constant) and the held impact
// velocities u_perp (state, eq. 16). One object per simulation; not shared between threads.
class BoundaryForceContacts {
 public:
  // frontier_names: the scene's, indexed like WallFace::frontier (for messages).
  BoundaryForceContacts(const BodySetup& setup, const WallGeometry& walls, double h, double dx_s,
                        int dim, std::vector<std::string> frontier_names = {},
                        double friction = 0.0, double gravity = 0.0);

  // Whether anything may ever touch: two bodies, or a body and a frontier face.
  bool any_pair() const { return any_pair_; }

  // The contact force and moment (about its centre of mass) on every body at the kinematics
  // `kin` (at time t), into `loads` (overwritten, one per body); updates the held velocities and
  // the work of each contact over the `dt` since the last evaluation (0 at the first).
  // `pressing`, when given, holds every other load on each body (the fluid's and gravity's, the
  // moment about the centre of mass): the part of it pressing a body into a face in reach is
  // cancelled by the normal reaction (above).
  // Kinematic bodies count as infinitely heavy; their own loads are reported but never applied.
  // Throws UnstableRun when a contact has pumped energy into its bodies (see above).
  void evaluate(const std::vector<BodyKinematics>& kin, std::vector<BodyLoad>& loads,
                double dt = 0.0, const std::vector<BodyLoad>* pressing = nullptr);

  // How many body-face and body-body pairs were within reach at the last evaluate (for tests and
  // the run log).
  int pairs_in_reach() const { return pairs_in_reach_; }

  // The held u_perp of body b against contact face f, and of bodies a < b (0: none held).
  double held_face_speed(int body, int face) const;
  double held_body_speed(int a, int b) const;

  const std::vector<ContactFace>& faces() const { return faces_; }

  // Checkpoints: every held velocity (body-face, then body-body) and the contacts' work, and their
  // restoration (a list of another length is a checkpoint of another scene: std::invalid_argument).
  std::vector<double> held_speeds() const;
  void restore_held_speeds(const std::vector<double>& speeds);

 private:
  struct Surface {  // a body's surface particles in its set-up frame
    std::vector<Vec3> offset, normal;  // from the centre of mass; into the solid
    double mass = 0.0;                 // the body's (0: kinematic, infinite)
    double particle_mass = 0.0;        // m_j: the body's mass over all its particles
    Box bounds;                        // the set-up mesh bounds
    Vec3 centre = Vec3::Zero();        // the set-up centre of mass
  };
  struct Particle {  // a surface particle now, world frame
    Vec3 x, u, n;
  };

  void place(int body, const BodyKinematics& kin);
  Box world_box(int body, const BodyKinematics& kin) const;
  // The work of one contact: trapezoidal in time, with its power at the last evaluation.
  struct Work {
    double done = 0.0, last_power = 0.0;
  };
  void account(Work& w, double power, double held, double mass, const std::string& pair);
  void body_and_faces(int body, const BodyKinematics& kin, const BodyLoad& pressing,
                      BodyLoad& load);
  struct Patch {  // the particles of a body in reach of a face: their mean, their spread in it
    Vec3 centre;
    double radius;
  };
  void add_normal_reaction(double mass, const BodyKinematics& kin, const Vec3& normal,
                           const Patch& patch, BodyLoad& others, BodyLoad& load) const;
  void body_and_body(int a, int b, const std::vector<BodyKinematics>& kin, BodyLoad& load_a,
                     BodyLoad& load_b);

  std::vector<Surface> surfaces_;
  std::vector<ContactFace> faces_;
  double h_, dx_s_, friction_;
  double unpumped_energy_per_kg_;  // |g| dx_s / 2: less energy than that is never a pump
  int dim_;
  bool any_pair_ = false;
  int pairs_in_reach_ = 0;
  std::vector<double> face_speed_;  // [body * faces + face]
  std::vector<double> body_speed_;  // [a * bodies + b], a < b
  std::vector<Work> face_work_, body_work_;  // indexed as the speeds
  std::vector<std::string> body_names_, frontier_names_;
  double dt_ = 0.0;
  std::vector<std::vector<Particle>> now_;  // scratch: each body's surface particles this step
};

}  // namespace flotsam
