// Openings of open frontiers (frontier/openings): where fluid leaves the run over a rim instead
// of stopping it as a particle through a wall.
#include "flotsam/frontier/openings.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "case_runner.hpp"

namespace flotsam::testing_cases {
namespace {

// The flagship's channel (3.5 x 0.5 x 0.5 m, no lid): one opening, the plane z = 0.5 facing up;
// a point has left through it once above that plane and outside the channel's outline.
TEST(Openings, AnOpenChannelMeshOpensUpwardsOverItsRim) {
  Scene scene;
  scene.dimensions = 3;
  FrontierSpec channel;
  channel.name = "channel";
  channel.mesh = kSource / "assets" / "channel-3.5x0.5x0.5-open.obj";
  scene.frontiers.push_back(channel);
  FrontierSpec closed;
  closed.name = "obstacle";
  closed.mesh = kSource / "assets" / "obstacle-0.15x0.15x0.75.obj";
  closed.side = FluidSide::Outside;
  scene.frontiers.push_back(closed);
  std::vector<std::string> notes;
  const std::vector<FrontierOpening> openings = frontier_openings(scene, notes);
  EXPECT_TRUE(notes.empty());
  ASSERT_EQ(openings.size(), 1u);  // the closed obstacle has none
  const FrontierOpening& o = openings[0];
  EXPECT_EQ(o.frontier, 0);
  EXPECT_NEAR(o.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(o.point.z(), 0.5, 1e-12);
  EXPECT_TRUE(o.left_through(Vec3(1.0, 0.52, 0.51)));   // over the side wall's rim
  EXPECT_TRUE(o.left_through(Vec3(3.6, 0.25, 0.6)));    // over the end wall's rim
  EXPECT_FALSE(o.left_through(Vec3(1.0, 0.25, 0.6)));   // above the water: may fall back in
  EXPECT_FALSE(o.left_through(Vec3(1.0, 0.52, 0.45)));  // behind the wall, below the rim: a leak
}

// A channel open at its top and at its downstream end has a rim in two planes: no opening, and
// the set-up says that fluid leaving over it stops the run.
TEST(Openings, ARimInTwoPlanesOpensNothingAndSaysSo) {
  const fs::path dir = fresh_dir("openings-two-planes");
  fs::create_directories(dir);
  // The unit box without its lid (z = 1) and its end (x = 1).
  std::ofstream(dir / "flume.obj")
      << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
         "v 0 1 1\nf 1 4 3\nf 1 3 2\nf 1 2 6\nf 1 6 5\nf 3 4 8\n"
         "f 3 8 7\nf 4 1 5\nf 4 5 8\n";
  Scene scene;
  scene.dimensions = 3;
  FrontierSpec flume;
  flume.name = "flume";
  flume.mesh = dir / "flume.obj";
  scene.frontiers.push_back(flume);
  std::vector<std::string> notes;
  EXPECT_TRUE(frontier_openings(scene, notes).empty());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("frontier 'flume' is open, but its rim is not in one plane"),
            std::string::npos)
      << notes[0];
}

// Water thrown against the far wall of an open tank (2D) runs up over it and leaves: the run
// goes on with the particles still in, and says how many left.
TEST(Openings, FluidThrownOverTheRimLeavesTheRun) {
  const fs::path dir = fresh_dir("openings");
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << "dimensions: 2\n"
                          "gravity: [0, 0, -9.81]\n"
                          "fluid: {density: 1000, sound_speed: 40}\n"
                          "resolution: {dx: 0.01}\n"
                          "time: {end: 0.25}\n"
                          "frontiers:\n"
                          "  - {name: tank, box: {min: [0, 0], max: [0.4, 0.15]}, open_top: true}\n"
                          "fluid_blocks:\n"
                          "  - {box: {min: [0.2, 0], max: [0.4, 0.1]}, velocity: [3, 0, 0]}\n"
                          "output: {every: 0.05}\n";
  std::string err;
  ASSERT_EQ(
      run_flotsam("run " + scene.string() + " -o " + (dir / "out").string() + " --quiet", &err), 0)
      << err;
  const std::string summary = read(dir / "out" / "summary.json");
  const auto at = summary.find("\"fluid_left_through_openings\"");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_GT(std::stod(summary.substr(summary.find(':', at) + 1)), 0.0) << summary;
  EXPECT_NE(read(dir / "out" / "run.log").find("fluid thrown over the rim leaves the run"),
            std::string::npos);
}

}  // namespace
}  // namespace flotsam::testing_cases
