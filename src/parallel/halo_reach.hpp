// How far a rank's halo reaches (docs/parallel.md): the cells, along each
// axis, around a rank's box whose particles the rank needs before an
// evaluation of the rates. The neighbour search needs `reach` cells (its
// candidates around a particle's cell), of every kind of particle.
//
// mDBC walls need more, of the fluid only: a wall particle's state comes
// from the fluid within 2h of its ghost node x + normal
// (backends/wall_extrapolation.hpp), and a rank computes it for the halo
// walls its own particles see (within `reach` cells of its box), so the
// fluid around those walls' ghost nodes must be there too:
//   reach (the wall) + the cells a ghost node lies from its wall + reach
// (the search around the ghost node). With it every rank extrapolates each
// wall it needs from the same neighbours, in the same order, as one
// process: no second exchange. Walls farther than `reach` are read by no
// own particle and by no extrapolation (which reads fluid only): not sent.
#pragma once

#include "backends/particle_arrays.hpp"
#include "neighbors/cell_grid.hpp"

namespace damsph {

/// Cells along each axis.
template <int D>
struct HaloReach {
  int cells[D];        // every particle of the cells within cells[a] of the box along each axis a
  int fluid_cells[D];  // and the fluid particles within fluid_cells[a] (>= cells[a])
};

/// The neighbour search's halo: shape.reach cells on every axis, of every kind.
template <int D>
HaloReach<D> search_halo_reach(const CellGridShape<D>& shape);

/// The halo of an mDBC run: the search's, and the fluid along axis a within
/// reach + g_a + reach cells, g_a the most cells a ghost node can lie from
/// its wall particle's cell along a (0 where no normal has a component
/// along a; the search around the ghost node still reaches along a). Fixed walls
/// count their normals' components; a moving wall's normal turns with its
/// body, so it counts its length on every axis. From the per-id tables,
/// which every rank holds whole (the reference normals, the moving ids):
/// every rank finds the same reach.
template <int D>
HaloReach<D> mdbc_halo_reach(const CellGridShape<D>& shape, const MdbcWallFields<D>& walls,
                             const MovingReferences& moving);

}  // namespace damsph
