// `damsph build`: the particles of a case (what GenCase does), written as a
// snapshot at t = 0 with an XDMF file to inspect the geometry in ParaView.
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "app/jobs.hpp"
#include "app/resource_check.hpp"
#include "app/run_state.hpp"
#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/io_error.hpp"
#include "io/run_directory.hpp"
#include "io/run_info.hpp"
#include "io/xdmf.hpp"

namespace damsph {

namespace {
template <int D>
std::size_t write_particles(const SolverSettings& settings, const InitialParticles& initial,
                            const CaseSpec& spec, const RunDirectory& dir) {
  Simulation<D> sim(settings, initial, "cpu");
  const SnapshotData snap = make_snapshot(sim, spec.file);
  KeyValues unused;
  for (const Parameter& p : unused_parameters(spec)) unused.emplace_back(p.key, p.value);
  const std::string h5 = dir.path() + "/particles.h5";
  write_snapshot(h5, snap, settings_as_key_values(settings), unused);
  write_xdmf_series(dir.path() + "/particles.xdmf", {{0.0, "particles.h5", snap.size()}});
  return snap.size();
}

/// normals.csv: each boundary particle's mDBC normal (the vector to its ghost
/// node, InitialParticles::normal); returns how many are not zero.
std::size_t write_normals(const InitialParticles& initial, const RunDirectory& dir) {
  CsvWriter csv(dir.path() + "/normals.csv", {{"x", "m"}, {"y", "m"}, {"z", "m"}, {"mk", ""},
                                              {"ghost_x", "m"}, {"ghost_y", "m"}, {"ghost_z", "m"}});
  std::size_t with = 0;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    if (initial.kind[i] == ParticleKind::Fluid) continue;
    const Point3& p = initial.position[i];
    const Point3& n = initial.normal[i];
    csv.row({p[0], p[1], p[2], static_cast<double>(initial.mk[i]), n[0], n[1], n[2]});
    if (n[0] != 0 || n[1] != 0 || n[2] != 0) ++with;
  }
  return with;
}
}  // namespace

int build_job(const BuildOptions& o) {
  try {
    CaseSpec spec = read_case(o.case_file, o.dp);
    const MemoryNeed need = build_memory_need(spec);
    const InitialParticles initial = build_particles(spec, &spec.warnings, &need);
    const SolverSettings settings = resolve_settings(spec, initial);
    RunDirectory dir = RunDirectory::create(o.output_dir, o.overwrite);
    for (const CaseWarning& w : spec.warnings)
      std::cerr << fmt::format("{}:{}: warning: {}\n", w.where.file, w.where.line, w.message);
    write_file_atomically(dir.case_copy(), spec.xml_text);
    settings.dimension == 2 ? write_particles<2>(settings, initial, spec, dir)
                            : write_particles<3>(settings, initial, spec, dir);
    std::map<std::pair<int, int>, std::size_t> counts;  // (kind, mk) -> count
    for (std::size_t i = 0; i < initial.size(); ++i)
      ++counts[{static_cast<int>(initial.kind[i]), initial.mk[i]}];
    const char* names[] = {"fluid", "fixed boundary", "moving boundary"};
    fmt::print("{}: {}D, dp = {} m, h = {:.6g} m, c0 = {:.4g} m/s\n", o.case_file, settings.dimension,
               settings.dp, settings.h, settings.speed_of_sound);
    for (const auto& [key, n] : counts)
      fmt::print("  mk {:>4}  {:<16} {:>10} particles\n", key.second, names[key.first], n);
    fmt::print("  total {:>31} particles\n", initial.size());
    if (!initial.normal.empty()) {
      std::size_t bound = 0;
      for (const ParticleKind kind : initial.kind) bound += kind != ParticleKind::Fluid;
      const std::size_t with = write_normals(initial, dir);
      fmt::print("  mDBC normals: {} of {} boundary particles have one; wrote {}/normals.csv\n", with, bound,
                 dir.path());
    }
    fmt::print("wrote {0}/particles.h5 and {0}/particles.xdmf (open the .xdmf in ParaView)\n", dir.path());
    return 0;
  } catch (const CaseError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "damsph build: error: " << e.what() << "\n";
    return 1;
  }
}

int info_job(const std::string& run_dir) {
  try {
    std::cout << describe_run(run_dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "damsph info: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
