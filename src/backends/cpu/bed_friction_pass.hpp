// The bed-friction pass of the CPU backend (physics/bed_friction.hpp; the
// per-particle bodies of its two loops, which the CUDA backend's kernels run
// too, are in backends/bed_columns.hpp): the
// water columns over the bed plane (backends/bed_columns.hpp: cells of dp
// in x, or x-y in 3D), their depth (the fluid's volume m / rho per bed
// area, averaged over the 3 or 3 x 3 columns around), whether they stand on
// a fixed bed (the lowest water of the column within the kernel support 2h
// above the column's highest fixed-wall particle), and each such column's
// particles' friction added to their acceleration. Near a vertical wall a
// column may hold the wall too and count as bedded: its water is next to
// the wall, where the DBC or mDBC wall acts anyway.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "backends/bed_columns.hpp"
#include "backends/particle_arrays.hpp"
#include "neighbors/cell_grid.hpp"
#include "physics/bed_friction.hpp"
#include "physics/parameters.hpp"

namespace damsph {

/// Adds the friction to the fluid particles' accelerations (in d, the
/// derived fields); returns the largest acceleration magnitude it left on a
/// particle it changed (0 if none), for the time step. `shape` is the
/// solver's whole neighbour grid (the columns' extent). In a parallel run
/// `halo` flags the halo copies (non-zero), which neither count in the
/// columns nor get friction, and `reduce` adds the other ranks' columns;
/// one process passes null and an empty function.
template <int D, class T>
Real add_bed_friction(const ParticleArrays<D>& p, DerivedFields<D, T>& d, const CellGridShape<D>& shape,
                      const PhysicsParams<D>& params, const std::uint8_t* halo = nullptr,
                      const BedColumnReduction<D>& reduce = {}) {
  const BedColumnGrid<D> grid = BedColumnGrid<D>::of(shape, params.dp);
  const Real unit = bed_volume_unit(params.mass_fluid, params.eos.rho0);
  BedColumns<D> columns(grid);
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {  // serial: O(N), a small part of a step
    if (halo && halo[k]) continue;
    const BedColumnEntry<D> e = bed_column_entry(grid, p.kind[k], p.position[k], p.density[k], params.mass_fluid, unit);
    if (e.fluid) {
      columns.volume[e.column] += e.volume;
      columns.low_water[e.column] = std::min(columns.low_water[e.column], e.z);
    } else if (e.wall) {
      columns.top_wall[e.column] = std::max(columns.top_wall[e.column], e.z);
    }
  }
  if (reduce) reduce(columns);
  if (columns.size() != grid.count()) throw std::logic_error("bed friction: the column reduction changed the columns");
  const BedColumnSums sums{columns.volume.data(), columns.low_water.data(), columns.top_wall.data()};
  Real max_acc = 0;
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) reduction(max : max_acc) if (count >= 4096)
  for (std::int64_t k = 0; k < count; ++k) {
    if (p.kind[k] != ParticleKind::Fluid || (halo && halo[k])) continue;
    Vec<D> acc = vec_cast<Real>(d.rate[k].acceleration);
    if (!add_particle_bed_friction(grid, sums, params, unit, p.position[k], p.velocity[k], acc)) continue;
    d.rate[k].acceleration = vec_cast<T>(acc);
    max_acc = std::max(max_acc, norm(acc));
  }
  return max_acc;
}

}  // namespace damsph
