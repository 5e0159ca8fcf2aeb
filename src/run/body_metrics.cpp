#include "flotsam/run/body_metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "flotsam/core/errors.hpp"
#include "flotsam/run/plots.hpp"
#include "flotsam/run/series.hpp"
#include "flotsam/run/validation.hpp"
#include "flotsam/run/wedge_entry_Wagner1932.hpp"

namespace flotsam {
namespace {

SourceLocation validation_key(const Scene& scene, const std::string& key) {
  return SourceLocation{scene.file.string(), 0, 0, "validation." + key};
}

// Every row of one body in bodies.csv, as named columns.
std::vector<std::vector<double>> read_body_rows(const std::filesystem::path& file,
                                                const std::string& body,
                                                std::vector<std::string>& header) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("no bodies.csv in " + file.parent_path().string());
  std::string line;
  std::getline(in, line);
  header = csv_cells(line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() != header.size() || cells[1] != body) continue;
    std::vector<double> row(cells.size(), 0.0);
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (k != 1) row[k] = std::stod(cells[k]);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::size_t column_index(const std::vector<std::string>& header, const std::string& column) {
  const auto it = std::find(header.begin(), header.end(), column);
  if (it == header.end() || column == "body" || column == "t")
    throw InputError("bodies.csv has no column '" + column + "'");
  return static_cast<std::size_t>(it - header.begin());
}

// The reference in the run's units, restricted to the times the run reached.
Series reference_in_run_units(const Scene& scene, const Series& run) {
  const ValidationSpec& v = *scene.validation;
  Series out;
  for (const auto& [t, value] : read_two_columns(*v.reference)) {
    const double time = scene.time.start + v.time_scale * t;
    if (run.empty() || time > run.back().first + 1e-9) continue;
    out.emplace_back(time, v.value_scale * value);
  }
  return out;
}

void require_series_keys(const Scene& scene) {
  const ValidationSpec& v = *scene.validation;
  if (!v.reference || v.body.empty() || v.column.empty())
    throw InputError(validation_key(scene, "metric"),
                     "body-series needs validation.reference, body (a body's name) and column "
                     "(a bodies.csv column, e.g. z or vz)");
}

// The body validation.body names, or null.
const BodySpec* validation_body(const Scene& scene) {
  for (const BodySpec& b : scene.bodies)
    if (b.name == scene.validation->body) return &b;
  return nullptr;
}

// The fluid's vertical acceleration of the body over g and its angular acceleration about y, per
// bodies.csv row (t - t_start), for a body whose mass and inertia the scene gives.
struct PeakLoadSeries {
  Series az_over_g, angular_acceleration;
};
PeakLoadSeries read_peak_load_series(const Scene& scene, const BodySpec& body,
                                     const std::filesystem::path& dir) {
  std::vector<std::string> header;
  const auto rows = read_body_rows(dir / "bodies.csv", body.name, header);
  const std::size_t fz = column_index(header, "fz_fluid"), my = column_index(header, "my_fluid");
  const double g = scene.gravity.norm(), inertia = (*body.inertia)(1, 1);
  PeakLoadSeries s;
  for (const auto& row : rows) {
    const double t = row[0] - scene.time.start;
    s.az_over_g.emplace_back(t, (row[fz] / *body.mass + scene.gravity.z()) / g);
    s.angular_acceleration.emplace_back(t, row[my] / inertia);
  }
  return s;
}

// The momentum theory's entry of the scene's wedge (validation.wedge, which must be given), for
// one wetting model; its t is t - t_start.
std::vector<WedgeEntryPoint> wedge_theory(const Scene& scene, WettingModel model) {
  const ValidationSpec& v = *scene.validation;
  const BodySpec* body = validation_body(scene);
  if (!body || !body->mass)
    throw InputError(validation_key(scene, "wedge"),
                     "the wedge theory needs validation.body naming a body whose mass is given");
  const WedgeDrop drop{.mass = *body->mass,
                       .speed = -body->velocity.z(),
                       .deadrise_deg = v.wedge->deadrise_deg,
                       .heel_deg = v.wedge->heel_deg,
                       .half_breadth = v.wedge->half_breadth,
                       .density = scene.fluid.density,
                       .gravity = scene.gravity.norm()};
  const double span = scene.time.end - scene.time.start;
  return wedge_entry(drop, model, span, span / 2000.0);
}

}  // namespace

Series read_body_column(const std::filesystem::path& file, const std::string& body,
                        const std::string& column) {
  std::vector<std::string> header;
  const auto rows = read_body_rows(file, body, header);
  const std::size_t k = column_index(header, column);
  Series out;
  for (const auto& row : rows) out.emplace_back(row[0], row[k]);
  return out;
}

std::vector<MetricValue> body_series_metric(const Scene& scene, const std::filesystem::path& dir) {
  require_series_keys(scene);
  const ValidationSpec& v = *scene.validation;
  const Series run = read_body_column(dir / "bodies.csv", v.body, v.column);
  const Series reference = reference_in_run_units(scene, run);
  double sum = 0.0;
  for (const auto& [t, value] : reference) sum += std::pow(interpolate(run, t) - value, 2);
  return {{v.column + "-rms", reference.empty() ? 1e300 : std::sqrt(sum / reference.size())}};
}

std::vector<MetricValue> floating_equilibrium_metric(const Scene& scene,
                                                     const std::filesystem::path& dir) {
  const ValidationSpec& v = *scene.validation;
  if (v.body.empty() || v.probe.empty())
    throw InputError(validation_key(scene, "metric"),
                     "floating-equilibrium needs validation.body and probe (a free-surface "
                     "probe away from the body, for the waterline)");
  std::vector<std::string> header;
  const auto rows = read_body_rows(dir / "bodies.csv", v.body, header);
  if (rows.empty()) throw InputError("bodies.csv has no row for body '" + v.body + "'");
  const auto col = [&](const std::string& c) { return column_index(header, c); };
  const std::vector<double>& last = rows.back();
  const Eigen::Quaterniond q(last[col("qw")], last[col("qx")], last[col("qy")], last[col("qz")]);
  const Mat3 axes = q.normalized().toRotationMatrix();
  // The body axes are those of the set-up attitude turned by q; a scene that starts tilted
  // measures the tilt from the mesh's own axes, which is what "face-up" refers to.
  double tilt = 90.0;
  for (int k = 0; k < 3; ++k) {
    const double c = std::min(1.0, std::abs(axes.col(k).z()));
    tilt = std::min(tilt, std::acos(c) * 180.0 / std::numbers::pi);
  }
  const Series surface = read_probe(dir / "probes.csv", "free-surface", v.probe);
  if (surface.empty())
    throw InputError(validation_key(scene, "probe"),
                     "no free-surface rows for probe '" + v.probe + "' in probes.csv");
  const double offset = std::abs(last[col("z")] - surface.back().second);
  double late = 0.0;
  const double t_end = last[0];
  for (const auto& row : rows)
    if (row[0] >= t_end - 0.5)
      late = std::max(late, Vec3(row[col("wx")], row[col("wy")], row[col("wz")]).norm());
  return {{"tilt-min-deg", tilt}, {"waterline-offset", offset}, {"late-angular-speed", late}};
}

std::vector<MetricValue> body_peak_loads_metric(const Scene& scene,
                                                const std::filesystem::path& dir) {
  const BodySpec* body = validation_body(scene);
  if (!body || !body->mass || !body->inertia)
    throw InputError(validation_key(scene, "body"),
                     "body-peak-loads needs validation.body naming a body with mass and inertia "
                     "given in the scene");
  const PeakLoadSeries s = read_peak_load_series(scene, *body, dir);
  auto largest = [](const Series& series) {  // in size, with its sign
    double peak = 0.0;
    for (const auto& point : series)
      if (std::abs(point.second) > std::abs(peak)) peak = point.second;
    return peak;
  };
  return {{"peak-az-over-g", largest(s.az_over_g)},
          {"peak-angular-acceleration", largest(s.angular_acceleration)}};
}

bool plot_body_peak_loads(const Scene& scene, const std::filesystem::path& dir) {
  const ValidationSpec& v = *scene.validation;
  const BodySpec* body = validation_body(scene);
  if (!body || !body->mass || !body->inertia) return true;  // the metric says what is missing
  const PeakLoadSeries s = read_peak_load_series(scene, *body, dir);
  const double g = scene.gravity.norm();
  std::vector<PlotSeries> lines{{"flotsam", s.az_over_g, "lines lw 2"}};
  if (v.wedge)
    for (auto [model, name] : {std::pair{WettingModel::Wagner, "Wagner"},
                               std::pair{WettingModel::VonKarman, "von Karman"}}) {
      Series theory;
      for (const WedgeEntryPoint& p : wedge_theory(scene, model))
        theory.emplace_back(p.t, p.acceleration / g);
      lines.push_back({std::string(name) + " (momentum theory, to the first chine)", theory,
                       "lines lw 2 dt 2"});
    }
  const bool drew =
      plot_lines(dir / (v.body + "-az.png"), scene.name + ": " + v.body + " vertical acceleration",
                 "t - t_start [s]", "a_z / g", lines);
  return plot_lines(dir / (v.body + "-angular-acceleration.png"),
                    scene.name + ": " + v.body + " angular acceleration", "t - t_start [s]",
                    "d omega_y / dt [rad/s2]",
                    {{"flotsam", s.angular_acceleration, "lines lw 2"}}) &&
         drew;
}

bool plot_body_series(const Scene& scene, const std::filesystem::path& dir) {
  require_series_keys(scene);
  const ValidationSpec& v = *scene.validation;
  const Series run = read_body_column(dir / "bodies.csv", v.body, v.column);
  Series shifted;
  for (const auto& [t, value] : run) shifted.emplace_back(t - scene.time.start, value);
  Series reference;
  for (const auto& [t, value] : reference_in_run_units(scene, run))
    reference.emplace_back(t - scene.time.start, value);
  std::vector<PlotSeries> lines{{"flotsam", shifted, "lines lw 2"},
                                {"reference", reference, "points pt 7 ps 1.2"}};
  if (v.wedge && v.column == "vz") {  // the theory's downward speed, as the run's vz
    Series theory;
    for (const WedgeEntryPoint& p : wedge_theory(scene, WettingModel::Wagner))
      theory.emplace_back(p.t, -p.speed);
    lines.push_back({"Wagner (momentum theory, to the first chine)", theory, "lines lw 2 dt 2"});
  }
  return plot_lines(dir / (v.body + "-" + v.column + ".png"),
                    scene.name + ": " + v.body + " " + v.column, "t - t_start [s]", v.column,
                    lines);
}

}  // namespace flotsam
