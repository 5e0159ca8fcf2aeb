// Cell list for the neighbour search (DESIGN.md step 1).
//
// Why this shape: cells have the kernel's support 2h as their side, so every neighbour of a
// particle lies in the 3^d cells around its own. Particles are kept sorted by cell (a counting
// sort each step, x fastest), so the three cells of a row along x are one contiguous index
// range: a gather loop visits 9 ranges in 3D (3 in 2D) and reads neighbours that are close in
// memory. The grid carries one layer of empty ghost cells on each side, so rows never need
// clamping. Only gathers: every particle sums into itself, there are no write races.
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
  NeighbourGrid() = default;
  // Covers `box` with cells of side >= `cell` (y collapsed to one cell in 2D).
  NeighbourGrid(const Box& box, double cell, int dim);

  // Sorts n points into cells: order[k] is the old index of the point that goes to place k,
  // start() describes the cells of the sorted points. Returns the index of the first point
  // outside the box, or -1 when all are inside (points outside are then not sorted).
  long sort(const double* x, const double* y, const double* z, std::size_t n,
            std::vector<std::uint32_t>& order);

  // The cell of a point, or -1 outside the box.
  long cell_of(double x, double y, double z) const;
  // Cell of sorted point k (valid after sort).
  std::uint32_t cell_of_sorted(std::size_t k) const { return sorted_cell_[k]; }

  // Index ranges [first, last) of the rows of cells around `cell` (9 in 3D, 3 in 2D).
  using Range = std::pair<std::uint32_t, std::uint32_t>;
  int neighbour_rows(long cell, std::array<Range, 9>& rows) const;
  // The same around an arbitrary point (e.g. a probe); 0 rows outside the box.
  int neighbour_rows_of_point(const Vec3& p, std::array<Range, 9>& rows) const;

  Box box() const { return box_; }
  double cell_size() const { return cell_; }
  long cells() const { return static_cast<long>(nx_) * ny_ * nz_; }
  std::size_t memory_bytes() const;

 private:
  long index(int i, int j, int k) const { return (static_cast<long>(k) * ny_ + j) * nx_ + i; }
  Box box_;
  Vec3 origin_ = Vec3::Zero();  // corner of the first ghost cell
  double cell_ = 1.0, inv_cell_ = 1.0;
  int dim_ = 3, nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> start_;        // cells() + 1 offsets into the sorted points
  std::vector<std::uint32_t> sorted_cell_;  // cell of each sorted point
  std::vector<std::uint32_t> point_cell_;   // scratch: cell of each unsorted point
};

}  // namespace flotsam
