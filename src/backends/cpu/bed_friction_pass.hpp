// The bed-friction pass of the CPU backend (physics/bed_friction.hpp): the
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
    const std::size_t c = grid.column(p.position[k]);
    const Real z = p.position[k][D - 1];
    if (p.kind[k] == ParticleKind::Fluid) {
      columns.volume[c] += std::llround(params.mass_fluid / p.density[k] / unit);
      columns.low_water[c] = std::min(columns.low_water[c], z);
    } else if (p.kind[k] == ParticleKind::FixedBound) {
      columns.top_wall[c] = std::max(columns.top_wall[c], z);
    }
  }
  if (reduce) reduce(columns);
  if (columns.size() != grid.count()) throw std::logic_error("bed friction: the column reduction changed the columns");
  const Real area = D == 3 ? grid.size * grid.size : grid.size;
  const Real support = 2 * params.h;
  const Real g = std::sqrt(norm2(params.gravity));
  const Real manning = params.bed_friction.manning;
  const int nx = grid.nx, ny = grid.ny;
  Real max_acc = 0;
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) reduction(max : max_acc) if (count >= 4096)
  for (std::int64_t k = 0; k < count; ++k) {
    if (p.kind[k] != ParticleKind::Fluid || (halo && halo[k])) continue;
    const std::size_t c = grid.column(p.position[k]);
    if (!(columns.low_water[c] - columns.top_wall[c] <= support)) continue;  // not standing on a fixed bed
    const int i = static_cast<int>(c % static_cast<std::size_t>(nx)), j = static_cast<int>(c / static_cast<std::size_t>(nx));
    std::int64_t sum = 0;  // exact: fixed point
    int used = 0;
    for (int dj = (D == 3 ? -1 : 0); dj <= (D == 3 ? 1 : 0); ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ii = i + di, jj = j + dj;
        if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
        const std::size_t cc = static_cast<std::size_t>(jj) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ii);
        if (columns.volume[cc] > 0) {
          sum += columns.volume[cc];
          ++used;
        }
      }
    const Real depth = static_cast<Real>(sum) * unit / (used * area);
    Vec<D> acc = vec_cast<Real>(d.rate[k].acceleration);
    acc += manning_acceleration<D>(g, manning, depth, p.velocity[k]);
    d.rate[k].acceleration = vec_cast<T>(acc);
    max_acc = std::max(max_acc, norm(acc));
  }
  return max_acc;
}

}  // namespace damsph
