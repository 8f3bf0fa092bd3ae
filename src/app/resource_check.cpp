#include "app/resource_check.hpp"

#include <sys/statvfs.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "app/run_state.hpp"
#include "backends/particle_arrays.hpp"
#include "case/impl/number_text.hpp"
#include "io/run_directory.hpp"

namespace damsph {

namespace {

/// A snapshot's and a checkpoint's fixed part (HDF5's superblock, groups,
/// the header's and the parameters' attributes, the chunk indexes): 31 KB
/// and 41 KB measured on a 2D case of 391 particles; counted with room.
constexpr double file_overhead = 96.0 * 1024;
/// One entry of the XDMF series (a grid with its 7 data items), about 1.8 KB.
constexpr double xdmf_entry = 2048;
/// One row of steps.csv ("step,time,dt,particles,excluded,wall", the times with 17 digits).
constexpr double step_row = 80;

bool parameter_on(const CaseSpec& spec, const char* key) {
  bool on = false;
  for (const Parameter& p : spec.parameters) {
    if (p.key != key) continue;
    const auto value = case_impl::parse_number(p.value);
    on = value && *value != 0;  // the last one is used
  }
  return on;
}

/// ParticleArrays' carried fields, with mDBC's and the moving references
/// when the case has them (counted for every particle).
template <int D>
double state_bytes(const CaseSpec& spec) {
  double bytes = 3.0 * sizeof(Vec<D>) + 2.0 * sizeof(Real) + sizeof(std::uint32_t) + sizeof(std::uint16_t) +
                 sizeof(ParticleKind);
  // MdbcWallFields: reference and present normals, mass factor, continuity shift.
  if (spec.normals.active) bytes += 3.0 * sizeof(Vec<D>) + sizeof(Real);
  // MovingReferences: id and reference position.
  if (!spec.motions.empty()) bytes += sizeof(std::uint32_t) + sizeof(Point3);
  return bytes;
}

template <int D, class T>
double derived_bytes() {
  return sizeof(typename decltype(DerivedFields<D, T>::sound_speed)::value_type) +
         sizeof(typename decltype(DerivedFields<D, T>::pressure_term)::value_type) + sizeof(ParticleRate<D, T>);
}

template <int D>
double build_bytes(const CaseSpec& spec) {
  double initial = 2.0 * sizeof(Point3) + sizeof(std::uint16_t) + sizeof(ParticleKind);
  if (spec.normals.active) initial += sizeof(Point3);
  return initial + state_bytes<D>(spec) + derived_bytes<D, float>() + snapshot_bytes_per_particle();
}

template <int D>
double run_bytes(const CaseSpec& spec, bool double_pairs) {
  const double derived = double_pairs ? derived_bytes<D, Real>() : derived_bytes<D, float>();
  // CpuBackend: FastRatesScratch's positions per axis (also the sort's
  // scratch) and near-wall marks; the cell grid's offsets, about one per particle.
  double backend = D * sizeof(Real) + sizeof(std::uint8_t) + sizeof(std::uint32_t);
  if (parameter_on(spec, "Shifting")) backend += sizeof(Vec<D>);
  // Two outputs (FileObserver::on_output), and make_checkpoint's copy of the reference rows.
  const double outputs = 2.0 * (snapshot_bytes_per_particle() + checkpoint_bytes_per_particle<D>()) + 3.0 * sizeof(double);
  return state_bytes<D>(spec) + derived + backend + outputs;
}

std::string dimension_text(const CaseSpec& spec) { return spec.two_d ? "2D" : "3D"; }

/// The parameter the message points at: TimeOut, else <parameters>.
SourceLocation time_out_location(const CaseSpec& spec) {
  SourceLocation where = spec.parameters_where;
  for (const Parameter& p : spec.parameters)
    if (p.key == "TimeOut") where = p.where;
  return where;
}

}  // namespace

MemoryNeed build_memory_need(const CaseSpec& spec) {
  return {spec.two_d ? build_bytes<2>(spec) : build_bytes<3>(spec), "damsph build (" + dimension_text(spec) + ")"};
}

MemoryNeed run_memory_need(const CaseSpec& spec, const std::string& precision) {
  const bool double_pairs = precision == "double";
  return {spec.two_d ? run_bytes<2>(spec, double_pairs) : run_bytes<3>(spec, double_pairs),
          "damsph run (" + dimension_text(spec) + ", " + (double_pairs ? "double" : "mixed") + " precision)"};
}

OutputEstimate estimate_run_output(const SolverSettings& s, std::size_t particles, std::int64_t written, double time) {
  OutputEstimate e;
  const double n = static_cast<double>(particles);
  const double out = s.time_out > 0 ? s.time_out : s.time_max;
  const double grid = std::floor(s.time_max / out + 1e-9);
  const bool end_between = s.time_max / out - grid > 1e-9;
  const double expected = 1 + grid + (end_between ? 1 : 0);
  e.snapshots = std::max(0.0, expected - static_cast<double>(written));
  e.snapshot_bytes = n * snapshot_bytes_per_particle() + file_overhead;
  e.checkpoint_bytes = n * (s.dimension == 2 ? checkpoint_bytes_per_particle<2>() : checkpoint_bytes_per_particle<3>()) +
                       file_overhead;
  // steps.csv: dt is at most about CFL h / c0 (the sound's limit), so at
  // least about this many steps; the XDMF series is rewritten (through a
  // temporary) at every output with all its entries; run.log, resolved.txt
  // and case.xml are small.
  const double remaining = std::max(0.0, s.time_max - time);
  const double steps = s.speed_of_sound > 0 && s.h > 0 ? remaining * s.speed_of_sound / (s.cfl * s.h) : 0;
  e.other_bytes = steps * step_row + 2 * expected * xdmf_entry + 1024.0 * 1024;
  e.total = e.snapshots * e.snapshot_bytes + 2 * e.checkpoint_bytes + e.other_bytes;
  return e;
}

double free_disk_bytes(const std::string& folder) {
  // TEST ONLY (see resource_check.hpp): a figure for the tests of the refusal.
  if (const char* test = std::getenv("DAMSPH_TEST_FREE_BYTES")) {
    if (const auto value = case_impl::parse_number(test)) return *value;
  }
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path path = fs::absolute(folder.empty() ? "." : folder, error);
  while (!path.empty() && !fs::exists(path, error) && path != path.parent_path()) path = path.parent_path();
  struct statvfs info {};
  if (::statvfs(path.c_str(), &info) != 0) return HUGE_VAL;  // unknown: no check rather than a false refusal
  return static_cast<double>(info.f_bavail) * static_cast<double>(info.f_frsize);
}

void check_output_space(const CaseSpec& spec, const SolverSettings& settings, std::size_t particles,
                        const std::string& output_dir, bool overwrite, std::int64_t written, double time) {
  const OutputEstimate e = estimate_run_output(settings, particles, written, time);
  const double free = free_disk_bytes(output_dir);
  const double reclaimed = overwrite ? RunDirectory::previous_run_bytes(output_dir) : 0;
  if (e.total <= free + reclaimed) return;
  const std::string reclaim_text =
      reclaimed > 0 ? fmt::format(" (and the previous run's outputs there, {}, which --overwrite removes)",
                                  bytes_text(reclaimed))
                    : "";
  throw CaseError(
      time_out_location(spec),
      fmt::format("the run would write about {} to {}: {} snapshots (t = 0 when new, every TimeOut = {} s up to "
                  "TimeMax = {} s, and the end) of up to {} each ({} particles x {} bytes), the checkpoint ({}, "
                  "twice while it is rewritten) and steps.csv; but the filesystem there has {} free{}; raise "
                  "TimeOut, shorten TimeMax (or give --tmax), raise dp, or choose a folder on another disk with "
                  "-o (damsph has no option to write fewer fields)",
                  bytes_text(e.total), output_dir, e.snapshots, case_impl::number_text(settings.time_out),
                  case_impl::number_text(settings.time_max), bytes_text(e.snapshot_bytes), particles,
                  snapshot_bytes_per_particle(), bytes_text(e.checkpoint_bytes), bytes_text(free), reclaim_text));
}

}  // namespace damsph
