// Checkpoints: the exact state a run needs to resume, as one HDF5 file.
// Generic, so the solver stores whatever it needs under names of its choice.
//
// File format:
//   /                      attributes  format = "damsph checkpoint", format_version = 1,
//                                      code_version, git_hash, created (ISO-8601 UTC)
//   /reals                 one float64 attribute per entry of `reals`
//   /integers              one int64 attribute per entry of `integers`
//   /strings               one string attribute per entry of `strings`
//   /real_arrays/NAME      rows x cols float64 dataset per entry of `real_arrays`
//   /integer_arrays/NAME   1-D int64 dataset per entry of `integer_arrays`
//
// Values are stored in the same binary form as in memory (IEEE binary64,
// 64-bit two's complement), so they round-trip bit for bit: -0.0,
// denormals, infinities and NaN payloads included. The file is written
// under a temporary name and renamed when complete, so a crash while
// checkpointing leaves the previous checkpoint intact.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace damsph {

struct CheckpointData {
  std::map<std::string, double> reals;
  std::map<std::string, long long> integers;
  std::map<std::string, std::string> strings;
  /// rows x cols values, stored row by row (values.size() == rows * cols).
  struct RealArray {
    std::size_t rows = 0, cols = 1;
    std::vector<double> values;
  };
  std::map<std::string, RealArray> real_arrays;
  std::map<std::string, std::vector<long long>> integer_arrays;
};

/// Writes `data` atomically. Names must be non-empty; array names must not
/// contain '/' or be "." (they name HDF5 datasets). IoError on failure, and
/// the previous file at `path` (if any) is then untouched.
void write_checkpoint(const std::string& path, const CheckpointData& data);

/// The arrays a parallel run's ranks fill together: rows x cols float64
/// (cols >= 1, stored 2-D as write_checkpoint stores its real arrays) and
/// 1-D int64 of `rows`.
struct CheckpointShape {
  std::map<std::string, std::pair<std::size_t, std::size_t>> real_arrays;  // name -> rows, cols
  std::map<std::string, std::size_t> integer_arrays;                         // name -> rows
};

/// For the ranks of a parallel run (src/parallel/collective_output.hpp):
/// creates `file_path` (not atomically; the caller renames a temporary
/// file) with everything in `data` written, and the arrays of `unwritten`
/// allocated but not written, for the ranks to fill. A name may not be in
/// both. IoError on failure.
void create_checkpoint_shell(const std::string& file_path, const CheckpointData& data,
                             const CheckpointShape& unwritten);

/// Reads a checkpoint written by write_checkpoint; IoError naming the file
/// and the entry if it is not a complete damsph checkpoint.
CheckpointData read_checkpoint(const std::string& path);

}  // namespace damsph
