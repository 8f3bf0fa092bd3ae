// What one rank sends to the others (docs/parallel.md): the copies of its
// particles that their neighbour searches need (halos), and the particles
// that have moved into another rank's box (migration). Pure selection on
// positions (and kinds) and a decomposition; the transport is
// parallel/mpi_exchange.
//
// A rank's particles all lie in its box (they migrate before every
// evaluation of the rates), and the neighbour search finds every neighbour
// of a particle in the cells within `reach` of its cell. So the particles a
// rank s needs are those of the cells within `reach` cells of s's box: the
// gather loop of s then visits, for each of its particles, the same
// neighbours as one process would. (mDBC runs reach farther for the fluid:
// halo_reach.hpp.)
#pragma once

#include <cstdint>
#include <vector>

#include "parallel/decomposition.hpp"
#include "parallel/halo_reach.hpp"

namespace damsph {

/// sends[s] = the indices (ascending) among position[0 .. count) that rank s
/// needs as halo (s != rank): in a cell within reach.cells[a] cells of s's
/// box along every axis a, or for a fluid particle within
/// reach.fluid_cells[a] (kind null: every particle counts as fluid).
/// Without `reach`: the neighbour search's.
template <int D>
std::vector<std::vector<std::uint32_t>> halo_sends(const Decomposition<D>& d, int rank,
                                                   const Vec<D>* position, const ParticleKind* kind,
                                                   std::size_t count, const HaloReach<D>& reach);
template <int D>
std::vector<std::vector<std::uint32_t>> halo_sends(const Decomposition<D>& d, int rank,
                                                   const Vec<D>* position, std::size_t count) {
  return halo_sends<D>(d, rank, position, nullptr, count, search_halo_reach<D>(d.shape));
}

/// moves[s] = the indices (ascending) among position[0 .. count) whose cell
/// is in s's box, for every s != rank: the particles rank `rank` must hand
/// over.
template <int D>
std::vector<std::vector<std::uint32_t>> migration_sends(const Decomposition<D>& d, int rank,
                                                        const Vec<D>* position, std::size_t count);

}  // namespace damsph
