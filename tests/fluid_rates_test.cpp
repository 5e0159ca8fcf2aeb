// The fluid rates eq. (1)-(2) on small particle sets: the identities they must keep
// (momentum conservation, Galilean invariance, hydrostatic balance, dissipation) and golden
// values on a perturbed lattice, so that a refactor that changes the physics is caught.
#include "flotsam/sph/fluid_rates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace flotsam;

namespace {

struct Cloud {
  FluidConstants k;
  FluidParticles f;
  NeighbourGrid grid;
};

// A jittered lattice block of n^d particles with spacing dx, sorted into the grid.
Cloud make_cloud(int dim, int n, double jitter, unsigned seed) {
  Cloud c;
  c.k.dim = dim;
  c.k.dx = 0.01;
  c.k.h = 1.3 * c.k.dx;
  c.k.c = 20.0;
  c.k.mass = c.k.rho_ref * std::pow(c.k.dx, dim);
  c.k.pressure_gradient_scale =
      1.0 / lattice_gradient_consistency(c.k.pressure, dim, c.k.h, c.k.dx);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  int id = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < (dim == 3 ? n : 1); ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p((i + 0.5 + u(rng)) * c.k.dx, dim == 3 ? (j + 0.5 + u(rng)) * c.k.dx : 0.0,
                     (k + 0.5 + u(rng)) * c.k.dx);
        c.f.push_back(p, Vec3::Zero(), c.k.rho_ref, id++);
      }
  const double side = n * c.k.dx;
  c.grid = NeighbourGrid(Box{Vec3::Zero(), Vec3(side, dim == 3 ? side : 0.0, side)},
                         2.0 * c.k.h, dim);
  std::vector<std::uint32_t> order;
  EXPECT_EQ(c.grid.sort(c.f.x.data(), c.f.y.data(), c.f.z.data(), c.f.size(), order), -1);
  std::vector<double> scratch;
  std::vector<std::int32_t> scratch_id;
  c.f.permute(order, scratch, scratch_id);
  const std::size_t m = c.f.size();
  c.f.pvx = c.f.vx, c.f.pvy = c.f.vy, c.f.pvz = c.f.vz;
  c.f.prho = c.f.rho;
  c.f.p.assign(m, 0.0);
  return c;
}

void set_random_fields(Cloud& c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // In the order of creation, so that each particle's fields do not depend on the order the
  // grid sorts particles into.
  std::vector<std::size_t> by_id(c.f.size());
  for (std::size_t i = 0; i < c.f.size(); ++i) by_id[c.f.id[i]] = i;
  for (std::size_t i : by_id) {
    c.f.pvx[i] = u(rng), c.f.pvz[i] = u(rng);
    c.f.pvy[i] = c.k.dim == 3 ? u(rng) : 0.0;
    c.f.prho[i] = c.k.rho_ref * (1.0 + 0.01 * u(rng));
    c.f.p[i] = c.k.c * c.k.c * (c.f.prho[i] - c.k.rho_ref);
  }
}

}  // namespace

// The symmetric pressure form and the pairwise viscosity conserve momentum exactly: with no
// gravity and no walls, sum_a m a_a = 0 to round-off, whatever the fields.
TEST(FluidRates, ConserveMomentum) {
  for (int dim : {2, 3}) {
    Cloud c = make_cloud(dim, dim == 3 ? 8 : 20, 0.2, 7);
    c.k.g = Vec3::Zero();
    c.k.alpha = 0.5;
    set_random_fields(c, 11);
    compute_fluid_rates(c.k, c.f, c.grid, {});
    Vec3 total = Vec3::Zero(), scale = Vec3::Zero();
    for (std::size_t i = 0; i < c.f.size(); ++i) {
      total += c.k.mass * Vec3(c.f.ax[i], c.f.ay[i], c.f.az[i]);
      scale += c.k.mass * Vec3(c.f.ax[i], c.f.ay[i], c.f.az[i]).cwiseAbs();
    }
    EXPECT_LT(total.norm(), 1e-12 * scale.norm()) << "dim " << dim;
  }
}

// A uniform translation changes nothing: no density rate, no viscous force.
TEST(FluidRates, AreGalileanInvariant) {
  Cloud c = make_cloud(3, 7, 0.2, 3);
  c.k.g = Vec3::Zero();
  for (std::size_t i = 0; i < c.f.size(); ++i) c.f.pvx[i] = 1.5, c.f.pvz[i] = -0.7;
  compute_fluid_rates(c.k, c.f, c.grid, {});
  for (std::size_t i = 0; i < c.f.size(); ++i) {
    EXPECT_NEAR(c.f.drho[i], 0.0, 1e-9);
    EXPECT_NEAR(c.f.ax[i], 0.0, 1e-9);
  }
}

// Inside a block (away from its edges) a hydrostatic field balances gravity: the pressure
// gradient, divided by its lattice consistency, cancels g to the order of the lattice error.
TEST(FluidRates, BalanceHydrostaticPressureInTheBulk) {
  for (int dim : {2, 3}) {
    Cloud c = make_cloud(dim, dim == 3 ? 12 : 24, 0.0, 1);
    const double top = (dim == 3 ? 12 : 24) * c.k.dx;
    for (std::size_t i = 0; i < c.f.size(); ++i) {
      c.f.p[i] = c.k.rho_ref * 9.81 * (top - c.f.z[i]);
      c.f.prho[i] = c.k.rho_ref + c.f.p[i] / (c.k.c * c.k.c);
    }
    compute_fluid_rates(c.k, c.f, c.grid, {});
    const double margin = 3.0 * c.k.h;
    for (std::size_t i = 0; i < c.f.size(); ++i) {
      const Vec3 x = c.f.position(i);
      if (x.x() < margin || x.x() > top - margin || x.z() < margin || x.z() > top - margin) continue;
      if (dim == 3 && (x.y() < margin || x.y() > top - margin)) continue;
      // Residual: the density varies slightly with depth, the SPH form is not exactly linear.
      EXPECT_NEAR(c.f.az[i], 0.0, 0.02 * 9.81) << "dim " << dim;
      EXPECT_NEAR(c.f.ax[i], 0.0, 1e-9);
    }
  }
}

// The Monaghan viscosity only removes kinetic energy: sum m u . a <= 0 with no pressure.
TEST(FluidRates, ViscosityDissipates) {
  Cloud c = make_cloud(2, 20, 0.2, 5);
  c.k.g = Vec3::Zero();
  c.k.alpha = 1.0;
  set_random_fields(c, 9);
  std::fill(c.f.p.begin(), c.f.p.end(), 0.0);
  c.k.delta = 0.0;
  compute_fluid_rates(c.k, c.f, c.grid, {});
  double power = 0.0;
  for (std::size_t i = 0; i < c.f.size(); ++i)
    power += c.k.mass * (c.f.pvx[i] * c.f.ax[i] + c.f.pvz[i] * c.f.az[i]);
  EXPECT_LT(power, 0.0);
}

// Density diffusion (delta-SPH) conserves mass: sum_a V_a drho_a = 0 for its pairwise part,
// and with the hydrostatic correction it leaves a hydrostatic density field alone.
TEST(FluidRates, DensityDiffusionLeavesHydrostaticsAlone) {
  Cloud c = make_cloud(2, 16, 0.1, 2);
  const double top = 16 * c.k.dx;
  for (std::size_t i = 0; i < c.f.size(); ++i) {
    c.f.p[i] = c.k.rho_ref * 9.81 * (top - c.f.z[i]);
    c.f.prho[i] = c.k.rho_ref + c.f.p[i] / (c.k.c * c.k.c);
  }
  compute_fluid_rates(c.k, c.f, c.grid, {});
  for (std::size_t i = 0; i < c.f.size(); ++i) EXPECT_NEAR(c.f.drho[i], 0.0, 1e-9);
}

// Golden values: the rates of a few particles of a perturbed 2D lattice with random fields,
// recorded from this implementation (cubic spline, anti-clustering pressure kernel, delta 0.1,
// alpha 0.05). A change here means the physics changed: check why before updating them.
TEST(FluidRates, GoldenValues) {
  Cloud c = make_cloud(2, 10, 0.15, 42);
  set_random_fields(c, 43);
  compute_fluid_rates(c.k, c.f, c.grid, {});
  // Particles by id (their index at creation), so that the values do not depend on the order
  // the grid sorts particles into.
  const std::int32_t probe_id[] = {0, 37, 55, 99};
  std::size_t probe[4];
  for (int n = 0; n < 4; ++n)
    probe[n] = std::find(c.f.id.begin(), c.f.id.end(), probe_id[n]) - c.f.id.begin();
  if (std::getenv("FLOTSAM_PRINT_GOLDEN")) {  // regenerates fluid_rates_golden.inc
    for (std::size_t i : probe)
      std::printf("{%.17g, %.17g, %.17g},\n", c.f.ax[i], c.f.az[i], c.f.drho[i]);
    GTEST_SKIP();
  }
  const double expected[][3] = {
#include "fluid_rates_golden.inc"
  };
  for (int n = 0; n < 4; ++n) {
    const std::size_t i = probe[n];
    ASSERT_LT(i, c.f.size());
    EXPECT_NEAR(c.f.ax[i], expected[n][0], 1e-9 * (1 + std::abs(expected[n][0])));
    EXPECT_NEAR(c.f.az[i], expected[n][1], 1e-9 * (1 + std::abs(expected[n][1])));
    EXPECT_NEAR(c.f.drho[i], expected[n][2], 1e-9 * (1 + std::abs(expected[n][2])));
  }
}
