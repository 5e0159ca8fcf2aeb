// Validation: a case's error against its reference, and `flotsam validate CASE_DIR`, which
// runs the case at each resolution of validation.dx (into dx-<dx>/) and writes validation.csv
// (case,dx,n_particles,steps,wall_s,metric,error) and error_vs_runtime.png (log-log). With
// validation.impact_models, each resolution runs with each model (into dx-<dx>-<model>/, rows of
// case "<name>/<model>").
//
// Metrics (validation.metric):
//  - hydrostatic-pressure: at the end of the run, the rms over fluid particles deeper than 2h
//    of (p - rho g (H - z)) / (rho g H), H the initial free-surface height; also reported:
//    max-speed, the largest particle speed over sqrt(g H).
//  - front-position: the surge front Z = x/a against T = t sqrt(2g/a) (a =
//    validation.length_scale, the column width; Martin & Moyce 1952), the rms relative error of
//    Z at the reference times inside validation.window [T_min, T_max]; the front comes from the
//    scene's `front` probe. `validate` adds a row front-change per resolution after the first:
//    the rms relative change of the front from the previous (coarser) resolution, i.e. whether
//    the discretisation error still falls once the error against the experiment is the model's.
//  - body metrics (body-series, floating-equilibrium, body-peak-loads): run/body_metrics.hpp;
//    body-events (event times, e.g. the dam break with a floating cube): run/body_events.hpp.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "flotsam/io/scene.hpp"
#include "flotsam/run/runner.hpp"

namespace flotsam {

struct MetricValue {
  std::string metric;
  double error;
  bool on_error_plot = true;  // false for counts and checks that are no error against the reference
};

// Reads a finished run's outputs in run_dir and scores them; InputError when the scene has no
// validation section or the metric is unknown.
std::vector<MetricValue> evaluate_metric(const Scene& scene, const std::filesystem::path& run_dir);

// Draws the case's comparison with its reference into run_dir (PNG via gnuplot); returns false,
// having said how to get the plots, when gnuplot is missing.
bool plot_comparison(const Scene& scene, const std::filesystem::path& run_dir);

struct ValidateOptions {
  RunOptions run;
  std::vector<Override> overrides;
  int levels = 0;  // 0: every resolution
};

struct ValidateOutcome {
  int exit_code = 0;    // the process exit code: 0, or 3 when a run stopped as unstable
  std::string message;  // the watchdog's diagnosis of the first unstable run ("dx = ...: ...")
};

// Throws InputError for a scene without a usable validation section or that cannot be built.
ValidateOutcome validate_case(const std::filesystem::path& case_dir, const ValidateOptions& options);

}  // namespace flotsam
