#include "app/gauge_recorder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "post/run_gauges.hpp"
#include "solver/point_conversion.hpp"

namespace damsph {

void truncate_csv_after_time(const std::string& path, double time) {
  std::ifstream in(path);
  if (!in) return;
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline: left by a killed run
    bool keep = header;
    if (!header) {
      try {
        keep = std::stod(line.substr(0, line.find(','))) <= time;
      } catch (const std::exception&) {
        keep = false;
      }
    }
    if (keep) kept += line + "\n";
    header = false;
  }
  write_file_atomically(path, kept);
}

GaugeRecorder::GaugeRecorder(const RunDirectory& dir, const std::vector<GaugeSpec>& gauges,
                             bool resume, double resume_time)
    : gauges_(gauges) {
  if (gauges.empty()) return;
  const std::string folder = dir.file("gauges");
  std::filesystem::create_directories(folder);
  for (const GaugeSpec& g : gauges) {
    const std::string path = folder + "/" + g.name + ".csv";
    if (resume) truncate_csv_after_time(path, resume_time);
    files_.push_back(std::make_unique<CsvWriter>(path, gauge_columns(g),
                                                 resume ? CsvMode::Append : CsvMode::Create));
  }
}

template <int D>
FluidSample fluid_sample(Simulation<D>& sim) {
  return fluid_sample(sim, sim.particles());  // synchronised to the host here only
}

template <int D>
FluidSample fluid_sample(Simulation<D>& sim, const ParticleArrays<D>& p) {
  const SolverSettings& s = sim.settings();
  FluidSample sample;
  sample.dimension = D;
  sample.time = sim.counters().time;
  sample.dp = s.dp;
  sample.h = s.h;
  sample.kernel = s.kernel == 1 ? KernelType::CubicSpline : KernelType::WendlandC2;
  sample.mass = sim.physics().mass_fluid;
  sample.mirror_y0 = D == 3 && s.symmetry;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;
    sample.position.push_back(to_point3<D>(p.position[i], s.plane_y));
    sample.velocity.push_back(to_point3<D>(p.velocity[i], 0.0));
    sample.density.push_back(p.density[i]);
    sample.pressure.push_back(sim.pressure(p.density[i]));
    sample.id.push_back(p.id[i]);
  }
  return sample;
}

template <int D>
void GaugeRecorder::record(Simulation<D>& sim, const std::vector<std::size_t>& due) {
  const FluidSample sample = fluid_sample(sim, sim.gauge_particles());
  const FluidProbe probe(sample);
  for (const std::size_t g : due) files_[g]->row(gauge_row(gauges_[g], probe));
}

template FluidSample fluid_sample<2>(Simulation<2>&);
template FluidSample fluid_sample<3>(Simulation<3>&);
template FluidSample fluid_sample<2>(Simulation<2>&, const ParticleArrays<2>&);
template FluidSample fluid_sample<3>(Simulation<3>&, const ParticleArrays<3>&);
template void GaugeRecorder::record<2>(Simulation<2>&, const std::vector<std::size_t>&);
template void GaugeRecorder::record<3>(Simulation<3>&, const std::vector<std::size_t>&);

}  // namespace damsph
