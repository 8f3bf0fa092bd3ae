// The output folder of a run and the names of what it holds:
//
//   OUT/case.xml                  the case as given
//   OUT/resolved.txt              every parameter as resolved (defaults included)
//   OUT/run.log                   the human log
//   OUT/steps.csv                 one row per step (machine readable)
//   OUT/snapshots/part_0000.h5    the snapshots (HDF5, see snapshot.hpp)
//   OUT/snapshots.xdmf            the series, for ParaView
//   OUT/excluded.csv              particles excluded, with the reason
//   OUT/checkpoint.h5             the state to resume from (see checkpoint.hpp)
//   OUT/gauges/<name>.csv         the case's in-run gauges (app/gauge_recorder.hpp)
//
// Nothing is overwritten silently: a folder that is not empty is only
// reused when the user asks for it (--overwrite).
#pragma once

#include <string>
#include <vector>

namespace damsph {

class RunDirectory {
 public:
  /// Creates `path` (and its parents) and its snapshots/ folder, and checks
  /// that files can be written there. If `path` holds anything and
  /// `overwrite` is false: IoError. If `overwrite` is true, the standard
  /// outputs of a previous run listed above are removed first (snapshots
  /// and temporary files included); other files are left alone.
  static RunDirectory create(const std::string& path, bool overwrite);
  /// The bytes of the files that create(path, true) would remove (the
  /// standard outputs of a previous run there); 0 when there are none.
  static double previous_run_bytes(const std::string& path);
  /// An existing run folder to resume (--resume): it must hold checkpoint.h5.
  static RunDirectory open_existing(const std::string& path);
  /// The names of the run folder `path`, checking and creating nothing (for
  /// readers of a finished run: `damsph info`, post-processing).
  static RunDirectory at(const std::string& path) { return RunDirectory(path); }

  const std::string& path() const { return path_; }
  std::string case_copy() const { return file("case.xml"); }
  std::string resolved() const { return file("resolved.txt"); }
  std::string log() const { return file("run.log"); }
  std::string step_log() const { return file("steps.csv"); }
  std::string snapshots_folder() const { return file("snapshots"); }
  /// snapshots/part_0000.h5 (at least 4 digits: part_12345.h5 after 9999).
  std::string snapshot(int index) const;
  std::string series() const { return file("snapshots.xdmf"); }
  std::string excluded() const { return file("excluded.csv"); }
  std::string checkpoint() const { return file("checkpoint.h5"); }
  /// Any other output of the run (gauges, analyses): OUT/name.
  std::string file(const std::string& name) const;

  /// The indices of the snapshots present (part_NNNN.h5), in increasing order.
  std::vector<int> snapshot_indices() const;

 private:
  explicit RunDirectory(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

/// The index of a snapshot file name ("part_0042.h5" -> 42), or -1 if the
/// name is not one of a snapshot.
int snapshot_index(const std::string& file_name);

}  // namespace damsph
