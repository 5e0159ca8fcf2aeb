// Cell list for the neighbour search (DESIGN.md step 1).
//
// Why this shape: cells have the kernel's support 2h as their side in y and z, so every
// neighbour of a particle lies in the 3 x 3 rows of cells around its own. Along x each cell is
// cut into kSlabs slabs, and particles are kept sorted by slab (a counting sort each step, x
// fastest): a row of cells along x is one contiguous index range, and any stretch of it along x
// is one too. neighbour_rows() gives the 9 rows of 3 whole cells (3 in 2D), a superset of the
// neighbours; neighbour_rows_within() trims each row to the slabs that a sphere of radius
// r <= 2h around the point reaches, given the point's distance to that row in y-z. The trimmed
// rows hold about 30% of candidates inside the support against 16% for 27 whole cells, at no
// extra cost per candidate. The grid carries one layer of empty ghost cells on each side, so
// rows never need clamping. Only gathers: every particle sums into itself, no write races.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

class NeighbourGrid {
 public:
  // Slabs per cell along x. 4 trims the rows to within 2h/4 of the sphere; more slabs trim
  // little more (31% of candidates inside against 29%) for a larger start table.
  static constexpr int kSlabs = 4;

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

}  // namespace flotsam
