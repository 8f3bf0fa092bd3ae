// Bed friction's water columns (physics/bed_friction.hpp): the bed plane (x
// in 2D, x-y in 3D) cut into columns of dp, and over each column the sums
// the friction needs from all of the column's particles, whatever their
// height: the fluid's volume m / rho, the lowest fluid particle, the highest
// fixed-wall particle.
//
// The two passes' per-particle bodies (a particle's entry into its column;
// a fluid particle's friction from the summed columns) are here, the same
// for the CPU backend's loops (backends/cpu/bed_friction_pass.hpp) and the
// CUDA backend's kernels (backends/cuda/device_kernels.cuh).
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
#include "physics/bed_friction.hpp"
#include "physics/host_device.hpp"
#include "physics/parameters.hpp"
#include "physics/particle_kind.hpp"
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
  DAMSPH_HD std::size_t count() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  /// The column of a point (clamped into the columns).
  DAMSPH_HD std::size_t column(const Vec<D>& x) const {
    const int i = clamp_index(static_cast<int>(std::floor((x[0] - origin[0]) / size)), nx);
    int j = 0;
    if constexpr (D == 3) j = clamp_index(static_cast<int>(std::floor((x[1] - origin[1]) / size)), ny);
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }

 private:
  DAMSPH_HD static int clamp_index(int k, int count) { return k < 0 ? 0 : (k >= count ? count - 1 : k); }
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

/// What one particle adds to its column (the first pass of the friction,
/// the same on every backend; the CPU adds serially, the CUDA backend with
/// atomics: the sums are exact and order-free, so both get the same bits).
template <int D>
struct BedColumnEntry {
  std::size_t column = 0;
  bool fluid = false, wall = false;  // which of the sums it enters (neither: a moving wall)
  std::int64_t volume = 0;           // a fluid particle's m / rho in units of bed_volume_unit
  Real z = 0;                        // its height
};

template <int D>
DAMSPH_HD inline BedColumnEntry<D> bed_column_entry(const BedColumnGrid<D>& grid, ParticleKind kind,
                                                    const Vec<D>& x, Real density, Real mass_fluid,
                                                    Real unit) {
  BedColumnEntry<D> e;
  e.column = grid.column(x);
  e.z = x[D - 1];
  if (kind == ParticleKind::Fluid) {
    e.fluid = true;
    e.volume = std::llround(mass_fluid / density / unit);
  } else if (kind == ParticleKind::FixedBound) {
    e.wall = true;
  }
  return e;
}

/// The summed columns as the friction reads them (the arrays of BedColumns
/// on the host, their device copies on a GPU).
struct BedColumnSums {
  const std::int64_t* volume;
  const Real* low_water;
  const Real* top_wall;
};

/// The friction of one fluid particle at x with velocity v added to acc
/// (the second pass, the same on every backend); false, acc untouched, if
/// its column does not stand on a fixed bed. The column stands on a bed
/// when its lowest water is within the kernel support 2h above its highest
/// fixed-wall particle; the depth is the fluid's volume per bed area over
/// the 3 (2D) or 3 x 3 (3D) columns around, those with water.
template <int D>
DAMSPH_HD inline bool add_particle_bed_friction(const BedColumnGrid<D>& grid, const BedColumnSums& sums,
                                                const PhysicsParams<D>& params, Real unit, const Vec<D>& x,
                                                const Vec<D>& v, Vec<D>& acc) {
  const std::size_t c = grid.column(x);
  if (!(sums.low_water[c] - sums.top_wall[c] <= 2 * params.h)) return false;  // not standing on a fixed bed
  const int nx = grid.nx, ny = grid.ny;
  const int i = static_cast<int>(c % static_cast<std::size_t>(nx)), j = static_cast<int>(c / static_cast<std::size_t>(nx));
  std::int64_t sum = 0;  // exact: fixed point
  int used = 0;
  for (int dj = (D == 3 ? -1 : 0); dj <= (D == 3 ? 1 : 0); ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int ii = i + di, jj = j + dj;
      if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
      const std::size_t cc = static_cast<std::size_t>(jj) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ii);
      if (sums.volume[cc] > 0) {
        sum += sums.volume[cc];
        ++used;
      }
    }
  const Real area = D == 3 ? grid.size * grid.size : grid.size;
  const Real depth = static_cast<Real>(sum) * unit / (used * area);
  const Real g = std::sqrt(norm2(params.gravity));
  acc += manning_acceleration<D>(g, params.bed_friction.manning, depth, v);
  return true;
}

/// Adds the other processes' sums to this process's, in place (sum of the
/// volumes, min of low_water, max of top_wall), in at least the columns
/// this process's own fluid reads: those of its particles and the columns
/// next to them. Set by the solver in a parallel run.
template <int D>
using BedColumnReduction = std::function<void(BedColumns<D>&)>;

}  // namespace damsph
