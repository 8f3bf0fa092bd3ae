// Progress of a run: on a terminal a bar with simulated time, steps/s and
// ETA, redrawn at most a few times a second; otherwise a plain line every
// 10 s of wall time (for logs and CI).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace damsph {

class Progress {
 public:
  Progress(double time_start, double time_end, bool enabled, std::FILE* out = stdout);
  void update(double time, std::int64_t step, std::size_t particles);
  /// For jobs over items (frames): `done` of time_end items, with items/s
  /// and ETA; `unit` names them ("frames").
  void update_items(std::size_t done, const char* unit);
  void finish();
  /// Clears a drawn bar so that a log line can be printed on its own line.
  void clear_line();

 private:
  using Clock = std::chrono::steady_clock;
  double time_start_, time_end_;
  bool enabled_, tty_;
  std::FILE* out_;
  Clock::time_point started_, last_print_;
  std::int64_t first_step_ = -1;
  bool drew_bar_ = false;
  std::size_t last_items_ = static_cast<std::size_t>(-1);
};

}  // namespace damsph
