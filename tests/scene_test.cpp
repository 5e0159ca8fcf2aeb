// Scene parsing: a valid scene gives the values written (defaults elsewhere), and every bad
// scene gives one InputError naming the file, the line and the key, and saying what to do.
#include "flotsam/io/scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace flotsam {
namespace {

namespace fs = std::filesystem;

// The smallest valid 3D scene, one line per key, so that tests can swap a line and know its
// number: 1 dimensions, 2 fluid, 3 resolution, 4 time, 5-6 fluid_blocks.
const std::vector<std::string> kMinimal = {
    "dimensions: 3",          "fluid: {density: 1000, sound_speed: 20}",
    "resolution: {dx: 0.02}", "time: {end: 1.0}",
    "fluid_blocks:",          "  - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}",
};

// kMinimal with lines replaced (1-based line -> text) and lines appended after it.
std::string minimal(const std::map<int, std::string>& replaced = {},
                    const std::vector<std::string>& appended = {}) {
  std::string text;
  for (std::size_t i = 0; i < kMinimal.size(); ++i) {
    const auto it = replaced.find(static_cast<int>(i) + 1);
    text += (it == replaced.end() ? kMinimal[i] : it->second) + "\n";
  }
  for (const auto& line : appended) text += line + "\n";
  return text;
}

Scene parse(const std::string& text, const std::vector<Override>& overrides = {}) {
  return parse_scene(text, "case/scene.yaml", overrides);
}

// The error that parsing `text` gives; fails the test when there is none.
InputError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse(text, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("none");
}

// Checks the error's location and that its message contains each of `parts`.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::vector<std::string>& parts = {},
                  const std::vector<Override>& overrides = {}) {
  const InputError e = error_of(text, overrides);
  const std::string what = e.what();
  EXPECT_EQ(e.where().line, line) << what;
  EXPECT_EQ(e.where().key, key) << what;
  if (line > 0) {
    EXPECT_NE(what.find("case/scene.yaml:" + std::to_string(line)), std::string::npos) << what;
  }
  if (!key.empty()) {
    EXPECT_NE(what.find("(" + key + ")"), std::string::npos) << what;
  }
  for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
}

// A temporary folder with files in it, removed at the end of the test.
class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("flotsam_scene_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const char* kFull3D = R"(name: tank-3d
dimensions: 3
gravity: [0, 0, -9.806]
fluid: {density: 1000, bulk_modulus: 6.0e4, artificial_viscosity: 0.02, density_diffusion: 0,
        kernel: wendland-c2, pressure_gradient_kernel: same}
resolution: {dx: 0.0125, h_over_dx: 1.5}
time: {start: 2.0, end: 6.5, cfl: 0.2}
domain: {min: [-1, -1, -1], max: [4, 2, 2]}
frontiers:
  - {name: channel, mesh: meshes/channel.obj, kind: semi-analytic}
  - name: post
    box: {min: [1, 0, 0], max: [1.2, 0.2, 0.5]}
    kind: particles
    side: outside
    open_top: true
    orientation: {axis: [0, 0, 1], angle: 90}
    position: [1.1, 0.1, 0.25]
    scale: 2
  - mesh: meshes/channel.obj
    orientation: {quaternion: [0, 0, 0, 2]}
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.35]}
    velocity: [0.1, 0, 0]
  - mesh: meshes/channel.obj
probes:
  - {name: H1, quantity: free-surface, at: [2.495, 0.135]}
  - {name: P1, quantity: pressure, at: [0, 0.25, 0.01]}
  - {name: F, quantity: front, direction: [2, 0, 0]}
output: {every: 0.1, probes_every: 0.01, checkpoint_every: 0, fields: false}
watchdog: {min_density_ratio: 0.8, max_density_ratio: 1.2, min_dt_ratio: 0.01}
validation: {dx: [0.025, 0.0125], reference: reference/front.csv, metric: front-position,
             window: [1, 3], length_scale: 0.057}
)";

TEST(Scene, Full3DSceneHasTheValuesWritten) {
  TempFolder folder;
  folder.write("meshes/channel.obj", "v 0 0 0\n");
  folder.write("reference/front.csv", "t,x\n");
  const fs::path file = folder.write("scene.yaml", kFull3D);
  const Scene s = load_scene(file);

  EXPECT_EQ(s.file, fs::absolute(file).lexically_normal());
  EXPECT_EQ(s.name, "tank-3d");
  EXPECT_EQ(s.dimensions, 3);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.806));
  EXPECT_DOUBLE_EQ(s.fluid.density, 1000);
  EXPECT_DOUBLE_EQ(s.fluid.sound_speed, std::sqrt(6.0e4 / 1000));
  EXPECT_DOUBLE_EQ(s.fluid.artificial_viscosity, 0.02);
  EXPECT_DOUBLE_EQ(s.fluid.density_diffusion, 0.0);
  EXPECT_EQ(s.fluid.kernel, KernelKind::WendlandC2);
  EXPECT_EQ(s.fluid.pressure_kernel, PressureKernelKind::Same);
  EXPECT_DOUBLE_EQ(s.resolution.dx, 0.0125);
  EXPECT_DOUBLE_EQ(s.h(), 1.5 * 0.0125);
  EXPECT_DOUBLE_EQ(s.time.start, 2.0);
  EXPECT_DOUBLE_EQ(s.time.end, 6.5);
  EXPECT_DOUBLE_EQ(s.time.cfl, 0.2);
  ASSERT_TRUE(s.domain);
  EXPECT_EQ(s.domain->min, Vec3(-1, -1, -1));
  EXPECT_EQ(s.domain->max, Vec3(4, 2, 2));

  ASSERT_EQ(s.frontiers.size(), 3u);
  const FrontierSpec& channel = s.frontiers[0];
  EXPECT_EQ(channel.name, "channel");
  EXPECT_EQ(channel.kind, FrontierKind::SemiAnalytic);
  EXPECT_EQ(channel.side, FluidSide::Inside);
  EXPECT_EQ(channel.mesh, folder.path() / "meshes/channel.obj");
  EXPECT_TRUE(channel.mesh->is_absolute());
  EXPECT_FALSE(channel.box);
  EXPECT_EQ(channel.where.line, 10);
  EXPECT_EQ(channel.where.key, "frontiers.0");
  const FrontierSpec& post = s.frontiers[1];
  EXPECT_EQ(post.kind, FrontierKind::Particles);
  EXPECT_EQ(post.side, FluidSide::Outside);
  ASSERT_TRUE(post.box);
  EXPECT_EQ(post.box->max, Vec3(1.2, 0.2, 0.5));
  EXPECT_TRUE(post.open_top);
  EXPECT_TRUE((post.orientation.rotation * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  EXPECT_EQ(post.position, Vec3(1.1, 0.1, 0.25));
  EXPECT_DOUBLE_EQ(post.scale, 2.0);
  EXPECT_EQ(post.where.line, 11);
  EXPECT_EQ(s.frontiers[2].name, "frontier-2");
  EXPECT_TRUE(s.frontiers[2].orientation.rotation.isApprox(Eigen::Quaterniond(0, 0, 0, 1)));

  ASSERT_EQ(s.fluid_blocks.size(), 2u);
  EXPECT_EQ(s.fluid_blocks[0].box->min, Vec3(0, 0, 0));
  EXPECT_EQ(s.fluid_blocks[0].velocity, Vec3(0.1, 0, 0));
  EXPECT_EQ(s.fluid_blocks[0].where.line, 22);
  EXPECT_EQ(s.fluid_blocks[1].mesh, folder.path() / "meshes/channel.obj");

  ASSERT_EQ(s.probes.size(), 3u);
  EXPECT_EQ(s.probes[0].quantity, ProbeQuantity::FreeSurface);
  EXPECT_EQ(s.probes[0].at, Vec3(2.495, 0.135, 0));
  EXPECT_EQ(s.probes[1].quantity, ProbeQuantity::Pressure);
  EXPECT_EQ(s.probes[1].at, Vec3(0, 0.25, 0.01));
  EXPECT_EQ(s.probes[2].quantity, ProbeQuantity::Front);
  EXPECT_EQ(s.probes[2].direction, Vec3(1, 0, 0));
  EXPECT_EQ(s.probes[2].where.line, 28);

  EXPECT_DOUBLE_EQ(s.output.every, 0.1);
  EXPECT_DOUBLE_EQ(s.output.probes_every, 0.01);
  EXPECT_DOUBLE_EQ(s.output.checkpoint_every, 0.0);
  EXPECT_FALSE(s.output.fields);
  EXPECT_DOUBLE_EQ(s.watchdog.min_density_ratio, 0.8);
  EXPECT_DOUBLE_EQ(s.watchdog.max_density_ratio, 1.2);
  EXPECT_DOUBLE_EQ(s.watchdog.min_dt_ratio, 0.01);
  ASSERT_TRUE(s.validation);
  EXPECT_EQ(s.validation->dx, (std::vector<double>{0.025, 0.0125}));
  EXPECT_EQ(s.validation->reference, folder.path() / "reference/front.csv");
  EXPECT_EQ(s.validation->metric, "front-position");
  EXPECT_EQ(s.validation->window, (std::vector<double>{1, 3}));
  EXPECT_DOUBLE_EQ(s.validation->length_scale, 0.057);
}

TEST(Scene, Full2DSceneLivesInTheXZPlane) {
  const Scene s = parse(R"(dimensions: 2
gravity: [0, 0, -9.81]
fluid: {sound_speed: 30}
resolution: {dx: 0.01}
time: {end: 0.5}
frontiers:
  - {box: {min: [0, 0], max: [1, 0.6]}, open_top: true,
     orientation: {axis: [0, 1, 0], angle: 5}}
fluid_blocks:
  - box: {min: [0, 7, 0], max: [0.2, 7, 0.4]}
    position: [0.1, 0.2]
    velocity: [0.5, 0, -1]
probes:
  - {name: H, quantity: free-surface, at: [0.3]}
  - {name: H2, quantity: free-surface, at: [0.3, 0.1]}
  - {name: P, at: [0.1, 0.05]}
  - {name: V, quantity: velocity, at: [0.1, 3, 0.05]}
)");
  EXPECT_EQ(s.dimensions, 2);
  EXPECT_EQ(s.name, "scene");  // the file's stem
  EXPECT_DOUBLE_EQ(s.fluid.sound_speed, 30);
  EXPECT_EQ(s.frontiers[0].box->min, Vec3(0, 0, 0));
  EXPECT_EQ(s.frontiers[0].box->max, Vec3(1, 0, 0.6));
  EXPECT_TRUE(s.frontiers[0].open_top);
  EXPECT_TRUE(s.frontiers[0].orientation.rotation.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(5 * std::numbers::pi / 180, Vec3::UnitY()))));
  EXPECT_EQ(s.fluid_blocks[0].box->min, Vec3(0, 0, 0));  // y = 7 is dropped
  EXPECT_EQ(s.fluid_blocks[0].box->max, Vec3(0.2, 0, 0.4));
  EXPECT_EQ(s.fluid_blocks[0].position, Vec3(0.1, 0, 0.2));
  EXPECT_EQ(s.fluid_blocks[0].velocity, Vec3(0.5, 0, -1));
  EXPECT_EQ(s.probes[0].at, Vec3(0.3, 0, 0));
  EXPECT_EQ(s.probes[1].at, Vec3(0.3, 0, 0));
  EXPECT_EQ(s.probes[2].quantity, ProbeQuantity::Pressure);
  EXPECT_EQ(s.probes[2].at, Vec3(0.1, 0, 0.05));
  EXPECT_EQ(s.probes[3].at, Vec3(0.1, 0, 0.05));
}

TEST(Scene, DefaultsAreTheHeaderDefaults) {
  const Scene s = parse(minimal());
  const Scene defaults;
  EXPECT_EQ(s.gravity, defaults.gravity);
  EXPECT_DOUBLE_EQ(s.fluid.artificial_viscosity, FluidSpec{}.artificial_viscosity);
  EXPECT_DOUBLE_EQ(s.fluid.density_diffusion, FluidSpec{}.density_diffusion);
  EXPECT_EQ(s.fluid.kernel, KernelKind::CubicSpline);
  EXPECT_EQ(s.fluid.pressure_kernel, PressureKernelKind::AntiClustering);
  EXPECT_DOUBLE_EQ(s.resolution.h_over_dx, 1.3);
  EXPECT_DOUBLE_EQ(s.time.start, 0.0);
  EXPECT_DOUBLE_EQ(s.time.cfl, 0.1);
  EXPECT_FALSE(s.domain);
  EXPECT_TRUE(s.frontiers.empty());
  EXPECT_TRUE(s.probes.empty());
  EXPECT_DOUBLE_EQ(s.output.every, OutputSpec{}.every);
  EXPECT_TRUE(s.output.fields);
  EXPECT_FALSE(s.validation);
  EXPECT_EQ(s.fluid_blocks[0].where.line, 6);
  EXPECT_EQ(s.fluid_blocks[0].where.key, "fluid_blocks.0");
}

TEST(SceneErrors, UnknownKeyNamesTheNearestOne) {
  expect_error(minimal({{2, "fluid:\n  sound_speed: 20\n  artificial_viscosty: 0.1"}}), 4,
               "fluid.artificial_viscosty", {"did you mean 'artificial_viscosity'?"});
  expect_error(minimal({}, {"colour: red"}), 7, "colour",
               {"unknown key 'colour'", "valid keys here: name, dimensions", "fluid_blocks"});
  expect_error(minimal({{3, "resolution: {dx: 0.02, hoverdx: 1.3}"}}), 3, "resolution.hoverdx",
               {"did you mean 'h_over_dx'?"});
}

TEST(SceneErrors, NegativeCheckpointIntervalIsRefused) {
  expect_error(minimal({}, {"output: {checkpoint_every: -0.5}"}), 7, "output.checkpoint_every",
               {"-0.5"});
}

TEST(SceneErrors, RepeatedKey) {
  expect_error(minimal({}, {"time: {end: 2}"}), 7, "time", {"given twice (also on line 4)"});
}

TEST(SceneErrors, YamlSyntaxErrorNamesItsLine) {
  expect_error("dimensions: 3\nfluid:\n  density: 1000\n   sound_speed: 20\n", 4, "",
               {"YAML syntax error"});
}

TEST(SceneErrors, EmptyOrNotAMappingOrTwoDocuments) {
  expect_error("", 0, "", {"case/scene.yaml", "the scene is empty"});
  expect_error("# only a comment\n", 0, "", {"the scene is empty"});
  expect_error("- dimensions: 3\n", 1, "", {"must be a mapping"});
  expect_error(minimal() + "---\ndimensions: 2\n", 7, "", {"one YAML document"});  // the ---
}

TEST(SceneErrors, MissingFile) {
  try {
    load_scene("/nonexistent/flotsam/scene.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/flotsam/scene.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

TEST(SceneErrors, NumbersMustBeFinite) {
  expect_error(minimal({{3, "resolution: {dx: .nan}"}}), 3, "resolution.dx", {"finite", ".nan"});
  expect_error(minimal({{4, "time: {end: .inf}"}}), 4, "time.end", {"finite"});
  expect_error(minimal({{1, "dimensions: 3\ngravity: [0, 0, -.inf]"}}), 2, "gravity.2", {"finite"});
  expect_error(minimal({{3, "resolution: {dx: fine}"}}), 3, "resolution.dx",
               {"must be a number, not 'fine'"});
}

TEST(SceneErrors, TypeErrorsNameKeyAndLine) {
  expect_error(minimal({{3, "resolution: {dx: [1, 2]}"}}), 3, "resolution.dx",
               {"must be a number, not a list"});
  expect_error(minimal({{1, "dimensions: 3\ngravity: {x: 1}"}}), 2, "gravity", {"must be a list"});
  expect_error(minimal({{1, "dimensions: 3\ngravity: [0, -9.81]"}}), 2, "gravity",
               {"3 numbers [x, y, z]"});
  expect_error(minimal({{3, "resolution: 0.02"}}), 3, "resolution", {"must be a mapping"});
  expect_error(minimal({}, {"output: {fields: maybe}"}), 7, "output.fields", {"true or false"});
}

TEST(SceneErrors, RequiredKeys) {
  expect_error(minimal({{1, "name: x"}}), 1, "dimensions", {"dimensions is required"});
  expect_error(minimal({{1, "dimensions: 4"}}), 1, "dimensions", {"2 (the x-z plane) or 3"});
  expect_error(minimal({{3, "resolution: {h_over_dx: 1.3}"}}), 3, "resolution.dx", {"required"});
  expect_error(minimal({{4, "time: {start: 0}"}}), 4, "time.end", {"required"});
  expect_error(minimal({{2, "fluid: {density: 1000}"}}), 2, "fluid",
               {"bulk_modulus", "sound_speed"});
  expect_error(minimal({{2, "fluid: {bulk_modulus: 1e5, sound_speed: 10}"}}), 2,
               "fluid.sound_speed", {"not both"});
  expect_error(minimal({{5, "fluid_blocks: []"}, {6, ""}}), 5, "fluid_blocks",
               {"at least one fluid block"});
}

TEST(SceneErrors, RangesSayTheRule) {
  expect_error(minimal({{4, "time: {end: 1.0, cfl: 1.5}"}}), 4, "time.cfl",
               {"cfl must be in (0, 1], not 1.5; the paper uses 0.1"});
  expect_error(minimal({{4, "time: {start: 2, end: 1}"}}), 4, "time.end", {"must be after"});
  expect_error(minimal({{3, "resolution: {dx: 0.02, h_over_dx: 3}"}}), 3, "resolution.h_over_dx",
               {"[1, 2.5]"});
  expect_error(minimal({{3, "resolution: {dx: -0.02}"}}), 3, "resolution.dx", {"> 0"});
  expect_error(minimal({{2, "fluid: {density: 1000, sound_speed: 20, density_diffusion: -1}"}}), 2,
               "fluid.density_diffusion", {">= 0"});
  expect_error(minimal({}, {"watchdog: {max_density_ratio: 0.9}"}), 7, "watchdog.max_density_ratio",
               {"above 1"});
  expect_error(minimal({{6, "  - box: {min: [0, 0, 0], max: [0.5, 0, 0.5]}"}}), 6,
               "fluid_blocks.0.box.max", {"min y = 0 is not below max y = 0"});
}

TEST(SceneErrors, BadWordListsTheChoices) {
  expect_error(
      minimal({}, {"frontiers:", "  - {box: {min: [0, 0, 0], max: [1, 1, 1]}, kind: wall}"}), 8,
      "frontiers.0.kind", {"unknown kind 'wall'", "use one of: semi-analytic, particles"});
  expect_error(
      minimal({}, {"frontiers:", "  - {box: {min: [0, 0, 0], max: [1, 1, 1]}, kind: particle}"}), 8,
      "frontiers.0.kind", {"did you mean 'particles'?"});
  expect_error(minimal({{2, "fluid: {sound_speed: 20, kernel: gauss}"}}), 2, "fluid.kernel",
               {"cubic-spline, wendland-c2"});
  expect_error(minimal({}, {"probes:", "  - {name: a, quantity: height, at: [1, 1]}"}), 8,
               "probes.0.quantity", {"free-surface, pressure, velocity, front"});
}

// A scene with bodies: the mesh file must exist, so these tests write one.
std::string with_bodies(const TempFolder& folder, const std::vector<std::string>& lines) {
  folder.write("cube.obj", "v 0 0 0\n");  // parsing checks that the file exists, not its content
  std::string text = minimal({}, {"bodies:"});
  for (const auto& line : lines) text += line + "\n";
  return text;
}

Scene parse_in(const TempFolder& folder, const std::string& text) {
  return parse_scene(text, folder.path() / "scene.yaml");
}

TEST(SceneBodies, DynamicAndKinematicBodiesAreRead) {
  TempFolder folder;
  const Scene s = parse_in(
      folder, with_bodies(folder, {
                  "  - {name: cube, mesh: cube.obj, mass: 0.0625, position: [0.1, 0.1, 0.12],",
                  "     orientation: {axis: [1, 0, 0], angle: 10}, velocity: [0, 0, -1],",
                  "     inertia: [1e-5, 2e-5, 3e-5], free: [z, rx]}",
                  "  - name: gate",
                  "    mesh: cube.obj",
                  "    motion: kinematic",
                  "    script: {velocity_table: [[0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0.11, 0, 0, 0]]}",
              }) + "impact: {model: none}\noutput: {bodies_every: 0.01}\n");
  ASSERT_EQ(s.bodies.size(), 2u);
  const BodySpec& cube = s.bodies[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_EQ(cube.mesh, folder.path() / "cube.obj");
  EXPECT_EQ(cube.motion, BodyMotion::Dynamic);
  EXPECT_DOUBLE_EQ(*cube.mass, 0.0625);
  EXPECT_TRUE(cube.position->isApprox(Vec3(0.1, 0.1, 0.12)));
  EXPECT_TRUE(cube.velocity.isApprox(Vec3(0, 0, -1)));
  EXPECT_DOUBLE_EQ((*cube.inertia)(2, 2), 3e-5);
  EXPECT_EQ(cube.linear_free, Vec3(0, 0, 1));
  EXPECT_EQ(cube.angular_free, Vec3(1, 0, 0));
  const BodySpec& gate = s.bodies[1];
  EXPECT_EQ(gate.motion, BodyMotion::Kinematic);
  ASSERT_TRUE(gate.script);
  ASSERT_EQ(gate.script->velocity_table.size(), 2u);
  EXPECT_DOUBLE_EQ(gate.script->velocity_table[1][3], 0.11);
  EXPECT_EQ(gate.linear_free, Vec3::Ones());  // unused by a kinematic body, left at its default
  EXPECT_DOUBLE_EQ(s.output.bodies_every, 0.01);
  EXPECT_EQ(s.impact.model, ImpactModel::None);
  EXPECT_DOUBLE_EQ(s.resolution.body_dx_ratio, 2.0);  // the paper's default
}

TEST(SceneBodies, TwoDimensionalBodiesMoveInTheirPlane) {
  TempFolder folder;
  std::string text = with_bodies(folder, {"  - {name: wedge, mesh: cube.obj, mass: 94, inertia: 4.5}"});
  text.replace(text.find("dimensions: 3"), 13, "dimensions: 2");
  text.replace(text.find("[0.5, 0.5, 0.5]"), 15, "[0.5, 0.5]");
  text.replace(text.find("[0, 0, 0]"), 9, "[0, 0]");
  const Scene s = parse_in(folder, text);
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].linear_free, Vec3(1, 0, 1));
  EXPECT_EQ(s.bodies[0].angular_free, Vec3(0, 1, 0));
  EXPECT_DOUBLE_EQ((*s.bodies[0].inertia)(1, 1), 4.5);
}

TEST(SceneErrors, BodiesAreChecked) {
  TempFolder folder;
  const auto check = [&](const std::vector<std::string>& lines, const std::string& key,
                         const std::string& part) {
    const std::string text = with_bodies(folder, lines);
    try {
      parse_in(folder, text);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, key) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  check({"  - {name: cube, mesh: cube.obj}"}, "bodies.0", "needs 'mass'");
  check({"  - {name: cube, mass: 1}"}, "bodies.0", "needs 'mesh'");
  check({"  - {name: cube, mesh: nothing.obj, mass: 1}"}, "bodies.0.mesh", "does not exist");
  check({"  - {name: cube, mesh: cube.obj, mass: 1, density: 500}"}, "bodies.0.density",
        "either mass or density");
  check({"  - {name: cube, mesh: cube.obj, mass: 1, motion: floating}"}, "bodies.0.motion",
        "dynamic, kinematic");
  check({"  - {name: cube, mesh: cube.obj, mass: 1, free: [z, q]}"}, "bodies.0.free.1",
        "'q' is not a motion");
  check({"  - {name: gate, mesh: cube.obj, motion: kinematic}"}, "bodies.0", "needs a 'script'");
  check({"  - {name: gate, mesh: cube.obj, motion: kinematic, mass: 2,",
         "     script: {keyframes: [[0, 0, 0, 0, 1, 0, 0, 0]]}}"},
        "bodies.0.mass", "moves by its script only");
  check({"  - {name: cube, mesh: cube.obj, mass: 1, script: {keyframes: [[0, 0, 0, 0, 1, 0, 0, 0]]}}"},
        "bodies.0.script", "motion: kinematic");
  check({"  - {name: gate, mesh: cube.obj, motion: kinematic, script: {velocity_table: [[0, 1]]}}"},
        "bodies.0.script.velocity_table.0", "7 numbers");
  check({"  - {name: a, mesh: cube.obj, mass: 1}", "  - {name: a, mesh: cube.obj, mass: 1}"},
        "bodies.1.name", "used twice");
  check({"  - {name: cube, mesh: cube.obj, mass: 1, inertia: [[1, 2, 0], [0, 1, 0], [0, 0, 1]]}"},
        "bodies.0.inertia", "symmetric");
}

TEST(SceneErrors, ImpactRestitutionAboveOneAndOddBodySpacingsAreRefused) {
  expect_error(minimal({}, {"impact: {model: bullet, restitution: 1.2}"}), 7, "impact.restitution",
               {"create energy", "0 to 1"});
  expect_error(minimal({{3, "resolution: {dx: 0.02, body_dx_ratio: 20}"}}), 3,
               "resolution.body_dx_ratio", {"[0.5, 8]"});
}

TEST(SceneErrors, FrontiersAndBlocksNeedOneShape) {
  expect_error(minimal({}, {"frontiers:", "  - {name: a}"}), 8, "frontiers.0",
               {"exactly one of 'mesh'"});
  expect_error(minimal({{6, "  - {box: {min: [0, 0, 0], max: [1, 1, 1]}, mesh: a.obj}"}}), 6,
               "fluid_blocks.0", {"exactly one of 'mesh'"});
  expect_error(minimal({}, {"frontiers:", "  - {box: {min: [0, 0, 0], max: [1, 1, 1]},",
                            "     orientation: {axis: [0, 0, 1]}}"}),
               9, "frontiers.0.orientation", {"'angle'"});
}

TEST(SceneErrors, MeshPathMustExist) {
  TempFolder folder;
  const fs::path file = folder.write(
      "scene.yaml", minimal({}, {"frontiers:", "  - {name: tank, mesh: meshes/missing.obj}"}));
  try {
    load_scene(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, 8) << what;
    EXPECT_EQ(e.where().key, "frontiers.0.mesh") << what;
    EXPECT_NE(what.find(file.string() + ":8"), std::string::npos) << what;
    EXPECT_NE(what.find((folder.path() / "meshes/missing.obj").string()), std::string::npos);
    EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
  }
  const fs::path with_reference =
      folder.write("other.yaml", minimal({}, {"validation: {dx: [0.02], reference: ref.csv}"}));
  EXPECT_THROW(load_scene(with_reference), InputError);
  folder.write("ref.csv", "t\n");
  EXPECT_EQ(load_scene(with_reference).validation->reference, folder.path() / "ref.csv");
}

TEST(SceneErrors, OpenTopIsForBoxesOnly) {
  TempFolder folder;
  folder.write("tank.obj", "v 0 0 0\n");
  const fs::path file = folder.write(
      "scene.yaml", minimal({}, {"frontiers:", "  - {mesh: tank.obj, open_top: true}"}));
  EXPECT_THROW(load_scene(file), InputError);
}

TEST(SceneErrors, Probes) {
  expect_error(
      minimal({}, {"probes:", "  - {name: a, at: [1, 1, 1]}", "  - {name: a, at: [1, 1, 1]}"}), 9,
      "probes.1.name", {"used twice (also on line 8)"});
  expect_error(minimal({}, {"probes:", "  - {at: [1, 1, 1]}"}), 8, "probes.0", {"needs a 'name'"});
  expect_error(minimal({}, {"probes:", "  - {name: p}"}), 8, "probes.0", {"needs 'at'"});
  expect_error(minimal({}, {"probes:", "  - {name: f, quantity: front, at: [1, 1]}"}), 8,
               "probes.0.at", {"remove it"});
  expect_error(minimal({}, {"probes:", "  - {name: h, quantity: free-surface, at: [1]}"}), 8,
               "probes.0.at", {"[x, y]"});
}

TEST(SceneErrors, TwoDimensionalRules) {
  const std::string two_d =
      minimal({{1, "dimensions: 2"}, {6, "  - box: {min: [0, 0], max: [1, 1]}"}});
  EXPECT_NO_THROW(parse(two_d));
  expect_error(two_d + "gravity: [0, -9.81, 0]\n", 7, "gravity", {"x-z plane"});
  expect_error(two_d +
                   "frontiers:\n  - {box: {min: [0, 0], max: [1, 1]},\n"
                   "     orientation: {axis: [0, 0, 1], angle: 10}}\n",
               9, "frontiers.0.orientation", {"about y"});
  expect_error(two_d + "probes:\n  - {name: p, at: [1]}\n", 8, "probes.0.at", {"[x, z]"});
}

TEST(SceneOverrides, ParseOverride) {
  const Override o = parse_override("a.b=1");
  EXPECT_EQ(o.key, "a.b");
  EXPECT_EQ(o.value, "1");
  EXPECT_EQ(parse_override("gravity=[0, 0, -1]").value, "[0, 0, -1]");
  EXPECT_EQ(parse_override("name=a=b").value, "a=b");
  EXPECT_THROW(parse_override("time.end"), InputError);
  EXPECT_THROW(parse_override("=1"), InputError);
}

TEST(SceneOverrides, NestedKeysAndListItems) {
  const std::string text = minimal({}, {"frontiers:", "  - {box: {min: [0, 0, 0], max: [1, 1, 1]}}",
                                        "probes:", "  - {name: a, at: [1, 1, 1]}"});
  const Scene s =
      parse(text, {parse_override("frontiers.0.kind=particles"), parse_override("time.end=0.5"),
                   parse_override("gravity=[0,0,-1]"), parse_override("resolution.h_over_dx=2"),
                   parse_override("output.every=0.02"), parse_override("probes.0.at.2=0.25"),
                   parse_override("fluid_blocks.0.box.max=[2, 2, 2]")});
  EXPECT_EQ(s.frontiers[0].kind, FrontierKind::Particles);
  EXPECT_EQ(s.frontiers[0].where.line, 8);  // the rest of the item still comes from the file
  EXPECT_DOUBLE_EQ(s.time.end, 0.5);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -1));
  EXPECT_DOUBLE_EQ(s.resolution.h_over_dx, 2.0);
  EXPECT_DOUBLE_EQ(s.output.every, 0.02);
  EXPECT_EQ(s.probes[0].at, Vec3(1, 1, 0.25));
  EXPECT_EQ(s.fluid_blocks[0].box->max, Vec3(2, 2, 2));
  // The last override of a key wins.
  EXPECT_DOUBLE_EQ(parse(text, {{"time.end", "0.5"}, {"time.end", "0.7"}}).time.end, 0.7);
}

TEST(SceneOverrides, ErrorsNameTheOption) {
  const std::string text = minimal({{1, "dimensions: 3\ngravity: [0, 0, -9.81]"}},
                                   {"frontiers:", "  - {box: {min: [0, 0, 0], max: [1, 1, 1]}}"});
  const auto check = [&](const Override& o, const std::string& key,
                         const std::vector<std::string>& parts) {
    const InputError e = error_of(text, {o});
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, 0) << what;
    EXPECT_EQ(e.where().key, key) << what;
    EXPECT_NE(what.find("--set " + o.key), std::string::npos) << what;
    EXPECT_EQ(what.find("case/scene.yaml"), std::string::npos) << what;
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
  };
  check({"frontiers.3.kind", "particles"}, "frontiers.3", {"out of range", "0 to 0"});
  check({"time.end", ".nan"}, "time.end", {"finite"});
  check({"time.end", "-1"}, "time.end", {"must be after"});
  check({"frontiers.0.kind", "wall"}, "frontiers.0.kind", {"semi-analytic, particles"});
  check({"fluid.viscosity", "1"}, "fluid.viscosity", {"unknown key 'viscosity'"});
  check({"gravity.x", "1"}, "gravity.x", {"by index"});
  check({"time.end.value", "1"}, "time.end.value", {"single value"});
  check({"gravity", "[0, 0"}, "gravity", {"not valid YAML"});
  check({"bodies.0.mass", "0.1"}, "bodies.0", {"out of range", "no items"});
  check({"probes.0.name", "a"}, "probes.0", {"out of range", "no items"});
  check({"output.every", ""}, "output.every", {"no value"});
  check({"watchdog.min_dt_ratio", "2"}, "watchdog.min_dt_ratio", {"(0, 1)"});
}

}  // namespace
}  // namespace flotsam
