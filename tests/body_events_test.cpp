// The body-events metric (run/body_events): each kind of event found in a bodies.csv whose
// trajectory is known, in order, each after the previous one, and an event the body never
// reaches reported as such.
#include "flotsam/run/body_events.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flotsam/run/validation.hpp"

namespace flotsam {
namespace {

namespace fs = std::filesystem;

// A cube at rest until t = 0.5 s, then along +x at 1 m/s to x = 0.9 m (t = 1.4 s), then back at
// 1 m/s, in a 2 m box whose wall is at x = 1; rows every 0.01 s.
fs::path write_case() {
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
         "validation:\n"
         "  dx: [0.01]\n"
         "  metric: body-events\n"
         "  body: cube\n"
         "  reference: events.csv\n"
         "  events:\n"
         "    - {name: starts, when: moves, distance: 0.01}\n"
         "    - {name: near-wall, when: reaches, frontier: box, distance: 0.1}\n"
         "    - {name: back, when: turns-back, axis: x, distance: 0.05}\n"
         "    - {name: recrosses, when: crosses, axis: x, value: 0.6}\n"
         "    - {name: lifts, when: moves, axis: z, distance: 0.01}\n";
  std::ofstream(dir / "events.csv")
      << "event,time_s\nstarts,0.5\nnear-wall,1.3\nback,1.5\nrecrosses,1.7\nlifts,1.9\n";
  std::ofstream csv(dir / "bodies.csv");
  csv << "t,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx_fluid,fy_fluid,fz_fluid,mx_fluid,my_fluid,"
         "mz_fluid,fx_contact,fy_contact,fz_contact\n";
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    const double x = t < 0.5 ? 0.0 : t < 1.4 ? t - 0.5 : 0.9 - (t - 1.4);
    csv << t << ",cube," << x << ",0,0.5,1,0,0,0";
    for (int c = 0; c < 15; ++c) csv << ",0";
    csv << "\n";
  }
  return dir;
}

TEST(BodyEvents, EachKindIsFoundInOrderAndAMissedOneIsSaid) {
  const fs::path dir = write_case();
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

}  // namespace
}  // namespace flotsam
