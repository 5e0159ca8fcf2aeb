// The dry impact cases (cases/impact-*) through `flotsam compare-impact`, as a user runs them:
// both impact models must give the paper's elastic, frictionless impacts (issue criteria, from
// the models' design: restitution 1 within 0.05, no body closer to the floor than half a side
// minus half a body-particle spacing, head-on momentum within 1% and energy within 5%).
#include <gtest/gtest.h>

#include <map>

#include "case_runner.hpp"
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
