// Uniform cell grid for the neighbour search (DESIGN.md §1, layer 2).
//
// Cells are cubes of side support / reach (the kernel support 2h, reach 1 or
// 2), so every neighbour of a particle lies in the (2 reach + 1)^D cells
// around its own (3^D cells of 2h, or 5^D cells of h: in 3D the candidates
// fill 125 h^3 instead of 216 h^3). Particles are sorted by linear cell index
// with a stable counting sort, so the neighbour order (and every sum over
// neighbours) is deterministic and the same on every backend. Cell x is the
// fastest index: the cells of a row (x - reach ... x + reach) are one
// contiguous range of sorted particles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "physics/host_device.hpp"
#include "physics/vec.hpp"

namespace damsph {

template <int D>
struct CellGridShape {
  Vec<D> origin;         // lower corner of cell (0, ..., 0)
  Real inv_cell_size;
  int dims[D];           // cells per axis
  int reach = 1;         // cells searched on each side: cell side = support / reach

  DAMSPH_HD int coordinate(Real x, int axis) const {
    int c = static_cast<int>(std::floor((x - origin[axis]) * inv_cell_size));
    return c < 0 ? 0 : (c >= dims[axis] ? dims[axis] - 1 : c);
  }
  DAMSPH_HD std::int64_t linear(const int* c) const {
    std::int64_t index = c[D - 1];
    for (int a = D - 2; a >= 0; --a) index = index * dims[a] + c[a];
    return index;
  }
  DAMSPH_HD std::int64_t cell_of(const Vec<D>& x) const {
    int c[D];
    for (int a = 0; a < D; ++a) c[a] = coordinate(x[a], a);
    return linear(c);
  }
  std::int64_t cell_count() const {
    std::int64_t n = 1;
    for (int a = 0; a < D; ++a) n *= dims[a];
    return n;
  }
};

/// Shape of the grid covering the box [lo, hi] for neighbours within
/// support: cells of side support / reach (reach 1 or more).
template <int D>
CellGridShape<D> make_grid_shape(const Vec<D>& lo, const Vec<D>& hi, Real support, int reach = 1) {
  CellGridShape<D> s;
  const Real cell_size = support / reach;
  s.origin = lo;
  s.reach = reach;
  s.inv_cell_size = 1 / cell_size;
  for (int a = 0; a < D; ++a)
    s.dims[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_size)) + 1);
  return s;
}

/// s cut to the cells 0 ... hi_cell[a] along each axis a (hi_cell[a] the
/// highest s.coordinate of any particle on that axis). The origin and the
/// cell size stay s's, so every particle has the same cell coordinates;
/// and since the linear index orders cells by (z, y, x) whatever the dims,
/// the sorted order and each particle's candidate rows (and its mirror
/// image's in y = 0) are the same as with s (the cut cells are empty). A
/// point beyond the cut is clamped into its last cells: more candidates,
/// the same ones within the support. What changes is the memory: no offset
/// is kept for the empty cells above the particles, where a domain leaves
/// room for the water to rise (DualSPHysics' CaseDambreak doubles its
/// height: half its cells are empty air).
template <int D>
CellGridShape<D> cut_to_occupied(const CellGridShape<D>& s, const int* hi_cell) {
  CellGridShape<D> cut = s;
  for (int a = 0; a < D; ++a) cut.dims[a] = std::max(1, std::min(s.dims[a], hi_cell[a] + 1));
  return cut;
}

/// The sorted cell structure: particles of cell c are [begin[c], begin[c+1]).
template <int D>
struct CellGrid {
  CellGridShape<D> shape;
  std::vector<std::uint32_t> begin;   // cell_count + 1 offsets into the sorted order
};

/// Stable counting sort of n positions into the grid, into caller-provided
/// arrays of n entries (a solver lends it derived fields): on return
/// `order[k]` is the index (before sorting) of the k-th particle in cell
/// order and `grid` holds the cell ranges; `cell` is scratch. No array per
/// cell beyond grid.begin: the particles are placed from the last, each at
/// the end of its cell's remaining range, which leaves begin[c + 1] at the
/// start of cell c, and one shift down restores the offsets.
template <int D>
void sort_into_cells(const Vec<D>* position, std::size_t n, const CellGridShape<D>& shape,
                     CellGrid<D>& grid, std::uint32_t* order, std::uint32_t* cell) {
  const std::int64_t cells = shape.cell_count();
  grid.shape = shape;
  grid.begin.assign(static_cast<std::size_t>(cells) + 1, 0);
  std::uint32_t* begin = grid.begin.data();
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>(shape.cell_of(position[i]));
    cell[i] = c;
    ++begin[c + 1];
  }
  for (std::int64_t c = 0; c < cells; ++c) begin[c + 1] += begin[c];
  for (std::size_t i = n; i-- > 0;) order[--begin[cell[i] + 1]] = static_cast<std::uint32_t>(i);
  // begin[c + 1] is now the start of cell c: shift down by one.
  for (std::int64_t c = 0; c < cells; ++c) begin[c] = begin[c + 1];
  begin[cells] = static_cast<std::uint32_t>(n);
}

/// The same with the order and the scratch in vectors (resized to n).
template <int D>
void sort_into_cells(const Vec<D>* position, std::size_t n, const CellGridShape<D>& shape,
                     CellGrid<D>& grid, std::vector<std::uint32_t>& order,
                     std::vector<std::uint32_t>& cell_scratch) {
  order.resize(n);
  cell_scratch.resize(n);
  sort_into_cells(position, n, shape, grid, order.data(), cell_scratch.data());
}

/// Calls row(first, last) for every row of cells around the cell of
/// coordinates c (each within the grid; that cell included): the cells
/// [first, last) by linear index, contiguous since x is the fastest index, in
/// a fixed order: rows by increasing (z, y); a row is the cells x - reach ...
/// x + reach of one (y, z). With later_only, only c's own row and the rows
/// after it in that order: the rows before it hold only cells before c's
/// row by linear index, hence only particles before c's in sorted order.
template <int D, class Row>
DAMSPH_HD inline void for_each_candidate_cell_row_of_cell(const CellGridShape<D>& s, const int* c,
                                                          Row&& row, bool later_only = false) {
  const int r = s.reach;
  const int x_lo = c[0] >= r ? c[0] - r : 0;
  const int x_hi = c[0] + r < s.dims[0] ? c[0] + r : s.dims[0] - 1;
  if constexpr (D == 2) {
    for (int z = later_only ? c[1] : c[1] - r; z <= c[1] + r; ++z) {
      if (z < 0 || z >= s.dims[1]) continue;
      int first_cell[2] = {x_lo, z};
      const std::int64_t first = s.linear(first_cell);
      row(first, first + (x_hi - x_lo) + 1);
    }
  } else {
    for (int z = later_only ? c[2] : c[2] - r; z <= c[2] + r; ++z) {
      if (z < 0 || z >= s.dims[2]) continue;
      for (int y = later_only && z == c[2] ? c[1] : c[1] - r; y <= c[1] + r; ++y) {
        if (y < 0 || y >= s.dims[1]) continue;
        int first_cell[3] = {x_lo, y, z};
        const std::int64_t first = s.linear(first_cell);
        row(first, first + (x_hi - x_lo) + 1);
      }
    }
  }
}

/// The same around the cell that holds point x.
template <int D, class Row>
DAMSPH_HD inline void for_each_candidate_cell_row(const CellGridShape<D>& s, const Vec<D>& x,
                                                  Row&& row) {
  int c[D];
  for (int a = 0; a < D; ++a) c[a] = s.coordinate(x[a], a);
  for_each_candidate_cell_row_of_cell<D>(s, c, row);
}

/// Calls row(b, e) for every contiguous range [b, e) of sorted particles in
/// the cells around x (its own cell included), in for_each_candidate_cell_row's order.
template <int D, class Row>
DAMSPH_HD inline void for_each_candidate_row(const CellGridShape<D>& s, const std::uint32_t* begin,
                                             const Vec<D>& x, Row&& row) {
  for_each_candidate_cell_row<D>(s, x, [&](std::int64_t first, std::int64_t last) {
    row(begin[first], begin[last]);
  });
}

/// Calls visit(j) for every particle j in the cells around x (its own cell
/// included), in a fixed order: rows by increasing (z, y), then particles in
/// sorted order along the row. The caller filters by distance.
template <int D, class Visit>
DAMSPH_HD inline void for_each_candidate(const CellGridShape<D>& s, const std::uint32_t* begin,
                                         const Vec<D>& x, Visit&& visit) {
  for_each_candidate_row<D>(s, begin, x, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t j = b; j < e; ++j) visit(j);
  });
}

}  // namespace damsph
