#include "flotsam/run/bench.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>

#include "flotsam/io/summary_json.hpp"
#include "flotsam/run/simulation.hpp"

namespace flotsam {
namespace {

// A column a x a x 2a of water at the left end of a closed 4a x a x 3a tank, dx = a / n.
Scene bench_scene(long particles) {
  const int n = std::max(4, static_cast<int>(std::lround(std::cbrt(particles / 2.0))));
  const double a = 0.5, dx = a / n;
  Scene s;
  s.name = "bench";
  s.file = "bench";
  s.dimensions = 3;
  s.fluid.sound_speed = 10.0 * std::sqrt(2.0 * 9.81 * 2.0 * a);
  s.resolution.dx = dx;
  s.time.end = 1e9;
  s.frontiers.emplace_back();
  s.frontiers.back().name = "tank";
  s.frontiers.back().box = Box{Vec3(0, 0, 0), Vec3(4 * a, a, 3 * a)};
  s.fluid_blocks.emplace_back();
  s.fluid_blocks.back().box = Box{Vec3(0, 0, 0), Vec3(a, a, 2 * a)};
  return s;
}

// Neighbours inside the support per particle, and the share of the candidates that the rates
// visit (the trimmed rows of neighbour_rows_within) that are neighbours.
std::pair<double, double> neighbour_counts(const Simulation& sim) {
  const State& s = sim.state();
  const double support = 2.0 * sim.model().k.h, support2 = support * support;
  long total = 0, candidates = 0;
  const std::size_t n = s.fluid.size();
#pragma omp parallel for reduction(+ : total, candidates)
  for (std::size_t i = 0; i < n; ++i) {
    std::array<NeighbourGrid::Range, 9> rows;
    const Vec3 xi = s.fluid.position(i);
    const int nr = s.grid.neighbour_rows_within(xi.x(), xi.y(), xi.z(), support, rows);
    for (int r = 0; r < nr; ++r) {
      candidates += rows[r].second - rows[r].first;
      for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j)
        if (j != i && (xi - s.fluid.position(j)).squaredNorm() < support2) ++total;
    }
  }
  return {n ? static_cast<double>(total) / n : 0.0,
          candidates ? static_cast<double>(total) / candidates : 0.0};
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(bench_scene(o.particles));
  for (int i = 0; i < o.warmup; ++i) sim.step();
  BenchResult r;
  r.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::map<std::string, double> before = sim.state().stage_seconds;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < o.steps; ++i) sim.step();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& [stage, seconds] : sim.state().stage_seconds)
    r.stages_s[stage] = seconds - (before.count(stage) ? before.at(stage) : 0.0);
  r.particles = sim.particle_count();
  r.steps = o.steps;
  r.threads = omp_get_max_threads();
  r.particle_steps_per_s = r.wall_s > 0 ? static_cast<double>(r.particles) * r.steps / r.wall_s : 0;
  std::tie(r.neighbours_per_particle, r.candidates_inside) = neighbour_counts(sim);
  const State& st = sim.state();
  const double bytes = static_cast<double>(
      st.fluid.memory_bytes() + st.grid.memory_bytes() + st.solid_grid.memory_bytes() +
      st.order.capacity() * sizeof(std::uint32_t) + st.scratch.capacity() * sizeof(double) +
      st.scratch_id.capacity() * sizeof(std::int32_t) +
      st.diagnostics.wall_distance.capacity() * sizeof(double));
  r.memory_bytes_per_particle = r.particles ? bytes / r.particles : 0.0;
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) r.max_rss_bytes = 1024.0 * usage.ru_maxrss;
  return r;
}

std::string bench_json(const BenchResult& r) {
  std::ostringstream s;
  s << "{\"particles\": " << r.particles << ", \"steps\": " << r.steps
    << ", \"wall_s\": " << json_number(r.wall_s)
    << ", \"particle_steps_per_s\": " << json_number(r.particle_steps_per_s)
    << ", \"neighbours_per_particle\": " << json_number(r.neighbours_per_particle)
    << ", \"candidates_inside\": " << json_number(r.candidates_inside)
    << ", \"threads\": " << r.threads << ", \"setup_s\": " << json_number(r.setup_s)
    << ", \"memory_bytes_per_particle\": " << json_number(r.memory_bytes_per_particle)
    << ", \"max_rss_bytes\": " << json_number(r.max_rss_bytes) << ", \"stages_s\": {";
  bool first = true;
  for (const auto& [stage, seconds] : r.stages_s) {
    s << (first ? "" : ", ") << "\"" << json_escape(stage) << "\": " << json_number(seconds);
    first = false;
  }
  s << "}}";
  return s.str();
}

}  // namespace flotsam
