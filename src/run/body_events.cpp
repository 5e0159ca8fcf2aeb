#include "flotsam/run/body_events.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/core/errors.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/run/impact_metrics.hpp"
#include "flotsam/run/plots.hpp"
#include "flotsam/run/series.hpp"
#include "flotsam/run/validation.hpp"

namespace flotsam {
namespace {

SourceLocation events_key(const Scene& scene) {
  return SourceLocation{scene.file.string(), 0, 0, "validation.events"};
}

const BodyTrack& track_of(const std::vector<BodyTrack>& tracks, const std::string& body,
                          const Scene& scene) {
  for (const BodyTrack& t : tracks)
    if (t.name == body) return t;
  throw InputError(SourceLocation{scene.file.string(), 0, 0, "validation.body"},
                   "bodies.csv has no rows of body '" + body + "'");
}

// event -> time from the reference's `event,time_s` rows (a header and notes allowed).
std::map<std::string, double> reference_times(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the reference file " + file.string());
  std::map<std::string, double> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> c = csv_cells(line);
    if (c.size() < 2) continue;
    try {
      out[c[0]] = std::stod(c[1]);
    } catch (const std::exception&) {  // the header
    }
  }
  if (out.empty()) throw InputError("the reference file " + file.string() + " times no event");
  return out;
}

// The frontier's faces alone, for the distance of `reaches`.
WallGeometry frontier_faces(const Scene& scene, const WallGeometry& all, const std::string& name) {
  WallGeometry out;
  out.dim = all.dim;
  for (std::size_t i = 0; i < scene.frontiers.size(); ++i)
    if (scene.frontiers[i].name == name)
      for (const WallFace& f : all.faces)
        if (f.frontier == static_cast<int>(i)) out.faces.push_back(f);
  return out;
}

// The smallest distance of the body's mesh vertices (placed at row k) to `walls`.
double gap(const BodyModel& body, const BodyTrack& track, std::size_t k,
           const WallGeometry& walls) {
  const Mat3 turn = track.q[k].toRotationMatrix();
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec3& v : body.mesh.vertices)
    nearest =
        std::min(nearest, nearest_wall(walls, track.x[k] + turn * (v - body.centre)).distance);
  return nearest;
}

// turns-back with a value: the row where the retreat began that brought the body back `distance`
// short of the value after it had gone `distance` beyond it (the band keeps a body that hovers at
// the value from counting). Scanning back from that return, the retreat began at the highest
// point met before the coordinate stands `distance` below it: a body drawn back into an
// obstacle's lee and then carried on again turned there, but did not start back.
std::size_t start_of_return(const BodyEventSpec& e, const BodyTrack& track, std::size_t from) {
  const std::size_t n = track.t.size();
  auto along = [&](std::size_t k) { return track.x[k][e.axis]; };
  double farthest = along(from);
  std::size_t back = n;
  for (std::size_t k = from; k < n && back == n; ++k) {
    farthest = std::max(farthest, along(k));
    if (farthest >= *e.value + e.distance && along(k) <= *e.value - e.distance) back = k;
  }
  if (back == n) return n;
  std::size_t highest = back;
  for (std::size_t k = back; k-- > from;) {
    if (along(k) > along(highest)) highest = k;
    if (along(k) <= along(highest) - e.distance) break;
  }
  return highest;
}

// How a body touches a frontier in the run: its mesh within the event's distance, or, under the
// paper's impact model, a surface particle within the 2h over which eq. (18) pushes it off. That
// model keeps the surfaces up to 2h apart while it acts, so the mesh alone would miss a contact
// that threw the body back.
struct Contact {
  const BodyModel& body;
  const BodyParticleModel& particles;
  const WallGeometry& walls;
  double force_reach = 0.0;  // 2h under the paper's model, 0 under Bullet's or none

  bool at(const BodyTrack& track, std::size_t k, double distance) const {
    if (gap(body, track, k, walls) <= distance) return true;
    if (force_reach <= 0.0) return false;
    const Mat3 turn = track.q[k].toRotationMatrix();
    // The body's surface particles come first in its range (BodyParticleSet::surface_count).
    for (std::uint32_t i = body.first; i < body.first + body.surface_count; ++i)
      if (nearest_wall(walls, track.x[k] + turn * particles.offset[i]).distance <= force_reach)
        return true;
    return false;
  }
};

// The row index of the event, searched from row `from` on (track.t.size(): never).
std::size_t find_event(const BodyEventSpec& e, const BodyTrack& track, std::size_t from,
                       const Contact& contact) {
  const std::size_t n = track.t.size();
  if (from >= n) return n;
  const Vec3 origin = track.x[from];
  auto along = [&](std::size_t k) { return track.x[k][e.axis]; };
  switch (e.when) {
    case BodyEventKind::Moves:
      for (std::size_t k = from; k < n; ++k) {
        const Vec3 d = track.x[k] - origin;
        if ((e.axis < 0 ? d.norm() : std::abs(d[e.axis])) >= e.distance) return k;
      }
      return n;
    case BodyEventKind::Reaches:
      for (std::size_t k = from; k < n; ++k)
        if (contact.at(track, k, e.distance)) return k;
      return n;
    case BodyEventKind::Crosses: {
      const double side = along(from) - *e.value;
      for (std::size_t k = from + 1; k < n; ++k)
        if ((along(k) - *e.value) * side <= 0.0 && along(k) != along(from)) return k;
      return n;
    }
    case BodyEventKind::TurnsBack: {
      if (e.value) return start_of_return(e, track, from);
      std::size_t highest = from;
      for (std::size_t k = from; k < n; ++k) {
        if (along(k) > along(highest)) highest = k;
        if (along(k) <= along(highest) - e.distance) return highest;
      }
      return n;
    }
  }
  return n;
}

// What the events are found in, read once: the run's tracks, and the scene's frontiers and bodies
// (the meshes whose vertices are placed along the track).
struct LoadedRun {
  std::vector<BodyTrack> tracks;
  WallGeometry walls;
  BodySetup setup;
};

LoadedRun load_run(const Scene& scene, const std::filesystem::path& dir) {
  LoadedRun run{read_body_tracks(dir / "bodies.csv"), build_all_wall_geometry(scene), {}};
  run.setup = build_bodies(scene, run.walls, 2.0 * scene.h());
  return run;
}

std::vector<TimedEvent> time_events(const Scene& scene, const LoadedRun& run) {
  const ValidationSpec& v = *scene.validation;
  if (v.events.empty() || v.body.empty() || !v.reference)
    throw InputError(events_key(scene),
                     "body-events needs validation.body, validation.reference (event,time_s) and "
                     "validation.events");
  const std::map<std::string, double> reference = reference_times(*v.reference);
  const BodyTrack& track = track_of(run.tracks, v.body, scene);
  const auto model = std::find_if(run.setup.bodies.begin(), run.setup.bodies.end(),
                                  [&](const BodyModel& b) { return b.name == v.body; });
  if (model == run.setup.bodies.end())
    throw InputError(SourceLocation{scene.file.string(), 0, 0, "validation.body"},
                     "the scene has no body '" + v.body + "'");
  const double force_reach =
      scene.impact.model == ImpactModel::BoundaryForce ? 2.0 * scene.h() : 0.0;
  std::vector<TimedEvent> out;
  std::size_t from = 0;
  for (const BodyEventSpec& e : v.events) {
    TimedEvent timed{e.name, std::nullopt, std::nullopt};
    if (const auto r = reference.find(e.name); r != reference.end()) timed.reference_s = r->second;
    const WallGeometry target = e.when == BodyEventKind::Reaches
                                    ? frontier_faces(scene, run.walls, e.frontier)
                                    : WallGeometry{};
    from = find_event(e, track, from, Contact{*model, run.setup.particles, target, force_reach});
    if (from < track.t.size()) timed.run_s = track.t[from];
    out.push_back(timed);
  }
  return out;
}

}  // namespace

std::vector<TimedEvent> time_body_events(const Scene& scene, const std::filesystem::path& dir) {
  return time_events(scene, load_run(scene, dir));
}

std::vector<MetricValue> body_events_metric(const Scene& scene, const std::filesystem::path& dir) {
  std::vector<MetricValue> out;
  double sum = 0.0;
  int found = 0, missed = 0;
  const LoadedRun run = load_run(scene, dir);
  for (const TimedEvent& e : time_events(scene, run)) {
    if (!e.reference_s) continue;
    if (!e.run_s) {
      ++missed;
      out.push_back({e.name + "-error-s", std::numeric_limits<double>::quiet_NaN()});
      continue;
    }
    const double error = std::abs(*e.run_s - *e.reference_s);
    out.push_back({e.name + "-error-s", error});
    sum += error * error;
    ++found;
  }
  out.push_back({"events-missed", static_cast<double>(missed), false});
  out.push_back(
      {"events-rms-s", found ? std::sqrt(sum / found) : std::numeric_limits<double>::quiet_NaN()});
  const ImpactReport impacts =
      analyse_impacts(run.tracks, run.setup, run.walls, scene.dimensions, /*dry=*/false);
  out.push_back({"penetration-over-body-dx", impacts.largest_penetration / scene.body_dx(), false});
  return out;
}

bool plot_body_events(const Scene& scene, const std::filesystem::path& dir) {
  const ValidationSpec& v = *scene.validation;
  const LoadedRun run = load_run(scene, dir);
  const std::vector<TimedEvent> events = time_events(scene, run);
  std::ofstream csv(dir / "events.csv");
  csv.precision(6);
  csv << "event,reference_s,run_s,error_s\n";
  for (const TimedEvent& e : events) {
    csv << e.name << "," << (e.reference_s ? std::to_string(*e.reference_s) : "") << ","
        << (e.run_s ? std::to_string(*e.run_s) : "never") << ",";
    if (e.reference_s && e.run_s) csv << *e.run_s - *e.reference_s;
    csv << "\n";
  }
  const BodyTrack& track = track_of(run.tracks, v.body, scene);
  Series x, y, z, marks_reference, marks_run;
  double top = 0.0;
  for (std::size_t k = 0; k < track.t.size(); ++k) {
    x.emplace_back(track.t[k], track.x[k].x());
    y.emplace_back(track.t[k], track.x[k].y());
    z.emplace_back(track.t[k], track.x[k].z());
    top = std::max(top, track.x[k].maxCoeff());
  }
  for (const TimedEvent& e : events) {
    if (e.reference_s) marks_reference.emplace_back(*e.reference_s, 1.05 * top);
    if (e.run_s) marks_run.emplace_back(*e.run_s, 0.95 * top);
  }
  bool drawn = plot_lines(dir / (v.body + "-trajectory.png"),
                          scene.name + ": " + v.body + " centre (event times marked)", "t [s]",
                          "position [m]",
                          {{"x", x, "lines lw 2"},
                           {"y", y, "lines lw 2"},
                           {"z", z, "lines lw 2"},
                           {"reference events", marks_reference, "impulses lw 2 dt 2"},
                           {"flotsam events", marks_run, "impulses lw 1"}});
  std::vector<PlotSeries> levels;
  for (const ProbeSpec& p : scene.probes)
    if (p.quantity == ProbeQuantity::FreeSurface)
      levels.push_back(
          {p.name, read_probe(dir / "probes.csv", "free-surface", p.name), "lines lw 2"});
  if (!levels.empty())
    drawn = plot_lines(dir / "free-surface.png", scene.name + ": free-surface levels", "t [s]",
                       "z [m]", levels) &&
            drawn;
  return drawn;
}

}  // namespace flotsam
