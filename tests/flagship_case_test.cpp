// The flagship, cases/dam-break-floating-cube (the paper's Sec. III.B), at its coarsest validation
// level (dx = 0.025 m: the cube is two fluid spacings wide) and up to t = 3.8 s, with each impact
// model, as a user runs it. Asserted, as far as this resolution resolves it: the cube rests on
// the dry floor until the water arrives, starts moving when the paper's account says (between
// 3.0 and 3.4 s, the accuracy of a reading from video) and is carried downstream to obstacle 2's
// row (x > 2.8 m) by 3.8 s; no vertex of it enters a frontier by more than half a body-particle
// spacing; the gate is where its script puts it. Whether it strikes obstacle 2 or slips past it
// is decided by the flow at the cube's scale, which this level does not resolve: the event times
// at dx = 0.0125 m are the validation's (README.md of the case).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "case_runner.hpp"
#include "flotsam/run/body_events.hpp"
#include "flotsam/run/body_metrics.hpp"

namespace flotsam::testing_cases {
namespace {

TEST(FlagshipCase, TheFlowPicksUpTheCubeOnTimeAndCarriesItDownstreamWithEitherImpactModel) {
  for (const std::string model : {"boundary-force", "bullet"}) {
    const fs::path dir = fresh_dir("flagship-" + model);
    const std::vector<std::string> sets{"resolution.dx=0.025", "time.end=3.8",
                                        "impact.model=" + model, "output.fields=false"};
    const std::vector<MetricValue> metrics = run_case("dam-break-floating-cube", sets, dir);
    EXPECT_LE(metric(metrics, "penetration-over-body-dx"), 0.5) << model;
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parse_override(s));
    const Scene scene =
        load_scene(kSource / "cases" / "dam-break-floating-cube" / "scene.yaml", overrides);
    const std::vector<TimedEvent> events = time_body_events(scene, dir);
    ASSERT_FALSE(events.empty());
    ASSERT_TRUE(events[0].run_s) << model << ": the cube never moved";
    EXPECT_GE(*events[0].run_s, 3.0) << model << ": starts moving";
    EXPECT_LE(*events[0].run_s, 3.4) << model << ": starts moving";
    double farthest = 0.0;
    for (const auto& [t, x] : read_body_column(dir / "bodies.csv", "cube", "x")) {
      if (t < 3.0) EXPECT_NEAR(x, 2.532, 1e-3) << model << " at t = " << t;
      farthest = std::max(farthest, x);
    }
    EXPECT_GT(farthest, 2.8) << model;
    const auto gate = read_body_column(dir / "bodies.csv", "gate", "z");
    ASSERT_FALSE(gate.empty());
    EXPECT_NEAR(gate.back().second, 0.2 + 0.11 * (gate.back().first - 2.0), 1e-6) << model;
  }
}

// The case's start_ensemble.py, as its README runs it, at the coarsest level and only to 3.45 s:
// each start y is the cube's first position in its run, and each run picks the cube up inside the
// account's window (3.0-3.4 s), the one event this short run reaches whatever the start.
TEST(FlagshipCase, TheStartEnsembleRunsEachStartAndCollatesItsEvents) {
  if (std::system("/usr/bin/python3 -c '' 2>/dev/null") != 0) GTEST_SKIP() << "no python3";
  const fs::path dir = fresh_dir("flagship-ensemble");
  fs::create_directories(dir);
  const fs::path script = kSource / "cases" / "dam-break-floating-cube" / "start_ensemble.py";
  const std::string command = "/usr/bin/python3 " + script.string() + " --flotsam " +
                              FLOTSAM_BINARY + " -o " + dir.string() +
                              " --y 0.309 0.311 --models bullet --set resolution.dx=0.025"
                              " --set time.end=3.45 --set output.fields=false > " +
                              (dir / "ensemble.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << (dir / "ensemble.log").string();
  for (const double y : {0.309, 0.311}) {
    char run[32];
    std::snprintf(run, sizeof run, "bullet-y%.4f", y);
    const auto ys = read_body_column(dir / run / "bodies.csv", "cube", "y");
    ASSERT_FALSE(ys.empty()) << run;
    EXPECT_NEAR(ys.front().second, y, 1e-9) << run;
  }
  std::ifstream in(dir / "ensemble.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "model,y,event,reference_s,run_s,error_s");
  int starts = 0, rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.rfind("bullet,", 0) != 0 || line.find(",starts-moving,") == std::string::npos)
      continue;
    const double t = std::stod(line.substr(line.rfind(',', line.rfind(',') - 1) + 1));
    EXPECT_GE(t, 3.0) << line;
    EXPECT_LE(t, 3.4) << line;
    ++starts;
  }
  EXPECT_EQ(starts, 2);
  EXPECT_EQ(rows, 10);  // two runs, the scene's five events each
}

}  // namespace
}  // namespace flotsam::testing_cases
