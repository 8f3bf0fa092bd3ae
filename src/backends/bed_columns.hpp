// Bed friction's water columns (physics/bed_friction.hpp): the bed plane (x
// in 2D, x-y in 3D) cut into columns of dp, and over each column the sums
// the friction needs from all of the column's particles, whatever their
// height: the fluid's volume m / rho, the lowest fluid particle, the highest
// fixed-wall particle.
//
// A parallel run's boxes are cut along z as well as across the plain, so a
// column's particles may lie on several ranks: each rank sums its own
// particles (not its halo copies) and the solver combines the ranks' sums
// (a BedColumnReduction, parallel/bed_column_reduction.hpp: the backend
// knows no MPI). For that to give one process's bits whatever the
// decomposition, the volume is summed in fixed point, int64 in units of
// 2^-40 of a particle's rest volume m / rho0, which is exact in any order;
// the lowest and highest heights are order-free already. The depth adds up
// to 9 columns, 2^23 rest volumes at most: the sum could overflow only with
// some 650,000 particles in a column (at RhopOutMin 700).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "physics/vec.hpp"

namespace damsph {

/// The columns' layout: columns of side `size` from the neighbour grid's
/// origin over the grid's whole extent (the solver's grid, the same on every
/// rank: not the backend's grid cut to its occupied cells), nx x ny of them
/// (ny = 1 in 2D), column (i, j) at j nx + i.
template <int D>
struct BedColumnGrid {
  Vec<D> origin;
  Real size = 0;
  int nx = 1, ny = 1;

  static BedColumnGrid of(const CellGridShape<D>& shape, Real column_size) {
    BedColumnGrid g;
    g.origin = shape.origin;
    g.size = column_size;
    g.nx = std::max(1, static_cast<int>(std::ceil(shape.dims[0] / shape.inv_cell_size / column_size)) + 1);
    if constexpr (D == 3)
      g.ny = std::max(1, static_cast<int>(std::ceil(shape.dims[1] / shape.inv_cell_size / column_size)) + 1);
    return g;
  }
  std::size_t count() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  /// The column of a point (clamped into the columns).
  std::size_t column(const Vec<D>& x) const {
    const int i = std::clamp(static_cast<int>(std::floor((x[0] - origin[0]) / size)), 0, nx - 1);
    int j = 0;
    if constexpr (D == 3) j = std::clamp(static_cast<int>(std::floor((x[1] - origin[1]) / size)), 0, ny - 1);
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
};

/// Every column's sums (one process's, or one rank's before the reduction).
template <int D>
struct BedColumns {
  BedColumnGrid<D> grid;
  std::vector<std::int64_t> volume;  // the fluid's m / rho, in units of bed_volume_unit
  std::vector<Real> low_water;       // the lowest fluid particle's z (m); 1e300 without fluid
  std::vector<Real> top_wall;        // the highest fixed-wall particle's z (m); -1e300 without

  explicit BedColumns(const BedColumnGrid<D>& g)
      : grid(g), volume(g.count(), 0), low_water(g.count(), 1e300), top_wall(g.count(), -1e300) {}
  std::size_t size() const { return volume.size(); }
};

/// The fixed-point unit of BedColumns::volume (m^D): 2^-40 of the rest
/// volume of a fluid particle.
inline Real bed_volume_unit(Real mass_fluid, Real rho0) { return std::ldexp(mass_fluid / rho0, -40); }

/// Adds the other processes' sums to this process's, in place (sum of the
/// volumes, min of low_water, max of top_wall), in at least the columns
/// this process's own fluid reads: those of its particles and the columns
/// next to them. Set by the solver in a parallel run.
template <int D>
using BedColumnReduction = std::function<void(BedColumns<D>&)>;

}  // namespace damsph
