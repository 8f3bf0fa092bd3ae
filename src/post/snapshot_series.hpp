// The snapshots of a finished (or running) run folder, in time order, and the
// constants of the run that post-processing needs (particle mass, h, kernel).
// Post-processing reads snapshots only through these and io/snapshot.hpp.
#pragma once

#include <string>
#include <vector>

#include "io/snapshot.hpp"

namespace damsph {

struct SnapshotEntry {
  int index = 0;       // part_NNNN.h5
  double time = 0;     // s, from the snapshot's header
  std::string path;
};

/// The snapshots of RUN_DIR whose time lies in [t_begin, t_end] (s), by
/// increasing index (= increasing time). IoError if the folder holds none.
std::vector<SnapshotEntry> list_snapshots(const std::string& run_dir, double t_begin = -1e300,
                                          double t_end = 1e300);

/// The entry whose time is nearest to t (ties: the earlier); `entries` non-empty.
const SnapshotEntry& nearest_snapshot(const std::vector<SnapshotEntry>& entries, double t);

/// What a run's snapshot says about its particles and kernel.
struct RunConstants {
  int dimension = 3;
  double dp = 0;        // m
  double h = 0;         // m
  double rho0 = 1000;   // kg/m3
  int kernel = 2;       // 1 cubic spline, 2 Wendland C2
  bool mirror_y0 = false;  // a symmetric half run (Symmetry 1, 3D): mirror it across y = 0
  /// Mass of a particle: rho0 dp^D (DualSPHysics' massfluid).
  double particle_mass() const;
};

/// From a snapshot's header and its /Parameters: rho0 and Kernel (an
/// IoError naming `file` if either is missing or invalid, or if dp or h is
/// not positive) and Symmetry (absent in older runs: 0). The one reader of
/// these for every post-processing tool.
RunConstants run_constants(const SnapshotHeader& header, const KeyValues& parameters,
                           const std::string& file);

/// run_constants of the snapshot at snapshot_path.
RunConstants read_run_constants(const std::string& snapshot_path);

}  // namespace damsph
