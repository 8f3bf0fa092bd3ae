// The frames of an experiment: a folder of images (16-bit TIFF, 8-bit PNG /
// JPEG / TIFF, sorted by name) or a video file (OpenCV's videoio). next()
// is safe to call from several threads: each call hands out the next frame
// (every `every`-th) with its number in the sequence.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include <omp.h>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "lab/frame_files.hpp"

namespace damsph::lab {

class FrameSource {
 public:
  /// A folder or a video file; `every` >= 1. Throws naming the path.
  FrameSource(const std::string& path, int every = 1);
  /// Frames that next() will hand out in all.
  std::size_t count() const { return count_; }
  /// The next frame: its number (0 = the first of the folder or video), its
  /// name (file, or "video frame N") and the grey image (8 or 16 bit).
  /// False when all were handed out. Thread-safe. Throws for an unreadable frame.
  bool next(int& number, std::string& name, cv::Mat& image);
  /// Frame `number` on its own (for a background frame); not thread-safe.
  cv::Mat frame(int number, std::string* name = nullptr);

 private:
  std::string path_;
  std::vector<std::string> files_;  // empty for a video
  cv::VideoCapture video_;
  int every_ = 1, video_frames_ = 0, video_position_ = 0;
  std::size_t count_ = 0, handed_ = 0;
  std::mutex mutex_;
};

/// The background image of `command` (for messages: "lab fronts"): the file
/// `background` if given, else frame `background_frame` of source; `name`
/// receives its name. Throws when neither is given.
cv::Mat read_background(FrameSource& source, const std::string& background, int background_frame,
                        const std::string& command, std::string& name);

/// Reads `source`'s frames on `threads` OpenMP threads (0: all), each
/// calling work(number, name, frame) on the frame it read, with OpenCV's own
/// threads at 1 meanwhile (parallel over frames, not inside them). The first
/// exception of any thread stops the others after their current frame and is
/// rethrown here. `work` synchronises what it shares.
template <class Work>
void for_each_frame_in_parallel(FrameSource& source, int threads, Work&& work) {
  std::mutex mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  const int cv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
#pragma omp parallel num_threads(threads > 0 ? threads : omp_get_max_threads())
  {
    int number = 0;
    std::string name;
    cv::Mat frame;
    try {
      while (!failed && source.next(number, name, frame)) work(number, name, frame);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  }
  cv::setNumThreads(cv_threads);
  if (error) std::rethrow_exception(error);
}

}  // namespace damsph::lab
