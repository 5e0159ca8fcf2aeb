// The neighbour grid against brute force on moving points (CompactNSearch's demo-as-test).
#include "flotsam/sph/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace flotsam;

namespace {

void expect_matches_brute_force(int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), jitter(-0.03, 0.03);
  const double support = 0.07;
  const Box box{Vec3(0, 0, 0), Vec3(1, dim == 3 ? 0.5 : 0.0, 0.8)};
  NeighbourGrid grid(box, support, dim);
  const int n = 3000;
  std::vector<double> x(n), y(n), z(n);
  for (int i = 0; i < n; ++i) {
    x[i] = u(rng) * box.max.x();
    y[i] = dim == 3 ? u(rng) * box.max.y() : 0.0;
    z[i] = u(rng) * box.max.z();
  }
  std::vector<std::uint32_t> order;
  for (int round = 0; round < 4; ++round) {
    ASSERT_EQ(grid.sort(x.data(), y.data(), z.data(), n, order), -1);
    std::vector<double> sx(n), sy(n), sz(n);
    for (int k = 0; k < n; ++k) sx[k] = x[order[k]], sy[k] = y[order[k]], sz[k] = z[order[k]];
    x = sx, y = sy, z = sz;
    for (int i = 0; i < n; i += 7) {
      std::set<std::uint32_t> found, expected;
      std::array<NeighbourGrid::Range, 9> rows;
      const int nr = grid.neighbour_rows(grid.cell_of_sorted(i), rows);
      for (int r = 0; r < nr; ++r)
        for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j) {
          const double d2 = std::pow(x[i] - x[j], 2) + std::pow(y[i] - y[j], 2) + std::pow(z[i] - z[j], 2);
          if (d2 < support * support) found.insert(j);
        }
      for (int j = 0; j < n; ++j) {
        const double d2 = std::pow(x[i] - x[j], 2) + std::pow(y[i] - y[j], 2) + std::pow(z[i] - z[j], 2);
        if (d2 < support * support) expected.insert(j);
      }
      ASSERT_EQ(found, expected) << "point " << i << " round " << round;
    }
    // Move every point a little (staying inside) and search again.
    for (int i = 0; i < n; ++i) {
      x[i] = std::clamp(x[i] + jitter(rng), 0.0, box.max.x());
      if (dim == 3) y[i] = std::clamp(y[i] + jitter(rng), 0.0, box.max.y());
      z[i] = std::clamp(z[i] + jitter(rng), 0.0, box.max.z());
    }
  }
}

}  // namespace

TEST(NeighbourGrid, MatchesBruteForce3D) { expect_matches_brute_force(3, 1); }
TEST(NeighbourGrid, MatchesBruteForce2D) { expect_matches_brute_force(2, 2); }

TEST(NeighbourGrid, ReportsAPointOutsideTheBox) {
  NeighbourGrid grid(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 0.1, 3);
  std::vector<double> x{0.5, 1.5}, y{0.5, 0.5}, z{0.5, 0.5};
  std::vector<std::uint32_t> order;
  EXPECT_EQ(grid.sort(x.data(), y.data(), z.data(), 2, order), 1);
}

TEST(NeighbourGrid, SortIsStableWithinACell) {
  NeighbourGrid grid(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 0.5, 3);
  std::vector<double> x{0.1, 0.9, 0.2, 0.3}, y(4, 0.1), z(4, 0.1);
  std::vector<std::uint32_t> order;
  ASSERT_EQ(grid.sort(x.data(), y.data(), z.data(), 4, order), -1);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 2, 3, 1}));
}
