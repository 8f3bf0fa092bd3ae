#include "parallel/collective_output.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"

#ifdef DAMSPH_PARALLEL_HDF5
#include <mpi.h>
#endif

namespace damsph {

bool collective_output_built() {
#ifdef DAMSPH_PARALLEL_HDF5
  return true;
#else
  return false;
#endif
}

#ifdef DAMSPH_PARALLEL_HDF5
namespace {

/// One rank's rows of one dataset.
struct Rows {
  std::string dataset;  // path in the file
  hid_t type;           // HDF5 memory type
  std::size_t element_bytes;
  const void* values;   // rows x cols elements, row by row
  std::size_t rows, cols;
  std::size_t first;    // this rank's first row in the file
  std::size_t most;     // the most rows any rank writes
};

template <class T>
Rows rows_of(std::string dataset, const T* values, std::size_t rows, std::size_t cols) {
  return {std::move(dataset), hdf5_memory_type<T>(), sizeof(T), values, rows, cols, 0, 0};
}

/// Sets each part's first row and the most rows of any rank (collective).
void place_rows(const MpiContext& mpi, std::vector<Rows>& parts) {
  for (Rows& part : parts) {
    const std::vector<std::int64_t> counts = mpi.all_gather(static_cast<std::int64_t>(part.rows));
    part.first = static_cast<std::size_t>(
        std::accumulate(counts.begin(), counts.begin() + mpi.rank(), std::int64_t{0}));
    part.most = static_cast<std::size_t>(*std::max_element(counts.begin(), counts.end()));
  }
}

/// Every rank writes its rows of every part into the file `tmp` that rank 0
/// made (collective). A rank whose transfer fails goes on with empty
/// selections, so that every rank makes the same collective calls; returns
/// this rank's first error ("" if none).
std::string fill_rows(const std::string& tmp, const std::vector<Rows>& parts, std::size_t piece_bytes) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string error;
  const auto note = [&](const std::string& what) {
    const std::string reason = hdf5_last_error();
    if (error.empty()) error = what + ": " + reason;
  };
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(access.get(), MPI_COMM_WORLD, MPI_INFO_NULL);
#if H5_VERSION_GE(1, 10, 7)
  H5Pset_file_locking(access.get(), false, true);  // as io/hdf5_file.cpp: locks fail on some cluster file systems
#endif
  H5Handle file(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, access.get()), H5Fclose);
  if (!file.valid()) {
    note("cannot open " + tmp + " on every rank of the run (MPI-IO)");
    return error;  // H5Fopen is collective: it fails on every rank
  }
  H5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
  for (const Rows& part : parts) {
    H5Handle set(H5Dopen2(file.get(), part.dataset.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) {
      note("cannot open dataset " + part.dataset + " in " + tmp);
      continue;
    }
    H5Handle space(H5Dget_space(set.get()), H5Sclose);
    const std::size_t row_bytes = part.cols * part.element_bytes;
    const std::size_t piece = std::max<std::size_t>(1, piece_bytes / row_bytes);
    const std::size_t rounds = (part.most + piece - 1) / piece;  // the same on every rank
    const int rank = H5Sget_simple_extent_ndims(space.get());
    for (std::size_t k = 0; k < rounds; ++k) {
      const std::size_t begin = std::min(part.rows, k * piece);
      const std::size_t n = std::min(piece, part.rows - begin);
      const hsize_t start[2] = {part.first + begin, 0}, count[2] = {n, part.cols};
      const hsize_t memory_dims[2] = {std::max<hsize_t>(n, 1), part.cols};
      H5Handle memory(H5Screate_simple(rank, memory_dims, nullptr), H5Sclose);
      const bool write = n > 0 && error.empty();
      if (write) {
        H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
      } else {
        H5Sselect_none(space.get());
        H5Sselect_none(memory.get());
      }
      const char* from = static_cast<const char*>(part.values) + (write ? begin * row_bytes : 0);
      static const char nothing = 0;
      if (H5Dwrite(set.get(), part.type, memory.get(), space.get(), transfer.get(), write ? from : &nothing) < 0)
        note("cannot write dataset " + part.dataset + " in " + tmp + " (MPI-IO); check the free space");
    }
  }
  if (file.close() < 0) note("cannot finish writing " + tmp + " (MPI-IO); check the free space");
  return error;
}

/// The collective write of a file rank 0 `create`s: rank 0 makes it under a
/// temporary name, every rank fills its rows, rank 0 renames it to `path`.
/// The same IoError on every rank when any step fails anywhere.
template <class Create>
void write_collectively(const MpiContext& mpi, const std::string& path, std::vector<Rows>& parts,
                        std::size_t piece_bytes, Create create) {
  place_rows(mpi, parts);
  std::string tmp, error;
  if (mpi.rank() == 0) {
    tmp = temporary_path_for(path);
    try {
      create(tmp);
    } catch (const std::exception& e) {
      error = e.what();
      std::remove(tmp.c_str());
    }
  }
  error = mpi.broadcast(error);
  if (!error.empty()) throw IoError(error);
  tmp = mpi.broadcast(tmp);
  error = fill_rows(tmp, parts, piece_bytes);
  if (mpi.sum(error.empty() ? 0 : 1) != 0) {
    if (mpi.rank() == 0) std::remove(tmp.c_str());
    throw IoError(!error.empty() ? error
                                 : "another rank of the run could not write its part of " + path +
                                       " (see its message); the previous file is unchanged");
  }
  if (mpi.rank() == 0) {
    try {
      commit_file(tmp, path);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  error = mpi.broadcast(error);
  if (!error.empty()) throw IoError(error);
}

}  // namespace

std::size_t write_snapshot_collectively(const MpiContext& mpi, const std::string& path,
                                        const SnapshotData& mine, const KeyValues& parameters,
                                        const KeyValues& unused, std::size_t piece_bytes) {
  const std::size_t n = mine.size();
  if (mine.velocity.size() != n || mine.density.size() != n || mine.pressure.size() != n ||
      mine.id.size() != n || mine.mk.size() != n || mine.kind.size() != n)
    throw std::logic_error("write_snapshot_collectively: the particle arrays differ in size");
  static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 must be three packed doubles");
  static_assert(sizeof(ParticleKind) == sizeof(std::uint8_t), "ParticleKind is stored as uint8");
  std::vector<Rows> parts = {
      rows_of("/Particles/position", reinterpret_cast<const double*>(mine.position.data()), n, 3),
      rows_of("/Particles/velocity", reinterpret_cast<const double*>(mine.velocity.data()), n, 3),
      rows_of("/Particles/density", mine.density.data(), n, 1),
      rows_of("/Particles/pressure", mine.pressure.data(), n, 1),
      rows_of("/Particles/id", mine.id.data(), n, 1),
      rows_of("/Particles/mk", mine.mk.data(), n, 1),
      rows_of("/Particles/kind", reinterpret_cast<const std::uint8_t*>(mine.kind.data()), n, 1)};
  const std::size_t total = static_cast<std::size_t>(mpi.sum(static_cast<std::int64_t>(n)));
  write_collectively(mpi, path, parts, piece_bytes, [&](const std::string& tmp) {
    create_snapshot_shell(tmp, mine.header, total, parameters, unused);
  });
  return total;
}

void write_checkpoint_collectively(const MpiContext& mpi, const std::string& path,
                                   const CheckpointData& shared, const CheckpointData& rows,
                                   std::size_t piece_bytes) {
  // The arrays every rank fills, as "name:cols;" in order: the same on every rank.
  std::string layout;
  bool consistent = rows.reals.empty() && rows.integers.empty() && rows.strings.empty();
  for (const auto& [name, array] : rows.real_arrays) {
    layout += "r" + name + ":" + std::to_string(array.cols) + ";";
    consistent = consistent && array.values.size() == array.rows * array.cols;
  }
  for (const auto& entry : rows.integer_arrays) layout += "i" + entry.first + ";";
  consistent = consistent && mpi.broadcast(layout) == layout;
  if (mpi.sum(consistent ? 0 : 1) != 0)
    throw std::logic_error("write_checkpoint_collectively: the ranks' arrays differ in names or columns, or hold scalars");
  std::vector<Rows> parts;
  for (const auto& [name, array] : rows.real_arrays)
    parts.push_back(rows_of("/real_arrays/" + name, array.values.data(), array.rows, array.cols));
  for (const auto& [name, values] : rows.integer_arrays)
    parts.push_back(rows_of("/integer_arrays/" + name, values.data(), values.size(), 1));
  CheckpointShape unwritten;  // rank 0's: the whole run's rows
  for (const auto& [name, array] : rows.real_arrays)
    unwritten.real_arrays[name] = {static_cast<std::size_t>(mpi.sum(static_cast<std::int64_t>(array.rows))), array.cols};
  for (const auto& [name, values] : rows.integer_arrays)
    unwritten.integer_arrays[name] = static_cast<std::size_t>(mpi.sum(static_cast<std::int64_t>(values.size())));
  write_collectively(mpi, path, parts, piece_bytes, [&](const std::string& tmp) {
    create_checkpoint_shell(tmp, shared, unwritten);
  });
}

#else

std::size_t write_snapshot_collectively(const MpiContext&, const std::string&, const SnapshotData&,
                                        const KeyValues&, const KeyValues&, std::size_t) {
  throw std::logic_error("this damsph is built without the MPI build of HDF5 (libhdf5-openmpi-dev): "
                         "parallel runs gather their outputs to rank 0");
}

void write_checkpoint_collectively(const MpiContext&, const std::string&, const CheckpointData&,
                                   const CheckpointData&, std::size_t) {
  throw std::logic_error("this damsph is built without the MPI build of HDF5 (libhdf5-openmpi-dev): "
                         "parallel runs gather their outputs to rank 0");
}

#endif

}  // namespace damsph
