#include "app/run_state.hpp"

#include <fmt/format.h>

#include "solver/point_conversion.hpp"

namespace damsph {

KeyValues settings_as_key_values(const SolverSettings& s) {
  auto num = [](double v) { return fmt::format("{}", v); };
  KeyValues kv = {
      {"dimension", num(s.dimension)},
      {"dp", num(s.dp)},
      {"h", num(s.h)},
      {"gravity", fmt::format("{} {} {}", s.gravity[0], s.gravity[1], s.gravity[2])},
      {"rho0", num(s.rho0)},
      {"gamma", num(s.gamma)},
      {"speed_of_sound", num(s.speed_of_sound)},
      {"hswl", num(s.hswl)},
      {"Kernel", s.kernel == 1 ? "1 (cubic spline)" : "2 (Wendland C2)"},
      {"ViscoTreatment", s.viscosity == 1 ? "1 (artificial)" : "2 (laminar)"},
      {"Visco", num(s.visco)},
      {"ViscoBoundFactor", num(s.visco_bound_factor)},
      {"DensityDT", num(s.density_diffusion)},
      {"DensityDTValue", num(s.density_diffusion_value)},
      {"CFLnumber", num(s.cfl)},
      {"StepAlgorithm", s.step_algorithm == StepAlgorithm::Verlet ? "1 (Verlet)" : "2 (symplectic)"},
      {"VerletSteps", num(s.verlet_steps)},
      {"TimeMax", num(s.time_max)},
      {"TimeOut", num(s.time_out)},
      {"DtIni", num(s.dt_ini)},
      {"DtMin", num(s.dt_min)},
      {"RhopOutMin", num(s.rho_out_min)},
      {"RhopOutMax", num(s.rho_out_max)},
      {"PartsOutMax", num(s.parts_out_max)},
      {"Symmetry", s.symmetry ? "1 (plane y = 0)" : "0"},
      {"PairPrecision", s.pair_precision == 1 ? "double" : "mixed (float pair terms on double differences)"},
      {"domain_min", fmt::format("{} {} {}", s.domain_min[0], s.domain_min[1], s.domain_min[2])},
      {"domain_max", fmt::format("{} {} {}", s.domain_max[0], s.domain_max[1], s.domain_max[2])},
      {"motions", num(static_cast<double>(s.motions.size()))},
      {"Boundary", s.boundary == 2 ? "2 (mDBC)" : "1 (DBC)"},
  };
  if (s.shifting != 0) {
    const char* mode[] = {"0", "1 (ignore walls)", "2 (ignore fixed walls)", "3 (full)"};
    kv.emplace_back("Shifting", mode[s.shifting]);
    kv.emplace_back("ShiftCoef", num(s.shift_coef));
    kv.emplace_back("ShiftTFS", num(s.shift_tfs));
  }
  if (s.bed_manning > 0) kv.emplace_back("BedFrictionManning", num(s.bed_manning));
  if (s.boundary == 2) {
    const char* slip[] = {"", "1 (wall velocity)", "2 (no-slip)", "3 (free-slip)"};
    kv.emplace_back("SlipMode", slip[s.slip_mode]);
    kv.emplace_back("MdbcThreshold", num(s.mdbc_threshold));
  }
  return kv;
}

namespace {

template <int D>
CheckpointData::RealArray flatten(const std::vector<Vec<D>>& v) {
  CheckpointData::RealArray a;
  a.rows = v.size();
  a.cols = D;
  a.values.reserve(v.size() * D);
  for (const Vec<D>& x : v)
    for (int c = 0; c < D; ++c) a.values.push_back(x[c]);
  return a;
}

template <int D>
void unflatten(const CheckpointData::RealArray& a, std::vector<Vec<D>>& v) {
  if (a.cols != static_cast<std::size_t>(D)) throw std::runtime_error("checkpoint: wrong dimension");
  v.resize(a.rows);
  for (std::size_t i = 0; i < a.rows; ++i)
    for (int c = 0; c < D; ++c) v[i][c] = a.values[i * D + c];
}

[[noreturn]] void missing(const std::string& name) {
  throw std::runtime_error("the checkpoint has no '" + name +
                           "' (written by another version of damsph?); it cannot be resumed");
}

const CheckpointData::RealArray& array(const CheckpointData& d, const std::string& name) {
  auto it = d.real_arrays.find(name);
  if (it == d.real_arrays.end()) missing(name);
  return it->second;
}

template <class Map>
const typename Map::mapped_type& value(const Map& m, const std::string& name) {
  auto it = m.find(name);
  if (it == m.end()) missing(name);
  return it->second;
}
}  // namespace

double snapshot_bytes_per_particle() {
  using S = SnapshotData;
  return sizeof(decltype(S::position)::value_type) + sizeof(decltype(S::velocity)::value_type) +
         sizeof(decltype(S::density)::value_type) + sizeof(decltype(S::pressure)::value_type) +
         sizeof(decltype(S::id)::value_type) + sizeof(decltype(S::mk)::value_type) +
         sizeof(decltype(S::kind)::value_type);
}

template <int D>
double checkpoint_bytes_per_particle() {
  // The real arrays of make_checkpoint: four of D columns, two of one and
  // the reference rows of 3; the integer arrays: id, mk, kind.
  return (4.0 * D + 2 + 3) * sizeof(double) + 3.0 * sizeof(long long);
}

template <int D>
SnapshotData make_snapshot(Simulation<D>& sim, const std::string& case_name) {
  return make_snapshot(sim, sim.particles(), case_name);
}

template <int D>
SnapshotData make_snapshot(const Simulation<D>& sim, const ParticleArrays<D>& p, const std::string& case_name) {
  const double y = sim.settings().plane_y;
  SnapshotData s;
  s.header.time = sim.counters().time;
  s.header.step = sim.counters().step;
  s.header.dp = sim.settings().dp;
  s.header.h = sim.settings().h;
  s.header.dimension = D;
  s.header.backend = sim.backend_name();
  s.header.case_name = case_name;
  const std::size_t n = p.size();
  s.position.resize(n);
  s.velocity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.position[i] = to_point3<D>(p.position[i], y);
    s.velocity[i] = to_point3<D>(p.velocity[i], 0.0);
  }
  s.density = p.density;
  s.pressure.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.pressure[i] = sim.pressure(p.density[i]);
  s.id = p.id;
  s.mk = p.mk;
  s.kind = p.kind;
  return s;
}

template <int D>
CheckpointData make_checkpoint(Simulation<D>& sim, const std::map<std::string, std::string>& meta) {
  return make_checkpoint(sim, sim.particles(), meta);
}

template <int D>
CheckpointData make_checkpoint(const Simulation<D>& sim, const ParticleArrays<D>& p,
                               const std::map<std::string, std::string>& meta) {
  const SolverCounters& c = sim.counters();
  CheckpointData d;
  d.strings = meta;
  d.integers["dimension"] = D;
  d.integers["step"] = c.step;
  d.integers["next_output"] = c.next_output;
  d.integers["snapshots"] = c.snapshots;
  d.integers["excluded_fluid"] = c.excluded_fluid;
  d.integers["dt_clamped"] = c.dt_clamped;
  d.reals["time"] = c.time;
  d.reals["last_dt"] = c.last_dt;
  d.real_arrays["position"] = flatten<D>(p.position);
  d.real_arrays["velocity"] = flatten<D>(p.velocity);
  // No scheme keeps r^n; the field is kept in the file (= r) for its readers.
  d.real_arrays["position_old"] = flatten<D>(p.position);
  d.real_arrays["velocity_old"] = flatten<D>(p.velocity_old);
  d.real_arrays["density"] = {p.size(), 1, p.density};
  d.real_arrays["density_old"] = {p.size(), 1, p.density_old};
  // One reference row per particle, as the particles are ordered: a moving
  // particle's reference position, zeros for the others.
  CheckpointData::RealArray ref{p.size(), 3, std::vector<double>(3 * p.size(), 0.0)};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::MovingBound) {
      const Point3& r = p.moving.of(p.id[i]);
      std::copy(r.begin(), r.end(), ref.values.begin() + static_cast<std::ptrdiff_t>(3 * i));
    }
  d.real_arrays["reference"] = ref;
  auto& id = d.integer_arrays["id"];
  auto& mk = d.integer_arrays["mk"];
  auto& kind = d.integer_arrays["kind"];
  for (std::size_t i = 0; i < p.size(); ++i) {
    id.push_back(p.id[i]);
    mk.push_back(p.mk[i]);
    kind.push_back(static_cast<long long>(p.kind[i]));
  }
  return d;
}

void restore_counters(const CheckpointData& d, SolverCounters& c) {
  c.step = value(d.integers, "step");
  c.next_output = value(d.integers, "next_output");
  c.snapshots = value(d.integers, "snapshots");
  c.excluded_fluid = value(d.integers, "excluded_fluid");
  c.dt_clamped = value(d.integers, "dt_clamped");
  c.time = value(d.reals, "time");
  c.last_dt = value(d.reals, "last_dt");
}

template <int D>
void restore_checkpoint(const CheckpointData& d, ParticleArrays<D>& p, SolverCounters& c) {
  if (value(d.integers, "dimension") != D) throw std::runtime_error("checkpoint: wrong dimension");
  restore_counters(d, c);
  const std::size_t n = array(d, "position").rows;
  p.resize_state(n);
  unflatten<D>(array(d, "position"), p.position);
  unflatten<D>(array(d, "velocity"), p.velocity);
  unflatten<D>(array(d, "velocity_old"), p.velocity_old);
  p.density = array(d, "density").values;
  p.density_old = array(d, "density_old").values;
  const auto& ref = array(d, "reference").values;
  const auto& id = value(d.integer_arrays, "id");
  const auto& mk = value(d.integer_arrays, "mk");
  const auto& kind = value(d.integer_arrays, "kind");
  std::vector<std::pair<std::uint32_t, Point3>> moving;
  for (std::size_t i = 0; i < n; ++i) {
    p.id[i] = static_cast<std::uint32_t>(id[i]);
    p.mk[i] = static_cast<std::uint16_t>(mk[i]);
    p.kind[i] = static_cast<ParticleKind>(kind[i]);
    if (p.kind[i] == ParticleKind::MovingBound)
      moving.emplace_back(p.id[i], Point3{ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]});
  }
  p.moving = MovingReferences::from(std::move(moving));
}

template double checkpoint_bytes_per_particle<2>();
template double checkpoint_bytes_per_particle<3>();
template SnapshotData make_snapshot<2>(const Simulation<2>&, const ParticleArrays<2>&, const std::string&);
template SnapshotData make_snapshot<3>(const Simulation<3>&, const ParticleArrays<3>&, const std::string&);
template CheckpointData make_checkpoint<2>(const Simulation<2>&, const ParticleArrays<2>&,
                                           const std::map<std::string, std::string>&);
template CheckpointData make_checkpoint<3>(const Simulation<3>&, const ParticleArrays<3>&,
                                           const std::map<std::string, std::string>&);
template SnapshotData make_snapshot<2>(Simulation<2>&, const std::string&);
template SnapshotData make_snapshot<3>(Simulation<3>&, const std::string&);
template CheckpointData make_checkpoint<2>(Simulation<2>&, const std::map<std::string, std::string>&);
template CheckpointData make_checkpoint<3>(Simulation<3>&, const std::map<std::string, std::string>&);
template void restore_checkpoint<2>(const CheckpointData&, ParticleArrays<2>&, SolverCounters&);
template void restore_checkpoint<3>(const CheckpointData&, ParticleArrays<3>&, SolverCounters&);

}  // namespace damsph
