// Cell list for the neighbour search (DESIGN.md step 1).
//
// Why this shape: cells have the kernel's support 2h as their side in y and z, so every
// neighbour of a particle lies in the 3 x 3 rows of cells around its own. Along x each cell is
// cut into kSlabs slabs, and particles are kept sorted by slab (a counting sort each step, x
// fastest): a row of cells along x is one contiguous index range, and any stretch of it along x
// is one too. neighbour_rows() gives the 9 rows of 3 whole cells (3 in 2D), a superset of the
// neighbours; neighbour_rows_within() trims each row to the slabs that a sphere of radius
// r <= 2h around the point reaches, given the point's distance to that row in y-z. The trimmed
// rows hold about 36% of candidates inside the support against 16% for 27 whole cells, at no
// extra cost per candidate. The grid carries one layer of empty ghost cells on each side, so
// rows never need clamping. Only gathers: every particle sums into itself, no write races.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

class NeighbourGrid {
 public:
  // Slabs per cell along x. Measured on `flotsam bench`'s block, the share of candidates inside
  // the support is 33% with 4 slabs, 36% with 8 and 37% with 16 (whose start table costs
  // 60 bytes a particle more there, for no speed).
  static constexpr int kSlabs = 8;

  NeighbourGrid() = default;
  // Covers `box` with cells of side >= `cell` (y collapsed to one cell in 2D).
  NeighbourGrid(const Box& box, double cell, int dim);

  // Sorts n points into cells: order[k] is the old index of the point that goes to place k,
  // start() describes the cells of the sorted points. Returns the index of the first point
  // outside the box, or -1 when all are inside (points outside are then not sorted). The sort
  // is stable: points keep their relative order inside a slab.
  long sort(const double* x, const double* y, const double* z, std::size_t n,
            std::vector<std::uint32_t>& order);

  // The cell (slab) of a point, or -1 outside the box.
  long cell_of(double x, double y, double z) const;
  // Cell of sorted point k (valid after sort).
  std::uint32_t cell_of_sorted(std::size_t k) const { return sorted_cell_[k]; }

  // Index ranges [first, last) of the rows of 3 whole cells around `cell` (9 in 3D, 3 in 2D).
  using Range = std::pair<std::uint32_t, std::uint32_t>;
  int neighbour_rows(long cell, std::array<Range, 9>& rows) const;
  // The same around an arbitrary point (e.g. a probe); 0 rows outside the box.
  int neighbour_rows_of_point(const Vec3& p, std::array<Range, 9>& rows) const;
  // Rows that hold every sorted point within `radius` (<= the cell side) of (x, y, z), each
  // cut to the slabs that the sphere reaches; empty rows are left out. 0 rows outside the box.
  int neighbour_rows_within(double x, double y, double z, double radius,
                            std::array<Range, 9>& rows) const;

  Box box() const { return box_; }
  double cell_size() const { return cell_; }
  // Slabs in the start table (kSlabs per cell).
  long cells() const { return static_cast<long>(nx_) * ny_ * nz_; }
  std::size_t memory_bytes() const;

 private:
  long index(int i, int j, int k) const { return (static_cast<long>(k) * ny_ + j) * nx_ + i; }
  // Slab along x of abscissa x, clamped to the grid (monotone in x, as the sort assigns it).
  int slab_of(double x) const;
  Box box_;
  double cell_ = 1.0, inv_cell_ = 1.0, inv_slab_ = 1.0;
  int dim_ = 3, nx_ = 0, ny_ = 0, nz_ = 0;  // nx_ counts slabs, ny_ and nz_ cells
  std::vector<std::uint32_t> start_;        // cells() + 1 offsets into the sorted points
  std::vector<std::uint32_t> sorted_cell_;  // cell of each sorted point
  std::vector<std::uint32_t> point_cell_;   // scratch: cell of each unsorted point
  std::vector<std::uint32_t> fill_;         // scratch of the counting sort
};

// Inline: called once per particle by the rates, where its cost is that of a few candidates.
inline int NeighbourGrid::slab_of(double x) const {
  // The first kSlabs slabs are the ghost cell below box.min; the last interior slab also takes
  // x = box.max.
  const double s = std::floor((x - box_.min.x()) * inv_slab_);
  return static_cast<int>(std::clamp(s, -double(kSlabs), double(nx_ - 2 * kSlabs - 1))) + kSlabs;
}

inline int NeighbourGrid::neighbour_rows_within(double x, double y, double z, double radius,
                                                std::array<Range, 9>& rows) const {
  if (!(x >= box_.min.x() && x <= box_.max.x() && z >= box_.min.z() && z <= box_.max.z())) return 0;
  if (dim_ == 3 && !(y >= box_.min.y() && y <= box_.max.y())) return 0;
  // The point's cell in y and z as cell_of() finds it, and its distances to the faces of that
  // cell below and above; a hair shorter than computed, so that a point on a face (sorted either
  // side of it by round-off) is never missed. Rows are a superset: the caller still tests
  // every distance.
  const double slack = 1e-9 * cell_;
  auto gaps = [&](double v, double lo, int cells, int& c) {
    c = std::min(cells - 2, 1 + static_cast<int>((v - lo) * inv_cell_));
    const double below = v - (lo + (c - 1) * cell_);
    return std::array<double, 3>{std::max(0.0, below - slack), 0.0,
                                 std::max(0.0, cell_ - below - slack)};
  };
  int j = 0, k = 0;
  const std::array<double, 3> gz = gaps(z, box_.min.z(), nz_, k);
  const std::array<double, 3> gy =
      dim_ == 3 ? gaps(y, box_.min.y(), ny_, j) : std::array<double, 3>{};
  const double r2 = radius * radius;
  const int jlo = dim_ == 3 ? -1 : 0, jhi = dim_ == 3 ? 1 : 0;
  int count = 0;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = jlo; dj <= jhi; ++dj) {
      const double d2 = gz[dk + 1] * gz[dk + 1] + gy[dj + 1] * gy[dj + 1];
      const double reach = std::sqrt(std::max(r2 - d2, 0.0)) * (1.0 + 1e-12) + slack;
      const std::uint32_t* row = start_.data() + index(0, j + dj, k + dk);
      const std::uint32_t first = row[slab_of(x - reach)];
      // A row beyond the radius is left empty.
      rows[count++] = {first, d2 < r2 ? row[slab_of(x + reach) + 1] : first};
    }
  return count;
}

}  // namespace flotsam
