// The stress cases (cases/stress/*): each either runs stably (finite, energy-bounded, no body
// deeper than half a body-particle spacing into a frontier or another body) or stops with exit 3,
// status "unstable" and a message saying what diverged, where and when. Which one each does is
// in its README; these tests hold it there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "case_runner.hpp"
#include "flotsam/body/body_setup.hpp"
#include "flotsam/run/impact_metrics.hpp"

namespace flotsam::testing_cases {
namespace {

struct Outcome {
  int exit_code = -1;
  std::string summary, err;
  std::vector<BodyTrack> tracks;
  double penetration = 0.0;  // m
  double body_dx = 0.0;
  double max_speed = 0.0;    // of any body centre
  bool finite = true;
};

Outcome run_stress(const std::string& name, const std::vector<std::string>& sets = {}) {
  const fs::path scene_file = kSource / "cases" / "stress" / name / "scene.yaml";
  const fs::path dir = fresh_dir("stress-" + name);
  std::string args = "run " + scene_file.string() + " -o " + dir.string() + " --quiet";
  std::vector<Override> overrides;
  for (const std::string& s : sets) args += " --set " + s, overrides.push_back(parse_override(s));
  Outcome o;
  o.exit_code = run_flotsam(args, &o.err);
  o.summary = read(dir / "summary.json");
  o.tracks = read_body_tracks(dir / "bodies.csv");
  const Scene scene = load_scene(scene_file, overrides);
  const WallGeometry walls = build_all_wall_geometry(scene);
  const BodySetup setup = build_bodies(scene, walls, 2.0 * scene.h());
  o.penetration = analyse_impacts(o.tracks, setup, walls, scene.dimensions, false).largest_penetration;
  o.body_dx = scene.body_dx();
  for (const BodyTrack& t : o.tracks)
    for (std::size_t i = 0; i < t.t.size(); ++i) {
      o.finite = o.finite && t.x[i].allFinite() && t.v[i].allFinite() && t.w[i].allFinite();
      o.max_speed = std::max(o.max_speed, t.v[i].norm());
    }
  return o;
}

void expect_stable(const Outcome& o) {
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.summary.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_TRUE(o.finite);
  EXPECT_LE(o.penetration, 0.5 * o.body_dx);
}

void expect_clean_stop(const Outcome& o, const std::string& what) {
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_NE(o.summary.find("\"status\": \"unstable\""), std::string::npos);
  EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("t = "), std::string::npos) << o.err;  // when
  EXPECT_TRUE(o.finite);                                      // what was written stays sound
}

// Density 50: the buoyancy work over its 0.1 m rise bounds its speed by
// sqrt(2 (rho - rho_b) g d / rho_b) = 6.1 m/s; it ends floating 95% out of the water.
TEST(StressCases, LightBodyRisesAndFloatsWithinItsEnergy) {
  const Outcome o = run_stress("light-body", {"time.end=0.6"});
  expect_stable(o);
  EXPECT_LE(o.max_speed, 6.1);
  EXPECT_NEAR(o.tracks[0].x.back().z(), 0.218, 0.01);  // centre 0.02 - 0.002 above the surface
}

// Density 8000 from the surface: never faster than its free fall from 0.13 m (1.6 m/s), on the
// floor at the end, never into it.
// It reaches the floor (its face within the contact's reach 2h = 13 mm of it) without going in,
// no faster than free fall, and however the water and the elastic contact toss it afterwards, it
// never climbs back to where it was released (z = 0.13 m): its energy is bounded.
TEST(StressCases, HeavyBodyLandsOnTheFloor) {
  const Outcome o = run_stress("heavy-body");
  expect_stable(o);
  EXPECT_LE(o.max_speed, 1.6);
  const std::vector<Vec3>& x = o.tracks[0].x;
  const auto lowest = std::min_element(x.begin(), x.end(),
                                       [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
  EXPECT_LE(lowest->z(), 0.02 + 0.013);
  for (auto it = lowest; it != x.end(); ++it) EXPECT_LT(it->z(), 0.13);
}

TEST(StressCases, FastWedgeStopsWithADensityDiagnosis) {
  expect_clean_stop(run_stress("fast-wedge"), "density left the allowed range");
}

TEST(StressCases, ThinPlateStopsWithADensityDiagnosis) {
  expect_clean_stop(run_stress("thin-plate"), "density left the allowed range");
}

// K = 1e8 Pa: a floating square barely moves (it starts at its equilibrium height within dx/2).
TEST(StressCases, StiffFluidHoldsAFloatingBodyStill) {
  const Outcome o = run_stress("stiff-fluid", {"time.end=0.05"});
  expect_stable(o);
  EXPECT_LE(o.max_speed, 0.05);
}

// Resting contacts: Bullet holds the stack; the paper's elastic model cannot, and says so.
TEST(StressCases, RestingStackHoldsWithBulletAndStopsWithTheElasticModel) {
  const Outcome o = run_stress("resting-stack", {"time.end=1.0"});
  expect_stable(o);
  for (const BodyTrack& t : o.tracks) {
    EXPECT_NEAR(t.x.back().x(), 0.15, 0.002) << t.name;  // no drift
    EXPECT_NEAR(t.x.back().z(), t.name == "lower" ? 0.02 : 0.06, 0.001) << t.name;
  }
  expect_clean_stop(run_stress("resting-stack", {"impact.model=boundary-force"}),
                    "impact.model: bullet");
}

// With either model: Bullet's contacts, or the paper's force with the normal reaction that
// holds what the flow presses into the walls.
TEST(StressCases, BodyPressedIntoACornerStaysThere) {
  for (const char* model : {"bullet", "boundary-force"}) {
    const Outcome o =
        run_stress("body-on-wall", {"time.end=0.6", std::string("impact.model=") + model});
    expect_stable(o);
    EXPECT_GE(o.tracks[0].x.back().x(), 0.575) << model;
    EXPECT_NEAR(o.tracks[0].x.back().z(), 0.02, 0.002) << model;
  }
}

}  // namespace
}  // namespace flotsam::testing_cases
