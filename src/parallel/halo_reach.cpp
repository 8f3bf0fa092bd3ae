#include "parallel/halo_reach.hpp"

#include <algorithm>
#include <cmath>

namespace damsph {

template <int D>
HaloReach<D> search_halo_reach(const CellGridShape<D>& shape) {
  HaloReach<D> r;
  for (int a = 0; a < D; ++a) r.cells[a] = r.fluid_cells[a] = shape.reach;
  return r;
}

template <int D>
HaloReach<D> mdbc_halo_reach(const CellGridShape<D>& shape, const MdbcWallFields<D>& walls,
                             const MovingReferences& moving) {
  // The largest offset of a ghost node from its wall along each axis (m).
  Real offset[D] = {};
  const std::vector<Vec<D>>& normal = walls.reference_normal_by_id;
  for (std::uint32_t id = 0; id < normal.size(); ++id) {
    const bool turns = std::binary_search(moving.id.begin(), moving.id.end(), id);
    const Real length = std::sqrt(norm2(normal[id]));
    for (int a = 0; a < D; ++a) offset[a] = std::max(offset[a], turns ? length : std::fabs(normal[id][a]));
  }
  HaloReach<D> r = search_halo_reach<D>(shape);
  for (int a = 0; a < D; ++a) {
    // A point moved by w cells changes its cell by at most ceil(w) cells;
    // floor(w + 1e-9) + 1 is that with room for the rounding of x + normal.
    // Where no normal has a component along a, x + 0 is x: the ghost nodes
    // stay in their walls' cells along a.
    const double w = offset[a] * shape.inv_cell_size;
    const int ghost = offset[a] == 0 ? 0 : static_cast<int>(std::floor(w + 1e-9)) + 1;
    // The search around the ghost node reaches `reach` cells along every
    // axis, also those the normals have no component along: a floor's wall
    // at the halo's side edge extrapolates from the fluid up to `reach`
    // cells beyond it sideways.
    r.fluid_cells[a] += ghost + shape.reach;
  }
  return r;
}

template HaloReach<2> search_halo_reach<2>(const CellGridShape<2>&);
template HaloReach<3> search_halo_reach<3>(const CellGridShape<3>&);
template HaloReach<2> mdbc_halo_reach<2>(const CellGridShape<2>&, const MdbcWallFields<2>&, const MovingReferences&);
template HaloReach<3> mdbc_halo_reach<3>(const CellGridShape<3>&, const MdbcWallFields<3>&, const MovingReferences&);

}  // namespace damsph
