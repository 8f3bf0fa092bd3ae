#include "io/snapshot.hpp"

#include <set>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"
#include "io/provenance.hpp"

namespace damsph {
namespace {

constexpr char format_name[] = "damsph snapshot";
constexpr long long format_version = 1;
constexpr char kind_codes[] = "0 fluid, 1 fixed boundary, 2 moving boundary";

static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 must be three packed doubles");
static_assert(sizeof(ParticleKind) == sizeof(std::uint8_t), "ParticleKind is stored as uint8");

const double* coordinates(const std::vector<Point3>& points) {
  return reinterpret_cast<const double*>(points.data());
}

void check_sizes(const std::string& path, const SnapshotData& data) {
  const std::size_t n = data.size();
  const std::pair<const char*, std::size_t> fields[] = {
      {"velocity", data.velocity.size()}, {"density", data.density.size()},
      {"pressure", data.pressure.size()}, {"id", data.id.size()},
      {"mk", data.mk.size()},             {"kind", data.kind.size()}};
  for (const auto& [name, size] : fields) {
    if (size != n) {
      throw IoError("cannot write snapshot " + path + ": " + name + " has " + std::to_string(size) +
                    " values for " + std::to_string(n) + " positions (a bug in the caller)");
    }
  }
  if (data.header.dimension != 2 && data.header.dimension != 3) {
    throw IoError("cannot write snapshot " + path + ": dimension is " +
                  std::to_string(data.header.dimension) + ", not 2 or 3 (a bug in the caller)");
  }
}

void check_keys(const std::string& path, const KeyValues& values, const char* group) {
  std::set<std::string> seen;
  for (const auto& entry : values) {
    if (entry.first.empty() || !seen.insert(entry.first).second) {
      throw IoError("cannot write snapshot " + path + ": " + group + " has " +
                    (entry.first.empty() ? "an empty name" : "'" + entry.first + "' twice") +
                    " (a bug in the caller)");
    }
  }
}

void write_header(Hdf5Group header, const SnapshotHeader& h, std::size_t count) {
  header.set_real_attribute("time", h.time);
  header.set_integer_attribute("step", h.step);
  header.set_real_attribute("dp", h.dp);
  header.set_real_attribute("h", h.h);
  header.set_integer_attribute("dimension", h.dimension);
  header.set_integer_attribute("particle_count", static_cast<long long>(count));
  header.set_string_attribute("backend", h.backend);
  header.set_string_attribute("case_name", h.case_name);
  stamp_provenance(header);
  header.set_string_attribute("units", "SI");
}

void write_key_values(Hdf5Group group, const KeyValues& values) {
  for (const auto& [name, value] : values) group.set_string_attribute(name, value);
}

// The particle datasets: name, units, description (position and velocity
// are N x 3, the others N).
constexpr char position_text[] = "particle position (x, y, z)";
constexpr char velocity_text[] = "particle velocity (x, y, z)";
constexpr char density_text[] = "particle density";
constexpr char pressure_text[] = "particle pressure";
constexpr char id_text[] = "particle id, stable over the run";
constexpr char mk_text[] = "DualSPHysics mk of the particle's block";

std::string kind_text() { return std::string("kind of particle: ") + kind_codes; }

void write_particles(Hdf5Group particles, const SnapshotData& data) {
  const std::size_t n = data.size();
  particles.write_matrix("position", coordinates(data.position), n, 3, "m", position_text);
  particles.write_matrix("velocity", coordinates(data.velocity), n, 3, "m/s", velocity_text);
  particles.write_vector("density", data.density, "kg/m3", density_text);
  particles.write_vector("pressure", data.pressure, "Pa", pressure_text);
  particles.write_vector("id", data.id, "-", id_text);
  particles.write_vector("mk", data.mk, "-", mk_text);
  particles.write_vector("kind", reinterpret_cast<const std::uint8_t*>(data.kind.data()), n, "-",
                         kind_text());
  particles.dataset("kind").set_string_attribute("codes", kind_codes);
}

void create_particles(Hdf5Group particles, std::size_t n) {
  particles.create_unwritten<double>("position", n, 3, "m", position_text);
  particles.create_unwritten<double>("velocity", n, 3, "m/s", velocity_text);
  particles.create_unwritten<double>("density", n, 0, "kg/m3", density_text);
  particles.create_unwritten<double>("pressure", n, 0, "Pa", pressure_text);
  particles.create_unwritten<std::uint32_t>("id", n, 0, "-", id_text);
  particles.create_unwritten<std::uint16_t>("mk", n, 0, "-", mk_text);
  particles.create_unwritten<std::uint8_t>("kind", n, 0, "-", kind_text());
  particles.dataset("kind").set_string_attribute("codes", kind_codes);
}

/// The file's groups and attributes; then `fill` the particles group.
template <class Fill>
void write_file(const std::string& file_path, const SnapshotHeader& header, std::size_t count,
                const KeyValues& parameters, const KeyValues& unused_parameters, Fill fill) {
  Hdf5File file = Hdf5File::create(file_path);
  {
    Hdf5Group root = file.root();
    root.set_string_attribute("format", format_name);
    root.set_integer_attribute("format_version", format_version);
    write_header(root.create_group("Header"), header, count);
    write_key_values(root.create_group("Parameters"), parameters);
    write_key_values(root.create_group("UnusedParameters"), unused_parameters);
    fill(root.create_group("Particles"));
  }
  file.close();
}

void check_format(const Hdf5Group& root) {
  if (!root.has_attribute("format") || root.string_attribute("format") != format_name) {
    throw IoError(root.file_path() + " is not a damsph snapshot (its root has no format = \"" +
                  format_name + "\" attribute); pass a file from the snapshots/ folder of a run");
  }
  if (root.integer_attribute("format_version") > format_version) {
    throw IoError(root.file_path() + " is a snapshot of a newer format (version " +
                  std::to_string(root.integer_attribute("format_version")) +
                  "); read it with a newer damsph");
  }
}

SnapshotHeader read_header(const Hdf5Group& header) {
  SnapshotHeader h;
  h.time = header.real_attribute("time");
  h.step = header.integer_attribute("step");
  h.dp = header.real_attribute("dp");
  h.h = header.real_attribute("h");
  h.dimension = static_cast<int>(header.integer_attribute("dimension"));
  h.backend = header.string_attribute("backend");
  h.case_name = header.string_attribute("case_name");
  return h;
}

std::size_t particle_count(const Hdf5Group& header) {
  const long long count = header.integer_attribute("particle_count");
  if (count < 0) {
    throw IoError(header.file_path() + " has a negative particle_count; the file is damaged");
  }
  return static_cast<std::size_t>(count);
}

KeyValues read_key_values(const Hdf5Group& group) {
  KeyValues values;
  for (const std::string& name : group.attribute_names()) {
    values.emplace_back(name, group.string_attribute(name));
  }
  return values;
}

std::vector<ParticleKind> read_kinds(const Hdf5Group& particles, std::size_t n) {
  std::vector<ParticleKind> kind(n);
  particles.dataset("kind").read_into(reinterpret_cast<std::uint8_t*>(kind.data()), n);
  for (const ParticleKind k : kind) {
    if (static_cast<unsigned>(k) > static_cast<unsigned>(ParticleKind::MovingBound)) {
      throw IoError("dataset /Particles/kind in " + particles.file_path() + " holds the value " +
                    std::to_string(static_cast<unsigned>(k)) + ", which is not a kind (" +
                    kind_codes + "); the file is damaged");
    }
  }
  return kind;
}

std::vector<Point3> read_points(const Hdf5Group& particles, const std::string& name,
                                std::size_t n) {
  const Hdf5Dataset set = particles.dataset(name);
  const std::vector<std::size_t> shape = set.shape();
  if (shape.size() != 2 || shape[1] != 3) {
    throw IoError("dataset " + set.object_path() + " in " + set.file_path() +
                  " is not an N x 3 array; the file is not a damsph snapshot or is damaged");
  }
  std::vector<Point3> points(n);
  set.read_into(reinterpret_cast<double*>(points.data()), 3 * n);
  return points;
}

template <class T>
std::vector<T> read_values(const Hdf5Group& particles, const std::string& name, std::size_t n) {
  std::vector<T> values(n);
  particles.dataset(name).read_into(values.data(), n);
  return values;
}

}  // namespace

void write_snapshot(const std::string& path, const SnapshotData& data,
                    const KeyValues& parameters, const KeyValues& unused_parameters) {
  check_sizes(path, data);
  check_keys(path, parameters, "Parameters");
  check_keys(path, unused_parameters, "UnusedParameters");
  write_through_temporary(path, [&](const std::string& tmp) {
    write_file(tmp, data.header, data.size(), parameters, unused_parameters,
               [&](Hdf5Group particles) { write_particles(std::move(particles), data); });
  });
}

void create_snapshot_shell(const std::string& file_path, const SnapshotHeader& header,
                           std::size_t count, const KeyValues& parameters,
                           const KeyValues& unused_parameters) {
  SnapshotData shape;
  shape.header = header;
  check_sizes(file_path, shape);
  check_keys(file_path, parameters, "Parameters");
  check_keys(file_path, unused_parameters, "UnusedParameters");
  write_file(file_path, header, count, parameters, unused_parameters,
             [&](Hdf5Group particles) { create_particles(std::move(particles), count); });
}

SnapshotData read_snapshot(const std::string& path) {
  const Hdf5File file = Hdf5File::open(path);
  const Hdf5Group root = file.root();
  check_format(root);
  const Hdf5Group header = root.group("Header");
  const std::size_t n = particle_count(header);
  const Hdf5Group particles = root.group("Particles");
  SnapshotData data;
  data.header = read_header(header);
  data.position = read_points(particles, "position", n);
  data.velocity = read_points(particles, "velocity", n);
  data.density = read_values<double>(particles, "density", n);
  data.pressure = read_values<double>(particles, "pressure", n);
  data.id = read_values<std::uint32_t>(particles, "id", n);
  data.mk = read_values<std::uint16_t>(particles, "mk", n);
  data.kind = read_kinds(particles, n);
  return data;
}

SnapshotParameters read_snapshot_parameters(const std::string& path) {
  const Hdf5File file = Hdf5File::open(path);
  const Hdf5Group root = file.root();
  check_format(root);
  return {read_key_values(root.group("Parameters")), read_key_values(root.group("UnusedParameters"))};
}

SnapshotInfo read_snapshot_info(const std::string& path) {
  const Hdf5File file = Hdf5File::open(path);
  const Hdf5Group root = file.root();
  check_format(root);
  const Hdf5Group header = root.group("Header");
  SnapshotInfo info;
  info.header = read_header(header);
  info.particle_count = particle_count(header);
  info.code_version = header.string_attribute("code_version");
  info.git_hash = header.string_attribute("git_hash");
  info.created = header.string_attribute("created");
  info.units = header.string_attribute("units");
  for (const ParticleKind k : read_kinds(root.group("Particles"), info.particle_count)) {
    ++info.kind_counts[static_cast<std::size_t>(k)];
  }
  return info;
}

}  // namespace damsph
