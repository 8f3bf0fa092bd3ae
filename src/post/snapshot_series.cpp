#include "post/snapshot_series.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "io/io_error.hpp"
#include "io/run_directory.hpp"

namespace damsph {

std::vector<SnapshotEntry> list_snapshots(const std::string& run_dir, double t_begin,
                                          double t_end) {
  const RunDirectory dir = RunDirectory::at(run_dir);
  const std::vector<int> indices = dir.snapshot_indices();
  if (indices.empty())
    throw IoError(fmt::format("{}: no snapshots (snapshots/part_NNNN.h5): is this a damsph run "
                              "folder, and has the run written its first output?",
                              run_dir));
  std::vector<SnapshotEntry> out;
  for (int k : indices) {
    SnapshotEntry e;
    e.index = k;
    e.path = dir.snapshot(k);
    e.time = read_snapshot_info(e.path).header.time;
    if (e.time >= t_begin && e.time <= t_end) out.push_back(std::move(e));
  }
  return out;
}

const SnapshotEntry& nearest_snapshot(const std::vector<SnapshotEntry>& entries, double t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < entries.size(); ++k)
    if (std::abs(entries[k].time - t) < std::abs(entries[best].time - t)) best = k;
  return entries[best];
}

double RunConstants::particle_mass() const {
  return rho0 * (dimension == 2 ? dp * dp : dp * dp * dp);
}

namespace {
const std::string& parameter(const KeyValues& parameters, const std::string& key,
                             const std::string& file) {
  for (const auto& [k, v] : parameters)
    if (k == key) return v;
  throw IoError(file + ": the snapshot has no parameter '" + key +
                "' (written by another version of damsph?); it cannot be post-processed");
}

double number(const std::string& text, const std::string& key, const std::string& file) {
  try {
    return std::stod(text);  // "2 (Wendland C2)" reads as 2
  } catch (const std::exception&) {
    throw IoError(file + ": the snapshot's parameter " + key + " = '" + text + "' is not a number");
  }
}
}  // namespace

RunConstants run_constants(const SnapshotHeader& header, const KeyValues& parameters,
                           const std::string& file) {
  RunConstants c;
  c.dimension = header.dimension;
  c.dp = header.dp;
  c.h = header.h;
  if (!(c.dp > 0) || !(c.h > 0))
    throw IoError(file + ": the snapshot's h or dp is not positive; it cannot be post-processed");
  const double kernel = number(parameter(parameters, "Kernel", file), "Kernel", file);
  if (kernel != 1 && kernel != 2)
    throw IoError(fmt::format("{}: unknown Kernel {} (1 cubic spline, 2 Wendland)", file, kernel));
  c.kernel = static_cast<int>(kernel);
  c.rho0 = number(parameter(parameters, "rho0", file), "rho0", file);
  if (!(c.rho0 > 0)) throw IoError(fmt::format("{}: the snapshot's rho0 = {} is not positive", file, c.rho0));
  for (const auto& [k, v] : parameters)
    if (k == "Symmetry") c.mirror_y0 = c.dimension == 3 && number(v, k, file) == 1;
  return c;
}

RunConstants read_run_constants(const std::string& snapshot_path) {
  return run_constants(read_snapshot_info(snapshot_path).header,
                       read_snapshot_parameters(snapshot_path).used, snapshot_path);
}

}  // namespace damsph
