#include "flotsam/io/scene_bodies.hpp"

#include <cmath>
#include <map>
#include <string>

#include "flotsam/io/scene_shapes.hpp"

namespace flotsam::scene_yaml {
namespace {

// `free: [x, z, ry]`: the motions a body may have; the rest are locked (a drop test held
// vertical, a 2D body in its plane).
struct Motion {
  const char* word;
  bool angular;
  int axis;
  bool in_2d;  // a 2D body moves in x-z and turns about y only
};
constexpr Motion kMotions[] = {{"x", false, 0, true},  {"y", false, 1, false},
                               {"z", false, 2, true},  {"rx", true, 0, false},
                               {"ry", true, 1, true},  {"rz", true, 2, false}};

void read_free(const Field& f, int dimensions, BodySpec& spec) {
  std::vector<std::string> words;
  for (const Motion& m : kMotions)
    if (dimensions == 3 || m.in_2d) words.push_back(m.word);
  const bool listed = f.exists();
  spec.linear_free = spec.angular_free = Vec3::Zero();
  for (const Motion& m : kMotions)  // the default: every motion of the body's dimensions
    if (!listed && (dimensions == 3 || m.in_2d))
      (m.angular ? spec.angular_free : spec.linear_free)[m.axis] = 1.0;
  for (const Field& item : f.items()) {
    const std::string w = item.text();
    const Motion* found = nullptr;
    for (const Motion& m : kMotions)
      if (w == m.word && (dimensions == 3 || m.in_2d)) found = &m;
    if (!found)
      item.fail("'" + w + "' is not a motion of a " + std::to_string(dimensions) + "D body; " +
                suggest(w, words, "motions"));
    (found->angular ? spec.angular_free : spec.linear_free)[found->axis] = 1.0;
  }
}

// 3D: [Ixx, Iyy, Izz] (world axes at set-up) or three rows of a symmetric positive-definite
// tensor; 2D: one number, the moment about y per metre of length.
Mat3 read_inertia(const Field& f, int dimensions) {
  if (dimensions == 2) {
    const double i = f.positive();
    return Mat3::Identity() * i;
  }
  const std::vector<Field> rows = f.items();
  Mat3 m = Mat3::Zero();
  if (rows.size() == 3 && !rows[0].is_list()) {
    for (int k = 0; k < 3; ++k) m(k, k) = rows[k].positive();
  } else if (rows.size() == 3) {
    for (int r = 0; r < 3; ++r) {
      const std::vector<double> v = rows[r].numbers();
      if (v.size() != 3) rows[r].fail("each row of the inertia tensor has 3 numbers");
      for (int c = 0; c < 3; ++c) m(r, c) = v[c];
    }
    if (!m.isApprox(m.transpose(), 1e-9)) f.fail("the inertia tensor must be symmetric");
    if (Eigen::SelfAdjointEigenSolver<Mat3>(m).eigenvalues().minCoeff() <= 0.0)
      f.fail("the inertia tensor must be positive definite");
  } else {
    f.fail("inertia is [Ixx, Iyy, Izz] or [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] "
           "(kg m2, about the centre of mass)");
  }
  return m;
}

template <std::size_t N>
std::vector<std::array<double, N>> read_rows(const Field& f, const std::string& columns) {
  std::vector<std::array<double, N>> rows;
  for (const Field& item : f.items()) {
    const std::vector<double> v = item.numbers();
    if (v.size() != N)
      item.fail("each row has " + std::to_string(N) + " numbers (" + columns + "), not " +
                std::to_string(v.size()));
    std::array<double, N> row;
    for (std::size_t k = 0; k < N; ++k) row[k] = v[k];
    rows.push_back(row);
  }
  if (rows.empty()) f.fail("the script needs at least one row (" + columns + ")");
  return rows;
}

ScriptSpec read_script(const Field& f) {
  f.expect_map({"velocity_table", "keyframes"});
  ScriptSpec spec;
  spec.where = f.where();
  const Field table = f["velocity_table"], keys = f["keyframes"];
  if (table.exists() == keys.exists())
    f.fail("a script is either velocity_table: [[t, vx, vy, vz, wx, wy, wz], ...] or "
           "keyframes: [[t, x, y, z, qw, qx, qy, qz], ...]; give exactly one");
  if (table.exists()) spec.velocity_table = read_rows<7>(table, "t, vx, vy, vz, wx, wy, wz");
  if (keys.exists()) spec.keyframes = read_rows<8>(keys, "t, x, y, z, qw, qx, qy, qz");
  return spec;
}

BodySpec read_body(const Field& f, std::size_t index, int dimensions,
                   const std::filesystem::path& folder) {
  f.expect_map({"name", "mesh", "motion", "position", "orientation", "scale", "mass", "density",
                "inertia", "velocity", "angular_velocity", "free", "script"});
  BodySpec spec;
  spec.where = f.where();
  spec.name = f["name"].exists() ? f["name"].text() : "body-" + std::to_string(index);
  if (!f["mesh"].exists())
    f.fail("body '" + spec.name + "' needs 'mesh': a closed mesh file (OBJ, STL, PLY, ...)");
  spec.mesh = read_existing_file(f["mesh"], folder);
  if (f["motion"].exists())
    spec.motion = f["motion"].word<BodyMotion>(
        {{"dynamic", BodyMotion::Dynamic}, {"kinematic", BodyMotion::Kinematic}});
  if (f["position"].exists()) spec.position = read_point(f["position"], dimensions);
  spec.orientation = read_orientation(f["orientation"], dimensions);
  spec.scale = f["scale"].positive_or(spec.scale);
  const Field mass = f["mass"], density = f["density"];
  if (mass.exists() && density.exists())
    density.fail("give either mass or density, not both (mass = density x the mesh's volume)");
  if (mass.exists()) spec.mass = mass.positive();
  if (density.exists()) spec.density = density.positive();
  if (f["inertia"].exists()) spec.inertia = read_inertia(f["inertia"], dimensions);
  if (f["velocity"].exists()) spec.velocity = read_vector(f["velocity"], dimensions);
  if (f["angular_velocity"].exists()) {
    spec.angular_velocity = read_vector(f["angular_velocity"], 3);
    if (dimensions == 2 && (spec.angular_velocity.x() != 0.0 || spec.angular_velocity.z() != 0.0))
      f["angular_velocity"].fail("a 2D body turns about y only: [0, wy, 0]");
  }
  read_free(f["free"], dimensions, spec);
  const bool kinematic = spec.motion == BodyMotion::Kinematic;
  if (f["script"].exists()) {
    if (!kinematic)
      f["script"].fail("a script drives a kinematic body; add 'motion: kinematic' or remove it");
    spec.script = read_script(f["script"]);
  }
  if (kinematic && !spec.script)
    f.fail("kinematic body '" + spec.name + "' needs a 'script' (velocity_table or keyframes)");
  if (kinematic)
    for (const char* key : {"mass", "density", "inertia", "velocity", "angular_velocity", "free"})
      if (f[key].exists())
        f[key].fail("a kinematic body moves by its script only; '" + std::string(key) +
                    "' does not apply, remove it");
  if (!kinematic && !spec.mass && !spec.density)
    f.fail("dynamic body '" + spec.name + "' needs 'mass' (kg" +
           std::string(dimensions == 2 ? " per metre" : "") + ") or 'density' (kg/m3)");
  return spec;
}

}  // namespace

std::vector<BodySpec> read_bodies(const Field& f, int dimensions,
                                  const std::filesystem::path& folder) {
  std::vector<BodySpec> bodies;
  std::map<std::string, int> lines;
  const std::vector<Field> items = f.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    bodies.push_back(read_body(items[i], i, dimensions, folder));
    const auto [first, fresh] = lines.emplace(bodies.back().name, bodies.back().where.line);
    if (!fresh)
      items[i]["name"].fail("body name '" + first->first + "' is used twice (also on line " +
                            std::to_string(first->second) + "); body names must be unique");
  }
  return bodies;
}

ImpactSpec read_impact(const Field& f) {
  f.expect_map({"model", "restitution", "friction"});
  ImpactSpec spec;
  if (f["model"].exists())
    spec.model = f["model"].word<ImpactModel>({{"none", ImpactModel::None},
                                               {"boundary-force", ImpactModel::BoundaryForce},
                                               {"bullet", ImpactModel::Bullet}});
  spec.restitution = f["restitution"].non_negative_or(spec.restitution);
  spec.friction = f["friction"].non_negative_or(spec.friction);
  if (spec.restitution > 1.0)
    f["restitution"].fail("a restitution above 1 makes impacts create energy; give 0 to 1");
  return spec;
}

}  // namespace flotsam::scene_yaml
