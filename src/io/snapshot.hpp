// Snapshots: the state of all particles at one output time, as one HDF5 file.
//
// File format (read it with h5py: f["Particles/position"][:],
// f["Header"].attrs["time"], f["Particles/density"].attrs["units"]):
//
//   /                     attributes  format = "damsph snapshot", format_version = 1
//   /Header               attributes  time (float64, s), step (int64),
//                                     dp (float64, m), h (float64, m),
//                                     dimension (int64: 2 or 3),
//                                     particle_count (int64, N),
//                                     backend (string: "cpu", "cuda", ...),
//                                     case_name (string),
//                                     code_version, git_hash (strings: the build that wrote it),
//                                     created (string, ISO-8601 UTC, e.g. 2024-05-01T12:34:56Z),
//                                     units = "SI" (every quantity is in SI units)
//   /Parameters           one string attribute per resolved parameter of the run
//                         (name -> value as text), in the order the solver gave them
//   /UnusedParameters     the same for parameters of the case that nothing used
//   /Particles/position   N x 3 float64, m       particle positions x, y, z
//             /velocity   N x 3 float64, m/s     particle velocities
//             /density    N     float64, kg/m3   particle densities
//             /pressure   N     float64, Pa      particle pressures
//             /id         N     uint32, -        particle ids (stable over the run)
//             /mk         N     uint16, -        DualSPHysics mk of the particle's block
//             /kind       N     uint8,  -        0 fluid, 1 fixed boundary, 2 moving boundary
//                                                (also in its attribute `codes`)
//
// Every dataset has the string attributes `units` and `description`; "-"
// marks labels that have no unit. A 2-D case (dimension 2, the x-z plane)
// still stores 3 coordinates, y being the plane's y. All strings are UTF-8.
// Particles are stored in the order of the arrays given (not sorted by id;
// a parallel run writes each rank's particles in id order, rank after rank).
//
// The file is written under a temporary name and renamed when complete, so a
// file under a final name is always a complete snapshot.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "solver/settings.hpp"

namespace damsph {

struct SnapshotHeader {
  double time = 0;      // s
  long long step = 0;
  double dp = 0;        // m
  double h = 0;         // m
  int dimension = 3;
  std::string backend = "cpu";
  std::string case_name;
};

struct SnapshotData {
  SnapshotHeader header;
  std::vector<Point3> position, velocity;  // m, m/s
  std::vector<double> density, pressure;   // kg/m3, Pa
  std::vector<std::uint32_t> id;
  std::vector<std::uint16_t> mk;
  std::vector<ParticleKind> kind;
  std::size_t size() const { return position.size(); }
};

using KeyValues = std::vector<std::pair<std::string, std::string>>;

/// Writes a self-describing snapshot atomically (temporary name, then
/// rename). Every array must have size() elements; parameter names must be
/// non-empty and unique. IoError on any failure, leaving `path` untouched.
void write_snapshot(const std::string& path, const SnapshotData& data,
                    const KeyValues& parameters, const KeyValues& unused_parameters);

/// For the ranks of a parallel run, which write their particles into one
/// file together (src/parallel/collective_output.hpp): creates `file_path`
/// (not atomically; the caller writes a temporary file and renames it) with
/// every group and attribute write_snapshot writes, and the datasets of
/// /Particles allocated for `count` particles but not written. Each rank
/// then writes its rows of /Particles/position (N x 3 float64), velocity
/// (N x 3 float64), density, pressure (N float64), id (N uint32), mk (N
/// uint16) and kind (N uint8).
void create_snapshot_shell(const std::string& file_path, const SnapshotHeader& header,
                           std::size_t count, const KeyValues& parameters,
                           const KeyValues& unused_parameters);

/// Reads a whole snapshot back; IoError naming the file and the dataset if it
/// is not a complete damsph snapshot.
SnapshotData read_snapshot(const std::string& path);

/// The parameters a snapshot records, in the order they were written.
struct SnapshotParameters {
  KeyValues used, unused;
};
SnapshotParameters read_snapshot_parameters(const std::string& path);

/// What a snapshot's header says, and its particles counted by kind, read
/// without loading positions or velocities (for `damsph info`).
struct SnapshotInfo {
  SnapshotHeader header;
  std::size_t particle_count = 0;
  std::string code_version, git_hash, created, units;
  std::array<std::size_t, 3> kind_counts{};  // indexed by ParticleKind: fluid, fixed, moving
};
SnapshotInfo read_snapshot_info(const std::string& path);

}  // namespace damsph
