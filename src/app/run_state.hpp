// Conversions between the solver's state and the io layer's files:
// snapshots (what users read) and checkpoints (what a resumed run reads).
#pragma once

#include <string>

#include "io/checkpoint.hpp"
#include "io/snapshot.hpp"
#include "solver/simulation.hpp"

namespace damsph {

/// The resolved settings as key = value pairs, for /Parameters and resolved.txt.
KeyValues settings_as_key_values(const SolverSettings& s);

template <int D>
SnapshotData make_snapshot(Simulation<D>& sim, const std::string& case_name);
/// The same of the given particles (a parallel rank's own, for the
/// collective outputs); the header is the run's.
template <int D>
SnapshotData make_snapshot(const Simulation<D>& sim, const ParticleArrays<D>& particles,
                           const std::string& case_name);

/// Exact solver state: arrays bit for bit and the counters. `meta` adds the
/// run's options (strings) so a resume can rebuild the same settings.
template <int D>
CheckpointData make_checkpoint(Simulation<D>& sim, const std::map<std::string, std::string>& meta);
/// The same of the given particles (a parallel rank's own).
template <int D>
CheckpointData make_checkpoint(const Simulation<D>& sim, const ParticleArrays<D>& particles,
                               const std::map<std::string, std::string>& meta);

/// What make_snapshot holds per particle, which is also what a snapshot file's
/// datasets hold per particle (position, velocity, density, pressure, id,
/// mk, kind: 71 bytes).
double snapshot_bytes_per_particle();
/// What make_checkpoint holds per particle, and its file's arrays: position,
/// velocity, position_old, velocity_old (D values each), density,
/// density_old, reference (3), id, mk, kind (as int64): 32 D + 64 bytes.
template <int D>
double checkpoint_bytes_per_particle();

/// The counters alone (what the other ranks of a resumed parallel run need).
void restore_counters(const CheckpointData& data, SolverCounters& counters);

template <int D>
void restore_checkpoint(const CheckpointData& data, ParticleArrays<D>& particles,
                        SolverCounters& counters);

}  // namespace damsph
