// `flotsam bench`: throughput of the full default fluid step (semi-analytic walls, delta-SPH,
// anti-clustering pressure kernel) on a 3D dam-break water block of about N particles in a
// closed box (DESIGN.md contract). Prints one JSON object.
#pragma once
#include <map>
#include <string>

namespace flotsam {

struct BenchOptions {
  long particles = 100000;
  int steps = 100;
  int warmup = 10;
  int threads = 0;
};

struct BenchResult {
  long particles = 0;
  int steps = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  double neighbours_per_particle = 0.0;
  double candidates_inside = 0.0;  // share of the candidates the rates visit that are neighbours
  int threads = 1;
  double setup_s = 0.0;
  // Bytes per fluid particle of what grows with the particles: the particle arrays, the grids
  // and the step's scratch (the wall tables and the code are not counted).
  double memory_bytes_per_particle = 0.0;
  double max_rss_bytes = 0.0;  // peak resident memory of the process
  std::map<std::string, double> stages_s;
};

BenchResult run_bench(const BenchOptions& options);
std::string bench_json(const BenchResult& r);

}  // namespace flotsam
