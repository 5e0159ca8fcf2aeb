// What set-up makes of the scene's rigid bodies (part of the constant Model): each body's mesh
// in world coordinates, its mass properties (one source for SPH and Bullet, METHOD.md section
// 5) and its body particles in the body frame (METHOD.md section 3).
//
// Body particles are kept flat over all bodies, indexed m in set-up order; body b owns
// [first, first + count). Offsets are taken from the set-up centre of mass, so that a body
// whose state is (centre c, rotation R from the set-up attitude) has its particle m at
// c + R offset[m] (eq. 9).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flotsam/body/kinematic_script.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

struct BodyModel {
  std::string name;
  bool kinematic = false;
  TriangleMesh mesh;              // world coordinates at set-up, closed, outward
  Box bounds;                     // the mesh's, kept: the watchdog tests every fluid particle
  std::vector<Segment> outline;   // 2D: the mesh's y = 0 cross-section
  double volume = 0.0;            // m3 (2D: m2, per metre of length)
  double mass = 0.0;              // kg (2D: kg/m); 0 for kinematic bodies
  Vec3 centre = Vec3::Zero();     // centre of mass at set-up
  Mat3 inertia = Mat3::Zero();    // about the centre, world axes at set-up
  Vec3 linear_free = Vec3::Ones(), angular_free = Vec3::Ones();
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();  // initial
  std::optional<KinematicScript> script;
  std::uint32_t first = 0, count = 0;  // its body particles
  std::uint32_t surface_count = 0;
};

struct BodyParticleModel {
  double volume = 0.0;                  // V_s = dx_s^d
  std::vector<Vec3> offset;             // x_s - x_CM at set-up
  std::vector<Vec3> normal;             // n_s at set-up, into the solid (interior: its proxy's)
  std::vector<Vec3> surface_offset;     // the surface point it carries - x_CM (interior: proxy's)
  std::vector<double> area;             // A_s (0 for interior particles)
  std::vector<std::int32_t> proxy;      // the surface particle m whose normal/acceleration it uses
  std::vector<std::int32_t> body;
  std::size_t size() const { return offset.size(); }
};

struct BodySetup {
  std::vector<BodyModel> bodies;
  BodyParticleModel particles;
};

// Imports, checks and samples every body of the scene. `walls` are all the scene's frontiers
// (of both kinds) for the overlap check. Throws InputError naming the body (and the frontier or
// the other body it overlaps).
BodySetup build_bodies(const Scene& scene, const WallGeometry& walls, double depth);

// True when p lies within `margin` of the box (2D: in x and z only).
bool inside_bounds(const Box& b, const Vec3& p, double margin, int dim);
// True when p lies inside the body (2D: inside its y = 0 outline).
bool body_contains(const BodyModel& body, const Vec3& p, int dim);
// The point of the body's surface (2D: of its outline) nearest p, and its distance from p.
Vec3 closest_surface_point(const BodyModel& body, const Vec3& p, int dim);
double distance_to_surface(const BodyModel& body, const Vec3& p, int dim);

// The water's first row round a body at set-up: the fluid particles outside it and within a
// spacing of its surface. Where the faces lie on the planes of the lattice's cells it stands
// dx/2 off them; where they miss the planes or lie at an angle to them, set-up takes out the
// water of the body's volume and moves what it keeps nearer than dx/2 out to dx/2
// (displaced_fluid.hpp), and the row stands from dx/2 to dx off, farther on some faces than on
// others. Let go at once, the body is pushed off where the water stands far (it falls in,
// compressed): a 0.05 m square (2D, dx = 0.005 m) moved 0.4 dx off the cell planes rose at
// 0.65 m/s after 0.1 s instead of 0.11. The settling of time.settle evens the row out.
struct WaterClearance {
  long first_row = 0;
  long uneven = 0;  // of them, a quarter spacing or more off dx/2
  double uneven_share() const {
    return first_row > 0 ? static_cast<double>(uneven) / static_cast<double>(first_row) : 0.0;
  }
};
// The free surface of a fluid block at set-up: the points x with g.x = surface (g.x grows with
// depth).
struct WaterLevel {
  Vec3 g = Vec3::Zero();
  double surface = 0.0;
};
// Adds fluid particle p, when its nearest point on the body lies under `level`.
void add_to_clearance(const BodyModel& body, const Vec3& p, double dx, int dim,
                      const WaterLevel& level, WaterClearance& clearance);
// The set-up note on it. Where more than a tenth of the first row is uneven, the note says so,
// and what to do unless the scene `settles` (time.settle) already.
std::string clearance_note(const BodyModel& body, const WaterClearance& clearance,
                           bool settles);

// How deep p (in the body's set-up frame) lies inside the body: its distance to the surface when
// inside, 0 outside (the watchdog: a fluid particle deep inside a body went through it).
double depth_inside(const BodyModel& body, const Vec3& p, int dim);

}  // namespace flotsam
