#include "flotsam/run/validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "flotsam/io/fields_reader.hpp"
#include "flotsam/run/body_events.hpp"
#include "flotsam/run/body_metrics.hpp"
#include "flotsam/run/plots.hpp"
#include "flotsam/run/series.hpp"

namespace flotsam {
namespace {

const ValidationSpec& spec_of(const Scene& scene) {
  if (!scene.validation)
    throw InputError(SourceLocation{scene.file.string(), 0, 0, "validation"},
                     "the scene has no 'validation' section, so there is nothing to compare with");
  return *scene.validation;
}

std::vector<MetricValue> hydrostatic(const Scene& scene, const std::filesystem::path& dir) {
  const auto h5 = dir / "fields.h5";
  const LoadedFrame first = load_frame(h5, 0), last = load_frame(h5, -1);
  const double g = scene.gravity.norm(), rho = scene.fluid.density;
  double height = -1e300;
  for (std::size_t i = 0; i < first.position.size(); ++i)
    if (first.kind[i] == 0) height = std::max(height, first.position[i].z());
  height += 0.5 * scene.resolution.dx;
  const double deep = 2.0 * scene.h();
  double sum = 0.0, speed = 0.0;
  long count = 0;
  for (std::size_t i = 0; i < last.position.size(); ++i) {
    if (last.kind[i] != 0) continue;
    speed = std::max(speed, last.velocity[i].norm());
    const double depth = height - last.position[i].z();
    if (depth <= deep) continue;
    const double e = (last.pressure[i] - rho * g * depth) / (rho * g * height);
    sum += e * e;
    ++count;
  }
  return {{"pressure-rms", count ? std::sqrt(sum / count) : 1.0},
          {"max-speed", speed / std::sqrt(g * height)}};
}

// (T, Z_experiment, Z_run) at the reference times inside the window that the run reached.
std::vector<std::array<double, 3>> front_at_reference_times(const Scene& scene,
                                                            const std::filesystem::path& dir) {
  const ValidationSpec& v = spec_of(scene);
  if (!v.reference || v.length_scale <= 0 || v.window.size() != 2)
    throw InputError(SourceLocation{scene.file.string(), 0, 0, "validation"},
                     "front-position needs validation.reference, length_scale (the column width "
                     "a) and window [T_min, T_max]");
  const Series reference = read_two_columns(*v.reference);
  const Series front = read_probe(dir / "probes.csv", "front");
  if (front.empty()) throw InputError("front-position needs a probe with quantity: front");
  const double a = v.length_scale, scale = std::sqrt(2.0 * scene.gravity.norm() / a);
  std::vector<std::array<double, 3>> out;
  for (const auto& [T, Z] : reference) {
    if (T < v.window[0] || T > v.window[1]) continue;
    const double t = scene.time.start + T / scale;
    if (t > front.back().first + 1e-9) continue;  // the run ended before this reference time
    out.push_back({T, Z, interpolate(front, t) / a});
  }
  return out;
}

std::vector<MetricValue> front_position(const Scene& scene, const std::filesystem::path& dir) {
  double sum = 0.0;
  const auto points = front_at_reference_times(scene, dir);
  for (const auto& [T, z_exp, z_run] : points) sum += std::pow((z_run - z_exp) / z_exp, 2);
  return {{"front-rms", points.empty() ? 1.0 : std::sqrt(sum / points.size())}};
}

}  // namespace

std::vector<MetricValue> evaluate_metric(const Scene& scene, const std::filesystem::path& dir) {
  const ValidationSpec& v = spec_of(scene);
  if (v.metric == "hydrostatic-pressure") return hydrostatic(scene, dir);
  if (v.metric == "front-position") return front_position(scene, dir);
  if (v.metric == "body-series") return body_series_metric(scene, dir);
  if (v.metric == "floating-equilibrium") return floating_equilibrium_metric(scene, dir);
  if (v.metric == "body-peak-loads") return body_peak_loads_metric(scene, dir);
  if (v.metric == "body-events") return body_events_metric(scene, dir);
  throw InputError(SourceLocation{scene.file.string(), 0, 0, "validation.metric"},
                   "unknown metric '" + v.metric +
                       "'; flotsam knows hydrostatic-pressure, front-position, body-series, "
                       "floating-equilibrium, body-peak-loads and body-events");
}

bool plot_comparison(const Scene& scene, const std::filesystem::path& dir) {
  if (!scene.validation) return true;
  const ValidationSpec& v = *scene.validation;
  if (v.metric == "front-position" && v.reference && v.length_scale > 0) {
    const Series front = read_probe(dir / "probes.csv", "front");
    const double a = v.length_scale, scale = std::sqrt(2.0 * scene.gravity.norm() / a);
    Series sim;
    for (const auto& [t, x] : front) sim.emplace_back((t - scene.time.start) * scale, x / a);
    Series experiment;  // the part of the experiment the run covers
    for (const auto& point : read_two_columns(*v.reference))
      if (sim.empty() || point.first <= sim.back().first + 0.5) experiment.push_back(point);
    return plot_lines(dir / "front.png", "Surge front: " + scene.name, "T = t sqrt(2g/a)",
                      "Z = x/a",
                      {{"flotsam", sim, "lines lw 2"},
                       {"experiment", experiment, "points pt 7 ps 1.2"}});
  }
  if (v.metric == "body-series") return plot_body_series(scene, dir);
  if (v.metric == "body-peak-loads") return plot_body_peak_loads(scene, dir);
  if (v.metric == "body-events") return plot_body_events(scene, dir);
  if (v.metric == "hydrostatic-pressure") {
    const LoadedFrame first = load_frame(dir / "fields.h5", 0), last = load_frame(dir / "fields.h5", -1);
    double height = -1e300;
    for (std::size_t i = 0; i < first.position.size(); ++i)
      if (first.kind[i] == 0) height = std::max(height, first.position[i].z());
    height += 0.5 * scene.resolution.dx;
    const double rho_g = scene.fluid.density * scene.gravity.norm();
    Series sim, exact{{0.0, 0.0}, {height, rho_g * height}};
    for (std::size_t i = 0; i < last.position.size(); ++i)
      if (last.kind[i] == 0) sim.emplace_back(height - last.position[i].z(), last.pressure[i]);
    return plot_lines(dir / "pressure.png", "Still water: " + scene.name, "depth H - z [m]",
                      "p [Pa]", {{"flotsam", sim, "points pt 7 ps 0.4"}, {"rho g (H - z)", exact, "lines lw 2"}});
  }
  return true;
}

ValidateOutcome validate_case(const std::filesystem::path& case_dir,
                              const ValidateOptions& options) {
  const auto scene_file = case_dir / "scene.yaml";
  const Scene base = load_scene(scene_file, options.overrides);
  const ValidationSpec& v = spec_of(base);
  if (v.dx.empty())
    throw InputError(SourceLocation{scene_file.string(), 0, 0, "validation.dx"},
                     "validation.dx lists no resolution");
  const std::size_t levels =
      options.levels > 0 ? std::min<std::size_t>(options.levels, v.dx.size()) : v.dx.size();
  prepare_output_folder(options.run.out_dir);
  std::ofstream csv(options.run.out_dir / "validation.csv");
  csv << "case,dx,n_particles,steps,wall_s,metric,error\n";
  csv.precision(9);
  std::map<std::string, Series> error_vs_time;
  ValidateOutcome outcome;
  const std::vector<std::string> models =
      v.impact_models.empty() ? std::vector<std::string>{""} : v.impact_models;
  for (const std::string& model : models) {
    std::vector<std::array<double, 3>> previous_front;  // of the previous resolution
    // With several impact models each has its rows (case "<name>/<model>") and its own curves.
    const std::string label = model.empty() ? base.name : base.name + "/" + model;
    const std::string suffix = model.empty() ? "" : " (" + model + ")";
    for (std::size_t level = 0; level < levels; ++level) {
      std::vector<Override> overrides = options.overrides;
      std::ostringstream dx;
      dx.precision(9);
      dx << v.dx[level];
      overrides.push_back({"resolution.dx", dx.str()});
      if (!model.empty()) overrides.push_back({"impact.model", model});
      const Scene scene = load_scene(scene_file, overrides);
      RunOptions run = options.run;
      run.out_dir = options.run.out_dir / ("dx-" + dx.str() + (model.empty() ? "" : "-" + model));
      std::cerr << "validate " << label << ": dx = " << dx.str() << " -> " << run.out_dir.string()
                << std::endl;
      const RunResult r = run_scene(scene, run);
      auto row = [&](const std::string& metric, double error) {
        csv << label << "," << dx.str() << "," << r.summary.n_fluid << "," << r.summary.steps << ","
            << r.summary.wall_s << "," << metric << "," << error << "\n";
        csv.flush();
      };
      if (r.exit_code != 0) {
        if (outcome.exit_code == 0)
          outcome.message = label + ", dx = " + dx.str() + ": " + r.summary.message;
        outcome.exit_code = r.exit_code;
        row("unstable", std::nan(""));
        continue;
      }
      for (const MetricValue& m : evaluate_metric(scene, run.out_dir)) {
        row(m.metric, m.error);
        if (m.on_error_plot && std::isfinite(m.error))
          error_vs_time[m.metric + suffix].emplace_back(r.summary.wall_s, m.error);
        std::cerr << "  " << m.metric << " = " << m.error << " (wall " << r.summary.wall_s << " s)"
                  << std::endl;
      }
      // The front's own convergence: its rms change from the previous, coarser resolution.
      // Against the experiment the error stops falling once it is the model's (inviscid, free
      // slip); this row shows whether the discretisation error still falls.
      if (v.metric == "front-position") {
        const auto front = front_at_reference_times(scene, run.out_dir);
        if (!previous_front.empty() && previous_front.size() == front.size()) {
          double sum = 0.0;
          for (std::size_t i = 0; i < front.size(); ++i)
            sum += std::pow((front[i][2] - previous_front[i][2]) / front[i][2], 2);
          const double change = std::sqrt(sum / front.size());
          row("front-change", change);
          error_vs_time["front-change" + suffix].emplace_back(r.summary.wall_s, change);
          std::cerr << "  front-change = " << change << std::endl;
        }
        previous_front = front;
      }
    }
  }
  std::vector<PlotSeries> series;
  for (auto& [metric, points] : error_vs_time)
    series.push_back({metric, points, "linespoints pt 7 ps 1.5 lw 2"});
  plot_lines(options.run.out_dir / "error_vs_runtime.png", "Error against run time: " + base.name,
             "wall time [s]", "error", series, /*log_log=*/true);
  return outcome;
}

}  // namespace flotsam
