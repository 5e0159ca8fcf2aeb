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
// Where it fails, and how that is caught: the force is conservative only while u_perp stays fixed.
// A body pressed into a contact by other forces (the flow, gravity on a resting stack) keeps
// approaching, so u_perp keeps growing and the rebound returns more than the approach took: the
// contact pumps energy into the body until it is thrown off. The work of each contact is
// therefore integrated over the contact; once it exceeds a quarter of the approach energy
// (1/2 mu u_perp^2) the run stops (UnstableRun) naming the pair, instead of ejecting the body
// silently. Resting and pressed contacts need impact.model: bullet.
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
                        int dim, std::vector<std::string> frontier_names = {});

  // Whether anything may ever touch: two bodies, or a body and a frontier face.
  bool any_pair() const { return any_pair_; }

  // The contact force and moment (about its centre of mass) on every body at the kinematics
  // `kin` (at time t), into `loads` (overwritten, one per body); updates the held velocities and
  // the work of each contact over the `dt` since the last evaluation (0 at the first). Kinematic
  // bodies count as infinitely heavy; their own loads are reported but never applied. Throws
  // UnstableRun when a contact has pumped energy into its bodies (see above).
  void evaluate(const std::vector<BodyKinematics>& kin, std::vector<BodyLoad>& loads,
                double dt = 0.0);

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
  void body_and_faces(int body, const BodyKinematics& kin, BodyLoad& load);
  void body_and_body(int a, int b, const std::vector<BodyKinematics>& kin, BodyLoad& load_a,
                     BodyLoad& load_b);

  std::vector<Surface> surfaces_;
  std::vector<ContactFace> faces_;
  double h_, dx_s_;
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
