// The scene: what a simulation is, as read from a YAML file (the model, never changed by a run).
// Keys fixed by DESIGN.md keep their names; every value is a word or a number in SI units.
// 2D scenes live in the x-z plane: a point given as [x, z] is stored as (x, 0, z); a point given
// as [x, y, z] in 2D keeps y = 0. Paths are absolute here (resolved against the scene's folder).
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flotsam/core/errors.hpp"
#include "flotsam/core/types.hpp"

namespace flotsam {

enum class KernelKind { CubicSpline, WendlandC2 };
// The kernel whose gradient the fluid pressure term uses: SPHERA's anti-clustering kernel
// (Gallati & Braschi) or the same kernel as everything else.
enum class PressureKernelKind { AntiClustering, Same };
// The velocity body particles show the free-slip continuity term eq. (12)
// (sph/mirror_velocity_Marrone2011.hpp): `mirrored-flow`, the fluid velocity at each body
// particle's mirror point (a linear fit), mirrored about the body's normal velocity, the
// default, for which the divergence is exact for a linear flow up to the surface;
// `mirrored-flow-shepard`, the same with a Shepard average; `own-velocity`, the paper's eq. (12)
// as written (each fluid particle's own velocity mirrored), which misses the velocity gradient
// along the surface and gives bodies a drag and an added mass far too large; `body-velocity`,
// the body particle's own velocity in the full vector form of Adami et al. (2012), which keeps
// the density next to a body in step with where its particles are (README: a translating body
// keeps its buoyancy, which it loses with the mirrored flow).
enum class BodyContinuityKind { MirroredFlow, MirroredFlowShepard, OwnVelocity, BodyVelocity };
// The pressure gradient next to bodies (sph/pressure_near_bodies.hpp): the paper's symmetric
// eq. (13) (default), whose zeroth-order term ties the first rows of water to the body, or the
// difference form, exact for a linear pressure whatever the particles' arrangement.
enum class BodyPressureKind { Symmetric, Difference };
enum class FrontierKind { SemiAnalytic, Particles };
// Which side of a frontier's surface holds the fluid: inside a tank, outside an obstacle.
enum class FluidSide { Inside, Outside };
enum class ProbeQuantity { FreeSurface, Pressure, Velocity, Front };

struct Box {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

// A rotation given in the scene, either as a quaternion [w, x, y, z] or as axis and angle (deg).
struct Orientation {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

struct FluidSpec {
  double density = 1000.0;         // rho_ref [kg/m3]
  double sound_speed = 0.0;        // c [m/s]; from bulk_modulus when that is given
  double artificial_viscosity = 0.05;  // Monaghan alpha
  double density_diffusion = 0.1;  // delta-SPH delta; 0 switches it off
  KernelKind kernel = KernelKind::CubicSpline;
  PressureKernelKind pressure_kernel = PressureKernelKind::AntiClustering;
  BodyContinuityKind body_continuity = BodyContinuityKind::MirroredFlow;
  BodyPressureKind body_pressure = BodyPressureKind::Symmetric;
  bool body_mirror_fill = false;   // weight body particles by the fluid at their mirror points
  bool body_shifting = false;      // shift the water next to bodies every step (Lind 2012)
};

struct ResolutionSpec {
  double dx = 0.0;           // fluid lattice spacing [m]
  double h_over_dx = 1.3;    // smoothing length h = h_over_dx * dx (paper: 1.3)
  double body_dx_ratio = 2.0;  // dx / dx_s: body particles are this much finer (paper: 2)
};

struct TimeSpec {
  double start = 0.0;
  double end = 0.0;
  double cfl = 0.1;  // dt = cfl * 2h / (c + |u|max), the paper's definition
  // Seconds the fluid settles before `start`, every body held still, with no output; the water
  // is then still (its velocities set to zero) when the clock starts (Simulation::settle).
  double settle = 0.0;
};

struct FrontierSpec {
  std::string name;
  FrontierKind kind = FrontierKind::SemiAnalytic;
  FluidSide side = FluidSide::Inside;
  std::optional<std::filesystem::path> mesh;  // any format assimp reads
  std::optional<Box> box;                     // a box instead of a mesh
  bool open_top = false;                      // a box without its top face (z = max)
  std::optional<Vec3> position;               // mesh centroid moved here (after orientation)
  Orientation orientation;
  double scale = 1.0;                         // mesh units to metres
  SourceLocation where;
};

struct FluidBlockSpec {
  std::optional<Box> box;
  std::optional<std::filesystem::path> mesh;  // a closed mesh, filled on the lattice
  std::optional<Vec3> position;
  Orientation orientation;
  double scale = 1.0;
  Vec3 velocity = Vec3::Zero();  // initial velocity of the block
  SourceLocation where;
};

enum class BodyMotion { Dynamic, Kinematic };
enum class ImpactModel { None, BoundaryForce, Bullet };

// A kinematic body's script (METHOD.md section 5): a piecewise-linear velocity table, rows
// t, vx, vy, vz, wx, wy, wz (the paper's gate), or position keyframes, rows
// t, x, y, z, qw, qx, qy, qz (the centre and the turn from the set-up attitude).
struct ScriptSpec {
  std::vector<std::array<double, 7>> velocity_table;
  std::vector<std::array<double, 8>> keyframes;
  SourceLocation where;
};

// A rigid body: a closed mesh, placed like a frontier (its centroid at `position`). Mass
// properties come from the mesh (uniform density) unless the scene gives them; in 2D they are
// per metre of length. Kinematic bodies follow their script and need no mass.
struct BodySpec {
  std::string name;
  std::filesystem::path mesh;
  BodyMotion motion = BodyMotion::Dynamic;
  std::optional<Vec3> position;
  Orientation orientation;
  double scale = 1.0;
  std::optional<double> mass;      // kg (2D: kg/m)
  std::optional<double> density;   // kg/m3, instead of mass
  std::optional<Mat3> inertia;     // about the centre of mass, world axes at set-up
  Vec3 velocity = Vec3::Zero();          // initial, of the centre of mass
  Vec3 angular_velocity = Vec3::Zero();  // initial, rad/s
  // Which motions are free: linear x, y, z and angular x, y, z (2D: x, z and ry only).
  Vec3 linear_free = Vec3::Ones();
  Vec3 angular_free = Vec3::Ones();
  std::optional<ScriptSpec> script;  // kinematic bodies only
  SourceLocation where;
};

struct ImpactSpec {
  ImpactModel model = ImpactModel::None;
  double restitution = 1.0;  // for model: bullet
  double friction = 0.0;
};

struct ProbeSpec {
  std::string name;
  ProbeQuantity quantity = ProbeQuantity::Pressure;
  // free-surface: a horizontal position ((x, y) in 3D, x in 2D; z unused);
  // pressure, velocity: a point; front: unused (the front runs along +x unless direction says).
  Vec3 at = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // front only
  SourceLocation where;
};

struct OutputSpec {
  double every = 0.05;          // particle frames (fields.h5) every this many seconds
  double probes_every = 0.0;    // probes.csv; 0 means "as often as frames / 10"
  double checkpoint_every = 0.0;  // checkpoint.h5 every this many seconds (0: only at the end)
  double bodies_every = 0.0;    // bodies.csv; 0 means "as often as probes"
  bool fields = true;           // write fields.h5 at all
};

struct WatchdogSpec {
  double min_density_ratio = 0.5;  // rho/rho_ref below this stops the run
  double max_density_ratio = 1.5;
  double min_dt_ratio = 1e-3;      // dt below this fraction of the first dt stops the run
};

// A moment in a body's motion that `validate` times (metric body-events, run/body_events.hpp),
// looked for after the previous event of the list (the first: from the start):
//  - moves: the centre has gone `distance` from where it was at the previous event (along `axis`
//    only, when one is given);
//  - reaches: a vertex of the body's mesh comes within `distance` of frontier `frontier`, or,
//    under the paper's impact model, a surface particle comes within the 2h its force acts over;
//  - crosses: the centre's coordinate along `axis` passes `value`, either way;
//  - turns-back: the centre's coordinate along `axis` falls `distance` below the largest it had
//    since the previous event; the event is when it had that largest value. With a `value`, the
//    turn that counts is the one that takes the body back `distance` short of `value` after it
//    went `distance` beyond it: the event is when that retreat began, the highest point before it
//    got back, and a retreat that ended in another advance of `distance` is not it.
enum class BodyEventKind { Moves, Reaches, Crosses, TurnsBack };
struct BodyEventSpec {
  std::string name;
  BodyEventKind when = BodyEventKind::Moves;
  int axis = -1;  // 0, 1, 2 for x, y, z; -1: the whole displacement (moves only)
  double distance = 0.0;
  std::optional<double> value;  // crosses: required; turns-back: the coordinate it returns to
  std::string frontier;
  SourceLocation where;
};

// The wedge a body is, for the momentum theory of its water entry (run/wedge_entry_Wagner1932.hpp)
// that wedge cases are drawn against; its mass, speed and the water come from the scene.
struct WedgeTheorySpec {
  double deadrise_deg = 0.0;
  double heel_deg = 0.0;
  double half_breadth = 0.0;  // keel to chine, horizontally, without heel [m]
};

// What `flotsam validate` runs and how it scores each run against the case's reference.
struct ValidationSpec {
  std::vector<double> dx;             // resolutions, coarse to fine
  std::optional<std::filesystem::path> reference;
  std::string metric;                 // e.g. "hydrostatic-pressure", "front-position"
  std::vector<double> window;         // metric-specific, e.g. [T_min, T_max] for the front
  double length_scale = 0.0;          // e.g. column width a for the Martin & Moyce scaling
  // Body metrics (bodies.csv): which body and column, and how the reference's units map to
  // the run's (time in s = time_scale x reference time; value = value_scale x reference value).
  std::string body;
  std::string column;
  double time_scale = 1.0;
  double value_scale = 1.0;
  std::string probe;                  // a free-surface probe the metric reads (floating bodies)
  std::vector<BodyEventSpec> events;  // body-events: in the order they happen
  // Each resolution is run with each of these impact models (words of impact.model); empty: the
  // scene's own.
  std::vector<std::string> impact_models;
  std::optional<WedgeTheorySpec> wedge;  // body-series (vz) and body-peak-loads draw the theory
};

struct Scene {
  std::filesystem::path file;  // the scene file itself (absolute)
  std::string name;
  int dimensions = 3;          // 2 or 3
  Vec3 gravity{0.0, 0.0, -9.81};
  FluidSpec fluid;
  ResolutionSpec resolution;
  TimeSpec time;
  std::optional<Box> domain;   // particles outside it stop the run; default: frontiers' box + 4h
  std::vector<FrontierSpec> frontiers;
  std::vector<FluidBlockSpec> fluid_blocks;
  std::vector<BodySpec> bodies;
  ImpactSpec impact;
  std::vector<ProbeSpec> probes;
  OutputSpec output;
  WatchdogSpec watchdog;
  std::optional<ValidationSpec> validation;

  double h() const { return resolution.h_over_dx * resolution.dx; }
  double body_dx() const { return resolution.dx / resolution.body_dx_ratio; }
};

// A --set KEY=VALUE override: KEY is a dotted path into the scene, list items by index.
struct Override {
  std::string key;
  std::string value;  // parsed as YAML (so "[0, 0, -9.81]" and "particles" both work)
};

// Parses KEY=VALUE; throws InputError naming the option when there is no '='.
Override parse_override(const std::string& text);

// Reads, overrides and validates a scene. Throws InputError naming the file, line and key of the
// first problem (an unknown key names the nearest valid one).
Scene load_scene(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// The same from text in memory (for tests); `file` only names the source in messages and
// resolves relative paths.
Scene parse_scene(const std::string& yaml_text, const std::filesystem::path& file,
                  const std::vector<Override>& overrides = {});

}  // namespace flotsam
