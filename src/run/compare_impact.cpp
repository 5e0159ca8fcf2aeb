#include "flotsam/run/compare_impact.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/io/summary_json.hpp"
#include "flotsam/run/impact_metrics.hpp"
#include "flotsam/run/plots.hpp"

namespace flotsam {
namespace {

struct ModelRun {
  std::string name;  // the scene's word for the model
  ImpactModel model;
};

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

int compare_impact(const std::filesystem::path& scene_file, const CompareImpactOptions& options) {
  const std::filesystem::path out = options.run.out_dir;
  std::filesystem::create_directories(out);
  const std::vector<ModelRun> models = {{"boundary-force", ImpactModel::BoundaryForce},
                                        {"bullet", ImpactModel::Bullet}};
  std::ofstream csv(out / "impact_compare.csv");
  csv << "model,metric,value\n";
  std::vector<PlotSeries> series;
  int exit_code = 0;
  for (const ModelRun& m : models) {
    Scene scene = load_scene(scene_file, options.overrides);
    if (scene.bodies.empty())
      throw InputError(scene_file.string() + ": compare-impact needs a scene with bodies");
    scene.impact.model = m.model;
    RunOptions run = options.run;
    run.out_dir = out / m.name;
    const RunResult result = run_scene(scene, run);
    if (result.exit_code != 0) exit_code = result.exit_code;
    // The same set-up the run had: its bodies (mass, inertia, mesh) and all its frontiers.
    const WallGeometry walls = build_all_wall_geometry(scene);
    const BodySetup setup = build_bodies(scene, walls, 2.0 * scene.h());
    const std::vector<BodyTrack> tracks = read_body_tracks(run.out_dir / "bodies.csv");
    const ImpactReport report =
        analyse_impacts(tracks, setup, walls, scene.dimensions, scene.fluid_blocks.empty());
    auto row = [&](const std::string& metric, double value) {
      csv << m.name << "," << metric << "," << number(value) << "\n";
    };
    for (std::size_t k = 0; k < report.events.size(); ++k) {
      const ImpactEvent& e = report.events[k];
      std::string who;
      for (int b : e.bodies) who += (who.empty() ? "" : "+") + tracks[b].name;
      const std::string prefix = "impact" + std::to_string(k + 1) + "_" + who + "_";
      row(prefix + "t_start_s", e.t_start);
      if (e.ongoing) {  // in contact at the end: resting, or still landing
        row(prefix + "in_contact_at_end", 1.0);
        continue;
      }
      row(prefix + "restitution", e.restitution);
      row(prefix + "energy_change", e.energy_change);
      if (e.bodies.size() >= 2) row(prefix + "momentum_change", e.momentum_change);
    }
    row("impacts", static_cast<double>(report.events.size()));
    row("largest_penetration_m", report.largest_penetration);
    row("largest_penetration_over_body_dx", report.largest_penetration / scene.body_dx());
    row("wall_s", result.summary.wall_s);
    row("steps", static_cast<double>(result.summary.steps));
    row("status_ok", result.summary.status == "ok" ? 1.0 : 0.0);
    // Trajectories: the coordinates that move.
    for (const BodyTrack& tr : tracks)
      for (int c = 0; c < 3; ++c) {
        double lo = tr.x.front()[c], hi = lo;
        for (const Vec3& x : tr.x) lo = std::min(lo, x[c]), hi = std::max(hi, x[c]);
        if (hi - lo <= 1e-9) continue;
        PlotSeries s;
        s.title = tr.name + " " + std::string(1, "xyz"[c]) + " (" + m.name + ")";
        s.style = m.model == ImpactModel::Bullet ? "lines lw 2 dt 2" : "lines lw 2";
        for (std::size_t i = 0; i < tr.t.size(); ++i) s.points.emplace_back(tr.t[i], tr.x[i][c]);
        series.push_back(std::move(s));
      }
  }
  plot_lines(out / "impact_trajectories.png", "centre of mass under both impact models", "t (s)",
             "position (m)", series);
  if (!options.run.quiet)
    std::cerr << "flotsam: compare-impact wrote " << (out / "impact_compare.csv").string() << "\n";
  return exit_code;
}

}  // namespace flotsam
