#include "parallel/domain.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "parallel/halo.hpp"
#include "parallel/particle_packing.hpp"

namespace damsph {

template <int D>
ParallelDomain<D>::ParallelDomain(const MpiContext& mpi, const CellGridShape<D>& shape, double threshold)
    : mpi_(mpi), shape_(shape), threshold_(threshold) {}

template <int D>
void ParallelDomain<D>::decompose(const ParticleArrays<D>& p) {
  // Every rank's histogram, summed: the same counts, so the same boxes, everywhere.
  const AxisCounts<D> local = local_axis_counts<D>(shape_, p.position);
  const MpiContext& mpi = mpi_;
  const AxisCounts<D> global = [&mpi, local](const CellBox<D>& box, int axis) { return mpi.sum(local(box, axis)); };
  decomposition_ = bisect<D>(shape_, mpi_.size(), global);
}

template <int D>
ExchangeReport ParallelDomain<D>::send_and_keep(ParticleArrays<D>& p,
                                                const std::vector<std::vector<std::uint32_t>>& moves) {
  ExchangeReport report;
  std::vector<std::vector<std::byte>> send(moves.size());
  std::vector<std::uint32_t> leaving;
  for (std::size_t r = 0; r < moves.size(); ++r) {
    send[r] = pack_particles<D>(p, moves[r]);
    report.particles += static_cast<std::int64_t>(moves[r].size());
    report.bytes += static_cast<std::int64_t>(send[r].size());
    leaving.insert(leaving.end(), moves[r].begin(), moves[r].end());
  }
  std::sort(leaving.begin(), leaving.end());
  p.remove(leaving);
  const auto received = mpi_.exchange(send);
  for (const auto& bytes : received) unpack_particles<D>(p, bytes);
  own_ = p.size();
  return report;
}

template <int D>
void ParallelDomain<D>::distribute(ParticleArrays<D>& p) {
  decompose(p);
  send_and_keep(p, migration_sends<D>(decomposition_, mpi_.rank(), p.position.data(), p.size()));
}

template <int D>
ExchangeReport ParallelDomain<D>::migrate(ParticleArrays<D>& p) {
  return send_and_keep(p, migration_sends<D>(decomposition_, mpi_.rank(), p.position.data(), p.size()));
}

template <int D>
LoadBalance ParallelDomain<D>::load() const {
  return load_balance(mpi_.all_gather(static_cast<std::int64_t>(own_)));
}

template <int D>
std::string ParallelDomain<D>::rebalance_if_needed(ParticleArrays<D>& p, double time, std::int64_t step) {
  const LoadBalance before = load();
  if (!before.needs_rebalance(threshold_)) return "";
  decompose(p);
  const ExchangeReport moved = migrate(p);
  const std::int64_t total_moved = mpi_.sum(moved.particles);
  const LoadBalance after = load();
  return fmt::format(
      "step {}, t = {:.6g} s: load balance: {} exceeds the threshold {:.1f} %; new decomposition, {} "
      "particles moved; now {}",
      step, time, before.describe(), 100 * threshold_, total_moved, after.describe());
}

template <int D>
ExchangeReport ParallelDomain<D>::attach_halos(ParticleArrays<D>& p, const HaloReach<D>& reach) {
  own_ = p.size();
  const auto sends = halo_sends<D>(decomposition_, mpi_.rank(), p.position.data(), p.kind.data(), p.size(), reach);
  ExchangeReport report;
  std::vector<std::vector<std::byte>> send(sends.size());
  for (std::size_t r = 0; r < sends.size(); ++r) {
    send[r] = pack_particles<D>(p, sends[r]);
    report.particles += static_cast<std::int64_t>(sends[r].size());
    report.bytes += static_cast<std::int64_t>(send[r].size());
  }
  const auto received = mpi_.exchange(send);
  for (const auto& bytes : received) unpack_particles<D>(p, bytes);
  return report;
}

template <int D>
void ParallelDomain<D>::detach_halos(ParticleArrays<D>& p) const {
  p.resize(own_);
}

template <int D>
ParticleArrays<D> ParallelDomain<D>::gather(ParticleArrays<D>& p) const {
  std::vector<std::uint32_t> mine(own_);
  std::iota(mine.begin(), mine.end(), 0u);
  const auto all = mpi_.gather(pack_particles<D>(p, mine));
  ParticleArrays<D> out;
  out.derived_in_float = p.derived_in_float;
  for (const auto& bytes : all) unpack_particles<D>(out, bytes);
  // By id.
  std::vector<std::uint32_t> order(out.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return out.id[a] < out.id[b]; });
  ParticleArrays<D> sorted;
  sorted.derived_in_float = out.derived_in_float;
  ParticleArrays<D>::for_each_carried_field(sorted, out, [&](auto& to, auto& from) {
    to.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) to[k] = from[order[k]];
  });
  sorted.resize(order.size());
  sorted.moving = p.moving;
  sorted.walls = p.walls;
  return sorted;
}

template class ParallelDomain<2>;
template class ParallelDomain<3>;

}  // namespace damsph
