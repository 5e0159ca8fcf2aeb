// Google Benchmark micro-benchmarks of the hot pieces of a step (issue #6): the kernel
// profiles, the neighbour grid's sort and row search, and the fluid rates on a jittered block.
// Built with the project, never run by ctest:
//   ./build/tests/bench/flotsam_microbench [--benchmark_filter=Rates]
// Items per second are kernel evaluations, points or particles.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>
#include <vector>

#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/kernels.hpp"
#include "flotsam/sph/neighbour_grid.hpp"

using namespace flotsam;

namespace {

template <KernelShape S>
void BM_KernelDerivative(benchmark::State& state) {
  std::vector<double> q(4096);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = 2.0 * (i + 0.5) / q.size();
  for (auto _ : state) {
    double sum = 0.0;
    for (double v : q) sum += Kernel::profile_derivative(S, v);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * q.size());
}
BENCHMARK(BM_KernelDerivative<KernelShape::CubicSpline>);
BENCHMARK(BM_KernelDerivative<KernelShape::AntiClustering>);
BENCHMARK(BM_KernelDerivative<KernelShape::WendlandC2>);

// A jittered cube of n^3 particles, h = 1.3 dx, sorted into its grid, with small random
// velocities and densities: the bulk of `flotsam bench`'s block.
struct Block {
  FluidConstants k;
  FluidParticles f;
  NeighbourGrid grid;
  explicit Block(int n) {
    k.dx = 0.01;
    k.h = 1.3 * k.dx;
    k.c = 40.0;
    k.mass = k.rho_ref * k.dx * k.dx * k.dx;
    k.pressure_gradient_scale = 1.0 / lattice_gradient_consistency(k.pressure, 3, k.h, k.dx);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    int id = 0;
    for (int c = 0; c < n; ++c)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a)
          f.push_back(
              Vec3((a + 0.5 + u(rng)) * k.dx, (b + 0.5 + u(rng)) * k.dx, (c + 0.5 + u(rng)) * k.dx),
              Vec3(u(rng), u(rng), u(rng)), k.rho_ref * (1.0 + 0.01 * u(rng)), id++);
    grid = NeighbourGrid(Box{Vec3::Zero(), Vec3::Constant(n * k.dx)}, 2.0 * k.h, 3);
    std::vector<std::uint32_t> order;
    grid.sort(f.x.data(), f.y.data(), f.z.data(), f.size(), order);
    std::vector<double> scratch;
    std::vector<std::int32_t> scratch_id;
    f.permute(order, scratch, scratch_id);
    f.pvx = f.vx, f.pvy = f.vy, f.pvz = f.vz, f.prho = f.rho;
    f.p.resize(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) f.p[i] = k.c * k.c * (f.prho[i] - k.rho_ref);
  }
};

void BM_GridSort(benchmark::State& state) {
  omp_set_num_threads(1);
  Block b(static_cast<int>(state.range(0)));
  std::vector<std::uint32_t> order;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        b.grid.sort(b.f.x.data(), b.f.y.data(), b.f.z.data(), b.f.size(), order));
  state.SetItemsProcessed(state.iterations() * b.f.size());
}
BENCHMARK(BM_GridSort)->Arg(32)->Arg(64);

void BM_RowsWithin(benchmark::State& state) {
  Block b(32);
  std::array<NeighbourGrid::Range, 9> rows;
  for (auto _ : state)
    for (std::size_t i = 0; i < b.f.size(); ++i)
      benchmark::DoNotOptimize(
          b.grid.neighbour_rows_within(b.f.x[i], b.f.y[i], b.f.z[i], 2.0 * b.k.h, rows));
  state.SetItemsProcessed(state.iterations() * b.f.size());
}
BENCHMARK(BM_RowsWithin);

// The whole fluid-fluid rates pass, one thread: particles per second.
void BM_FluidRates(benchmark::State& state) {
  omp_set_num_threads(1);
  Block b(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    compute_fluid_rates(b.k, b.f, b.grid, {});
    benchmark::DoNotOptimize(b.f.ax.data());
  }
  state.SetItemsProcessed(state.iterations() * b.f.size());
}
BENCHMARK(BM_FluidRates)->Arg(24)->Arg(48)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
