// The body-events metric (run/body_events): each kind of event found in a bodies.csv whose
// trajectory is known, in order, each after the previous one, and an event the body never
// reaches reported as such.
#include "flotsam/run/body_events.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "flotsam/core/errors.hpp"
#include "flotsam/run/validation.hpp"

namespace flotsam {
namespace {

namespace fs = std::filesystem;

// A cube whose centre moves along x as `x_at(t)` says (y and z fixed), rows every 0.01 s to
// t = 2 s, in a 2 m box whose wall is at x = 1; `events` and `reference` are the validation's,
// `impact` the scene's impact block (none if empty).
fs::path write_case(const std::string& events, const std::string& reference,
                    const std::function<double(double)>& x_at, const std::string& impact = "") {
  const fs::path dir = fs::temp_directory_path() / ("flotsam-events-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml")
      << "dimensions: 3\n"
         "gravity: [0, 0, 0]\n"
         "fluid: {density: 1000, sound_speed: 10}\n"
         "resolution: {dx: 0.01}\n"
         "time: {end: 2.0}\n"
         "frontiers:\n"
         "  - {name: box, box: {min: [-1, -1, 0], max: [1, 1, 1]}}\n"
         "bodies:\n"
         "  - {name: cube, mesh: "
      << (fs::path(FLOTSAM_SOURCE_DIR) / "assets" / "cube-0.05.obj").string()
      << ", mass: 0.1, position: [0, 0, 0.5]}\n"
      << impact
      << "validation:\n"
         "  dx: [0.01]\n"
         "  metric: body-events\n"
         "  body: cube\n"
         "  reference: events.csv\n"
         "  events:\n"
      << events;
  std::ofstream(dir / "events.csv") << "event,time_s\n" << reference;
  std::ofstream csv(dir / "bodies.csv");
  csv << "t,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx_fluid,fy_fluid,fz_fluid,mx_fluid,my_fluid,"
         "mz_fluid,fx_contact,fy_contact,fz_contact\n";
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    csv << t << ",cube," << x_at(t) << ",0,0.5,1,0,0,0";
    for (int c = 0; c < 15; ++c) csv << ",0";
    csv << "\n";
  }
  return dir;
}

// At rest until t = 0.5 s, then along +x at 1 m/s to x = 0.9 m (t = 1.4 s), then back at 1 m/s.
fs::path write_there_and_back_case() {
  return write_case(
      "    - {name: starts, when: moves, distance: 0.01}\n"
      "    - {name: near-wall, when: reaches, frontier: box, distance: 0.1}\n"
      "    - {name: back, when: turns-back, axis: x, distance: 0.05}\n"
      "    - {name: recrosses, when: crosses, axis: x, value: 0.6}\n"
      "    - {name: lifts, when: moves, axis: z, distance: 0.01}\n",
      "starts,0.5\nnear-wall,1.3\nback,1.5\nrecrosses,1.7\nlifts,1.9\n", [](double t) {
        return t < 0.5 ? 0.0 : t < 1.4 ? t - 0.5 : 0.9 - (t - 1.4);
      });
}

TEST(BodyEvents, EachKindIsFoundInOrderAndAMissedOneIsSaid) {
  const fs::path dir = write_there_and_back_case();
  const Scene scene = load_scene(dir / "scene.yaml");
  const std::vector<TimedEvent> events = time_body_events(scene, dir);
  ASSERT_EQ(events.size(), 5u);
  ASSERT_TRUE(events[0].run_s && events[1].run_s && events[2].run_s && events[3].run_s);
  EXPECT_NEAR(*events[0].run_s, 0.51, 1e-9);  // 1 cm from rest
  EXPECT_NEAR(*events[1].run_s, 1.38, 1e-9);  // the face (x + 0.025) within 0.1 of x = 1
  EXPECT_NEAR(*events[2].run_s, 1.40, 1e-9);  // the farthest point, once 5 cm back from it
  EXPECT_NEAR(*events[3].run_s, 1.70, 1e-9);  // back through x = 0.6
  EXPECT_FALSE(events[4].run_s);              // never lifts
  EXPECT_NEAR(*events[1].reference_s, 1.3, 1e-12);
  const std::vector<MetricValue> m = evaluate_metric(scene, dir);
  auto value = [&](const std::string& name) {
    for (const MetricValue& v : m)
      if (v.metric == name) return v.error;
    ADD_FAILURE() << "no " << name;
    return 0.0;
  };
  EXPECT_NEAR(value("near-wall-error-s"), 0.08, 1e-9);
  EXPECT_TRUE(std::isnan(value("lifts-error-s")));
  EXPECT_EQ(value("events-missed"), 1.0);
  EXPECT_NEAR(value("events-rms-s"), std::sqrt((0.01 * 0.01 + 0.08 * 0.08 + 0.1 * 0.1 + 0.0) / 4.0),
              1e-9);
  fs::remove_all(dir);
}

// A body carried past x = 0.6 to 0.9 m, drawn back 0.15 m (into an obstacle's lee, say), carried
// on 0.1 m, and then back through x = 0.6 for good: the first turn is at the farthest point
// (1.40 s), but the return to 0.6 (counted at 0.55, the distance short of it) began at the later,
// lower peak (1.65 s).
TEST(BodyEvents, TheReturnPastAValueStartsAtTheLastPeakNotAtTheFirstTurn) {
  auto x_at = [](double t) {
    if (t < 0.5) return 0.0;
    if (t < 1.4) return t - 0.5;             // out to 0.9
    if (t < 1.55) return 0.9 - (t - 1.4);    // drawn back to 0.75
    if (t < 1.65) return 0.75 + (t - 1.55);  // on to 0.85
    return 0.85 - (t - 1.65);                // back through 0.55 at 1.95 s
  };
  const fs::path dir = write_case(
      "    - {name: turns, when: turns-back, axis: x, distance: 0.05}\n"
      "    - {name: returns, when: turns-back, axis: x, distance: 0.05, value: 0.6}\n"
      "    - {name: returns-to-0.9, when: turns-back, axis: x, distance: 0.05, value: 0.9}\n",
      "turns,1.4\nreturns,1.65\nreturns-to-0.9,1.9\n", x_at);
  const Scene scene = load_scene(dir / "scene.yaml");
  const std::vector<TimedEvent> events = time_body_events(scene, dir);
  ASSERT_EQ(events.size(), 3u);
  ASSERT_TRUE(events[0].run_s && events[1].run_s);
  EXPECT_NEAR(*events[0].run_s, 1.40, 1e-9);
  EXPECT_NEAR(*events[1].run_s, 1.65, 1e-9);
  EXPECT_FALSE(events[2].run_s);  // after 1.65 s it never goes 0.05 beyond 0.9
  fs::remove_all(dir);
}

// A body that comes back to x = 0.58 and stays there, 2 cm short of the value but not the
// distance short of it, has not returned: it hovers where it turned.
TEST(BodyEvents, ABodyHoveringAtTheValueHasNotReturned) {
  auto x_at = [](double t) {
    if (t < 0.5) return 0.0;
    if (t < 1.4) return t - 0.5;             // out to 0.9
    return std::max(0.58, 0.9 - (t - 1.4));  // back to 0.58 at 1.72 s, and there on
  };
  const fs::path dir =
      write_case("    - {name: returns, when: turns-back, axis: x, distance: 0.05, value: 0.6}\n",
                 "returns,1.4\n", x_at);
  const std::vector<TimedEvent> events = time_body_events(load_scene(dir / "scene.yaml"), dir);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_FALSE(events[0].run_s);
  fs::remove_all(dir);
}

// A cube that stops with its face 15 mm off the wall at x = 1 has not reached it within 1 mm; under
// the paper's impact model it has, from when its outer particles (0 to 2.5 mm inside its faces)
// came within 2h = 0.026 m of the wall, where eq. (18) pushes it off: x from 0.9490-0.9515 m,
// the row at t = 1.45 or 1.46 s.
TEST(BodyEvents, UnderThePapersImpactModelABodyReachesAFrontierWhereItsForceActs) {
  auto x_at = [](double t) { return t < 0.5 ? 0.0 : std::min(t - 0.5, 0.96); };
  const std::string events = "    - {name: near, when: reaches, frontier: box, distance: 0.001}\n";
  for (const std::string impact : {"", "impact: {model: bullet}\n"}) {
    const fs::path dir = write_case(events, "near,1.4\n", x_at, impact);
    const std::vector<TimedEvent> e = time_body_events(load_scene(dir / "scene.yaml"), dir);
    EXPECT_FALSE(e.at(0).run_s) << impact;
    fs::remove_all(dir);
  }
  const fs::path dir = write_case(events, "near,1.4\n", x_at, "impact: {model: boundary-force}\n");
  const std::vector<TimedEvent> e = time_body_events(load_scene(dir / "scene.yaml"), dir);
  ASSERT_TRUE(e.at(0).run_s);
  EXPECT_GE(*e[0].run_s, 1.45 - 1e-9);
  EXPECT_LE(*e[0].run_s, 1.46 + 1e-9);
  fs::remove_all(dir);
}

// A value on an event that takes none is refused, naming the scene file.
TEST(BodyEvents, AValueOnlyCrossesAndTurnsBackTake) {
  const fs::path dir = write_case("    - {name: starts, when: moves, distance: 0.01, value: 0.6}\n",
                                  "starts,0.5\n", [](double) { return 0.0; });
  try {
    load_scene(dir / "scene.yaml");
    ADD_FAILURE() << "a moves event with a value was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("only crosses and turns-back take a 'value'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.yaml"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flotsam
