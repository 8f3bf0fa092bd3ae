#include "io/checkpoint.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"
#include "io/provenance.hpp"

namespace damsph {
namespace {

constexpr char format_name[] = "damsph checkpoint";
constexpr long long format_version = 1;

void check_name(const std::string& path, const std::string& name, bool names_dataset) {
  const bool bad = name.empty() || (names_dataset && (name == "." || name.find('/') != std::string::npos));
  if (bad) {
    throw IoError("cannot write checkpoint " + path + ": the entry name '" + name +
                  "' is empty or not usable as a dataset name (a bug in the caller)");
  }
}

template <class Map>
void check_names(const std::string& path, const Map& entries, bool names_dataset) {
  for (const auto& entry : entries) check_name(path, entry.first, names_dataset);
}

std::string real_text(const std::string& name) {
  return "restart state '" + name + "' (units as the solver uses them)";
}
std::string integer_text(const std::string& name) { return "restart state '" + name + "'"; }

void write_arrays(Hdf5Group& root, const CheckpointData& data, const CheckpointShape& unwritten) {
  Hdf5Group reals = root.create_group("real_arrays");
  for (const auto& [name, array] : data.real_arrays) {
    reals.write_matrix(name, array.values.data(), array.rows, array.cols, "-", real_text(name));
  }
  for (const auto& [name, shape] : unwritten.real_arrays) {
    reals.create_unwritten<double>(name, shape.first, shape.second, "-", real_text(name));
  }
  Hdf5Group integers = root.create_group("integer_arrays");
  for (const auto& [name, values] : data.integer_arrays) {
    integers.write_vector(name, values, "-", integer_text(name));
  }
  for (const auto& [name, rows] : unwritten.integer_arrays) {
    integers.create_unwritten<long long>(name, rows, 0, "-", integer_text(name));
  }
}

void write_contents(Hdf5Group root, const CheckpointData& data, const CheckpointShape& unwritten) {
  root.set_string_attribute("format", format_name);
  root.set_integer_attribute("format_version", format_version);
  stamp_provenance(root);
  Hdf5Group reals = root.create_group("reals");
  for (const auto& [name, value] : data.reals) reals.set_real_attribute(name, value);
  Hdf5Group integers = root.create_group("integers");
  for (const auto& [name, value] : data.integers) integers.set_integer_attribute(name, value);
  Hdf5Group strings = root.create_group("strings");
  for (const auto& [name, value] : data.strings) strings.set_string_attribute(name, value);
  write_arrays(root, data, unwritten);
}

void check_format(const Hdf5Group& root) {
  if (!root.has_attribute("format") || root.string_attribute("format") != format_name) {
    throw IoError(root.file_path() + " is not a damsph checkpoint (its root has no format = \"" +
                  format_name + "\" attribute); pass the checkpoint.h5 of a run");
  }
  if (root.integer_attribute("format_version") > format_version) {
    throw IoError(root.file_path() + " is a checkpoint of a newer format (version " +
                  std::to_string(root.integer_attribute("format_version")) +
                  "); resume it with a newer damsph");
  }
}

void read_arrays(const Hdf5Group& root, CheckpointData& data) {
  const Hdf5Group reals = root.group("real_arrays");
  for (const std::string& name : reals.member_names()) {
    Matrix<double> matrix = reals.read_matrix<double>(name);
    data.real_arrays[name] = {matrix.rows, matrix.cols, std::move(matrix.values)};
  }
  const Hdf5Group integers = root.group("integer_arrays");
  for (const std::string& name : integers.member_names()) {
    data.integer_arrays[name] = integers.read_vector<long long>(name);
  }
}

void check_contents(const std::string& path, const CheckpointData& data) {
  check_names(path, data.reals, false);
  check_names(path, data.integers, false);
  check_names(path, data.strings, false);
  check_names(path, data.real_arrays, true);
  check_names(path, data.integer_arrays, true);
  for (const auto& [name, array] : data.real_arrays) {
    if (array.values.size() != array.rows * array.cols) {
      throw IoError("cannot write checkpoint " + path + ": real array '" + name + "' has " +
                    std::to_string(array.values.size()) + " values for " +
                    std::to_string(array.rows) + " x " + std::to_string(array.cols) +
                    " (a bug in the caller)");
    }
  }
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointData& data) {
  check_contents(path, data);
  write_through_temporary(path, [&](const std::string& tmp) {
    Hdf5File file = Hdf5File::create(tmp);
    write_contents(file.root(), data, {});
    file.close();
  });
}

void create_checkpoint_shell(const std::string& file_path, const CheckpointData& data,
                             const CheckpointShape& unwritten) {
  check_contents(file_path, data);
  check_names(file_path, unwritten.real_arrays, true);
  check_names(file_path, unwritten.integer_arrays, true);
  for (const auto& entry : unwritten.real_arrays) {
    if (data.real_arrays.count(entry.first) != 0) {
      throw IoError("cannot write checkpoint " + file_path + ": real array '" + entry.first +
                    "' is both given and left to fill (a bug in the caller)");
    }
  }
  for (const auto& entry : unwritten.integer_arrays) {
    if (data.integer_arrays.count(entry.first) != 0) {
      throw IoError("cannot write checkpoint " + file_path + ": integer array '" + entry.first +
                    "' is both given and left to fill (a bug in the caller)");
    }
  }
  Hdf5File file = Hdf5File::create(file_path);
  write_contents(file.root(), data, unwritten);
  file.close();
}

CheckpointData read_checkpoint(const std::string& path) {
  const Hdf5File file = Hdf5File::open(path);
  const Hdf5Group root = file.root();
  check_format(root);
  CheckpointData data;
  const Hdf5Group reals = root.group("reals");
  for (const std::string& name : reals.attribute_names()) data.reals[name] = reals.real_attribute(name);
  const Hdf5Group integers = root.group("integers");
  for (const std::string& name : integers.attribute_names()) {
    data.integers[name] = integers.integer_attribute(name);
  }
  const Hdf5Group strings = root.group("strings");
  for (const std::string& name : strings.attribute_names()) {
    data.strings[name] = strings.string_attribute(name);
  }
  read_arrays(root, data);
  return data;
}

}  // namespace damsph
