#include "io/run_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "io/file_descriptor.hpp"
#include "io/io_error.hpp"

namespace damsph {
namespace {

namespace fs = std::filesystem;

constexpr const char* standard_files[] = {"case.xml",   "resolved.txt",   "run.log",
                                          "steps.csv",  "snapshots.xdmf", "excluded.csv",
                                          "checkpoint.h5"};

bool is_standard(const std::string& name) {
  return std::find(std::begin(standard_files), std::end(standard_files), name) != std::end(standard_files);
}

/// A temporary file left by a killed writer: `<output>.tmp.<pid>` (atomic_file.hpp).
bool is_temporary(const std::string& name) {
  const std::size_t mark = name.rfind(".tmp.");
  if (mark == std::string::npos || mark + 5 == name.size()) return false;
  const std::string owner = name.substr(0, mark);
  const bool digits = std::all_of(name.begin() + static_cast<std::ptrdiff_t>(mark + 5), name.end(),
                                  [](unsigned char c) { return std::isdigit(c) != 0; });
  return digits && (is_standard(owner) || snapshot_index(owner) >= 0);
}

void remove_entry(const fs::path& entry) {
  std::error_code error;
  fs::remove(entry, error);
  if (error) {
    throw IoError("cannot remove " + entry.string() + " of the previous run: " + error.message() +
                  "; remove it by hand or choose another output directory with -o");
  }
}

/// The entries of `folder` whose file name satisfies `wanted` (none if it cannot be read).
template <class Predicate>
std::vector<fs::path> entries_where(const fs::path& folder, Predicate wanted) {
  std::vector<fs::path> found;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (wanted(it->path().filename().string())) found.push_back(it->path());
  }
  return found;
}

/// The standard outputs of a previous run in `folder`: visit(path) for each
/// (those that do not exist too).
template <class Visit>
void for_each_previous_output(const fs::path& folder, Visit visit) {
  for (const char* name : standard_files) visit(folder / name);
  for (const fs::path& entry : entries_where(folder, is_temporary)) visit(entry);
  const auto snapshot_file = [](const std::string& name) {
    return snapshot_index(name) >= 0 || is_temporary(name);
  };
  for (const fs::path& entry : entries_where(folder / "snapshots", snapshot_file)) visit(entry);
  // The in-run gauges (gauges/<name>.csv): a gauge the new case no longer
  // has must not be left looking like one of its results.
  const auto gauge_file = [](const std::string& name) {
    return name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0;
  };
  for (const fs::path& entry : entries_where(folder / "gauges", gauge_file)) visit(entry);
}

/// Removes the standard outputs of a previous run from `folder` (--overwrite).
void remove_previous_run(const fs::path& folder) { for_each_previous_output(folder, remove_entry); }

bool is_empty_folder(const std::string& path) {
  std::error_code error;
  fs::directory_iterator entries(path, error);
  if (error) {
    throw IoError("cannot read output directory " + path + ": " + error.message() +
                  "; choose another with -o");
  }
  return entries == fs::directory_iterator();
}

/// Creates and removes a probe file: the honest test that `folder` can be written.
void check_writable(const std::string& folder) {
  const std::string probe = (fs::path(folder) / fmt::format(".damsph-write-test.{}", ::getpid())).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw IoError("cannot write in output directory " + folder + ": " + system_reason(errno) +
                  "; choose another with -o");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void make_folder(const std::string& path) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error) {
    throw IoError("cannot create output directory " + path + ": " + error.message() +
                  "; choose another with -o");
  }
}

}  // namespace

double RunDirectory::previous_run_bytes(const std::string& path) {
  double bytes = 0;
  for_each_previous_output(path, [&](const fs::path& entry) {
    std::error_code error;
    if (!fs::is_regular_file(entry, error)) return;
    const std::uintmax_t size = fs::file_size(entry, error);
    if (!error) bytes += static_cast<double>(size);
  });
  return bytes;
}

int snapshot_index(const std::string& file_name) {
  constexpr std::size_t prefix = 5, suffix = 3;  // "part_" and ".h5"
  if (file_name.size() < prefix + 4 + suffix || file_name.compare(0, prefix, "part_") != 0 ||
      file_name.compare(file_name.size() - suffix, suffix, ".h5") != 0) {
    return -1;
  }
  const std::string digits = file_name.substr(prefix, file_name.size() - prefix - suffix);
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(),
                                        [](unsigned char c) { return std::isdigit(c) != 0; })) {
    return -1;
  }
  return std::stoi(digits);
}

RunDirectory RunDirectory::create(const std::string& path, bool overwrite) {
  if (path.empty()) throw IoError("no output directory given; name one with -o");
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw IoError("cannot use " + path + " as output directory: it exists and is not a directory; "
                  "choose another with -o");
  }
  if (!fs::exists(status)) {
    make_folder(path);
  } else if (!is_empty_folder(path)) {
    if (!overwrite) {
      throw IoError("output directory " + path +
                    " is not empty; choose another with -o or pass --overwrite");
    }
    remove_previous_run(path);
  }
  RunDirectory run(path);
  make_folder(run.snapshots_folder());
  check_writable(path);
  check_writable(run.snapshots_folder());
  return run;
}

RunDirectory RunDirectory::open_existing(const std::string& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) {
    throw IoError("cannot resume from " + path + ": " +
                  (fs::exists(path, error) ? "it is not a directory" : "it does not exist") +
                  "; pass the output directory of the run to resume");
  }
  RunDirectory run(path);
  if (!fs::is_regular_file(run.checkpoint(), error)) {
    throw IoError("cannot resume from " + path + ": it holds no checkpoint.h5 (the run wrote none); "
                  "start the run again instead");
  }
  return run;
}

std::string RunDirectory::file(const std::string& name) const {
  return (fs::path(path_) / name).string();
}

std::string RunDirectory::snapshot(int index) const {
  if (index < 0) {
    throw IoError("snapshot index " + std::to_string(index) + " for " + path_ +
                  " is negative (a bug in the caller)");
  }
  return (fs::path(snapshots_folder()) / fmt::format("part_{:04d}.h5", index)).string();
}

std::vector<int> RunDirectory::snapshot_indices() const {
  std::vector<int> indices;
  const auto snapshot_file = [](const std::string& name) { return snapshot_index(name) >= 0; };
  for (const fs::path& entry : entries_where(snapshots_folder(), snapshot_file)) {
    std::error_code error;
    if (fs::is_regular_file(entry, error)) indices.push_back(snapshot_index(entry.filename().string()));
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

}  // namespace damsph
