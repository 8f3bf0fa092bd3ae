// A thin RAII layer over the HDF5 C API for the snapshot and checkpoint
// writers: files, groups, 1-D and 2-D datasets of a few numeric types (each
// with `units` and `description` string attributes), and scalar attributes
// (real, integer, string) on the file, groups and datasets.
//
// HDF5's own error printing is switched off; every failure becomes an IoError
// that names the file and the object, with HDF5's innermost reason.
//
// Stored types are fixed little-endian (IEEE float, two's complement
// integers), so on the usual little-endian machines values are written and
// read back bit for bit, without conversion. Strings are variable-length
// UTF-8 (h5py reads them as `str`). Files use the HDF5 1.8 format, readable
// by any HDF5 from 1.8 on; attribute creation order is kept on groups.
// Datasets are chunked (chunks of about 1 MiB, all of equal size) and not
// compressed, for speed. HDF5 file locking is off: no damsph file is ever
// changed in place (see atomic_file.hpp), and locks fail on some cluster
// file systems.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "io/hdf5_handle.hpp"

namespace damsph {

/// The element types a dataset may hold. `long` and `long long` are both
/// allowed because std::int64_t is one and the checkpoint uses the other;
/// both are stored as 64-bit signed integers (on LP64 systems).
template <class T>
inline constexpr bool is_hdf5_element =
    std::is_same_v<T, double> || std::is_same_v<T, float> || std::is_same_v<T, long> ||
    std::is_same_v<T, long long> || std::is_same_v<T, std::uint32_t> ||
    std::is_same_v<T, std::uint16_t> || std::is_same_v<T, std::uint8_t>;

/// HDF5's innermost reason for its last failure (the operating system's
/// words where a file driver gives them); clears HDF5's error stack.
std::string hdf5_last_error();

/// The HDF5 memory type of T (H5T_NATIVE_DOUBLE for double, ...).
template <class T>
hid_t hdf5_memory_type();

/// A 2-D array, rows x cols, stored row by row.
template <class T>
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<T> values;
};

/// Anything that carries attributes: the file's root group, a group, a dataset.
class Hdf5Object {
 public:
  const std::string& file_path() const { return file_; }
  /// The object's path inside the file ("/", "/Header", "/Particles/position").
  const std::string& object_path() const { return path_; }
  hid_t id() const { return handle_.get(); }

  /// Creates (or replaces) a scalar attribute.
  void set_real_attribute(const std::string& name, double value);
  void set_integer_attribute(const std::string& name, long long value);
  void set_string_attribute(const std::string& name, const std::string& value);

  bool has_attribute(const std::string& name) const;
  /// Reads a scalar attribute; IoError if it is missing or of another kind.
  double real_attribute(const std::string& name) const;
  long long integer_attribute(const std::string& name) const;
  std::string string_attribute(const std::string& name) const;
  /// Attribute names, in creation order where the object tracks it (damsph
  /// groups do), else in name order.
  std::vector<std::string> attribute_names() const;

 protected:
  Hdf5Object(H5Handle handle, std::string file, std::string path);
  /// "attribute NAME of /PATH in FILE": for error messages.
  std::string describe(const std::string& attribute) const;

  H5Handle handle_;
  std::string file_, path_;
};

class Hdf5Dataset : public Hdf5Object {
 public:
  /// The extent of each dimension (one entry for a 1-D dataset).
  std::vector<std::size_t> shape() const;
  std::size_t element_count() const;
  /// The `units` and `description` attributes every damsph dataset carries.
  std::string units() const { return string_attribute("units"); }
  std::string description() const { return string_attribute("description"); }

  /// Reads all elements (any rank, row by row) into `destination`, which holds
  /// exactly `count` of them. IoError if the count differs or the stored type
  /// does not fit T without loss (e.g. int64 into uint16, double into float).
  template <class T>
  void read_into(T* destination, std::size_t count) const;
  /// A 1-D dataset's values.
  template <class T>
  std::vector<T> read() const;
  /// A 2-D dataset (a 1-D one reads as rows x 1).
  template <class T>
  Matrix<T> read_matrix() const;

 private:
  friend class Hdf5Group;
  using Hdf5Object::Hdf5Object;
};

class Hdf5Group : public Hdf5Object {
 public:
  Hdf5Group create_group(const std::string& name);
  Hdf5Group group(const std::string& name) const;
  Hdf5Dataset dataset(const std::string& name) const;
  bool contains(const std::string& name) const;
  /// Names of the groups and datasets in this group, in name order.
  std::vector<std::string> member_names() const;

  /// Writes a 1-D dataset of `count` values with its units and description.
  template <class T>
  void write_vector(const std::string& name, const T* values, std::size_t count,
                    const std::string& units, const std::string& description);
  template <class T>
  void write_vector(const std::string& name, const std::vector<T>& values,
                    const std::string& units, const std::string& description) {
    write_vector(name, values.data(), values.size(), units, description);
  }
  /// Writes a 2-D dataset, `rows` x `cols`, from values stored row by row.
  template <class T>
  void write_matrix(const std::string& name, const T* values, std::size_t rows,
                    std::size_t cols, const std::string& units, const std::string& description);

  /// Creates a dataset of `rows` x `cols` values of T (`cols` 0: a 1-D
  /// dataset of `rows`), with its units and description, allocated in the
  /// file but not written: for a writer that fills it in parts afterwards,
  /// such as the ranks of a parallel run (src/parallel/collective_output.hpp).
  /// Stored contiguous, the layout parallel writes are fastest into.
  template <class T>
  void create_unwritten(const std::string& name, std::size_t rows, std::size_t cols,
                        const std::string& units, const std::string& description);

  template <class T>
  std::vector<T> read_vector(const std::string& name) const {
    return dataset(name).read<T>();
  }
  template <class T>
  Matrix<T> read_matrix(const std::string& name) const {
    return dataset(name).read_matrix<T>();
  }

 private:
  friend class Hdf5File;
  using Hdf5Object::Hdf5Object;
  std::string child_path(const std::string& name) const;
  template <class T>
  void write_array(const std::string& name, const T* values, const std::vector<hsize_t>& dims,
                   const std::string& units, const std::string& description);
};

class Hdf5File {
 public:
  /// Creates `path` for writing, replacing a file of that name.
  static Hdf5File create(const std::string& path);
  /// Opens an existing file for reading.
  static Hdf5File open(const std::string& path);

  const std::string& path() const { return path_; }
  /// The root group "/" (its attributes are the file's attributes).
  Hdf5Group root() const;
  /// Flushes and closes the file, reporting failures (the destructor closes
  /// silently). Every group and dataset of the file must be gone by then.
  void close();

 private:
  Hdf5File(H5Handle handle, std::string path) : handle_(std::move(handle)), path_(std::move(path)) {}
  H5Handle handle_;
  std::string path_;
};

}  // namespace damsph
