// The in-run gauges of a run (SolverSettings::gauges): one CSV per gauge,
// RUN_DIR/gauges/<name>.csv, a row appended (and handed to the operating
// system) at each gauge time, so a killed run keeps every row it computed.
// The rows are computed by post/run_gauges (the code of `damsph measure`).
#pragma once

#include <memory>
#include <vector>

#include "io/csv_writer.hpp"
#include "io/run_directory.hpp"
#include "post/fluid_sample.hpp"
#include "solver/simulation.hpp"

namespace damsph {

class GaugeRecorder {
 public:
  /// A new run creates the files (replacing old ones of those names). A
  /// resumed run keeps the rows with time <= resume_time (those of the
  /// checkpoint it continues from) and drops later ones, which the resumed
  /// run computes again: no row is lost or written twice.
  GaugeRecorder(const RunDirectory& dir, const std::vector<GaugeSpec>& gauges, bool resume,
                double resume_time);

  template <int D>
  void record(Simulation<D>& sim, const std::vector<std::size_t>& due);

 private:
  std::vector<GaugeSpec> gauges_;
  std::vector<std::unique_ptr<CsvWriter>> files_;
};

/// The fluid particles of a run as the gauges read them (positions and
/// velocities in 3D, the run's kernel, h, dp and fluid mass, the symmetry
/// plane). Reads the particles on the host.
template <int D>
FluidSample fluid_sample(Simulation<D>& sim);
/// The same from a set of the run's particles (Simulation::gauge_particles).
template <int D>
FluidSample fluid_sample(Simulation<D>& sim, const ParticleArrays<D>& particles);

/// Keeps the header and the rows of a CSV whose first column (a time) is at
/// most `time`; rewrites the file atomically. A missing file is left missing.
void truncate_csv_after_time(const std::string& path, double time);

}  // namespace damsph
