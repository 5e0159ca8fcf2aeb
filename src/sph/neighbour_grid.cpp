#include "flotsam/sph/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {

NeighbourGrid::NeighbourGrid(const Box& box, double cell, int dim) : box_(box), dim_(dim) {
  const Vec3 extent = box.max - box.min;
  auto cells_along = [&](double length) {
    return std::max(1, static_cast<int>(std::ceil(length / cell)));
  };
  cell_ = cell;
  inv_cell_ = 1.0 / cell_;
  inv_slab_ = kSlabs / cell_;
  nx_ = (cells_along(extent.x()) + 2) * kSlabs;
  nz_ = cells_along(extent.z()) + 2;
  ny_ = dim == 2 ? 1 : cells_along(extent.y()) + 2;
  start_.assign(static_cast<std::size_t>(cells()) + 1, 0);
}

long NeighbourGrid::cell_of(double x, double y, double z) const {
  if (!(x >= box_.min.x() && x <= box_.max.x() && z >= box_.min.z() && z <= box_.max.z()))
    return -1;
  const int k = std::min(nz_ - 2, 1 + static_cast<int>((z - box_.min.z()) * inv_cell_));
  int j = 0;
  if (dim_ == 3) {
    if (!(y >= box_.min.y() && y <= box_.max.y())) return -1;
    j = std::min(ny_ - 2, 1 + static_cast<int>((y - box_.min.y()) * inv_cell_));
  }
  return index(slab_of(x), j, k);
}

long NeighbourGrid::sort(const double* x, const double* y, const double* z, std::size_t n,
                         std::vector<std::uint32_t>& order) {
  point_cell_.resize(n);
  long outside = -1;
#pragma omp parallel for schedule(static) if (n > 8192) reduction(max : outside)
  for (std::size_t p = 0; p < n; ++p) {
    const long c = cell_of(x[p], y[p], z[p]);
    point_cell_[p] = static_cast<std::uint32_t>(std::max(c, 0L));
    if (c < 0) outside = std::max(outside, static_cast<long>(p));
  }
  if (outside >= 0) return outside;

  // Counting sort, stable: particles keep their relative order inside a cell, which keeps the
  // result independent of the thread count.
  std::fill(start_.begin(), start_.end(), 0u);
  for (std::size_t p = 0; p < n; ++p) ++start_[point_cell_[p] + 1];
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order.resize(n);
  sorted_cell_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t k = fill_[point_cell_[p]]++;
    order[k] = static_cast<std::uint32_t>(p);
    sorted_cell_[k] = point_cell_[p];
  }
  return -1;
}

int NeighbourGrid::neighbour_rows(long cell, std::array<Range, 9>& rows) const {
  const int i = static_cast<int>(cell % nx_) / kSlabs;
  const long rest = cell / nx_;
  const int j = static_cast<int>(rest % ny_);
  const int k = static_cast<int>(rest / ny_);
  int count = 0;
  const int jlo = dim_ == 3 ? j - 1 : j, jhi = dim_ == 3 ? j + 1 : j;
  const int first = (i - 1) * kSlabs, last = (i + 2) * kSlabs - 1;
  for (int kk = k - 1; kk <= k + 1; ++kk)
    for (int jj = jlo; jj <= jhi; ++jj)
      rows[count++] = {start_[index(first, jj, kk)], start_[index(last, jj, kk) + 1]};
  return count;
}

int NeighbourGrid::neighbour_rows_of_point(const Vec3& p, std::array<Range, 9>& rows) const {
  const long c = cell_of(p.x(), p.y(), p.z());
  return c < 0 ? 0 : neighbour_rows(c, rows);
}

std::size_t NeighbourGrid::memory_bytes() const {
  return (start_.capacity() + sorted_cell_.capacity() + point_cell_.capacity() + fill_.capacity()) *
         sizeof(std::uint32_t);
}

}  // namespace flotsam
