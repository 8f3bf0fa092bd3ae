#include "parallel/bed_column_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace damsph {

namespace {

constexpr std::size_t kColumnBytes = sizeof(std::int64_t) + 2 * sizeof(Real);

ColumnRect intersection(const ColumnRect& a, const ColumnRect& b) {
  ColumnRect r;
  for (int k = 0; k < 2; ++k) r.lo[k] = std::max(a.lo[k], b.lo[k]), r.hi[k] = std::min(a.hi[k], b.hi[k]);
  return r;
}

template <int D>
ColumnRect grown_by_one(const BedColumnGrid<D>& grid, ColumnRect r) {
  if (r.empty()) return r;
  const int n[2] = {grid.nx, grid.ny};
  for (int k = 0; k < (D == 3 ? 2 : 1); ++k) r.lo[k] = std::max(0, r.lo[k] - 1), r.hi[k] = std::min(n[k], r.hi[k] + 1);
  return r;
}

// f(column index) over the rectangle, row by row.
template <int D, class F>
void for_each_column(const BedColumnGrid<D>& grid, const ColumnRect& r, F&& f) {
  for (int j = r.lo[1]; j < r.hi[1]; ++j)
    for (int i = r.lo[0]; i < r.hi[0]; ++i)
      f(static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(i));
}

}  // namespace

template <int D>
ColumnRect columns_under(const BedColumnGrid<D>& grid, const CellGridShape<D>& shape, const CellBox<D>& box) {
  ColumnRect r;
  if (box.cells() == 0) return r;
  r.hi[1] = 1;  // 2D: the one row
  const Real cell = 1 / shape.inv_cell_size;
  const int n[2] = {grid.nx, grid.ny};
  for (int k = 0; k < (D == 3 ? 2 : 1); ++k) {
    r.lo[k] = box.lo[k] <= 0 ? 0 : std::max(0, static_cast<int>(std::floor(box.lo[k] * cell / grid.size)) - 1);
    r.hi[k] = box.hi[k] >= shape.dims[k] ? n[k]
                                          : std::min(n[k], static_cast<int>(std::ceil(box.hi[k] * cell / grid.size)) + 1);
  }
  return r;
}

template <int D>
std::int64_t reduce_bed_columns(const MpiContext& mpi, const Decomposition<D>& d, BedColumns<D>& columns) {
  const std::size_t n = columns.size();
  if (columns.low_water.size() != n || columns.top_wall.size() != n || n != columns.grid.count())
    throw std::invalid_argument("reduce_bed_columns: fields of different sizes");
  if (mpi.size() == 1) return 0;
  if (d.ranks() != mpi.size()) throw std::invalid_argument("reduce_bed_columns: a decomposition for another world");
  const std::size_t ranks = static_cast<std::size_t>(mpi.size()), me = static_cast<std::size_t>(mpi.rank());
  std::vector<ColumnRect> under(ranks);
  for (std::size_t r = 0; r < ranks; ++r) under[r] = columns_under<D>(columns.grid, d.shape, d.boxes[r]);
  const ColumnRect read = grown_by_one<D>(columns.grid, under[me]);
  // To s: this rank's sums over the columns it can hold that s reads.
  std::vector<std::vector<std::byte>> send(ranks);
  std::int64_t sent = 0;
  for (std::size_t s = 0; s < ranks; ++s) {
    if (s == me) continue;
    const ColumnRect rect = intersection(under[me], grown_by_one<D>(columns.grid, under[s]));
    std::vector<std::byte>& out = send[s];
    out.resize(rect.count() * kColumnBytes);
    std::byte* at = out.data();
    for_each_column<D>(columns.grid, rect, [&](std::size_t c) {
      std::memcpy(at, &columns.volume[c], sizeof(std::int64_t));
      std::memcpy(at + sizeof(std::int64_t), &columns.low_water[c], sizeof(Real));
      std::memcpy(at + sizeof(std::int64_t) + sizeof(Real), &columns.top_wall[c], sizeof(Real));
      at += kColumnBytes;
    });
    sent += static_cast<std::int64_t>(out.size());
  }
  const std::vector<std::vector<std::byte>> received = mpi.exchange(send);
  // From s: its sums over the columns it can hold that this rank reads.
  for (std::size_t s = 0; s < ranks; ++s) {
    if (s == me) continue;
    const ColumnRect rect = intersection(under[s], read);
    const std::vector<std::byte>& in = received[s];
    if (in.size() != rect.count() * kColumnBytes)
      throw std::logic_error(fmt::format("reduce_bed_columns: {} bytes from rank {}, expected {}", in.size(), s,
                                         rect.count() * kColumnBytes));
    const std::byte* at = in.data();
    for_each_column<D>(columns.grid, rect, [&](std::size_t c) {
      std::int64_t volume;
      Real low, top;
      std::memcpy(&volume, at, sizeof volume);
      std::memcpy(&low, at + sizeof(std::int64_t), sizeof low);
      std::memcpy(&top, at + sizeof(std::int64_t) + sizeof(Real), sizeof top);
      columns.volume[c] += volume;
      columns.low_water[c] = std::min(columns.low_water[c], low);
      columns.top_wall[c] = std::max(columns.top_wall[c], top);
      at += kColumnBytes;
    });
  }
  return sent;
}

template ColumnRect columns_under<2>(const BedColumnGrid<2>&, const CellGridShape<2>&, const CellBox<2>&);
template ColumnRect columns_under<3>(const BedColumnGrid<3>&, const CellGridShape<3>&, const CellBox<3>&);
template std::int64_t reduce_bed_columns<2>(const MpiContext&, const Decomposition<2>&, BedColumns<2>&);
template std::int64_t reduce_bed_columns<3>(const MpiContext&, const Decomposition<3>&, BedColumns<3>&);

}  // namespace damsph
