#include "parallel/halo.hpp"

namespace damsph {

namespace {

// Whether boxes a and b, each grown by margin[x] cells along each axis x, overlap.
template <int D>
bool near_each_other(const CellBox<D>& a, const CellBox<D>& b, const int* margin) {
  for (int x = 0; x < D; ++x)
    if (a.hi[x] + margin[x] <= b.lo[x] - margin[x] || b.hi[x] + margin[x] <= a.lo[x] - margin[x]) return false;
  return true;
}

}  // namespace

template <int D>
std::vector<std::vector<std::uint32_t>> halo_sends(const Decomposition<D>& d, int rank,
                                                   const Vec<D>* position, const ParticleKind* kind,
                                                   std::size_t count, const HaloReach<D>& halo_reach) {
  std::vector<std::vector<std::uint32_t>> sends(static_cast<std::size_t>(d.ranks()));
  // The widest reach (the fluid's) selects the ranks and the inner part;
  // each particle is then tested with its kind's.
  const int* reach = halo_reach.fluid_cells;
  const CellBox<D>& own = d.boxes[static_cast<std::size_t>(rank)];
  // The ranks whose halos can reach into this box, and the box's inner part,
  // farther than `reach` cells from its faces, which no other halo reaches.
  std::vector<int> near, all;
  CellBox<D> inner = own;
  for (int a = 0; a < D; ++a) inner.lo[a] += reach[a], inner.hi[a] -= reach[a];
  for (int s = 0; s < d.ranks(); ++s) {
    const CellBox<D>& b = d.boxes[static_cast<std::size_t>(s)];
    if (s == rank || b.cells() == 0) continue;
    all.push_back(s);
    if (own.cells() > 0 && near_each_other(own, b, reach)) near.push_back(s);
  }
  for (std::size_t i = 0; i < count; ++i) {
    int c[D];
    for (int a = 0; a < D; ++a) c[a] = d.shape.coordinate(position[i][a], a);
    if (inner.contains(c)) continue;
    const int* mine = kind == nullptr || kind[i] == ParticleKind::Fluid ? halo_reach.fluid_cells : halo_reach.cells;
    // A particle outside its own box (not migrated yet) is tested against every rank.
    for (int s : own.contains(c) ? near : all)
      if (d.boxes[static_cast<std::size_t>(s)].near(c, mine)) sends[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(i));
  }
  return sends;
}

template <int D>
std::vector<std::vector<std::uint32_t>> migration_sends(const Decomposition<D>& d, int rank,
                                                        const Vec<D>* position, std::size_t count) {
  std::vector<std::vector<std::uint32_t>> moves(static_cast<std::size_t>(d.ranks()));
  const CellBox<D>& own = d.boxes[static_cast<std::size_t>(rank)];
  for (std::size_t i = 0; i < count; ++i) {
    int c[D];
    for (int a = 0; a < D; ++a) c[a] = d.shape.coordinate(position[i][a], a);
    if (own.contains(c)) continue;  // most particles stay: no search
    const int owner = d.owner(c);
    if (owner != rank && owner >= 0) moves[static_cast<std::size_t>(owner)].push_back(static_cast<std::uint32_t>(i));
  }
  return moves;
}

template std::vector<std::vector<std::uint32_t>> halo_sends<2>(const Decomposition<2>&, int, const Vec<2>*,
                                                                const ParticleKind*, std::size_t, const HaloReach<2>&);
template std::vector<std::vector<std::uint32_t>> halo_sends<3>(const Decomposition<3>&, int, const Vec<3>*,
                                                                const ParticleKind*, std::size_t, const HaloReach<3>&);
template std::vector<std::vector<std::uint32_t>> migration_sends<2>(const Decomposition<2>&, int, const Vec<2>*, std::size_t);
template std::vector<std::vector<std::uint32_t>> migration_sends<3>(const Decomposition<3>&, int, const Vec<3>*, std::size_t);

}  // namespace damsph
