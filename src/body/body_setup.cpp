#include "flotsam/body/body_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "flotsam/body/body_particles.hpp"
#include "flotsam/geometry/mass_properties.hpp"
#include "flotsam/geometry/mesh_import.hpp"

namespace flotsam {
namespace {

// Mass properties: the mesh's (uniform density) unless the scene gives mass, density or inertia.
void set_mass_properties(const BodySpec& spec, int dim, BodyModel& b) {
  VolumeProperties v;
  try {
    v = dim == 2 ? area_properties(b.outline) : volume_properties(b.mesh);
  } catch (const InputError& e) {  // it knows the mesh, not which body it is
    throw InputError(spec.where, "body '" + spec.name + "': " + e.detail());
  }
  if (!(v.volume > 0.0))
    throw InputError(spec.where, "body '" + spec.name + "': its mesh " + spec.mesh.string() +
                                     " encloses no volume" +
                                     (dim == 2 ? " at y = 0 (a 2D body is the mesh's cross-section "
                                                 "at y = 0: the prism must cross that plane)"
                                               : ""));
  b.volume = v.volume;
  b.centre = v.centroid;
  if (dim == 2) b.centre.y() = 0.0;
  if (b.kinematic) return;
  const double density = spec.density ? *spec.density : *spec.mass / v.volume;
  b.mass = density * v.volume;
  b.inertia = spec.inertia ? *spec.inertia : Mat3(density * v.inertia);
  // Each number was finite, but mass / volume or density x volume need not be (1e308 kg).
  if (!(std::isfinite(b.mass) && b.inertia.allFinite()))
    throw InputError(spec.where, "body '" + spec.name + "': its mass (" + number_text(b.mass) +
                                     " kg) or inertia is not a finite number for its volume of " +
                                     number_text(v.volume) + " m" + (dim == 2 ? "2" : "3") +
                                     "; check mass, density and scale");
}

void check_overlaps(const Scene& scene, const WallGeometry& walls, const BodySetup& setup) {
  const int dim = scene.dimensions;
  const BodyParticleModel& m = setup.particles;
  for (const BodyModel& b : setup.bodies) {
    const SourceLocation& where = scene.bodies[&b - setup.bodies.data()].where;
    // Against walls, each particle and each surface particle's point on the mesh: a body's
    // particles lie from half a spacing to a spacing and a half inside its faces, so a face a
    // little through a wall may hold none of them beyond it. A face resting on a wall is
    // allowed: its points may lie behind it by the mesh's single-precision round-off, far
    // under the 1% of dx_s allowed here.
    const double resting = 0.01 * scene.body_dx();
    auto check_walls = [&](const Vec3& p, const char* what, double allowed) {
      if (walls.faces.empty()) return;
      const WallDistance d = nearest_wall(walls, p);
      if (!(d.distance < -allowed)) return;
      const int f = walls.faces[d.face].frontier;
      throw InputError(where, "body '" + b.name + "' starts inside frontier '" +
                                  scene.frontiers[f].name + "': its " + what + " at " +
                                  point_text(p) + " is " + number_text(-d.distance) +
                                  " m behind that frontier's surface; move the body into the "
                                  "fluid region (its position is its centre of mass)");
    };
    for (std::uint32_t i = b.first; i < b.first + b.count; ++i) {
      const Vec3 p = b.centre + m.offset[i];
      check_walls(p, "particle", 0.0);
      // Bodies may touch: their particles, not their surface points, tell an overlap.
      for (const BodyModel& other : setup.bodies) {
        if (&other == &b || !inside_bounds(other.bounds, p, 0.0, dim)) continue;
        if (body_contains(other, p, dim))
          throw InputError(where, "body '" + b.name + "' starts inside body '" + other.name +
                                      "' (its particle at " + point_text(p) +
                                      " is inside it); move one of them");
      }
      if (m.area[i] != 0.0) check_walls(b.centre + m.surface_offset[i], "surface", resting);
    }
  }
}

}  // namespace

bool inside_bounds(const Box& b, const Vec3& p, double margin, int dim) {
  for (int k = 0; k < 3; ++k) {
    if (dim == 2 && k == 1) continue;
    if (p[k] < b.min[k] - margin || p[k] > b.max[k] + margin) return false;
  }
  return true;
}

Vec3 closest_surface_point(const BodyModel& body, const Vec3& p, int dim) {
  double best = std::numeric_limits<double>::infinity();
  Vec3 closest = p;
  auto consider = [&](const Vec3& q) {
    if (const double d = (q - p).squaredNorm(); d < best) best = d, closest = q;
  };
  if (dim == 2) {
    for (const Segment& s : body.outline) consider(closest_point_on_segment(p, s.a, s.b));
  } else {
    for (int t = 0; t < static_cast<int>(body.mesh.triangles.size()); ++t)
      consider(closest_point_on_triangle(p, body.mesh.corner(t, 0), body.mesh.corner(t, 1),
                                         body.mesh.corner(t, 2)));
  }
  return closest;
}

double distance_to_surface(const BodyModel& body, const Vec3& p, int dim) {
  return (closest_surface_point(body, p, dim) - p).norm();
}

bool body_contains(const BodyModel& body, const Vec3& p, int dim) {
  return dim == 2 ? contains_2d(body.outline, p) : contains(body.mesh, p);
}

void add_to_clearance(const BodyModel& body, const Vec3& p, double dx, int dim,
                      const WaterLevel& level, WaterClearance& clearance) {
  if (!inside_bounds(body.bounds, p, dx, dim) || body_contains(body, p, dim)) return;
  const Vec3 q = closest_surface_point(body, p, dim);
  const double d = (q - p).norm();
  // Above the water (a body dropped onto it) the gap is air, not water.
  if (d >= dx || level.g.dot(q) < level.surface) return;
  ++clearance.first_row;
  // A corner of a face on the cell planes has its diagonal neighbour at 0.71 dx: even.
  if (std::abs(d - 0.5 * dx) > (0.25 - 1e-3) * dx) ++clearance.uneven;
}

std::string clearance_note(const BodyModel& body, const WaterClearance& clearance,
                           bool settles) {
  std::ostringstream s;
  s << "body '" << body.name << "': " << clearance.uneven << " of the " << clearance.first_row
    << " fluid particles next to it stand a quarter spacing or more off the dx/2 of a face on "
       "the fluid lattice's cell planes";
  if (!(clearance.uneven_share() > 0.1)) return s.str();
  if (settles)
    s << "; they even out while it is held (time.settle)";
  else
    s << ": the water falls in where it stands far, and jolts the body in its first steps. Let "
         "the water settle round it first (time.settle), or put its faces on the planes of the "
         "fluid lattice's cells (a fluid block's corner + k dx) where they are parallel to them";
  return s.str();
}

double depth_inside(const BodyModel& body, const Vec3& p, int dim) {
  if (!inside_bounds(body.bounds, p, 0.0, dim) || !body_contains(body, p, dim)) return 0.0;
  return distance_to_surface(body, p, dim);
}

BodySetup build_bodies(const Scene& scene, const WallGeometry& walls, double depth) {
  const int dim = scene.dimensions;
  const double dx_s = scene.body_dx();
  BodySetup setup;
  BodyParticleModel& all = setup.particles;
  all.volume = std::pow(dx_s, dim);
  for (const BodySpec& spec : scene.bodies) {
    BodyModel b;
    b.name = spec.name;
    b.kinematic = spec.motion == BodyMotion::Kinematic;
    try {
      b.mesh = import_checked_mesh(spec.mesh, spec.where, /*allow_open=*/false);
    } catch (const InputError& e) {  // the key names the list item; a user knows the name
      throw InputError(spec.where, "body '" + spec.name + "': " + e.detail());
    }
    place_mesh(b.mesh, spec.scale, spec.orientation, spec.position);
    b.bounds = b.mesh.bounds();
    if (dim == 2) b.outline = cross_section_y0(b.mesh);
    set_mass_properties(spec, dim, b);
    b.linear_free = spec.linear_free;
    b.angular_free = spec.angular_free;
    b.velocity = spec.velocity;
    b.angular_velocity = spec.angular_velocity;
    if (spec.script) {
      const ScriptSpec& s = *spec.script;
      b.script = s.keyframes.empty()
                     ? KinematicScript::velocity_table(s.velocity_table, scene.time.start,
                                                       RigidPose{b.centre, Eigen::Quaterniond::Identity()}, s.where)
                     : KinematicScript::keyframes(s.keyframes, s.where);
    }
    BodyParticleSet set;
    try {
      set = sample_body(b.mesh, dx_s, depth, dim);
    } catch (const InputError& e) {
      throw InputError(spec.where, "body '" + spec.name + "': " + e.what());
    }
    b.first = static_cast<std::uint32_t>(all.size());
    b.count = static_cast<std::uint32_t>(set.size());
    b.surface_count = static_cast<std::uint32_t>(set.surface_count());
    const auto body_index = static_cast<std::int32_t>(setup.bodies.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
      all.offset.push_back(set.position[i] - b.centre);
      all.normal.push_back(set.normal[i]);
      all.surface_offset.push_back(set.surface_point[i] - b.centre);
      all.area.push_back(set.area[i]);
      all.proxy.push_back(static_cast<std::int32_t>(b.first) + set.proxy[i]);
      all.body.push_back(body_index);
    }
    setup.bodies.push_back(std::move(b));
  }
  check_overlaps(scene, walls, setup);
  return setup;
}

}  // namespace flotsam
