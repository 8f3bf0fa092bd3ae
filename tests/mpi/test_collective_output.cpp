// Collective snapshots and checkpoints under mpirun (ctest runs this binary
// with 1 to 4 ranks): the file every rank writes its share of reads back
// as the file one process writes of all the shares in rank order, header,
// parameters and attributes included; a rank with no particles, and
// datasets written in several rounds, take part like the others; a file
// that cannot be made fails on every rank alike, with the previous file
// left as it was.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"
#include "parallel/collective_output.hpp"

namespace damsph {
namespace {

const MpiContext& mpi() { return mpi_world(); }

/// A folder every rank sees: rank 0's, named by its process id, made
/// empty; removed when every rank is done with it (collective both ways).
struct SharedFolder {
  std::string path;
  explicit SharedFolder(const std::string& what)
      : path(mpi().broadcast((std::filesystem::temp_directory_path() /
                              ("damsph-" + what + "-" + std::to_string(::getpid()))).string())) {
    if (mpi().rank() == 0) {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    mpi().barrier();
  }
  ~SharedFolder() {
    mpi().barrier();
    if (mpi().rank() == 0) std::filesystem::remove_all(path);
  }
  SharedFolder(const SharedFolder&) = delete;
  SharedFolder& operator=(const SharedFolder&) = delete;
};

/// No writer's temporary file (`<name>.tmp.<pid>`) is left in `folder`.
void expect_no_temporary(const std::string& folder) {
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

/// Particle i of a run of n, the same on every rank.
void add_particle(SnapshotData& s, std::size_t i) {
  const double x = static_cast<double>(i);
  s.position.push_back({0.001 * x, -0.5 + 1e-7 * x, 1.0 / (1.0 + x)});
  s.velocity.push_back({std::sin(x), -0.0, 1e-300 * x});  // a negative zero and denormals, bit for bit
  s.density.push_back(1000.0 + 0.01 * x);
  s.pressure.push_back(-3.5 + x);
  s.id.push_back(static_cast<std::uint32_t>(3 * i + 1));
  s.mk.push_back(static_cast<std::uint16_t>(i % 7));
  s.kind.push_back(static_cast<ParticleKind>(i % 3));
}

SnapshotHeader header() {
  SnapshotHeader h;
  h.time = 0.125;
  h.step = 4321;
  h.dp = 0.002;
  h.h = 0.0035;
  h.dimension = 3;
  h.backend = "cpu";
  h.case_name = "cases/turin.xml";
  return h;
}

/// Rank r's share of n particles: a block whose size depends on r (the
/// last rank of several holds none), and the whole run in rank order.
struct Shares {
  SnapshotData mine, all;
};
Shares shares(std::size_t n) {
  Shares s;
  s.mine.header = s.all.header = header();
  const int size = mpi().size();
  std::vector<std::size_t> first(static_cast<std::size_t>(size) + 1, 0);
  for (int r = 0; r < size; ++r) {
    const std::size_t count = size > 1 && r == size - 1 ? 0 : n / static_cast<std::size_t>(size) + static_cast<std::size_t>(r);
    first[static_cast<std::size_t>(r) + 1] = first[static_cast<std::size_t>(r)] + count;
  }
  for (std::size_t i = 0; i < first.back(); ++i) add_particle(s.all, i);
  for (std::size_t i = first[static_cast<std::size_t>(mpi().rank())];
       i < first[static_cast<std::size_t>(mpi().rank()) + 1]; ++i)
    add_particle(s.mine, i);
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

const KeyValues parameters = {{"CFLnumber", "0.2"}, {"Boundary", "2"}};
const KeyValues unused = {{"RhopOutMin", "700"}};

TEST(MpiCollectiveOutput, SnapshotReadsAsOneProcessesFileOfTheSharesInRankOrder) {
  if (!collective_output_built()) GTEST_SKIP() << "built without parallel HDF5";
  const SharedFolder shared_folder("collective-snapshot");
  const std::string& folder = shared_folder.path;
  // One transfer per dataset; then pieces of 100 bytes: several rounds,
  // more on the ranks that hold more.
  for (const std::size_t piece : {collective_piece_bytes, std::size_t{100}}) {
    SCOPED_TRACE(piece);
    const Shares s = shares(1000);
    const std::string path = folder + "/part_0001.h5", serial = folder + "/serial.h5";
    // Rank 0 alone passes the parameters: the others' are ignored.
    const bool root = mpi().rank() == 0;
    const std::size_t count = write_snapshot_collectively(mpi(), root ? path : "", s.mine, root ? parameters : KeyValues{},
                                                          root ? unused : KeyValues{}, piece);
    EXPECT_EQ(count, s.all.size());
    if (root) write_snapshot(serial, s.all, parameters, unused);
    mpi().barrier();
    const SnapshotData got = read_snapshot(path), want = read_snapshot(serial);
    EXPECT_EQ(got.size(), want.size());
    EXPECT_TRUE(same_bits(got.position, want.position));
    EXPECT_TRUE(same_bits(got.velocity, want.velocity));
    EXPECT_TRUE(same_bits(got.density, want.density));
    EXPECT_TRUE(same_bits(got.pressure, want.pressure));
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(got.mk, want.mk);
    EXPECT_EQ(got.kind, want.kind);
    EXPECT_EQ(got.header.time, want.header.time);
    EXPECT_EQ(got.header.step, want.header.step);
    EXPECT_EQ(got.header.case_name, want.header.case_name);
    const SnapshotParameters p = read_snapshot_parameters(path);
    EXPECT_EQ(p.used, parameters);
    EXPECT_EQ(p.unused, unused);
    const SnapshotInfo a = read_snapshot_info(path), b = read_snapshot_info(serial);
    EXPECT_EQ(a.particle_count, b.particle_count);
    EXPECT_EQ(a.kind_counts, b.kind_counts);
    EXPECT_EQ(a.units, "SI");
    // Every dataset carries the same units and description as one process writes.
    const Hdf5File fa = Hdf5File::open(path), fb = Hdf5File::open(serial);
    const Hdf5Group ga = fa.root().group("Particles"), gb = fb.root().group("Particles");
    EXPECT_EQ(ga.member_names(), gb.member_names());
    for (const std::string& name : gb.member_names()) {
      EXPECT_EQ(ga.dataset(name).units(), gb.dataset(name).units()) << name;
      EXPECT_EQ(ga.dataset(name).description(), gb.dataset(name).description()) << name;
      EXPECT_EQ(ga.dataset(name).shape(), gb.dataset(name).shape()) << name;
    }
    EXPECT_EQ(ga.dataset("kind").string_attribute("codes"), gb.dataset("kind").string_attribute("codes"));
    mpi().barrier();  // every rank has read before the next round replaces the file
  }
  expect_no_temporary(folder);
}

TEST(MpiCollectiveOutput, CheckpointReadsAsOneProcessesFileOfTheSharesInRankOrder) {
  if (!collective_output_built()) GTEST_SKIP() << "built without parallel HDF5";
  const SharedFolder shared_folder("collective-checkpoint");
  const std::string& folder = shared_folder.path;
  const Shares s = shares(700);
  // Each rank's rows: a 3-column real array, a 1-column one, an integer one.
  const auto rows_of = [](const SnapshotData& d) {
    CheckpointData rows;
    auto& position = rows.real_arrays["position"];
    position.rows = d.size(), position.cols = 3;
    for (const Point3& x : d.position) position.values.insert(position.values.end(), x.begin(), x.end());
    rows.real_arrays["density"] = {d.size(), 1, d.density};
    auto& id = rows.integer_arrays["id"];
    for (const std::uint32_t i : d.id) id.push_back(static_cast<long long>(i) - 5);  // negatives too
    return rows;
  };
  CheckpointData shared;  // rank 0's scalars and whole arrays
  shared.reals["time"] = 0.125;
  shared.reals["last_dt"] = -0.0;
  shared.integers["step"] = 4321;
  shared.strings["case_file"] = "cases/turin.xml";
  shared.real_arrays["output_times"] = {3, 1, {0.0, 0.05, 0.1}};
  shared.integer_arrays["output_counts"] = {700, 700, 699};
  for (const std::size_t piece : {collective_piece_bytes, std::size_t{64}}) {
    SCOPED_TRACE(piece);
    const std::string path = folder + "/checkpoint.h5", serial = folder + "/serial.h5";
    write_checkpoint_collectively(mpi(), mpi().rank() == 0 ? path : "", mpi().rank() == 0 ? shared : CheckpointData{},
                                  rows_of(s.mine), piece);
    CheckpointData whole = rows_of(s.all);
    whole.reals = shared.reals, whole.integers = shared.integers, whole.strings = shared.strings;
    whole.real_arrays["output_times"] = shared.real_arrays["output_times"];
    whole.integer_arrays["output_counts"] = shared.integer_arrays["output_counts"];
    if (mpi().rank() == 0) write_checkpoint(serial, whole);
    mpi().barrier();
    const CheckpointData got = read_checkpoint(path), want = read_checkpoint(serial);
    EXPECT_EQ(got.integers, want.integers);
    EXPECT_EQ(got.strings, want.strings);
    ASSERT_EQ(got.reals.size(), want.reals.size());
    for (const auto& [name, value] : want.reals)
      EXPECT_EQ(std::memcmp(&got.reals.at(name), &value, sizeof value), 0) << name;
    ASSERT_EQ(got.real_arrays.size(), want.real_arrays.size());
    for (const auto& [name, array] : want.real_arrays) {
      const auto& other = got.real_arrays.at(name);
      EXPECT_EQ(other.rows, array.rows) << name;
      EXPECT_EQ(other.cols, array.cols) << name;
      EXPECT_TRUE(same_bits(other.values, array.values)) << name;
    }
    EXPECT_EQ(got.integer_arrays, want.integer_arrays);
    mpi().barrier();
  }
  // Arrays that differ between the ranks are a bug: refused on every rank.
  if (mpi().size() > 1) {
    CheckpointData rows = rows_of(s.mine);
    if (mpi().rank() == 1) rows.real_arrays["position"].cols = 1, rows.real_arrays["position"].rows *= 3;
    EXPECT_THROW(write_checkpoint_collectively(mpi(), folder + "/bad.h5", shared, rows), std::logic_error);
  }
}

TEST(MpiCollectiveOutput, AFileThatCannotBeMadeFailsOnEveryRankAndLeavesThePreviousOne) {
  if (!collective_output_built()) GTEST_SKIP() << "built without parallel HDF5";
  const SharedFolder shared_folder("collective-failure");
  const std::string& folder = shared_folder.path;
  const Shares s = shares(300);
  // No such folder: rank 0 cannot create the file; every rank hears why.
  const std::string nowhere = folder + "/no-such-folder/part_0000.h5";
  try {
    write_snapshot_collectively(mpi(), nowhere, s.mine, parameters, unused);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  // A folder where the file should be: made and written, but not renamed
  // over it; the folder stays, no temporary file is left.
  const std::string blocked = folder + "/part_0001.h5";
  if (mpi().rank() == 0) std::filesystem::create_directories(blocked + "/inside");
  mpi().barrier();
  EXPECT_THROW(write_snapshot_collectively(mpi(), blocked, s.mine, parameters, unused), IoError);
  EXPECT_TRUE(std::filesystem::is_directory(blocked + "/inside"));
  expect_no_temporary(folder);
}

}  // namespace
}  // namespace damsph
