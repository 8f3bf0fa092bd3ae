#include "app/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

#include <fmt/format.h>

namespace damsph {

namespace {
std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--:--:--";
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{:02}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

Progress::Progress(double time_start, double time_end, bool enabled, std::FILE* out)
    : time_start_(time_start),
      time_end_(time_end),
      enabled_(enabled),
      tty_(isatty(fileno(out)) != 0),
      out_(out),
      started_(Clock::now()),
      last_print_(started_) {}

void Progress::update(double time, std::int64_t step, std::size_t particles) {
  if (!enabled_) return;
  if (first_step_ < 0) first_step_ = step - 1;
  const auto now = Clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (since_print < (tty_ ? 0.25 : 10.0)) return;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - started_).count();
  const double done = std::clamp((time - time_start_) / (time_end_ - time_start_), 0.0, 1.0);
  const double steps_per_s = static_cast<double>(step - first_step_) / std::max(wall, 1e-9);
  const double eta = done > 0 ? wall * (1 - done) / done : -1;
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(done * width);
    fmt::print(out_, "\r[{}{}] {:5.1f}%  t = {:.4f} / {:.4f} s  step {}  {:.1f} steps/s  {} particles  ETA {}  ",
               std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(width - filled), ' '), 100 * done, time,
               time_end_, step, steps_per_s, particles, clock_text(eta));
    drew_bar_ = true;
  } else {
    fmt::print(out_, "progress: t = {:.4f} / {:.4f} s ({:.1f}%), step {}, {:.1f} steps/s, {} particles, ETA {}\n",
               time, time_end_, 100 * done, step, steps_per_s, particles, clock_text(eta));
  }
  std::fflush(out_);
}

void Progress::update_items(std::size_t done, const char* unit) {
  if (!enabled_ || done == last_items_) return;
  const auto now = Clock::now();
  const double total = time_end_ - time_start_;
  const bool last = static_cast<double>(done) >= total;
  if (!last && std::chrono::duration<double>(now - last_print_).count() < (tty_ ? 0.25 : 10.0)) return;
  last_print_ = now;
  last_items_ = done;
  const double wall = std::chrono::duration<double>(now - started_).count();
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1.0;
  const double rate = static_cast<double>(done) / std::max(wall, 1e-9);
  const double eta = fraction > 0 ? wall * (1 - fraction) / fraction : -1;
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r[{}{}] {:5.1f}%  {} / {:.0f} {}  {:.1f} {}/s  ETA {}  ",
               std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(width - filled), ' '), 100 * fraction, done, total, unit, rate,
               unit, clock_text(eta));
    drew_bar_ = true;
  } else {
    fmt::print(out_, "progress: {} / {:.0f} {} ({:.1f}%), {:.1f} {}/s, ETA {}\n", done, total, unit, 100 * fraction,
               rate, unit, clock_text(eta));
  }
  std::fflush(out_);
}

void Progress::clear_line() {
  if (enabled_ && tty_ && drew_bar_) {
    fmt::print(out_, "\r\033[K");
    std::fflush(out_);
    drew_bar_ = false;
  }
}

void Progress::finish() {
  if (enabled_ && tty_ && drew_bar_) fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace damsph
