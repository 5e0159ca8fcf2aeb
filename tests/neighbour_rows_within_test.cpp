// The trimmed rows of the neighbour grid (neighbour_rows_within) against brute force on moving
// points, with points on the box faces and corners where round-off decides the cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "flotsam/sph/neighbour_grid.hpp"

using namespace flotsam;

namespace {

void expect_trimmed_rows_match_brute_force(int dim, unsigned seed, double radius_fraction) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), jitter(-0.03, 0.03);
  const double cell = 0.07, radius = radius_fraction * cell;
  const Box box{Vec3(0, 0, 0), Vec3(1, dim == 3 ? 0.5 : 0.0, 0.8)};
  NeighbourGrid grid(box, cell, dim);
  const int n = 3000;
  std::vector<double> x(n), y(n), z(n);
  for (int i = 0; i < n; ++i) {
    x[i] = u(rng) * box.max.x();
    y[i] = dim == 3 ? u(rng) * box.max.y() : 0.0;
    z[i] = u(rng) * box.max.z();
    if (i % 50 == 0) x[i] = box.max.x();  // on the faces, where the last cell takes them
    if (i % 70 == 0) z[i] = 0.0;
    if (i % 90 == 0 && dim == 3) y[i] = box.max.y();
    if (i % 110 == 0) x[i] = 3 * cell;  // on a cell boundary
  }
  std::vector<std::uint32_t> order;
  for (int round = 0; round < 3; ++round) {
    ASSERT_EQ(grid.sort(x.data(), y.data(), z.data(), n, order), -1);
    std::vector<double> sx(n), sy(n), sz(n);
    for (int k = 0; k < n; ++k) sx[k] = x[order[k]], sy[k] = y[order[k]], sz[k] = z[order[k]];
    x = sx, y = sy, z = sz;
    auto d2 = [&](int i, int j) {
      return std::pow(x[i] - x[j], 2) + std::pow(y[i] - y[j], 2) + std::pow(z[i] - z[j], 2);
    };
    for (int i = 0; i < n; i += 3) {
      std::set<std::uint32_t> found, expected;
      std::array<NeighbourGrid::Range, 9> rows;
      const int nr = grid.neighbour_rows_within(x[i], y[i], z[i], radius, rows);
      for (int r = 0; r < nr; ++r)
        for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j)
          if (d2(i, j) < radius * radius) found.insert(j);
      for (int j = 0; j < n; ++j)
        if (d2(i, j) < radius * radius) expected.insert(j);
      ASSERT_EQ(found, expected) << "point " << i << " round " << round;
    }
    for (int i = 0; i < n; ++i) {
      x[i] = std::clamp(x[i] + jitter(rng), 0.0, box.max.x());
      if (dim == 3) y[i] = std::clamp(y[i] + jitter(rng), 0.0, box.max.y());
      z[i] = std::clamp(z[i] + jitter(rng), 0.0, box.max.z());
    }
  }
}

}  // namespace

TEST(NeighbourGrid, TrimmedRowsMatchBruteForce3D) {
  expect_trimmed_rows_match_brute_force(3, 3, 1.0);
}
TEST(NeighbourGrid, TrimmedRowsMatchBruteForce2D) {
  expect_trimmed_rows_match_brute_force(2, 4, 1.0);
}
TEST(NeighbourGrid, TrimmedRowsMatchBruteForceSmallerRadius) {
  expect_trimmed_rows_match_brute_force(3, 5, 0.6);
}

// The trimmed rows hold far fewer candidates than the 27 whole cells.
TEST(NeighbourGrid, TrimmedRowsHoldFewerCandidates) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cell = 0.1;
  NeighbourGrid grid(Box{Vec3::Zero(), Vec3::Constant(1.0)}, cell, 3);
  const int n = 20000;
  std::vector<double> x(n), y(n), z(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng), y[i] = u(rng), z[i] = u(rng);
  std::vector<std::uint32_t> order;
  ASSERT_EQ(grid.sort(x.data(), y.data(), z.data(), n, order), -1);
  long whole = 0, trimmed = 0;
  for (int k = 0; k < n; k += 10) {
    const int i = order[k];
    std::array<NeighbourGrid::Range, 9> rows;
    const int a = grid.neighbour_rows_of_point(Vec3(x[i], y[i], z[i]), rows);
    for (int r = 0; r < a; ++r) whole += rows[r].second - rows[r].first;
    const int b = grid.neighbour_rows_within(x[i], y[i], z[i], cell, rows);
    for (int r = 0; r < b; ++r) trimmed += rows[r].second - rows[r].first;
  }
  EXPECT_LT(trimmed, 0.6 * whole);
}
