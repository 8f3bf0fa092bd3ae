// Bed friction's water columns over the ranks of a parallel run
// (backends/bed_columns.hpp, docs/parallel.md). Each rank sums its own
// particles per column; the friction of its fluid then reads the columns
// of its particles and the columns next to them (the depth is a 3 or
// 3 x 3 average). A rank's particles lie in its box, so it contributes to
// the columns under its box only (its footprint) and reads the footprint
// grown by one column: rank r sends rank s its sums over footprint(r) ∩
// (footprint(s) + 1), which both compute from the decomposition, in one
// exchange. Ranks side by side across the plain share a strip of columns;
// ranks stacked along z share their whole footprint. The volumes are fixed
// point (int64) and add exactly, min and max are order-free: every rank
// gets one process's numbers whatever the decomposition.
#pragma once

#include <cstdint>

#include "backends/bed_columns.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/mpi_context.hpp"

namespace damsph {

/// A rectangle of columns [lo[k], hi[k]) along x (k = 0) and y (k = 1; [0,
/// 1) in 2D).
struct ColumnRect {
  int lo[2] = {0, 0}, hi[2] = {0, 0};
  bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1]; }
  std::size_t count() const {
    return empty() ? 0 : static_cast<std::size_t>(hi[0] - lo[0]) * static_cast<std::size_t>(hi[1] - lo[1]);
  }
};

/// The columns the particles of a box of cells can fall in: the cells'
/// extent, one column more on each side for the rounding of the two
/// floors, and at the grid's edges the columns beyond (positions outside
/// the grid are clamped into its edge cells and into the edge columns).
/// Empty for an empty box.
template <int D>
ColumnRect columns_under(const BedColumnGrid<D>& grid, const CellGridShape<D>& shape, const CellBox<D>& box);

/// In place; collective. `d` is the decomposition the particles lie in.
/// Returns the bytes this rank sent.
template <int D>
std::int64_t reduce_bed_columns(const MpiContext& mpi, const Decomposition<D>& d, BedColumns<D>& columns);

}  // namespace damsph
