// Validation by event times (metric body-events): when a body starts moving, reaches an obstacle,
// passes it, turns back... (validation.events, scene.hpp), found in a finished run's bodies.csv
// and compared with the times of the case's reference, a CSV `event,time_s` (further columns are
// notes). This is how an experiment known from its video (the paper's dam break with a floating
// cube, Sec. III.B) is scored: each event's time error, the events the run never reached, and
// the deepest the body went into a frontier (over the vertices of its mesh) as a check that the
// contacts held.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flotsam/io/scene.hpp"

namespace flotsam {

struct MetricValue;

struct TimedEvent {
  std::string name;
  std::optional<double> reference_s;  // absent: the reference does not time it
  std::optional<double> run_s;        // absent: the run never reached it
};

// Every validation event of the scene, in order, with the reference's and the run's times.
// InputError when the scene has no events, the body is not in bodies.csv or the reference
// cannot be read.
std::vector<TimedEvent> time_body_events(const Scene& scene, const std::filesystem::path& run_dir);

// One value per event, "<event>-error-s" = |t_run - t_reference| (NaN when the run missed it),
// then "events-missed" (how many), "events-rms-s" over the events found, and
// "penetration-over-body-dx": the deepest a vertex of the body's mesh went into a frontier,
// over the body-particle spacing dx_s.
std::vector<MetricValue> body_events_metric(const Scene& scene,
                                            const std::filesystem::path& run_dir);

// Writes run_dir/events.csv (event,reference_s,run_s,error_s) and draws the body's trajectory
// (x, y, z against t, the reference's event times marked) into run_dir/<body>-trajectory.png and
// the free-surface probes into run_dir/free-surface.png.
bool plot_body_events(const Scene& scene, const std::filesystem::path& run_dir);

}  // namespace flotsam
