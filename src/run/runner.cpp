#include "flotsam/run/runner.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "flotsam/io/bodies_csv.hpp"
#include "flotsam/io/fields_h5.hpp"
#include "flotsam/io/probes_csv.hpp"
#include "flotsam/io/progress.hpp"
#include "flotsam/io/resume_outputs.hpp"
#include "flotsam/io/run_log.hpp"
#include "flotsam/run/probes.hpp"
#include "flotsam/run/simulation.hpp"
#include "flotsam/run/validation.hpp"

namespace flotsam {

const char* flotsam_version() {
#ifdef FLOTSAM_VERSION
  return FLOTSAM_VERSION;
#else
  return "unknown";
#endif
}

namespace {

// One frame of every particle: fluid first, then wall particles.
void write_frame(FieldsWriter& writer, const Simulation& sim) {
  const State& s = sim.state();
  const FluidParticles& f = s.fluid;
  const SolidParticles& w = s.solids;
  const std::size_t nf = f.size(), n = nf + w.size();
  std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n), rho(n), p(n);
  std::vector<std::int8_t> kind(n, 0);
  std::vector<std::int32_t> body(n, -1);
  const FluidConstants& k = sim.model().k;
  const double c2 = k.c * k.c, rho_ref = k.rho_ref;  // for the walls' density, from eq. (3)
  for (std::size_t i = 0; i < nf; ++i) {
    x[i] = f.x[i], y[i] = f.y[i], z[i] = f.z[i];
    vx[i] = f.vx[i], vy[i] = f.vy[i], vz[i] = f.vz[i];
    rho[i] = f.rho[i], p[i] = k.pressure_of(f.rho[i]);
  }
  for (std::size_t j = 0; j < w.size(); ++j) {
    const std::size_t i = nf + j;
    x[i] = w.x[j], y[i] = w.y[j], z[i] = w.z[j];
    vx[i] = w.vx[j], vy[i] = w.vy[j], vz[i] = w.vz[j];
    p[i] = w.p[j], rho[i] = rho_ref + w.p[j] / c2;
    kind[i] = w.kind[j], body[i] = w.body[j];
  }
  writer.write({s.t, x, y, z, vx, vy, vz, rho, p, kind, body});
}

void write_probes(ProbesWriter& writer, const Simulation& sim) {
  const State& s = sim.state();
  std::vector<double> pressure(s.fluid.size());
  for (std::size_t i = 0; i < pressure.size(); ++i)
    pressure[i] = sim.model().k.pressure_of(s.fluid.rho[i]);
  const ProbeContext ctx{sim.model().k, s.fluid, pressure, s.grid,
                         sim.model().walls ? &*sim.model().walls : nullptr, sim.model().floor_z};
  for (const ProbeSpec& probe : sim.model().scene.probes)
    for (const ProbeValue& v : measure_probe(probe, ctx)) writer.write(s.t, probe.name, v.quantity, v.value);
}

// What the last bodies.csv rows were written with: the contact force reported is the mean since.
struct LastBodyRow {
  double t = 0.0;
  std::vector<Vec3> impulses;
  bool written = false;
};

// One row per body: its state at t, the fluid's load on it (eq. 7-8) and the contact force: the
// mean since the previous row (Bullet's impulses act within single steps; the paper's force is
// smooth), the force at t on the first row; 0 with impact.model none.
void write_bodies(BodiesWriter& writer, const Simulation& sim, LastBodyRow& last) {
  const State& s = sim.state();
  const std::vector<Vec3> impulses =
      s.contact_impulses.empty() ? std::vector<Vec3>(s.contact_loads.size(), Vec3::Zero())
                                 : s.contact_impulses;
  const std::vector<BodyModel>& bodies = sim.model().bodies.bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyKinematics& k = s.body_kinematics[i];
    BodyRow row;
    row.body = bodies[i].name;
    row.centre = k.centre;
    row.rotation = Eigen::Quaterniond(k.rotation).normalized();
    row.velocity = k.velocity;
    row.angular_velocity = k.angular_velocity;
    row.fluid_force = s.body_loads[i].force;
    row.fluid_moment = s.body_loads[i].moment;
    row.contact_force = last.written && s.t > last.t
                            ? ((impulses[i] - last.impulses[i]) / (s.t - last.t)).eval()
                            : s.contact_loads[i].force;
    writer.write(s.t, row);
  }
  last = {s.t, impulses, true};
}

// Output times on a fixed grid t_start + k * every, robust to rounding.
struct Schedule {
  double start, every;
  long next = 0;
  bool due(double t) const { return every > 0 && t >= start + next * every - 1e-9 * every; }
  void advance(double t) {
    while (due(t)) ++next;
  }
};

}  // namespace

// A folder that cannot be made or written is bad input (an option), found before set-up rather
// than as an internal error from the first file written.
void prepare_output_folder(const std::filesystem::path& dir) {
  const SourceLocation where{"-o " + dir.string(), 0, 0, ""};
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(where, "the output folder cannot be made (" +
                                (ec ? ec.message() : std::string("a file has that name")) +
                                "); give -o a folder you may write to");
  const std::filesystem::path probe = dir / ".flotsam-write-test";
  if (!std::ofstream(probe))
    throw InputError(where,
                     "the output folder cannot be written to; give -o a folder you may "
                     "write to");
  std::filesystem::remove(probe, ec);
}

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  prepare_output_folder(options.out_dir);
  const auto summary_file = options.out_dir / "summary.json";
  const bool restart = !options.restart.empty();
  RunLog log(options.out_dir / "run.log", !options.quiet, restart);
  RunResult result;
  RunSummary& sum = result.summary;
  sum.version = flotsam_version();
  sum.scene = scene.file.string();
  sum.dimensions = scene.dimensions;
  sum.dx = scene.resolution.dx;
  sum.threads = omp_get_max_threads();
  sum.status = "running";

  std::optional<Simulation> sim;
  std::optional<Checkpoint> resumed;
  try {
    sim.emplace(scene);
    if (restart) {
      try {
        resumed = read_checkpoint(options.restart);
        sim->restore(*resumed);
      } catch (const InputError& e) {  // the option at fault, as -o's errors name theirs
        throw InputError(SourceLocation{"--restart " + options.restart.string(), 0, 0, ""},
                         e.detail());
      }
    }
  } catch (const InputError& e) {
    sum.status = "error";
    sum.message = e.what();
    write_summary(summary_file, sum);
    throw;
  }
  const Model& model = sim->model();
  sum.n_fluid = sim->particle_count();
  sum.n_body_particles = static_cast<long>(model.bodies.particles.size());
  sum.n_wall_particles = static_cast<long>(sim->state().solids.size()) - sum.n_body_particles;
  sum.n_bodies = static_cast<int>(model.bodies.bodies.size());
  sum.stages = model.stages;
  sum.stages.push_back("output");
  write_summary(summary_file, sum);
  log.line("scene " + scene.file.string() + ": " + std::to_string(scene.dimensions) + "D, " +
           std::to_string(sum.n_fluid) + " fluid particles, dx = " + std::to_string(sum.dx) +
           " m, " + std::to_string(sum.threads) + " threads");
  for (const std::string& note : model.setup_notes) log.line(note);
  std::string stages = "stages:";
  for (const std::string& s : sum.stages) stages += " " + s;
  log.line(stages);

  // On a restart the outputs continue from the checkpoint's time: later rows and frames (written
  // by the interrupted run after its last checkpoint) are dropped, new ones appended.
  const double t_resume = sim->state().t;
  if (restart) {
    keep_rows_up_to(options.out_dir / "probes.csv", t_resume);
    keep_rows_up_to(options.out_dir / "bodies.csv", t_resume);
    log.line("restarted from " + options.restart.string() + " at t = " + std::to_string(t_resume) +
             " s, step " + std::to_string(sim->state().steps));
  }
  std::optional<FieldsWriter> fields;
  if (scene.output.fields)
    fields.emplace(options.out_dir, restart ? std::optional<double>(t_resume) : std::nullopt);
  std::optional<ProbesWriter> probes;
  if (!scene.probes.empty()) probes.emplace(options.out_dir / "probes.csv", restart);
  const double probe_every =
      scene.output.probes_every > 0 ? scene.output.probes_every : scene.output.every / 10.0;
  Schedule frame_times{scene.time.start, scene.output.every};
  Schedule probe_times{scene.time.start, probe_every};
  std::optional<BodiesWriter> bodies;
  if (!model.bodies.bodies.empty()) bodies.emplace(options.out_dir / "bodies.csv", restart);
  Schedule body_times{scene.time.start,
                      scene.output.bodies_every > 0 ? scene.output.bodies_every : probe_every};
  Schedule checkpoint_times{scene.time.start, scene.output.checkpoint_every};
  checkpoint_times.advance(scene.time.start);  // the start is no checkpoint
  const std::vector<Schedule*> schedules = {&frame_times, &probe_times, &body_times,
                                            &checkpoint_times};
  if (resumed) {
    const std::vector<std::int64_t>& next = resumed->integer("output_schedules", schedules.size());
    for (std::size_t i = 0; i < schedules.size(); ++i) schedules[i]->next = static_cast<long>(next[i]);
  }
  LastBodyRow last_row;
  if (resumed) {  // the rows before the checkpoint were written with these
    const std::vector<double>& r = resumed->real("last_body_row");
    last_row.written = r.size() >= 1 && r[0] > 0.0;
    last_row.t = r.size() >= 2 ? r[1] : 0.0;
    for (std::size_t k = 2; k + 2 < r.size(); k += 3) last_row.impulses.emplace_back(r[k], r[k + 1], r[k + 2]);
  }
  auto save_checkpoint = [&]() {
    Checkpoint c = sim->snapshot();
    c.version = flotsam_version();
    std::vector<std::int64_t>& next = c.integers["output_schedules"];
    for (const Schedule* s : schedules) next.push_back(s->next);
    std::vector<double>& r = c.reals["last_body_row"];
    r = {last_row.written ? 1.0 : 0.0, last_row.t};
    for (const Vec3& v : last_row.impulses) r.insert(r.end(), {v.x(), v.y(), v.z()});
    write_checkpoint(options.out_dir / "checkpoint.h5", c);
  };
  Progress progress(scene.time.start, scene.time.end, !options.quiet);
  std::map<std::string, double> output_seconds;

  auto emit = [&]() {
    const auto t0 = std::chrono::steady_clock::now();
    const double t = sim->state().t;
    if (fields && frame_times.due(t)) {
      sim->prepare_frame();
      write_frame(*fields, *sim), frame_times.advance(t);
    }
    if (probes && probe_times.due(t)) write_probes(*probes, *sim), probe_times.advance(t);
    if (bodies && body_times.due(t)) write_bodies(*bodies, *sim, last_row), body_times.advance(t);
    output_seconds["output"] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  const auto start = std::chrono::steady_clock::now();
  try {
    if (!restart && scene.time.settle > 0.0 && !model.dry) {
      log.line("settling the fluid for " + number_text(scene.time.settle) +
               " s before the start, bodies held (time.settle; no output meanwhile)");
      sim->settle();
      std::ostringstream s;
      s << "settled in " << sim->state().settle_steps << " steps (the water stopped at "
        << sim->state().settle_stops << " peaks of its kinetic energy); the largest fluid speed "
        << "then, " << sim->state().settle_residual_speed << " m/s, was set to zero";
      log.line(s.str());
    }
    if (!restart) emit();  // a restart's outputs at t_resume are written already
    while (sim->state().t < scene.time.end - 1e-12) {
      sim->step();
      emit();
      if (checkpoint_times.due(sim->state().t)) {
        checkpoint_times.advance(sim->state().t);
        save_checkpoint();
      }
      progress.update(sim->state().t, sim->state().steps);
    }
    sum.status = "ok";
    save_checkpoint();  // a clean stop: the run can be extended (a later time.end) from here
  } catch (const UnstableRun& e) {
    sum.status = "unstable";
    sum.message = e.what();
    result.exit_code = 3;
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum.steps = sim->state().steps;
  sum.t_end = sim->state().t;
  sum.wall_s = wall;
  const long steps_here = sum.steps - (resumed ? resumed->integer("counters")[0] : 0) +
                         sim->state().settle_steps;
  sum.particle_steps_per_s = wall > 0 ? static_cast<double>(sum.n_fluid) * steps_here / wall : 0.0;
  sum.stages_s = sim->state().stage_seconds;
  sum.stages_s["output"] = output_seconds["output"];
  sum.extra["dt_first"] = sim->state().dt_first;
  if (restart) sum.extra["restarted_at"] = t_resume;  // wall_s and the speed: this part only
  if (const long settle = sim->state().settle_steps; settle > 0) {  // in wall_s and the speed
    sum.extra["settle_s"] = scene.time.settle;
    sum.extra["settle_steps"] = static_cast<double>(settle);
    sum.extra["settle_residual_speed"] = sim->state().settle_residual_speed;
  }
  sum.extra["sound_speed"] = model.k.c;
  sum.extra["h"] = model.k.h;
  if (const double seen = sim->state().density_max_seen; seen > 0.0) {  // a step was checked
    const double rho_ref = model.k.rho_ref;
    sum.extra["density_ratio_min"] = sim->state().density_min_seen / rho_ref;
    sum.extra["density_ratio_max"] = seen / rho_ref;
    std::ostringstream s;
    s << "fluid density within [" << sim->state().density_min_seen / rho_ref << ", "
      << seen / rho_ref << "] rho0 over the steps run (the watchdog allows ["
      << scene.watchdog.min_density_ratio << ", " << scene.watchdog.max_density_ratio
      << "]); the largest pressure is " << model.k.pressure_of(seen) << " Pa";
    log.line(s.str());
  }
  if (!model.openings.empty())
    sum.extra["fluid_left_through_openings"] = static_cast<double>(sim->state().fluid_left);
  if (const long spray = sim->state().spray_removed; spray > 0) {
    sum.extra["spray_particles_removed"] = static_cast<double>(spray);
    std::ostringstream s;
    s << "took out " << spray << " spray particles (isolated droplets whose density left the "
      << "watchdog's range; " << 100.0 * spray / sum.n_fluid << "% of the fluid)";
    log.line(s.str());
  }
  if (!model.bodies.bodies.empty()) {
    sum.extra["body_dx"] = scene.body_dx();
    sum.extra["capped_body_accelerations"] = static_cast<double>(sim->state().capped_accelerations);
  }
  write_summary(summary_file, sum);
  std::ostringstream end;
  end << (sum.status == "ok" ? "done" : "STOPPED (unstable)") << ": t = " << sum.t_end << " s, "
      << sum.steps << " steps in " << wall << " s, " << sum.particle_steps_per_s
      << " particle-steps/s";
  log.line(end.str());
  if (!sum.message.empty()) log.line(sum.message);
  // A case with a reference also gets its comparison plot and its error in the log.
  if (sum.status == "ok" && scene.validation) {
    plot_comparison(scene, options.out_dir);
    for (const MetricValue& m : evaluate_metric(scene, options.out_dir))
      log.line("error against the reference: " + m.metric + " = " + std::to_string(m.error));
  }
  return result;
}

}  // namespace flotsam
