#include "io/hdf5_file.hpp"

#include <algorithm>
#include <filesystem>
#include <type_traits>

#include "io/io_error.hpp"

namespace damsph {
namespace {

constexpr std::size_t chunk_target_bytes = std::size_t{1} << 20;  // about 1 MiB per chunk
constexpr char not_damsph_hint[] =
    "; check that the file was written by damsph (this version) and is not damaged";

void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

/// File access properties: no file locking. damsph never changes a finished
/// file in place (writers rename a complete temporary file over it), so locks
/// protect nothing here, and they fail on some cluster file systems.
H5Handle access_properties() {
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
#if H5_VERSION_GE(1, 10, 7)
  H5Pset_file_locking(access.get(), false, true);
#endif
  return access;
}

herr_t collect_error(unsigned, const H5E_error2_t* error, void* data) {
  auto* reasons = static_cast<std::vector<std::string>*>(data);
  if (error != nullptr && error->desc != nullptr) reasons->emplace_back(error->desc);
  return 0;
}

/// HDF5's innermost reason for the last failure; clears HDF5's error stack.
std::string hdf5_reason() {
  std::vector<std::string> reasons;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &reasons);
  H5Eclear2(H5E_DEFAULT);
  if (reasons.empty()) return "no reason given by HDF5";
  // The file drivers report "..., errno = 2, error message = 'No such file or directory', ...":
  // the operating system's words are what the user needs.
  const std::string& inner = reasons.front();
  const std::string marker = "error message = '";
  const std::size_t start = inner.find(marker);
  if (start == std::string::npos) return inner;
  const std::size_t end = inner.find('\'', start + marker.size());
  return inner.substr(start + marker.size(), end - start - marker.size());
}

}  // namespace

std::string hdf5_last_error() { return hdf5_reason(); }

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& hint) {
  throw IoError(what + ": " + hdf5_reason() + hint);
}

}  // namespace

template <class T>
hid_t hdf5_memory_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, long>) return H5T_NATIVE_LONG;
  else if constexpr (std::is_same_v<T, long long>) return H5T_NATIVE_LLONG;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_NATIVE_UINT16;
  else return H5T_NATIVE_UINT8;
}

namespace {

template <class T>
hid_t memory_type() {
  return hdf5_memory_type<T>();
}

/// The type stored in the file: fixed little-endian, whatever the machine.
template <class T>
hid_t stored_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
  else if constexpr (std::is_same_v<T, float>) return H5T_IEEE_F32LE;
  else if constexpr (std::is_signed_v<T>) return sizeof(T) == 8 ? H5T_STD_I64LE : H5T_STD_I32LE;
  else if constexpr (sizeof(T) == 4) return H5T_STD_U32LE;
  else if constexpr (sizeof(T) == 2) return H5T_STD_U16LE;
  else return H5T_STD_U8LE;
}

std::string type_name(hid_t type) {
  const std::size_t bytes = H5Tget_size(type);
  switch (H5Tget_class(type)) {
    case H5T_FLOAT: return std::to_string(8 * bytes) + "-bit float";
    case H5T_INTEGER:
      return std::to_string(8 * bytes) + "-bit " +
             (H5Tget_sign(type) == H5T_SGN_2 ? "signed" : "unsigned") + " integer";
    case H5T_STRING: return "string";
    default: return "non-numeric data";
  }
}

/// Whether values of the stored `type` fit T without loss.
template <class T>
bool fits(hid_t type) {
  const std::size_t bytes = H5Tget_size(type);
  if constexpr (std::is_floating_point_v<T>) {
    return H5Tget_class(type) == H5T_FLOAT && bytes <= sizeof(T);
  } else {
    if (H5Tget_class(type) != H5T_INTEGER) return false;
    const bool stored_signed = H5Tget_sign(type) == H5T_SGN_2;
    if (stored_signed == std::is_signed_v<T>) return bytes <= sizeof(T);
    return !stored_signed && bytes < sizeof(T);  // unsigned into a wider signed type
  }
}

H5Handle variable_string_type(H5T_cset_t cset = H5T_CSET_UTF8) {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), cset);
  return type;
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

/// Rows per chunk: chunks of about chunk_target_bytes, all of the same size
/// (so the last one is not mostly empty).
hsize_t chunk_rows(hsize_t rows, std::size_t row_bytes) {
  const hsize_t total = rows * row_bytes;
  const hsize_t chunks = std::max<hsize_t>(1, (total + chunk_target_bytes - 1) / chunk_target_bytes);
  return std::max<hsize_t>(1, (rows + chunks - 1) / chunks);
}

}  // namespace

// ---- Hdf5Object: attributes ----

Hdf5Object::Hdf5Object(H5Handle handle, std::string file, std::string path)
    : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

std::string Hdf5Object::describe(const std::string& attribute) const {
  return "attribute '" + attribute + "' of " + path_ + " in " + file_;
}

namespace {

void write_scalar_attribute(hid_t object, const std::string& name, hid_t stored, hid_t memory,
                            const void* value, const std::string& where) {
  const std::string what = "cannot write " + where;
  if (H5Aexists(object, name.c_str()) > 0 && H5Adelete(object, name.c_str()) < 0) fail(what, "");
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle attribute(H5Acreate2(object, name.c_str(), stored, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose);
  if (!attribute.valid()) fail(what, "");
  if (H5Awrite(attribute.get(), memory, value) < 0 || attribute.close() < 0) fail(what, "");
}

}  // namespace

void Hdf5Object::set_real_attribute(const std::string& name, double value) {
  write_scalar_attribute(id(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, describe(name));
}

void Hdf5Object::set_integer_attribute(const std::string& name, long long value) {
  write_scalar_attribute(id(), name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value, describe(name));
}

void Hdf5Object::set_string_attribute(const std::string& name, const std::string& value) {
  const H5Handle type = variable_string_type();
  const char* text = value.c_str();
  write_scalar_attribute(id(), name, type.get(), type.get(), &text, describe(name));
}

bool Hdf5Object::has_attribute(const std::string& name) const {
  const htri_t exists = H5Aexists(id(), name.c_str());
  if (exists < 0) fail("cannot look up " + describe(name), "");
  return exists > 0;
}

namespace {

/// Opens a one-value attribute whose stored type is of class `kind`.
H5Handle open_scalar(hid_t object, const std::string& name, H5T_class_t kind,
                     const std::string& where, H5Handle& type) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists < 0) fail("cannot look up " + where, "");
  if (exists == 0) throw IoError(where + " is missing" + not_damsph_hint);
  H5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attribute.valid()) fail("cannot open " + where, not_damsph_hint);
  type = H5Handle(H5Aget_type(attribute.get()), H5Tclose);
  H5Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1 || H5Tget_class(type.get()) != kind) {
    throw IoError(where + " holds " + type_name(type.get()) + ", not the single " +
                  (kind == H5T_FLOAT ? "real" : kind == H5T_INTEGER ? "integer" : "string") +
                  " value expected" + not_damsph_hint);
  }
  return attribute;
}

}  // namespace

double Hdf5Object::real_attribute(const std::string& name) const {
  H5Handle type;
  const H5Handle attribute = open_scalar(id(), name, H5T_FLOAT, describe(name), type);
  double value = 0;
  if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) < 0) fail("cannot read " + describe(name), "");
  return value;
}

long long Hdf5Object::integer_attribute(const std::string& name) const {
  H5Handle type;
  const H5Handle attribute = open_scalar(id(), name, H5T_INTEGER, describe(name), type);
  long long value = 0;
  if (H5Aread(attribute.get(), H5T_NATIVE_LLONG, &value) < 0) fail("cannot read " + describe(name), "");
  return value;
}

std::string Hdf5Object::string_attribute(const std::string& name) const {
  H5Handle type;
  const H5Handle attribute = open_scalar(id(), name, H5T_STRING, describe(name), type);
  const H5T_cset_t cset = H5Tget_cset(type.get());
  if (H5Tis_variable_str(type.get()) > 0) {
    const H5Handle memory = variable_string_type(cset);
    char* text = nullptr;
    if (H5Aread(attribute.get(), memory.get(), &text) < 0) fail("cannot read " + describe(name), "");
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  // A fixed-length string (as other tools may write): read it null-terminated.
  const std::size_t bytes = H5Tget_size(type.get());
  H5Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory.get(), bytes + 1);
  H5Tset_cset(memory.get(), cset);
  H5Tset_strpad(memory.get(), H5T_STR_NULLTERM);
  std::string buffer(bytes + 1, '\0');
  if (H5Aread(attribute.get(), memory.get(), buffer.data()) < 0) fail("cannot read " + describe(name), "");
  return buffer.substr(0, buffer.find('\0'));
}

std::vector<std::string> Hdf5Object::attribute_names() const {
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Aiterate2(id(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &index, collect_name, &names) >= 0) {
    return names;
  }
  H5Eclear2(H5E_DEFAULT);  // creation order is not tracked here: use name order
  names.clear();
  index = 0;
  if (H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names) < 0) {
    fail("cannot list the attributes of " + path_ + " in " + file_, not_damsph_hint);
  }
  return names;
}

// ---- Hdf5Dataset ----

std::vector<std::size_t> Hdf5Dataset::shape() const {
  H5Handle space(H5Dget_space(id()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail("cannot read the shape of dataset " + path_ + " in " + file_, not_damsph_hint);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::size_t Hdf5Dataset::element_count() const {
  std::size_t count = 1;
  for (const std::size_t extent : shape()) count *= extent;
  return count;
}

template <class T>
void Hdf5Dataset::read_into(T* destination, std::size_t count) const {
  static_assert(is_hdf5_element<T>, "not a type damsph stores in HDF5");
  const std::string where = "dataset " + path_ + " in " + file_;
  H5Handle type(H5Dget_type(id()), H5Tclose);
  if (!type.valid()) fail("cannot read the type of " + where, not_damsph_hint);
  if (!fits<T>(type.get())) {
    throw IoError(where + " holds " + type_name(type.get()) + " values, which do not fit the " +
                  type_name(memory_type<T>()) + " values expected" + not_damsph_hint);
  }
  const std::size_t stored = element_count();
  if (stored != count) {
    throw IoError(where + " holds " + std::to_string(stored) + " values where " +
                  std::to_string(count) + " were expected" + not_damsph_hint);
  }
  if (count == 0) return;
  if (H5Dread(id(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, destination) < 0) {
    fail("cannot read " + where, not_damsph_hint);
  }
}

template <class T>
std::vector<T> Hdf5Dataset::read() const {
  const std::vector<std::size_t> extents = shape();
  if (extents.size() != 1) {
    throw IoError("dataset " + path_ + " in " + file_ + " has " + std::to_string(extents.size()) +
                  " dimensions, not 1" + not_damsph_hint);
  }
  std::vector<T> values(extents[0]);
  read_into(values.data(), values.size());
  return values;
}

template <class T>
Matrix<T> Hdf5Dataset::read_matrix() const {
  const std::vector<std::size_t> extents = shape();
  if (extents.empty() || extents.size() > 2) {
    throw IoError("dataset " + path_ + " in " + file_ + " has " + std::to_string(extents.size()) +
                  " dimensions, not 2" + not_damsph_hint);
  }
  Matrix<T> matrix;
  matrix.rows = extents[0];
  matrix.cols = extents.size() == 2 ? extents[1] : 1;
  matrix.values.resize(matrix.rows * matrix.cols);
  read_into(matrix.values.data(), matrix.values.size());
  return matrix;
}

// ---- Hdf5Group ----

std::string Hdf5Group::child_path(const std::string& name) const {
  return (path_ == "/" ? "/" : path_ + "/") + name;
}

Hdf5Group Hdf5Group::create_group(const std::string& name) {
  H5Handle properties(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_attr_creation_order(properties.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Handle group(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("cannot create group " + child_path(name) + " in " + file_, "");
  return Hdf5Group(std::move(group), file_, child_path(name));
}

bool Hdf5Group::contains(const std::string& name) const {
  const htri_t exists = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
  if (exists < 0) fail("cannot look up " + child_path(name) + " in " + file_, not_damsph_hint);
  return exists > 0;
}

Hdf5Group Hdf5Group::group(const std::string& name) const {
  if (!contains(name)) throw IoError(file_ + " has no group " + child_path(name) + not_damsph_hint);
  H5Handle group(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("cannot open group " + child_path(name) + " in " + file_, not_damsph_hint);
  return Hdf5Group(std::move(group), file_, child_path(name));
}

Hdf5Dataset Hdf5Group::dataset(const std::string& name) const {
  if (!contains(name)) throw IoError(file_ + " has no dataset " + child_path(name) + not_damsph_hint);
  H5Handle set(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail("cannot open dataset " + child_path(name) + " in " + file_, not_damsph_hint);
  return Hdf5Dataset(std::move(set), file_, child_path(name));
}

std::vector<std::string> Hdf5Group::member_names() const {
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_link, &names) < 0) {
    fail("cannot list the members of " + path_ + " in " + file_, not_damsph_hint);
  }
  return names;
}

template <class T>
void Hdf5Group::write_array(const std::string& name, const T* values,
                            const std::vector<hsize_t>& dims, const std::string& units,
                            const std::string& description) {
  static_assert(is_hdf5_element<T>, "not a type damsph stores in HDF5");
  const std::string what = "cannot write dataset " + child_path(name) + " in " + file_;
  const int rank = static_cast<int>(dims.size());
  H5Handle space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
  H5Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t count = 1;
  for (const hsize_t extent : dims) count *= extent;
  if (count > 0) {  // chunked, no compression (speed); an empty dataset stays contiguous
    std::vector<hsize_t> chunk = dims;
    chunk[0] = chunk_rows(dims[0], static_cast<std::size_t>(count / dims[0]) * sizeof(T));
    if (H5Pset_chunk(properties.get(), rank, chunk.data()) < 0) fail(what, "");
  }
  H5Handle set(H5Dcreate2(id(), name.c_str(), stored_type<T>(), space.get(), H5P_DEFAULT,
                          properties.get(), H5P_DEFAULT),
               H5Dclose);
  if (!set.valid()) fail(what, "");
  if (count > 0 && H5Dwrite(set.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) {
    fail(what, "; check the free space");
  }
  Hdf5Dataset dataset(std::move(set), file_, child_path(name));
  dataset.set_string_attribute("units", units);
  dataset.set_string_attribute("description", description);
}

template <class T>
void Hdf5Group::create_unwritten(const std::string& name, std::size_t rows, std::size_t cols,
                                 const std::string& units, const std::string& description) {
  static_assert(is_hdf5_element<T>, "not a type damsph stores in HDF5");
  const std::string what = "cannot create dataset " + child_path(name) + " in " + file_;
  const std::vector<hsize_t> dims = cols == 0 ? std::vector<hsize_t>{rows} : std::vector<hsize_t>{rows, cols};
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  H5Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // Allocated now and never filled: the writers fill every element.
  if (H5Pset_layout(properties.get(), H5D_CONTIGUOUS) < 0 ||
      H5Pset_alloc_time(properties.get(), H5D_ALLOC_TIME_EARLY) < 0 ||
      H5Pset_fill_time(properties.get(), H5D_FILL_TIME_NEVER) < 0) {
    fail(what, "");
  }
  H5Handle set(H5Dcreate2(id(), name.c_str(), stored_type<T>(), space.get(), H5P_DEFAULT,
                          properties.get(), H5P_DEFAULT),
               H5Dclose);
  if (!set.valid()) fail(what, "; check the free space");
  Hdf5Dataset dataset(std::move(set), file_, child_path(name));
  dataset.set_string_attribute("units", units);
  dataset.set_string_attribute("description", description);
}

template <class T>
void Hdf5Group::write_vector(const std::string& name, const T* values, std::size_t count,
                             const std::string& units, const std::string& description) {
  write_array(name, values, {hsize_t{count}}, units, description);
}

template <class T>
void Hdf5Group::write_matrix(const std::string& name, const T* values, std::size_t rows,
                             std::size_t cols, const std::string& units,
                             const std::string& description) {
  write_array(name, values, {hsize_t{rows}, hsize_t{cols}}, units, description);
}

#define DAMSPH_HDF5_ELEMENT(T)                                                                   \
  template hid_t hdf5_memory_type<T>();                                                          \
  template void Hdf5Group::create_unwritten<T>(const std::string&, std::size_t, std::size_t,     \
                                               const std::string&, const std::string&);          \
  template void Hdf5Dataset::read_into<T>(T*, std::size_t) const;                                \
  template std::vector<T> Hdf5Dataset::read<T>() const;                                          \
  template Matrix<T> Hdf5Dataset::read_matrix<T>() const;                                        \
  template void Hdf5Group::write_vector<T>(const std::string&, const T*, std::size_t,            \
                                           const std::string&, const std::string&);              \
  template void Hdf5Group::write_matrix<T>(const std::string&, const T*, std::size_t,            \
                                           std::size_t, const std::string&, const std::string&);
DAMSPH_HDF5_ELEMENT(double)
DAMSPH_HDF5_ELEMENT(float)
DAMSPH_HDF5_ELEMENT(long)
DAMSPH_HDF5_ELEMENT(long long)
DAMSPH_HDF5_ELEMENT(std::uint32_t)
DAMSPH_HDF5_ELEMENT(std::uint16_t)
DAMSPH_HDF5_ELEMENT(std::uint8_t)
#undef DAMSPH_HDF5_ELEMENT

// ---- Hdf5File ----

Hdf5File Hdf5File::create(const std::string& path) {
  quiet_hdf5();
  H5Handle creation(H5Pcreate(H5P_FILE_CREATE), H5Pclose);  // also the root group's properties
  H5Pset_attr_creation_order(creation.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Handle access = access_properties();
  H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()), H5Fclose);
  if (!file.valid()) {
    fail("cannot create HDF5 file " + path,
         "; check that its folder exists and can be written, and the free space");
  }
  return Hdf5File(std::move(file), path);
}

Hdf5File Hdf5File::open(const std::string& path) {
  quiet_hdf5();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw IoError("cannot open " + path + ": " +
                  (std::filesystem::exists(path, error) ? "it is not a regular file" : "there is no such file") +
                  "; check the path");
  }
  const H5Handle access = access_properties();
  H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), H5Fclose);
  if (!file.valid()) {
    const std::string reason = hdf5_reason();
    const bool foreign = reason.find("signature") != std::string::npos;  // "file signature not found"
    throw IoError("cannot open " + path + ": " +
                  (foreign ? std::string("it is not an HDF5 file (or it is truncated)") : reason) +
                  not_damsph_hint);
  }
  return Hdf5File(std::move(file), path);
}

Hdf5Group Hdf5File::root() const {
  H5Handle group(H5Gopen2(handle_.get(), "/", H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("cannot open the root group of " + path_, not_damsph_hint);
  return Hdf5Group(std::move(group), path_, "/");
}

void Hdf5File::close() {
  if (!handle_.valid()) return;
  const ssize_t open_objects = H5Fget_obj_count(
      handle_.get(), H5F_OBJ_DATASET | H5F_OBJ_GROUP | H5F_OBJ_DATATYPE | H5F_OBJ_ATTR | H5F_OBJ_LOCAL);
  if (open_objects > 0) {
    throw IoError("internal error: " + std::to_string(open_objects) + " objects of " + path_ +
                  " are still open when it is closed; please report this bug");
  }
  if (handle_.close() < 0) {
    fail("cannot finish writing HDF5 file " + path_, "; check the free space");
  }
}

}  // namespace damsph
