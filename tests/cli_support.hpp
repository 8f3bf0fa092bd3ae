// Running the damsph program from tests: exit code and captured output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace damsph::testing_support {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs a shell command line, its stderr with its stdout.
inline CommandResult run_command(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// Runs `damsph ARGS` (the binary built with the tests, or the command
/// DAMSPH_TEST_BINARY names: scripts/gpu-bundle.sh) through the shell.
inline CommandResult run_damsph(const std::string& args) {
  const char* moved = std::getenv("DAMSPH_TEST_BINARY");
  return run_command(std::string(moved && *moved ? moved : DAMSPH_BINARY) + " " + args);
}

/// A fresh empty directory for one test, private to this process (two test
/// runs on one machine, e.g. two checkouts, must not share it).
inline std::string fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("damsph-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace damsph::testing_support
