// The shipped cases at coarse resolution, run through the flotsam binary as a user would, and
// scored against their references with the tolerances of DESIGN.md / the case READMEs; plus
// the command line's contracts (exit codes, messages, outputs, determinism).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "case_runner.hpp"
#include "flotsam/io/fields_reader.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/run/validation.hpp"

using namespace flotsam;
using namespace flotsam::testing_cases;

// Still water (DESIGN.md / issue tolerance): the pressure of particles deeper than 2h within
// 3% rms of rho g (H - z) (relative to rho g H) and no particle faster than 0.02 sqrt(g H), at
// the end of the case, with each frontier kind, 2D and 3D (coarse resolutions).
TEST(Cases, HydrostaticStaysStill) {
  struct Run {
    const char* name;
    std::vector<std::string> sets;
  };
  const Run runs[] = {
      {"hydrostatic-2d", {"resolution.dx=0.02"}},
      {"hydrostatic-2d", {"resolution.dx=0.02", "frontiers.0.kind=particles"}},
      {"hydrostatic-3d", {"resolution.dx=0.03"}},
      {"hydrostatic-3d", {"resolution.dx=0.03", "frontiers.0.kind=particles"}},
  };
  int k = 0;
  for (const Run& r : runs) {
    const auto m = run_case(r.name, r.sets, fresh_dir("hydro-" + std::to_string(k++)));
    const std::string what = std::string(r.name) + (r.sets.size() > 1 ? " particles" : " semi-analytic");
    EXPECT_LT(metric(m, "pressure-rms"), 0.03) << what;
    EXPECT_LT(metric(m, "max-speed"), 0.02) << what;
  }
}

// Martin & Moyce's surge front within 15% (rms over T in [0.8, 3.5]) at the coarsest
// validation resolution of each dam-break case.
TEST(Cases, DamBreakFrontFollowsMartinMoyce) {
  const auto m2 = run_case("dam-break-2d", {"resolution.dx=0.0028575"}, fresh_dir("db2"));
  EXPECT_LT(metric(m2, "front-rms"), 0.15);
  const auto m3 = run_case("dam-break-3d", {"resolution.dx=0.005715"}, fresh_dir("db3"));
  EXPECT_LT(metric(m3, "front-rms"), 0.15);
}

TEST(Cases, DamBreakWritesEnoughFramesToFollowTheFront) {
  const fs::path dir = fresh_dir("db2-frames");
  run_case("dam-break-2d", {"resolution.dx=0.0057150", "time.end=0.19"}, dir);
  // 30 or more frames before T = 3.5 (t = 0.189 s).
  int before = 0;
  const int n = count_frames(dir / "fields.h5");
  for (int i = 0; i < n; ++i)
    if (load_frame(dir / "fields.h5", i).time < 3.5 / std::sqrt(2 * 9.81 / 0.05715)) ++before;
  EXPECT_GE(before, 30);
}

TEST(Cli, OutputsFollowTheContracts) {
  const fs::path dir = fresh_dir("contracts");
  run_case("hydrostatic-2d", {"resolution.dx=0.04", "time.end=0.2"}, dir);
  const std::string summary = read(dir / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"semi-analytic-frontiers\""), std::string::npos);
  // A fluid-only scene builds no body, Bullet or contact stage.
  const std::size_t at = summary.find("\"stages\": [");
  ASSERT_NE(at, std::string::npos);
  const std::string stages = summary.substr(at, summary.find(']', at) - at);
  for (const char* word : {"body", "bullet", "impact", "contact"})
    EXPECT_EQ(stages.find(word), std::string::npos) << stages;
  const std::string checker = (kSource.parent_path() / "shared/checks/outputs.py").string();
  if (!fs::exists(checker) || std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
    GTEST_SKIP() << "no outputs.py or h5py";
  EXPECT_EQ(std::system(("/usr/bin/python3 " + checker + " " + dir.string() + " >/dev/null").c_str()), 0);
}

TEST(Cli, BadSceneIsExitCodeTwoWithFileLineAndKey) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << "dimensions: 2\nfluid: {density: 1000, sound_speed: 10,\n"
                                       "  artificial_viscosty: 0.1}\n";
  std::string err;
  EXPECT_EQ(run_flotsam("run " + (dir / "scene.yaml").string() + " -o " + (dir / "out").string(), &err), 2);
  EXPECT_NE(err.find("scene.yaml:3"), std::string::npos) << err;
  EXPECT_NE(err.find("artificial_viscosity"), std::string::npos) << err;
  EXPECT_EQ(run_flotsam("check " + (dir / "missing.yaml").string(), &err), 2);
  EXPECT_EQ(run_flotsam("run", &err), 2);  // no scene given
}

TEST(Cli, CheckListsWhatTheSceneBuilds) {
  const fs::path log = fresh_dir("check-out");
  const std::string cmd = std::string(FLOTSAM_BINARY) + " check " +
                          (kSource / "cases/hydrostatic-2d/scene.yaml").string() + " > " +
                          log.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string out = read(log);
  EXPECT_NE(out.find("fluid particles: 2000"), std::string::npos) << out;
  EXPECT_NE(out.find("semi-analytic-frontiers"), std::string::npos) << out;
  EXPECT_NE(out.find("first dt"), std::string::npos) << out;
}

// A run that blows up stops with exit 3, status "unstable", a diagnosis, and readable files.
TEST(Cli, WatchdogStopsAnUnstableRunCleanly) {
  const fs::path dir = fresh_dir("unstable");
  std::string err;
  // Water thrown at 30 m/s into the floor of a tank with c = 5 m/s: the density leaves range.
  const int code = run_flotsam("run " + (kSource / "cases/hydrostatic-2d/scene.yaml").string() +
                               " -o " + dir.string() +
                               " --quiet --set resolution.dx=0.02 --set fluid.sound_speed=5"
                               " --set fluid_blocks.0.velocity=[0,0,-30] --set time.end=0.5",
                           &err);
  EXPECT_EQ(code, 3) << err;
  const std::string summary = read(dir / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"unstable\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("at t = "), std::string::npos) << summary;
  // It says the pressure, so that an impact's own compression can be told from an instability.
  EXPECT_NE(summary.find("Its pressure c^2 (rho - rho0) is "), std::string::npos) << summary;
  EXPECT_GE(count_frames(dir / "fields.h5"), 1);
  EXPECT_NO_THROW(load_frame(dir / "fields.h5", -1));
}

// summary.json records how far the fluid was compressed. In still water the densest particle is
// the floor's row, at its hydrostatic rho0 (1 + g (H - dx/2) / c^2), and the thinnest the top row;
// the run's first adjustment from the lattice overshoots by a few percent of rho g H (the case
// holds the pressure within 3% rms), so the densest may exceed the floor's value by up to 20%.
TEST(Cli, SummaryRecordsHowFarTheFluidWasCompressed) {
  const fs::path dir = fresh_dir("compression");
  std::string err;
  const int code = run_flotsam("run " + (kSource / "cases/hydrostatic-2d/scene.yaml").string() +
                                   " -o " + dir.string() +
                                   " --quiet --set resolution.dx=0.02 --set time.end=0.5",
                               &err);
  ASSERT_EQ(code, 0) << err;
  const std::string summary = read(dir / "summary.json");
  auto number = [&](const std::string& key) {
    const std::size_t at = summary.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(summary.substr(at + key.size() + 4));
  };
  const double g = 9.81, c = 20.0, depth = 0.4, dx = 0.02;
  const double floor_excess = g * (depth - 0.5 * dx) / (c * c);
  const double densest = number("density_ratio_max"), thinnest = number("density_ratio_min");
  EXPECT_GE(densest - 1.0, floor_excess) << summary;
  EXPECT_LE(densest - 1.0, 1.2 * floor_excess) << summary;
  EXPECT_GE(thinnest, 1.0) << summary;  // still water holds no tension
  EXPECT_LE(thinnest - 1.0, 2.0 * g * dx / (c * c)) << summary;  // the top rows, near the surface
  EXPECT_NE(read(dir / "run.log").find("fluid density within ["), std::string::npos);
}

// The same scene with 1 and 2 threads gives bit-identical particles: every loop gathers into
// its own particle in a fixed order, and the cell sort is stable.
TEST(Cli, ResultsDoNotDependOnTheThreadCount) {
  const fs::path a = fresh_dir("threads-1"), b = fresh_dir("threads-2");
  const std::string scene = (kSource / "cases/dam-break-2d/scene.yaml").string();
  const std::string common = " --quiet --set resolution.dx=0.0057150 --set time.end=0.05";
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + a.string() + " --threads 1" + common), 0);
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + b.string() + " --threads 2" + common), 0);
  const LoadedFrame fa = load_frame(a / "fields.h5", -1), fb = load_frame(b / "fields.h5", -1);
  ASSERT_EQ(fa.position.size(), fb.position.size());
  for (std::size_t i = 0; i < fa.position.size(); ++i) {
    ASSERT_EQ(fa.position[i], fb.position[i]) << i;
    ASSERT_EQ(fa.pressure[i], fb.pressure[i]) << i;
  }
}

// `validate` on hydrostatic-2d: the error falls as dx falls (first two resolutions).
TEST(Cli, ValidateShowsTheErrorFallingWithDx) {
  const fs::path dir = fresh_dir("validate");
  std::string err;
  ASSERT_EQ(run_flotsam("validate " + (kSource / "cases/hydrostatic-2d").string() + " -o " +
                        dir.string() + " --quiet --levels 2",
                    &err),
            0)
      << err;
  std::ifstream csv(dir / "validation.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "case,dx,n_particles,steps,wall_s,metric,error");
  std::vector<double> errors;
  while (std::getline(csv, line))
    if (line.find(",pressure-rms,") != std::string::npos)
      errors.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_LT(errors[1], errors[0]);
}
