#include "parallel/halo.hpp"

namespace damsph {

template <int D>
std::vector<std::vector<std::uint32_t>> halo_sends(const Decomposition<D>& d, int rank,
                                                   const Vec<D>* position, std::size_t count) {
  std::vector<std::vector<std::uint32_t>> sends(static_cast<std::size_t>(d.ranks()));
  const int reach = d.shape.reach;
  for (std::size_t i = 0; i < count; ++i) {
    int c[D];
    for (int a = 0; a < D; ++a) c[a] = d.shape.coordinate(position[i][a], a);
    for (int s = 0; s < d.ranks(); ++s) {
      if (s == rank) continue;
      const CellBox<D>& b = d.boxes[static_cast<std::size_t>(s)];
      if (b.cells() > 0 && b.near(c, reach)) sends[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(i));
    }
  }
  return sends;
}

template <int D>
std::vector<std::vector<std::uint32_t>> migration_sends(const Decomposition<D>& d, int rank,
                                                        const Vec<D>* position, std::size_t count) {
  std::vector<std::vector<std::uint32_t>> moves(static_cast<std::size_t>(d.ranks()));
  for (std::size_t i = 0; i < count; ++i) {
    const int owner = d.owner_of(position[i]);
    if (owner != rank && owner >= 0) moves[static_cast<std::size_t>(owner)].push_back(static_cast<std::uint32_t>(i));
  }
  return moves;
}

template std::vector<std::vector<std::uint32_t>> halo_sends<2>(const Decomposition<2>&, int, const Vec<2>*, std::size_t);
template std::vector<std::vector<std::uint32_t>> halo_sends<3>(const Decomposition<3>&, int, const Vec<3>*, std::size_t);
template std::vector<std::vector<std::uint32_t>> migration_sends<2>(const Decomposition<2>&, int, const Vec<2>*, std::size_t);
template std::vector<std::vector<std::uint32_t>> migration_sends<3>(const Decomposition<3>&, int, const Vec<3>*, std::size_t);

}  // namespace damsph
