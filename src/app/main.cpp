// The flotsam command line (DESIGN.md "Contracts: Command line").
// Exit codes: 0 done, 2 bad input (scene, mesh, option), 3 stopped by the watchdog, 1 internal.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <limits>

#include "flotsam/core/errors.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/run/bench.hpp"
#include "flotsam/run/compare_impact.hpp"
#include "flotsam/run/runner.hpp"
#include "flotsam/run/simulation.hpp"
#include "flotsam/run/validate_all.hpp"
#include "flotsam/run/validation.hpp"

namespace {

using namespace flotsam;

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) out.push_back(parse_override(s));
  return out;
}

int check(const std::string& file, const std::vector<std::string>& sets) {
  const Scene scene = load_scene(file, parse_overrides(sets));
  Simulation sim(scene);
  const Model& m = sim.model();
  const double dt = sim.next_dt();
  std::cout << "scene " << scene.file.string() << " (" << scene.name << "): valid\n"
            << "  " << scene.dimensions << "D, dx = " << m.k.dx << " m, h = " << m.k.h
            << " m, c = " << m.k.c << " m/s\n"
            << "  fluid particles: " << sim.particle_count() << "\n"
            << "  wall particles: " << sim.state().solids.size() - m.bodies.particles.size() << "\n"
            << "  bodies: " << m.bodies.bodies.size() << " (" << m.bodies.particles.size()
            << " body particles)\n"
            << "  frontiers: " << scene.frontiers.size() << ", probes: " << scene.probes.size()
            << "\n"
            << "  first dt = " << dt << " s, about "
            << number_text(std::ceil((scene.time.end - scene.time.start) / dt))
            << " steps to t = " << scene.time.end << " s";
  if (scene.time.settle > 0.0 && !m.dry)
    std::cout << ", after about " << number_text(std::ceil(scene.time.settle / dt))
              << " steps of settling (time.settle, bodies held)";
  std::cout << "\n  stages:";
  for (const std::string& s : m.stages) std::cout << " " << s;
  std::cout << " output\n";
  for (const std::string& note : m.setup_notes) std::cout << "  " << note << "\n";
  return 0;
}

int run(const std::string& file, const std::vector<std::string>& sets, const RunOptions& opt) {
  const Scene scene = load_scene(file, parse_overrides(sets));
  const RunResult r = run_scene(scene, opt);
  if (r.exit_code == 3) std::cerr << "flotsam: run stopped as unstable: " << r.summary.message << "\n";
  return r.exit_code;
}

// The command line as a shell would read it back, for the validation report's header.
std::string command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_./=:,+@%") == std::string::npos;
    std::string quoted = "'";
    for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += (i ? " " : "") + (plain ? arg : quoted + "'");
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flotsam: rigid bodies carried by free-surface flows (weakly compressible SPH)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", flotsam::flotsam_version());

  std::string scene_file, out_dir = "out", case_dir;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;

  // Ranges with integer ends: CLI11's NonNegativeNumber names 1.8e308 in all its 309 digits.
  const CLI::Range kThreadCount(0, 4096);

  CLI::App* run_cmd = app.add_subcommand("run", "run one simulation");
  run_cmd->add_option("scene", scene_file, "scene file (YAML)")->required();
  run_cmd->add_option("-o,--out", out_dir, "output directory");
  run_cmd->add_option("--set", sets, "override a scene key: KEY=VALUE (dotted path)");
  run_cmd->add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(kThreadCount);
  run_cmd->add_flag("--quiet", quiet, "no progress bar or log on stderr");
  std::string restart;
  run_cmd->add_option("--restart", restart,
                      "continue from a checkpoint (DIR/checkpoint.h5), appending to -o DIR");

  CLI::App* check_cmd = app.add_subcommand("check", "validate a scene and print what it builds");
  check_cmd->add_option("scene", scene_file, "scene file (YAML)")->required();
  check_cmd->add_option("--set", sets, "override a scene key: KEY=VALUE");

  ValidateOptions vopt;
  std::string all_dir;
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "run a case at each of its resolutions; error vs run time");
  CLI::Option* case_opt =
      validate_cmd->add_option("case", case_dir, "case folder (holding scene.yaml)");
  validate_cmd
      ->add_option("--all", all_dir,
                   "every case under this folder, with a report (index.html, report.md) in -o")
      ->excludes(case_opt);
  validate_cmd->add_option("-o,--out", out_dir, "output directory");
  validate_cmd->add_option("--set", sets, "override a scene key for every run: KEY=VALUE");
  validate_cmd->add_option("--threads", threads, "OpenMP threads")->check(kThreadCount);
  validate_cmd->add_option("--levels", vopt.levels, "run only the first N resolutions")
      ->check(CLI::Range(0, 1000));
  validate_cmd->add_flag("--quiet", quiet, "no progress bar");

  CLI::App* compare_cmd = app.add_subcommand(
      "compare-impact", "run a scene with the paper's impact model and with Bullet's contacts");
  compare_cmd->add_option("scene", scene_file, "scene file (YAML)")->required();
  compare_cmd->add_option("-o,--out", out_dir, "output directory");
  compare_cmd->add_option("--set", sets, "override a scene key for both runs: KEY=VALUE");
  compare_cmd->add_option("--threads", threads, "OpenMP threads");
  compare_cmd->add_flag("--quiet", quiet, "no progress bar");

  BenchOptions bopt;
  CLI::App* bench_cmd = app.add_subcommand("bench", "fluid-step throughput on this machine");
  bench_cmd->add_option("--particles", bopt.particles, "about this many fluid particles")
      ->check(CLI::Range(1L, 2'000'000'000L));
  bench_cmd->add_option("--steps", bopt.steps, "timed steps (after a warm-up)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  bench_cmd->add_option("--warmup", bopt.warmup, "untimed steps first")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  bench_cmd->add_option("--threads", bopt.threads, "OpenMP threads")->check(kThreadCount);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line, like every other bad input (CLI11's own output adds a second one).
    std::cerr << "flotsam: " << e.what() << " (flotsam --help lists the options)\n";
    return 2;
  }

  try {
    RunOptions opt{out_dir, restart, threads, quiet};
    if (*run_cmd) return run(scene_file, sets, opt);
    if (*check_cmd) return check(scene_file, sets);
    if (*validate_cmd) {
      vopt.run = opt;
      vopt.overrides = parse_overrides(sets);
      if (!all_dir.empty()) return validate_all(all_dir, {vopt, command_line(argc, argv)});
      if (case_dir.empty()) throw InputError("validate needs a CASE_DIR, or --all CASES_DIR");
      const ValidateOutcome outcome = validate_case(case_dir, vopt);
      if (outcome.exit_code == 3)
        std::cerr << "flotsam: run stopped as unstable: " << outcome.message << "\n";
      return outcome.exit_code;
    }
    if (*compare_cmd) return compare_impact(scene_file, {opt, parse_overrides(sets)});
    if (*bench_cmd) {
      std::cout << bench_json(run_bench(bopt)) << std::endl;
      return 0;
    }
  } catch (const flotsam::InputError& e) {
    std::cerr << "flotsam: " << e.what() << "\n";
    return 2;
  } catch (const flotsam::UnstableRun& e) {
    std::cerr << "flotsam: unstable: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "flotsam: out of memory: the scene needs more memory than this machine gives; "
                 "a coarser resolution.dx (fewer particles) or a smaller domain needs less\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "flotsam: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
