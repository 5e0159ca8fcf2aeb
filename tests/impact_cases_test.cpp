// The dry impact cases (cases/impact-*) through `flotsam compare-impact`, as a user runs them:
// both impact models must give the paper's elastic, frictionless impacts (issue criteria, from
// the models' design: restitution 1 within 0.05, no body closer to the floor than half a side
// minus half a body-particle spacing, head-on momentum within 1% and energy within 5%).
#include <gtest/gtest.h>

#include <map>

#include "case_runner.hpp"
#include "flotsam/run/body_metrics.hpp"
#include "flotsam/run/series.hpp"

namespace flotsam::testing_cases {
namespace {

// impact_compare.csv as model -> metric -> value.
std::map<std::string, std::map<std::string, double>> compare(const std::string& scene,
                                                              const std::string& name) {
  const fs::path dir = fresh_dir(name);
  std::string err;
  EXPECT_EQ(run_flotsam("compare-impact " + (kSource / "cases" / scene).string() + " -o " +
                            dir.string() + " --quiet",
                        &err),
            0)
      << err;
  std::map<std::string, std::map<std::string, double>> out;
  std::istringstream in(read(dir / "impact_compare.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "model,metric,value");
  while (std::getline(in, line)) {
    const std::vector<std::string> c = csv_cells(line);
    if (c.size() == 3) out[c[0]][c[1]] = std::stod(c[2]);
  }
  EXPECT_TRUE(fs::exists(dir / "boundary-force" / "bodies.csv"));
  EXPECT_TRUE(fs::exists(dir / "bullet" / "bodies.csv"));
  return out;
}

void expect_elastic_wall_impact(const std::map<std::string, std::map<std::string, double>>& r) {
  ASSERT_EQ(r.size(), 2u);
  for (const auto& [model, m] : r) {
    EXPECT_EQ(m.at("impacts"), 1.0) << model;
    EXPECT_NEAR(m.at("impact1_cube_restitution"), 1.0, 0.05) << model;
    EXPECT_LE(m.at("largest_penetration_over_body_dx"), 0.5) << model;
    EXPECT_EQ(m.at("status_ok"), 1.0) << model;
  }
}

TEST(ImpactCases, CubeOnTheFloorAtOneMetrePerSecondIsElasticWithBothModels) {
  expect_elastic_wall_impact(compare("impact-body-wall/scene.yaml", "impact-wall"));
}

TEST(ImpactCases, CubeOnTheFloorAtATenthOfAMetrePerSecondIsElasticWithBothModels) {
  expect_elastic_wall_impact(compare("impact-body-wall-slow/scene.yaml", "impact-wall-slow"));
}

TEST(ImpactCases, HeadOnCubesKeepMomentumAndEnergyWithBothModels) {
  const auto r = compare("impact-body-body/scene.yaml", "impact-body-body");
  ASSERT_EQ(r.size(), 2u);
  for (const auto& [model, m] : r) {
    EXPECT_EQ(m.at("impacts"), 1.0) << model;
    EXPECT_NEAR(m.at("impact1_left+right_restitution"), 1.0, 0.05) << model;
    EXPECT_LE(m.at("impact1_left+right_momentum_change"), 0.01) << model;
    EXPECT_LE(std::abs(m.at("impact1_left+right_energy_change")), 0.05) << model;
    EXPECT_LE(m.at("largest_penetration_over_body_dx"), 0.5) << model;
  }
}

TEST(ImpactCases, OffCentreCubesSpinAndKeepMomentumAndEnergyWithBothModels) {
  const auto r = compare("impact-body-body/scene-offset.yaml", "impact-body-body-offset");
  ASSERT_EQ(r.size(), 2u);
  for (const auto& [model, m] : r) {
    EXPECT_EQ(m.at("impacts"), 1.0) << model;
    EXPECT_LE(m.at("impact1_left+right_momentum_change"), 0.01) << model;
    EXPECT_LE(std::abs(m.at("impact1_left+right_energy_change")), 0.05) << model;
  }
  // They spin: the left cube's final angular speed (bodies.csv) is far from 0.
  for (const std::string model : {"boundary-force", "bullet"}) {
    std::istringstream in(read(scratch_dir("impact-body-body-offset") / model / "bodies.csv"));
    std::string line, last_left;
    while (std::getline(in, line))
      if (line.find(",left,") != std::string::npos) last_left = line;
    const std::vector<std::string> c = csv_cells(last_left);
    ASSERT_GE(c.size(), 15u);
    EXPECT_GT(std::abs(std::stod(c[13])), 1.0) << model << ": w_y of the left cube";
  }
}

// Resting and sliding under gravity: a cube set down on the floor must stay on it (within half a
// body-particle spacing, 1.25 mm), and one sliding at 0.5 m/s with friction 0.3 must stop after
// v^2 / (2 mu g) = 42.5 mm (Amontons; within 5%: Bullet's friction is solved per contact point
// and iteration) with either model.
TEST(ImpactCases, ACubeRestsOnTheFloorAndSlidesToAStopUnderFrictionWithBothModels) {
  const std::string scene = (kSource / "cases" / "impact-body-wall" / "scene.yaml").string();
  const std::string on_floor =
      " --quiet --set gravity=[0,0,-9.81] --set bodies.0.position=[-0.05,0,0.025]"
      " --set impact.friction=0.3 --set impact.restitution=0 --set time.end=0.3"
      " --set output.bodies_every=0.005";
  for (const std::string model : {"boundary-force", "bullet"}) {
    const fs::path rest = fresh_dir("impact-rest-" + model);
    std::string err;
    ASSERT_EQ(run_flotsam("run " + scene + " -o " + rest.string() + on_floor +
                              " --set bodies.0.velocity=[0,0,0] --set impact.model=" + model,
                          &err),
              0)
        << err;
    for (const auto& [t, z] : read_body_column(rest / "bodies.csv", "cube", "z"))
      EXPECT_NEAR(z, 0.025, 0.00125) << model << " at t = " << t;
    const fs::path slide = fresh_dir("impact-slide-" + model);
    ASSERT_EQ(run_flotsam("run " + scene + " -o " + slide.string() + on_floor +
                              " --set bodies.0.velocity=[0.5,0,0] --set impact.model=" + model,
                          &err),
              0)
        << err;
    const auto x = read_body_column(slide / "bodies.csv", "cube", "x");
    ASSERT_FALSE(x.empty());
    EXPECT_NEAR(x.back().second + 0.05, 0.5 * 0.5 / (2 * 0.3 * 9.81), 0.05 * 0.0425) << model;
  }
}

// A scene pays only for what it uses: no contact stage without a possible contact.
TEST(ImpactCases, ContactStageOnlyWhenSomethingCanTouch) {
  const fs::path dir = fresh_dir("impact-stages");
  const std::string scene = (kSource / "cases" / "impact-body-wall" / "scene.yaml").string();
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + dir.string() + " --quiet --set time.end=0.001"), 0);
  EXPECT_NE(read(dir / "summary.json").find("\"impact-boundary-force\""), std::string::npos);
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + dir.string() +
                        " --quiet --set time.end=0.001 --set impact.model=none"),
            0);
  EXPECT_EQ(read(dir / "summary.json").find("\"impact-boundary-force\""), std::string::npos);
  ASSERT_EQ(run_flotsam("run " + scene + " -o " + dir.string() +
                        " --quiet --set time.end=0.001 --set impact.model=bullet"),
            0);
  EXPECT_NE(read(dir / "summary.json").find("\"rigid-step-bullet-contacts\""), std::string::npos);
}

}  // namespace
}  // namespace flotsam::testing_cases
