// What `damsph build` and `damsph run` need of the machine, checked before
// they start: memory per particle (handed to build_particles, which refuses
// a case whose particles would not fit: case/memory_check.hpp) and the disk
// space a run's outputs take (refused before the run folder is created).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "case/case_spec.hpp"
#include "case/memory_check.hpp"

namespace damsph {

/// `damsph build` at its peak, per particle: the case's particles
/// (InitialParticles, kept), the Simulation's arrays made from a copy of them
/// (the carried state and the derived fields the CPU backend allocates) and
/// the snapshot written (make_snapshot's copy).
MemoryNeed build_memory_need(const CaseSpec& spec);

/// `damsph run` at its peak, per particle: the carried state (ParticleArrays;
/// with mDBC walls their fields, with motions the moving references, both
/// counted for every particle), the derived fields (float with mixed pair
/// precision, double with "double"), the CPU backend's per-axis positions,
/// near-wall marks and about one cell offset per particle (a domain far
/// larger than the water has more cells), the shifting displacements when
/// Shifting is on, and two outputs' copies (snapshot and checkpoint: the
/// previous output's stay alive on the writer thread until the next one is
/// made). Not counted: neighbour blocks (per thread), gauges, the CUDA
/// backend's device memory.
MemoryNeed run_memory_need(const CaseSpec& spec, const std::string& precision);

/// What a run will write, estimated before it starts.
struct OutputEstimate {
  double snapshots = 0;        // files still to write
  double snapshot_bytes = 0;   // each (an upper bound: exclusions make them smaller)
  double checkpoint_bytes = 0; // one checkpoint.h5
  double other_bytes = 0;      // steps.csv (about one row per step), the XDMF series, logs
  double total = 0;            // all: the checkpoint counted twice, as it is rewritten through a temporary file
};

/// The outputs of a run of `particles` particles from time `time` (s) with
/// `written` snapshots already on disk (0 for a new run) up to
/// settings.time_max: a snapshot at t = 0 (new runs), one per multiple of
/// TimeOut up to TimeMax, and one at the end when TimeMax is not such a
/// multiple.
OutputEstimate estimate_run_output(const SolverSettings& settings, std::size_t particles, std::int64_t written,
                                   double time);

/// Bytes free for this user on the filesystem that holds `folder` (or, when it
/// does not exist yet, its nearest existing parent): statvfs's f_bavail * f_frsize.
/// TEST ONLY: the environment variable DAMSPH_TEST_FREE_BYTES, when set to a
/// number, replaces the figure (so that tests can check the refusal without
/// filling a disk); never set it otherwise.
double free_disk_bytes(const std::string& folder);

/// A CaseError at the case's TimeOut parameter (or <parameters>) when the
/// estimated outputs need more than the free space of output_dir's
/// filesystem (plus, with overwrite, the previous run's outputs there, which
/// the run removes first).
void check_output_space(const CaseSpec& spec, const SolverSettings& settings, std::size_t particles,
                        const std::string& output_dir, bool overwrite, std::int64_t written, double time);

}  // namespace damsph
