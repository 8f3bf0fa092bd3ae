// The MPI world of a run (docs/parallel.md): started only when the program
// runs under mpirun (or srun), so that a plain `damsph run` neither needs
// nor touches MPI. No MPI header here: callers compile with or without MPI
// (DAMSPH_HAVE_MPI, CMake's find_package(MPI)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace damsph {

class MpiContext {
 public:
  /// Whether this build has MPI.
  static bool built_with_mpi();
  /// Whether the process was started by an MPI launcher (OpenMPI's mpirun,
  /// a PMI/PMIx launcher such as Slurm's srun): its environment says so.
  static bool launched();

  /// MPI_Init_thread (MPI_THREAD_FUNNELED: OpenMP threads compute, the main
  /// thread communicates) if launched() and built_with_mpi(); otherwise a
  /// world of one rank without MPI. Errors return (MPI_ERRORS_RETURN) and
  /// become exceptions naming the call.
  MpiContext(int* argc, char*** argv);
  ~MpiContext();
  MpiContext(const MpiContext&) = delete;
  MpiContext& operator=(const MpiContext&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  double min(double x) const;
  std::int64_t sum(std::int64_t x) const;
  /// Element-wise sum over the ranks (every rank passes the same length).
  std::vector<std::int64_t> sum(const std::vector<std::int64_t>& x) const;
  /// Every rank's x, by rank.
  std::vector<std::int64_t> all_gather(std::int64_t x) const;
  /// send[r] goes to rank r; returns what each rank sent to this one, by
  /// rank. Messages pass only between the ranks that have something for
  /// each other (a sparse exchange: synchronous sends, probed receives and
  /// a non-blocking barrier), never all to all. One message is at most
  /// 2 GiB (MPI's int count).
  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& send) const;
  /// Rank 0 gets every rank's bytes, by rank; the others get nothing.
  std::vector<std::vector<std::byte>> gather(const std::vector<std::byte>& mine) const;
  /// Every rank gets rank 0's bytes (its `bytes` are replaced); sent in
  /// pieces of at most 1 GiB, so any size goes.
  void broadcast(std::vector<std::byte>& bytes) const;
  /// Rank 0's `text`, on every rank (collective).
  std::string broadcast(const std::string& text) const;
  void barrier() const;
  /// Ends every rank of the run (MPI_Abort): a rank that fails must not
  /// leave the others waiting in a collective.
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
  mutable unsigned exchange_sequence_ = 0;  // exchange(): alternating tags
};

/// The process's world: the one main() made (set_mpi_world), or a world of
/// one rank without MPI.
const MpiContext& mpi_world();
void set_mpi_world(const MpiContext* world);

}  // namespace damsph
