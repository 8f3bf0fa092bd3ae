// One rank's share of a parallel run (docs/parallel.md): the decomposition,
// and the moves of particles it implies, on a rank's ParticleArrays. Layer
// 4½ of DESIGN.md: the solver calls it between its steps; physics and
// backends know nothing of it.
//
// The arrays hold the rank's own particles first, then (between
// attach_halos and detach_halos) the halo copies the neighbour search needs.
// Every public call is collective: all ranks call it, in the same order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "backends/particle_arrays.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/halo_reach.hpp"
#include "parallel/mpi_context.hpp"

namespace damsph {

struct ExchangeReport {
  std::int64_t particles = 0;  // sent by this rank
  std::int64_t bytes = 0;      // sent by this rank
};

template <int D>
class ParallelDomain {
 public:
  /// `shape`: the solver's cell grid (the same on every rank).
  ParallelDomain(const MpiContext& mpi, const CellGridShape<D>& shape, double rebalance_threshold = 0.10);

  /// The case is read on rank 0: p holds every particle there and none
  /// elsewhere. Sends every rank rank 0's tables kept by id (the moving
  /// references, the wall normals), decomposes by the global counts and
  /// hands each particle to its owner, in rounds of at most
  /// `round_particles` (4 Mi: 400 MB of messages in 3D).
  void distribute(ParticleArrays<D>& p, std::size_t round_particles = std::size_t{1} << 22);
  /// Hands the particles that have left this rank's box to their owners
  /// and appends those that arrive (p holds own particles only).
  ExchangeReport migrate(ParticleArrays<D>& p);
  /// If the largest rank's load exceeds the mean by more than the
  /// threshold: a new decomposition, and the migration it implies. Returns
  /// the log line ("" when nothing changed). Without `work` the load is the
  /// particle count, and the decomposition divides the present particles.
  /// With `work` (this rank's seconds of work since the last check, every
  /// rank passing its own) the load is the work: the slowest rank is the one
  /// over the mean, and the decomposition weighs each particle with its
  /// rank's work per particle, so that the new boxes divide the estimated
  /// work (the dry walls of a tank cost a fraction of the water).
  std::string rebalance_if_needed(ParticleArrays<D>& p, double time, std::int64_t step, double work = -1);
  /// Appends to p the copies of the other ranks' particles in the cells
  /// within `reach` of this rank's box (by default the neighbour search's;
  /// every rank passes the same); p's first own() particles stay its own.
  ExchangeReport attach_halos(ParticleArrays<D>& p, const HaloReach<D>& reach);
  ExchangeReport attach_halos(ParticleArrays<D>& p) { return attach_halos(p, search_halo_reach<D>(shape_)); }
  /// Drops the halo copies.
  void detach_halos(ParticleArrays<D>& p) const;
  /// Rank 0 gets every rank's own particles, ordered by id (the order does
  /// not depend on the number of ranks); the others get empty arrays.
  /// With `chosen` (indices of own particles, any order): those only.
  ParticleArrays<D> gather(ParticleArrays<D>& p, const std::vector<std::uint32_t>* chosen = nullptr) const;
  /// A copy of this rank's own particles of `p` (no halos), in id order,
  /// with the tables kept by id: what the rank writes of a collective output.
  ParticleArrays<D> own_in_id_order(ParticleArrays<D>& p) const;

  std::size_t own() const { return own_; }
  const Decomposition<D>& decomposition() const { return decomposition_; }
  const MpiContext& mpi() const { return mpi_; }
  LoadBalance load() const;

 private:
  void decompose(const ParticleArrays<D>& p, std::vector<std::int64_t> weight = {});
  ExchangeReport send_and_keep(ParticleArrays<D>& p, const std::vector<std::vector<std::uint32_t>>& moves);

  const MpiContext& mpi_;
  CellGridShape<D> shape_;
  double threshold_;
  Decomposition<D> decomposition_;
  std::size_t own_ = 0;
};

}  // namespace damsph
