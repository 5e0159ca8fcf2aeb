// Bad input through the real command line (DESIGN.md "Contracts: Command line"): each case
// writes a scene, and the files it names, into a fresh folder, runs `flotsam run` and
// `flotsam check` on it, and expects exit code 2 and ONE line on stderr naming the file, the
// line or the object at fault and saying what to do. Every case fails at parsing or set-up, so
// the whole suite takes seconds. The base scene itself must pass `check` (GoodScene below), so
// each case fails for its own reason.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = FLOTSAM_SOURCE_DIR;

// The base scene, one entry per line, so that a case can replace a line and know its number:
// 4 resolution, 5 time, 7 the tank, 9 the fluid block; bodies go on lines 10 and 11. The tank
// has particle walls: semi-analytic ones cost most of a second of set-up, every time.
const std::vector<std::string> kBase = {
    "dimensions: 3",
    "gravity: [0, 0, -9.81]",
    "fluid: {density: 1000, sound_speed: 20}",
    "resolution: {dx: 0.04}",
    "time: {end: 0.01, cfl: 0.1}",
    "frontiers:",
    "  - {name: tank, box: {min: [0, 0, 0], max: [0.4, 0.4, 0.4]}, kind: particles}",
    "fluid_blocks:",
    "  - box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}",
};

// kBase with lines replaced (1-based line -> text) and lines appended after it.
std::string base(const std::map<int, std::string>& replaced = {},
                 const std::vector<std::string>& appended = {}) {
  std::string text;
  for (std::size_t i = 0; i < kBase.size(); ++i) {
    const auto it = replaced.find(static_cast<int>(i) + 1);
    text += (it == replaced.end() ? kBase[i] : it->second) + "\n";
  }
  for (const std::string& line : appended) text += line + "\n";
  return text;
}

// The base scene with bodies (lines 10 on); a body line is "  - {name: ..., ...}".
std::string with_bodies(const std::vector<std::string>& body_lines) {
  std::vector<std::string> lines{"bodies:"};
  lines.insert(lines.end(), body_lines.begin(), body_lines.end());
  return base({}, lines);
}

std::string body(const std::string& name, const std::string& keys) {
  return "  - {name: " + name + ", " + keys + "}";
}

struct BadInput {
  std::string name;                   // the test's name; the scene file is <name>.yaml
  std::string scene;                  // its text
  std::vector<std::string> expected;  // what the message must contain
  std::string options = "";           // more command-line options (--set ...)
  std::string scene_path = "";        // instead of <name>.yaml (a missing file, a folder)
  bool names_the_scene = true;        // false where the fault is in an option, not the file
};

// GoogleTest names a failing case by this rather than by its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

// A folder with the files the cases name: a closed cube, an open box, PLY files that make assimp
// read forever, abort or crash, random bytes as .obj and .stl, a folder and a FIFO with mesh
// names.
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("flotsam-bad-input-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_ / "folder.obj");
    fs::copy_file(kSource / "assets/cube-0.05.obj", path_ / "cube.obj");
    fs::copy_file(kSource / "tests/data/open-box.obj", path_ / "open-box.obj");
    fs::copy_file(kSource / "tests/data/ply-read-forever-by-assimp.ply", path_ / "loops.ply");
    fs::copy_file(kSource / "tests/data/ply-that-aborts-assimp.ply", path_ / "aborts.ply");
    fs::copy_file(kSource / "tests/data/ply-that-crashes-assimp.ply", path_ / "crashes.ply");
    std::mt19937 bytes(7);
    std::string noise(4096, '\0');
    for (char& c : noise) c = static_cast<char>(bytes() & 0xff);
    std::ofstream(path_ / "random.obj", std::ios::binary) << noise;
    std::ofstream(path_ / "random.stl", std::ios::binary) << noise;
    ::mkfifo((path_ / "fifo.obj").c_str(), 0644);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(path_ / file) << text;
    return path_ / file;
  }

 private:
  fs::path path_;
};

struct Outcome {
  int code = -1;  // the exit code; -1 when killed by a signal
  std::string err;
};

// Runs flotsam in `folder` (so relative scene paths are short, as a user types them).
Outcome run_flotsam(const Folder& folder, const std::string& args) {
  const fs::path err = folder.path() / "stderr.txt";
  const std::string cmd = "cd " + folder.path().string() + " && " + FLOTSAM_BINARY + " " + args +
                          " > /dev/null 2> " + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// Exit code 2 and one line "flotsam: ..." holding every expected part.
void expect_refused(const Outcome& o, const std::vector<std::string>& expected,
                    const std::string& command) {
  SCOPED_TRACE(command);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_EQ(o.err.rfind("flotsam: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "not one line:\n" << o.err;
  for (const std::string& part : expected)
    EXPECT_NE(o.err.find(part), std::string::npos) << "no '" << part << "' in: " << o.err;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, IsExitCodeTwoWithOneClearMessage) {
  const BadInput& c = GetParam();
  Folder folder(c.name);
  std::string scene = c.scene_path;
  if (scene.empty()) scene = folder.write(c.name + ".yaml", c.scene).filename().string();
  std::vector<std::string> expected = c.expected;
  if (c.names_the_scene) expected.push_back(scene);  // the file at fault, as the user wrote it
  const Outcome run = run_flotsam(folder, "run " + scene + " -o out --quiet " + c.options);
  RecordProperty("message", run.err);  // --gtest_output=xml lists every message
  expect_refused(run, expected, "run");
  expect_refused(run_flotsam(folder, "check " + scene + " " + c.options), expected, "check");
}

const std::string kCube = "mesh: cube.obj, mass: 0.1, position: [0.3, 0.3, 0.3]";
const std::string kSemiAnalyticTank =
    "  - {name: tank, box: {min: [0, 0, 0], max: [0.4, 0.4, 0.4]}}";

// Scene structure and syntax.
INSTANTIATE_TEST_SUITE_P(
    Structure, BadInputTest,
    ::testing::Values(
        BadInput{"EmptyFile", "", {"the scene is empty", "dimensions"}},
        BadInput{"OnlyComments", "# nothing yet\n", {"the scene is empty"}},
        BadInput{"AList", "- dimensions: 3\n- fluid: {}\n", {":1", "must be a mapping"}},
        BadInput{"AScalar", "hello\n", {":1", "must be a mapping"}},
        BadInput{"YamlSyntaxError",
                 base({{3, "fluid: {density: 1000, sound_speed: 20"}}),
                 {":4", "YAML syntax error"}},
        // Found by fuzz/scene_fuzz: yaml-cpp 0.7 loops on a stray ',' until memory runs out.
        BadInput{"StrayComma", ",\n", {":1:1", "YAML syntax error", "','"}},
        BadInput{"StrayCommaBeforeAScene", ",\n" + base(), {":1:1", "YAML syntax error"}},
        BadInput{"TwoDocuments", base({}, {"---", "dimensions: 2"}), {":10", "remove the '---'"}},
        BadInput{"TabIndentation", base({}, {"bodies:", "\t- {name: a}"}), {"YAML syntax error"}},
        BadInput{"UnknownTopLevelKey",
                 base({}, {"gravty: [0, 0, -9.81]"}),
                 {":10:1", "(gravty)", "did you mean 'gravity'?"}},
        BadInput{"UnknownNestedKey",
                 base({{4, "resolution: {dx: 0.04, h_over_d: 1.3}"}}),
                 {":4", "(resolution.h_over_d)", "did you mean 'h_over_dx'?"}},
        BadInput{"MissingSceneFile", "", {"scene file not found"}, "", "missing.yaml"},
        BadInput{"ScenePathIsAFolder",
                 "",
                 {"this is a folder", "folder.obj/scene.yaml"},
                 "",
                 "folder.obj"}),
    [](const auto& info) { return info.param.name; });

// Numbers out of range, NaN and infinity.
INSTANTIATE_TEST_SUITE_P(
    Numbers, BadInputTest,
    ::testing::Values(
        BadInput{"ZeroDx", base({{4, "resolution: {dx: 0}"}}), {":4", "(resolution.dx)", "> 0"}},
        BadInput{"NegativeDx",
                 base({{4, "resolution: {dx: -0.04}"}}),
                 {":4", "(resolution.dx)", "not -0.04"}},
        BadInput{"OneDimension", base({{1, "dimensions: 1"}}), {":1", "2 (the x-z plane) or 3"}},
        BadInput{"FourDimensions", base({{1, "dimensions: 4"}}), {":1", "or 3, not 4"}},
        BadInput{"NanDx",
                 base({{4, "resolution: {dx: .nan}"}}),
                 {":4", "(resolution.dx)", "finite number"}},
        BadInput{"InfiniteGravity",
                 base({{2, "gravity: [0, 0, -.inf]"}}),
                 {":2", "(gravity.2)", "finite number"}},
        BadInput{"NanBlockCorner",
                 base({{9, "  - box: {min: [0, .nan, 0], max: [0.2, 0.2, 0.2]}"}}),
                 {":9", "(fluid_blocks.0.box.min.1)", "finite number"}},
        BadInput{"InfiniteBodyPosition",
                 with_bodies({body("cube", "mesh: cube.obj, mass: 0.1, position: [.inf, 0, 0]")}),
                 {":11", "(bodies.0.position.0)", "finite number"}},
        BadInput{"NanFluidDensity",
                 base({{3, "fluid: {density: .NaN, sound_speed: 20}"}}),
                 {":3", "(fluid.density)", "finite number"}},
        BadInput{"MirrorFillWithoutTheMirroredFlow",
                 base({{3, "fluid: {density: 1000, sound_speed: 20, body_continuity: own-velocity, "
                           "body_mirror_fill: true}"}}),
                 {":3", "(fluid.body_mirror_fill)", "needs body_continuity"}},
        BadInput{"MirrorFillWithTheBodyVelocity",
                 base({{3, "fluid: {density: 1000, sound_speed: 20, "
                           "body_continuity: body-velocity, body_mirror_fill: true}"}}),
                 {":3", "(fluid.body_mirror_fill)", "needs body_continuity", "not body-velocity"}},
        BadInput{
            "InfiniteBodyDensity",
            with_bodies({body("cube", "mesh: cube.obj, density: .inf, position: [0.3, 0.3, 0.3]")}),
            {":11", "(bodies.0.density)", "finite number"}},
        BadInput{"NanEndTime", base({{5, "time: {end: .nan}"}}), {":5", "(time.end)", "finite"}},
        BadInput{
            "InfiniteEndTime", base({{5, "time: {end: .inf}"}}), {":5", "(time.end)", "finite"}},
        BadInput{
            "NanCfl", base({{5, "time: {end: 0.01, cfl: .nan}"}}), {":5", "(time.cfl)", "finite"}},
        BadInput{"ZeroCfl",
                 base({{5, "time: {end: 0.01, cfl: 0}"}}),
                 {":5", "(time.cfl)", "(0, 1], not 0"}},
        BadInput{"NegativeCfl",
                 base({{5, "time: {end: 0.01, cfl: -0.1}"}}),
                 {"(time.cfl)", "(0, 1], not -0.1"}},
        BadInput{"CflTen", base({{5, "time: {end: 0.01, cfl: 10}"}}), {"(time.cfl)", "not 10"}},
        BadInput{
            "CflMillion", base({{5, "time: {end: 0.01, cfl: 1e6}"}}), {"(time.cfl)", "not 1e+06"}},
        BadInput{"NegativeSettle",
                 base({{5, "time: {end: 0.01, settle: -0.5}"}}),
                 {":5", "(time.settle)", "0 or more, not -0.5"}},
        BadInput{"NanSettle",
                 base({{5, "time: {end: 0.01, settle: .nan}"}}),
                 {":5", "(time.settle)", "finite"}},
        BadInput{"NegativeEndTime",
                 base({{5, "time: {end: -1}"}}),
                 {":5", "(time.end)", "must be after time.start"}},
        BadInput{"EndBeforeStart",
                 base({{5, "time: {start: 1, end: 0.5}"}}),
                 {"(time.end)", "(0.5) must be after time.start (1)"}},
        BadInput{"ZeroSoundSpeed",
                 base({{3, "fluid: {density: 1000, sound_speed: 0}"}}),
                 {":3", "(fluid.sound_speed)", "> 0"}},
        BadInput{"NegativeDensity",
                 base({{3, "fluid: {density: -1000, sound_speed: 20}"}}),
                 {":3", "(fluid.density)", "not -1000"}},
        BadInput{"ZeroBodyMass",
                 with_bodies({body("cube", "mesh: cube.obj, mass: 0, position: [0.3, 0.3, 0.3]")}),
                 {":11", "(bodies.0.mass)", "> 0"}},
        BadInput{"NegativeBodyMass",
                 with_bodies({body("cube", "mesh: cube.obj, mass: -1, position: [0.3, 0.3, 0.3]")}),
                 {"(bodies.0.mass)", "not -1"}},
        BadInput{
            "ZeroBodyDensity",
            with_bodies({body("cube", "mesh: cube.obj, density: 0, position: [0.3, 0.3, 0.3]")}),
            {"(bodies.0.density)", "> 0"}},
        BadInput{
            "NegativeBodyDensity",
            with_bodies({body("cube", "mesh: cube.obj, density: -500, position: [0.3, 0.3, 0.3]")}),
            {"(bodies.0.density)", "not -500"}},
        BadInput{
            "NanOverride", base(), {"--set time.end", "finite"}, "--set time.end=.nan", "", false}),
    [](const auto& info) { return info.param.name; });

// Mesh files.
INSTANTIATE_TEST_SUITE_P(
    Meshes, BadInputTest,
    ::testing::Values(
        BadInput{"MissingMesh",
                 with_bodies({body("cube", "mesh: nothing.obj, mass: 0.1")}),
                 {":11", "(bodies.0.mesh)", "nothing.obj", "does not exist"}},
        BadInput{"MeshIsAFolder",
                 with_bodies({body("cube", "mesh: folder.obj, mass: 0.1")}),
                 {"(bodies.0.mesh)", "folder.obj' is a folder"}},
        BadInput{"MeshIsAFifo",
                 with_bodies({body("cube", "mesh: fifo.obj, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "fifo.obj", "not a regular file"}},
        BadInput{"RandomBytesObj",
                 with_bodies({body("cube", "mesh: random.obj, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "random.obj", "could not be read", "OBJ, STL"}},
        BadInput{"RandomBytesStl",
                 with_bodies({body("cube", "mesh: random.stl, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "random.stl", "could not be read"}},
        BadInput{"RandomBytesFrontier",
                 base({{7, "  - {name: tank, mesh: random.obj}"}}),
                 {":7", "(frontiers.0)", "frontier 'tank'", "random.obj", "could not be read"}},
        // Found by fuzz/mesh_fuzz: assimp 5.2 re-reads the first file without end and reads
        // past a buffer on the second; our header check stops both before assimp sees them.
        BadInput{"PlyThatAssimpReadsForever",
                 with_bodies({body("cube", "mesh: loops.ply, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "loops.ply", "not a valid PLY file: line 4"}},
        BadInput{"PlyThatCrashesAssimp",
                 with_bodies({body("cube", "mesh: crashes.ply, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "crashes.ply", "not a valid PLY file: line 4"}},
        // Found by fuzz/mesh_fuzz: Debian's assimp 5.2 aborts on a failed internal check.
        BadInput{"PlyThatAbortsAssimp",
                 with_bodies({body("cube", "mesh: aborts.ply, mass: 0.1")}),
                 {"(bodies.0)", "body 'cube'", "aborts.ply", "assimp's internal check"}},
        BadInput{"OpenBodyMesh",
                 with_bodies({body("lid", "mesh: open-box.obj, mass: 0.1, scale: 0.05")}),
                 {"(bodies.0)", "body 'lid'", "open-box.obj", "not closed: 4 open edges"}}),
    [](const auto& info) { return info.param.name; });

// Set-up: where things are, and sizes that do not fit.
INSTANTIATE_TEST_SUITE_P(
    Setup, BadInputTest,
    ::testing::Values(
        BadInput{
            "BodyThroughTheTankWall",
            with_bodies({body("cube", "mesh: cube.obj, mass: 0.1, position: [0.39, 0.2, 0.2]")}),
            {":11", "(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        BadInput{
            "BodyOutsideTheTank",
            with_bodies({body("cube", "mesh: cube.obj, mass: 0.1, position: [0.8, 0.2, 0.2]")}),
            {"(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        BadInput{"BodyInsideAnotherBody",
                 with_bodies({body("a", kCube), body("b",
                                                     "mesh: cube.obj, mass: 0.1, "
                                                     "position: [0.32, 0.3, 0.3]")}),
                 {"(bodies.0)", "body 'a' starts inside body 'b'"}},
        BadInput{
            "FluidBlockOutsideTheTank",
            base({{7, kSemiAnalyticTank}, {9, "  - box: {min: [1, 1, 1], max: [1.2, 1.2, 1.2]}"}}),
            {":9", "(fluid_blocks.0)", "holds no particle", "inside the frontiers"}},
        BadInput{"FluidBlockOutsideTheDomain",
                 base({{7, kSemiAnalyticTank}}, {"domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}"}),
                 {":9", "(fluid_blocks.0)", "reaches outside the domain", "enlarge 'domain'"}},
        BadInput{"DxFarTooSmall",
                 base({{4, "resolution: {dx: 1e-5}"}}),
                 {"(resolution.dx)", "neighbour grid", "raise resolution.dx"}},
        BadInput{"DomainFarTooLarge",
                 base({}, {"domain: {min: [-1e6, -1e6, -1e6], max: [1e6, 1e6, 1e6]}"}),
                 {"(resolution.dx)", "neighbour grid", "'domain'"}},
        BadInput{"StartTimeBeyondTheClock",
                 base({{5, "time: {start: 1e299, end: 1e300}"}}, {"output: {every: 1e293}"}),
                 {"(time.start)", "precision of the clock", "nearer 0"}},
        BadInput{
            "VelocityThatStopsTheClock",
            base({{9,
                   "  - {box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}, velocity: [1e300, 0, 0]}"}}),
            {"first time step is 0 s", "initial velocity"}},
        BadInput{"OutputIntervalFarTooSmall",
                 base({}, {"output: {every: 1e-300}"}),
                 {":10", "(output.every)", "outputs over the run", "give at least 1e-10 s"}},
        BadInput{
            "BodyMassOverflows",
            with_bodies({body("cube", "mesh: cube.obj, mass: 1e308, position: [0.3, 0.3, 0.3]")}),
            {":11", "(bodies.0)", "body 'cube'", "not a finite number"}},
        BadInput{"BodyScaledToNothing",
                 with_bodies({body("cube",
                                   "mesh: cube.obj, mass: 0.1, scale: 1e-300, "
                                   "position: [0.3, 0.3, 0.3]")}),
                 {":11", "(bodies.0)", "body 'cube'", "no volume"}}),
    [](const auto& info) { return info.param.name; });

// Impacts, the body continuity and checkpoints: the keys that came with the impact models and
// restarts, and bodies overlapping frontiers on the code paths those models add (Bullet's contacts,
// the paper's boundary force, dry scenes with no fluid at all).
const std::string kBodyThroughTheWall =
    body("cube", "mesh: cube.obj, mass: 0.1, position: [0.39, 0.2, 0.2]");

INSTANTIATE_TEST_SUITE_P(
    ImpactsAndCheckpoints, BadInputTest,
    ::testing::Values(
        BadInput{
            "RestitutionAboveOne",
            base({}, {"impact: {model: bullet, restitution: 1.5}"}),
            {":10", "(impact.restitution)", "above 1 makes impacts create energy", "give 0 to 1"}},
        BadInput{"NegativeRestitution",
                 base({}, {"impact: {model: bullet, restitution: -0.1}"}),
                 {":10", "(impact.restitution)", "must be >= 0, not -0.1"}},
        BadInput{"NanRestitution",
                 base({}, {"impact: {model: bullet, restitution: .nan}"}),
                 {":10", "(impact.restitution)", "finite number"}},
        BadInput{"NegativeFriction",
                 base({}, {"impact: {model: bullet, friction: -1}"}),
                 {":10", "(impact.friction)", "must be >= 0, not -1"}},
        BadInput{
            "UnknownImpactModel",
            base({}, {"impact: {model: rigid}"}),
            {":10", "(impact.model)", "unknown model 'rigid'", "none, boundary-force, bullet"}},
        BadInput{"UnknownImpactKey",
                 base({}, {"impact: {model: bullet, restitusion: 0.5}"}),
                 {":10", "(impact.restitusion)", "did you mean 'restitution'?"}},
        BadInput{"UnknownBodyContinuity",
                 base({{3, "fluid: {density: 1000, sound_speed: 20, body_continuity: mirror}"}}),
                 {":3", "(fluid.body_continuity)", "'mirror'",
                  "mirrored-flow, mirrored-flow-shepard, own-velocity, body-velocity"}},
        BadInput{"UnknownBodyPressureGradient",
                 base({{3, "fluid: {density: 1000, sound_speed: 20, "
                           "body_pressure_gradient: antisymmetric}"}}),
                 {":3", "(fluid.body_pressure_gradient)", "'antisymmetric'",
                  "difference, symmetric"}},
        BadInput{"WedgeTheoryHeelAsLargeAsItsDeadrise",
                 base({}, {"validation: {dx: [0.02], wedge: {deadrise: 10, heel: 10, "
                           "half_breadth: 0.3}}"}),
                 {":10", "(validation.wedge.heel)", "smaller than the deadrise"}},
        BadInput{"WedgeTheoryWithoutItsBreadth",
                 base({}, {"validation: {dx: [0.02], wedge: {deadrise: 20}}"}),
                 {":10", "(validation.wedge)", "half_breadth"}},
        BadInput{"NegativeCheckpointInterval",
                 base({}, {"output: {checkpoint_every: -1}"}),
                 {":10", "(output.checkpoint_every)", "must be >= 0, not -1"}},
        // Counting checkpoint times of 1e-300 s once never ended, as frames did.
        BadInput{
            "CheckpointIntervalFarTooSmall",
            base({}, {"output: {checkpoint_every: 1e-300}"}),
            {":10", "(output.checkpoint_every)", "outputs over the run", "give at least 1e-10 s"}},
        BadInput{"BodyThroughTheWallWithBulletContacts",
                 with_bodies({kBodyThroughTheWall, "impact: {model: bullet}"}),
                 {":11", "(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        BadInput{"BodyThroughTheWallWithBoundaryForce",
                 with_bodies({kBodyThroughTheWall, "impact: {model: boundary-force}"}),
                 {":11", "(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        BadInput{"BodyThroughASemiAnalyticWall",
                 base({{7, kSemiAnalyticTank}}, {"bodies:", kBodyThroughTheWall}),
                 {":11", "(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        // Dry scenes (bodies and frontiers, no fluid block): lines 8 and 9 hold the bodies.
        BadInput{"DryBodyThroughTheTankWall",
                 base({{8, "bodies:"}, {9, kBodyThroughTheWall}}, {"impact: {model: bullet}"}),
                 {":9", "(bodies.0)", "body 'cube' starts inside frontier 'tank'"}},
        BadInput{
            "DrySceneSettles",
            base({{5, "time: {end: 0.01, settle: 0.5}"}, {8, "bodies:"}, {9, body("a", kCube)}},
                 {"impact: {model: bullet}"}),
            {":5", "(time.settle)", "no fluid to settle; remove time.settle"}},
        BadInput{"DryBodiesInsideEachOther",
                 base({{8, "bodies:"}, {9, body("a", kCube)}},
                      {body("b", "mesh: cube.obj, mass: 0.1, position: [0.32, 0.3, 0.3]"),
                       "impact: {model: boundary-force}"}),
                 {":9", "(bodies.0)", "body 'a' starts inside body 'b'"}},
        BadInput{"DrySceneWithoutFrontiers",
                 "dimensions: 3\nfluid: {density: 1000, sound_speed: 20}\n"
                 "resolution: {dx: 0.04}\ntime: {end: 0.01}\nbodies:\n" +
                     body("cube", kCube) + "\n",
                 {"(domain)", "nothing bounds the fluid or the bodies", "add a frontier"}},
        BadInput{"NoFluidBlockAndNoBody",
                 base({{8, ""}, {9, ""}}),
                 {"(fluid_blocks)", "at least one fluid block or one body"}}),
    [](const auto& info) { return info.param.name; });

// The base scene, with and without a body, is good: the cases above fail for their own reason.
TEST(BadInput, GoodSceneChecks) {
  Folder folder("GoodScene");
  folder.write("good.yaml", base());
  folder.write("good-body.yaml", with_bodies({body("cube", kCube)}));
  for (const char* scene : {"good.yaml", "good-body.yaml"}) {
    const Outcome o = run_flotsam(folder, std::string("check ") + scene);
    EXPECT_EQ(o.code, 0) << scene << ": " << o.err;
  }
}

// A block reaching past a semi-analytic tank wall keeps only the water inside: farther than 2h
// from the wall, where the wall terms no longer tell the side, particles were once kept outside
// (275 instead of 250 here) and fell out of the domain at the first step.
TEST(BadInput, BlockPastTheTankKeepsOnlyTheWaterInside) {
  Folder folder("BlockPastTheTank");
  folder.write("scene.yaml", base({{7, kSemiAnalyticTank},
                                   {9, "  - box: {min: [0, 0, 0], max: [0.6, 0.2, 0.2]}"}}));
  const fs::path out = folder.path() / "check.txt";
  ASSERT_EQ(std::system(("cd " + folder.path().string() + " && " + FLOTSAM_BINARY +
                         " check scene.yaml > " + out.string())
                            .c_str()),
            0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("fluid particles: 250\n"), std::string::npos) << text.str();
}

// A mesh the user may not read. Root reads any file, so this needs another user.
TEST(BadInput, UnreadableMesh) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  Folder folder("UnreadableMesh");
  folder.write("scene.yaml", with_bodies({body("cube",
                                               "mesh: locked.obj, mass: 0.1, "
                                               "position: [0.3, 0.3, 0.3]")}));
  fs::copy_file(kSource / "assets/cube-0.05.obj", folder.path() / "locked.obj");
  fs::permissions(folder.path() / "locked.obj", fs::perms::none);
  expect_refused(run_flotsam(folder, "check scene.yaml"),
                 {"scene.yaml:11", "body 'cube'", "locked.obj", "cannot be read"}, "check");
}

// --restart names a checkpoint of this scene: a missing file, a folder, a file that is not HDF5,
// an HDF5 file that is not a checkpoint, and checkpoints of another scene or resolution are each
// one line naming the option and the file. (run only: check has no --restart.)
TEST(BadInput, BadRestartsAreOneLine) {
  Folder folder("BadRestarts");
  folder.write("scene.yaml", base());
  folder.write("other.yaml", with_bodies({body("cube", kCube)}));
  const Outcome first = run_flotsam(folder, "run scene.yaml -o out --quiet");
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_TRUE(fs::exists(folder.path() / "out" / "checkpoint.h5"));
  const std::string run = "run scene.yaml -o again --quiet --restart ";
  const std::string give = "give the checkpoint.h5 of an earlier run's output directory";
  expect_refused(run_flotsam(folder, run + "missing.h5"),
                 {"--restart missing.h5", "no such checkpoint", give}, "missing");
  expect_refused(run_flotsam(folder, run + "out"), {"--restart out:", "no such checkpoint"},
                 "a folder");
  expect_refused(run_flotsam(folder, run + "cube.obj"),
                 {"--restart cube.obj", "unreadable checkpoint", "not an HDF5 file", give},
                 "not HDF5");
  expect_refused(run_flotsam(folder, run + "out/fields.h5"),
                 {"--restart out/fields.h5", "not a flotsam checkpoint", give}, "fields.h5");
  const std::string foreign[] = {"another scene or resolution",
                                 "restart with the scene and --set options that wrote it"};
  expect_refused(run_flotsam(folder, "run other.yaml -o again --quiet --restart out/checkpoint.h5"),
                 {"--restart out/checkpoint.h5", foreign[0], foreign[1]}, "another scene");
  expect_refused(run_flotsam(folder, run + "out/checkpoint.h5 --set resolution.dx=0.03"),
                 {"--restart out/checkpoint.h5", "'fluid_x' holds 125 values", "needs 216",
                  foreign[0], foreign[1]},
                 "another resolution");
}

// Command-line options are input too.
TEST(BadInput, BadOptionsAreOneLine) {
  Folder folder("BadOptions");
  folder.write("scene.yaml", base());
  expect_refused(run_flotsam(folder, "run scene.yaml -o out --threads -1"), {"--threads"}, "run");
  expect_refused(run_flotsam(folder, "run scene.yaml -o out --threads many"), {"--threads"}, "run");
  expect_refused(run_flotsam(folder, "run"), {"scene"}, "run");
  expect_refused(run_flotsam(folder, "check scene.yaml --set time.end"), {"KEY=VALUE"}, "check");
  // -o naming a file, or a folder under one: nothing can be written there.
  folder.write("taken", "");
  expect_refused(run_flotsam(folder, "run scene.yaml -o taken --quiet"),
                 {"-o taken", "output folder cannot be made"}, "run");
  expect_refused(run_flotsam(folder, "run scene.yaml -o taken/out --quiet"),
                 {"-o taken/out", "output folder cannot be made"}, "run");
}

}  // namespace
