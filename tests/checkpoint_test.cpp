// Checkpoints (checkpoint.h5, flotsam run --restart): a run killed with SIGKILL and continued from
// its last checkpoint ends exactly where the uninterrupted run ends, bit for bit (same build);
// and a restored simulation steps exactly as the one it was saved from, bodies, Bullet and held
// impact velocities included.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "case_runner.hpp"
#include "flotsam/run/simulation.hpp"

extern char** environ;

namespace flotsam::testing_cases {
namespace {

// Steps a and b side by side and expects identical states (every fluid and body value).
void expect_same_steps(Simulation& a, Simulation& b, int steps) {
  for (int k = 0; k < steps; ++k) {
    a.step();
    b.step();
  }
  const State& sa = a.state();
  const State& sb = b.state();
  EXPECT_EQ(sa.t, sb.t);
  EXPECT_EQ(sa.steps, sb.steps);
  EXPECT_EQ(sa.fluid.x, sb.fluid.x);
  EXPECT_EQ(sa.fluid.vz, sb.fluid.vz);
  EXPECT_EQ(sa.fluid.rho, sb.fluid.rho);
  ASSERT_EQ(sa.body_kinematics.size(), sb.body_kinematics.size());
  for (std::size_t i = 0; i < sa.body_kinematics.size(); ++i) {
    EXPECT_EQ(sa.body_kinematics[i].centre, sb.body_kinematics[i].centre) << i;
    EXPECT_EQ(sa.body_kinematics[i].rotation, sb.body_kinematics[i].rotation) << i;
    EXPECT_EQ(sa.body_kinematics[i].angular_velocity, sb.body_kinematics[i].angular_velocity) << i;
    EXPECT_EQ(sa.contact_loads[i].force, sb.contact_loads[i].force) << i;
  }
}

void expect_restore_continues_exactly(const fs::path& scene_file, const std::vector<Override>& sets,
                                      int before, int after) {
  const Scene scene = load_scene(scene_file, sets);
  Simulation original(scene);
  for (int k = 0; k < before; ++k) original.step();
  Simulation restored(scene);
  restored.restore(original.snapshot());
  expect_same_steps(original, restored, after);
}

TEST(Checkpoint, RestoredSimulationStepsExactlyAsTheOriginal_FluidAndBody) {
  expect_restore_continues_exactly(kSource / "tests" / "data" / "rising-square-2d.yaml", {}, 30, 30);
}

// Dry cubes in the middle of an impact: the held impact velocity (eq. 16) is part of the state.
TEST(Checkpoint, RestoredSimulationStepsExactlyAsTheOriginal_DuringAnImpact) {
  const fs::path scene = kSource / "cases" / "impact-body-body" / "scene.yaml";
  expect_restore_continues_exactly(scene, {}, 150, 100);
  expect_restore_continues_exactly(scene, {parse_override("impact.model=bullet")}, 50, 100);
}

TEST(Checkpoint, ACheckpointOfAnotherSceneIsRefused) {
  const fs::path dir = fresh_dir("checkpoint-other");
  const std::string square = (kSource / "tests" / "data" / "rising-square-2d.yaml").string();
  ASSERT_EQ(run_flotsam("run " + square + " -o " + dir.string() + " --quiet --set time.end=0.002"), 0);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5"));  // written at the clean stop
  std::string err;
  const std::string other = (kSource / "cases" / "impact-body-wall" / "scene.yaml").string();
  EXPECT_EQ(run_flotsam("run " + other + " -o " + dir.string() + " --quiet --restart " +
                            (dir / "checkpoint.h5").string(),
                        &err),
            2);
  EXPECT_NE(err.find("checkpoint.h5"), std::string::npos) << err;
  EXPECT_NE(err.find("another scene"), std::string::npos) << err;
  EXPECT_EQ(run_flotsam("run " + other + " -o " + dir.string() + " --quiet --restart " +
                            (dir / "missing.h5").string(),
                        &err),
            2);
  EXPECT_NE(err.find("no such checkpoint"), std::string::npos) << err;
}

TEST(Checkpoint, ARunKilledAndRestartedEndsExactlyAsTheUninterruptedOne) {
  const std::string scene = (kSource / "tests" / "data" / "rising-square-2d.yaml").string();
  const std::string sets = " --quiet --threads 1 --set time.end=0.12 --set output.checkpoint_every=0.01"
                           " --set output.fields=true --set output.every=0.02";
  const fs::path whole = fresh_dir("checkpoint-whole"), killed = fresh_dir("checkpoint-killed");
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + whole.string() + sets), 0);

  // The same run, killed with SIGKILL once it has written a checkpoint past t = 0.03 s.
  std::vector<std::string> args = {FLOTSAM_BINARY, "run", scene, "-o", killed.string()};
  std::istringstream extra(sets);
  for (std::string a; extra >> a;) args.push_back(a);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, FLOTSAM_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  bool finished = false;
  for (int tries = 0; tries < 6000; ++tries) {  // up to 10 minutes on a loaded machine
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      finished = true;
      break;
    }
    if (fs::exists(killed / "checkpoint.h5")) {
      try {
        if (read_checkpoint(killed / "checkpoint.h5").real("clock")[0] >= 0.03) break;
      } catch (const InputError&) {  // being renamed into place: look again
      }
    }
  }
  ASSERT_FALSE(finished) << "the run ended before it could be killed";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  std::string err;
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + killed.string() + sets + " --restart " +
                            (killed / "checkpoint.h5").string(),
                        &err),
            0)
      << err;
  EXPECT_EQ(read(killed / "bodies.csv"), read(whole / "bodies.csv"));
  EXPECT_EQ(read(killed / "fields.xdmf"), read(whole / "fields.xdmf"));
  EXPECT_NE(read(killed / "run.log").find("restarted from"), std::string::npos);
}

}  // namespace
}  // namespace flotsam::testing_cases
