// A parallel run's snapshots and checkpoints written by all its ranks at
// once (docs/parallel.md), into one file of the layout one process writes
// (io/snapshot.hpp, io/checkpoint.hpp), so every tool reads it unchanged.
//
// HDF5 built over MPI-IO (Debian: libhdf5-openmpi-dev). Rank 0 creates the
// file under a temporary name with every group and attribute, and the
// per-particle datasets allocated; every rank then writes its own particles'
// rows (rank 0's first, then rank 1's, ...) with collective transfers, in
// pieces of at most 1 GiB per rank; rank 0 renames the finished file to its
// name. As in one process, a file under its final name is complete, and a
// failed write leaves the previous one. No rank holds more than its own
// particles, whatever the run's size (a gather to rank 0 needs the whole run
// there, which stops at about 1e8 particles: docs/performance.md).
#pragma once

#include <cstddef>
#include <string>

#include "io/checkpoint.hpp"
#include "io/snapshot.hpp"
#include "parallel/mpi_context.hpp"

namespace damsph {

/// Whether this build writes a parallel run's outputs collectively (its HDF5
/// is the MPI one); without it they are gathered to rank 0 and written there.
bool collective_output_built();

/// The most bytes one rank writes of one dataset in one transfer (well under
/// MPI-IO's int count); more goes in several rounds. Tests pass less.
inline constexpr std::size_t collective_piece_bytes = std::size_t{1} << 30;

/// Collective. `mine`: this rank's particles (rank 0's header is the
/// file's; the others' is ignored). `path`, `parameters`, `unused`: rank
/// 0's (the others' are ignored). Returns the snapshot's particle count,
/// all ranks'. IoError on every rank, the file at `path` untouched, when
/// rank 0 cannot create or rename the file or any rank cannot write its rows.
std::size_t write_snapshot_collectively(const MpiContext& mpi, const std::string& path,
                                        const SnapshotData& mine, const KeyValues& parameters,
                                        const KeyValues& unused,
                                        std::size_t piece_bytes = collective_piece_bytes);

/// Collective. `shared`: rank 0's scalars and whole arrays (the others'
/// are ignored). `rows`: this rank's rows of the per-particle arrays, which
/// the file holds rank after rank; every rank gives the same array names
/// and columns, and no scalars (std::logic_error otherwise, on every rank).
/// `path`: rank 0's. IoError as for snapshots.
void write_checkpoint_collectively(const MpiContext& mpi, const std::string& path,
                                   const CheckpointData& shared, const CheckpointData& rows,
                                   std::size_t piece_bytes = collective_piece_bytes);

}  // namespace damsph
