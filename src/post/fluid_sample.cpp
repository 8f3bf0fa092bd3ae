#include "post/fluid_sample.hpp"

#include "io/io_error.hpp"
#include "io/run_directory.hpp"
#include "post/snapshot_series.hpp"

namespace damsph {

FluidSample fluid_sample(const SnapshotData& snapshot, const KeyValues& parameters,
                         const std::string& file) {
  FluidSample s;
  const SnapshotHeader& head = snapshot.header;
  s.dimension = head.dimension;
  s.time = head.time;
  s.dp = head.dp;
  s.h = head.h;
  const RunConstants run = run_constants(head, parameters, file);
  s.kernel = run.kernel == 1 ? KernelType::CubicSpline : KernelType::WendlandC2;
  s.mass = run.particle_mass();
  s.mirror_y0 = run.mirror_y0;
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    if (snapshot.kind[i] != ParticleKind::Fluid) continue;
    s.position.push_back(snapshot.position[i]);
    s.velocity.push_back(snapshot.velocity[i]);
    s.density.push_back(snapshot.density[i]);
    s.pressure.push_back(snapshot.pressure[i]);
    s.id.push_back(snapshot.id[i]);
  }
  return s;
}

std::vector<std::string> run_snapshot_files(const std::string& run_dir) {
  const RunDirectory dir = RunDirectory::at(run_dir);
  std::vector<std::string> paths;
  for (const int k : dir.snapshot_indices()) paths.push_back(dir.snapshot(k));
  if (paths.empty())
    throw IoError(run_dir + " holds no snapshots (snapshots/part_NNNN.h5); is it the output folder "
                  "of damsph run?");
  return paths;
}

FluidSample read_fluid_sample(const std::string& path) {
  const SnapshotData snapshot = read_snapshot(path);
  return fluid_sample(snapshot, read_snapshot_parameters(path).used, path);
}

}  // namespace damsph
