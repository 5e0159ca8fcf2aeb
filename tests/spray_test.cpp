// The watchdog and spray (Simulation::remove_spray): a droplet of a few particles whose density
// leaves the range is taken out and counted; a compressed blob with a full support stops the run.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "case_runner.hpp"
#include "flotsam/io/checkpoint_h5.hpp"

using namespace flotsam::testing_cases;

namespace {

// Still water 0.2 m deep in a 1 m tank, and in the air above it pairs of blocks thrown at each
// other at 60 m/s, three times the sound speed: their density leaves [0.5, 1.5] rho_ref in a few
// steps. `blocks` adds them to the scene's fluid_blocks.
fs::path write_scene(const std::string& name, const std::string& blocks,
                     double end = 0.02) {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << R"(name: )" << name << R"(
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.01, h_over_dx: 1.3}
time: {end: )" << end << R"(, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [1, 1]}}
fluid_blocks:
  - box: {min: [0, 0], max: [1, 0.2]}
)" << blocks << R"(output: {every: 0.01}
)";
  return dir;
}

// Two droplets of two particles each, thrown at each other.
constexpr char kDroplets[] = R"(  - {box: {min: [0.40, 0.6], max: [0.41, 0.62]}, velocity: [60, 0, 0]}
  - {box: {min: [0.44, 0.6], max: [0.45, 0.62]}, velocity: [-60, 0, 0]}
)";

// Runs dir/scene.yaml into dir/out with `extra` options; the exit code, stderr in *err.
int run_scene(const fs::path& dir, const std::string& extra, std::string* err) {
  return run_flotsam("run " + (dir / "scene.yaml").string() + " -o " + (dir / "out").string() +
                         " --quiet" + extra,
                     err);
}

}  // namespace

// Two droplets of two particles each collide: four particles, a fifth of a full support (21 at
// h = 1.3 dx in 2D), so their density says nothing of the flow's compression. They are taken
// out and counted, and the still water below goes on.
TEST(Spray, CollidingDropletsAreTakenOutAndCounted) {
  const fs::path dir = write_scene("spray-droplets", kDroplets);
  std::string err;
  ASSERT_EQ(run_scene(dir, "", &err), 0) << err;
  const std::string summary = read(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"spray_particles_removed\": 4"), std::string::npos) << summary;
  EXPECT_NE(read(dir / "out" / "run.log").find("took out 4 spray particles"), std::string::npos);
}

// A run that took spray out restarts from its checkpoint with the particles still in, and goes
// on counting: its arrays must all have shrunk with the particles taken out.
TEST(Spray, ARunThatTookSprayOutRestartsFromItsCheckpoint) {
  const fs::path dir = write_scene("spray-restart", kDroplets, 0.01);
  const fs::path checkpoint = dir / "out" / "checkpoint.h5";
  std::string err;
  ASSERT_EQ(run_scene(dir, "", &err), 0) << err;
  ASSERT_EQ(flotsam::read_checkpoint(checkpoint).integer("counters")[3], 4);
  ASSERT_EQ(run_scene(dir, " --set time.end=0.02 --restart " + checkpoint.string(), &err), 0)
      << err;
  const flotsam::Checkpoint end = flotsam::read_checkpoint(checkpoint);
  EXPECT_DOUBLE_EQ(end.real("clock")[0], 0.02);
  EXPECT_EQ(end.real("fluid_x").size(), 2000u);  // the still water's 100 x 20
  EXPECT_EQ(end.real("fluid_z").size(), 2000u);
  EXPECT_NE(read(dir / "out" / "summary.json").find("\"spray_particles_removed\": 4"),
            std::string::npos);
}

// Two blocks of 3 x 3 particles collide: 18 particles pressed together hold a full support, and
// their compression is the flow's own: the run stops with the density diagnosis.
TEST(Spray, ACompressedBlobStopsTheRun) {
  const fs::path dir = write_scene("spray-blob", R"(  - {box: {min: [0.40, 0.6], max: [0.43, 0.63]}, velocity: [60, 0, 0]}
  - {box: {min: [0.46, 0.6], max: [0.49, 0.63]}, velocity: [-60, 0, 0]}
)");
  std::string err;
  EXPECT_EQ(run_scene(dir, "", &err), 3);
  EXPECT_NE(err.find("density left the allowed range"), std::string::npos) << err;
}
