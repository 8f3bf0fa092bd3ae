#include "lab/frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "lab/opencv_support.hpp"

namespace damsph::lab {
namespace fs = std::filesystem;

std::vector<std::string> list_frames(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".tif" || ext == ".tiff" || ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp")
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw std::runtime_error(folder + ": no image files (.tif .png .jpg) in the folder");
  return out;
}

FrameSource::FrameSource(const std::string& path, int every) : path_(path), every_(std::max(1, every)) {
  if (fs::is_directory(path)) {
    files_ = list_frames(path);
    count_ = (files_.size() + every_ - 1) / every_;
    return;
  }
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": no such frames folder or video file");
  if (!video_.open(path)) throw std::runtime_error(path + ": not a video OpenCV can read");
  video_frames_ = static_cast<int>(video_.get(cv::CAP_PROP_FRAME_COUNT));
  if (video_frames_ <= 0) throw std::runtime_error(path + ": the video has no frames");
  count_ = (static_cast<std::size_t>(video_frames_) + every_ - 1) / every_;
}

bool FrameSource::next(int& number, std::string& name, cv::Mat& image) {
  std::string file;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (handed_ >= count_) return false;
    number = static_cast<int>(handed_) * every_;
    ++handed_;
    if (files_.empty()) {
      // Video: decode in order under the lock, skipping frames not wanted.
      cv::Mat colour;
      while (video_position_ <= number) {
        if (!video_.read(colour)) throw std::runtime_error(path_ + ": cannot decode video frame " + std::to_string(video_position_));
        ++video_position_;
      }
      if (colour.channels() == 3) cv::cvtColor(colour, image, cv::COLOR_BGR2GRAY);
      else image = colour.clone();
      name = "video frame " + std::to_string(number);
      return true;
    }
    file = files_[number];
  }
  image = read_image(file);  // outside the lock: files decode in parallel
  name = file;
  return true;
}

cv::Mat FrameSource::frame(int number, std::string* name) {
  if (!files_.empty()) {
    if (number < 0 || number >= static_cast<int>(files_.size()))
      throw std::runtime_error(path_ + ": no frame " + std::to_string(number));
    if (name) *name = files_[number];
    return read_image(files_[number]);
  }
  cv::VideoCapture v(path_);
  v.set(cv::CAP_PROP_POS_FRAMES, number);
  cv::Mat colour, grey;
  if (!v.read(colour)) throw std::runtime_error(path_ + ": cannot decode video frame " + std::to_string(number));
  if (colour.channels() == 3) cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  else grey = colour;
  if (name) *name = path_ + " frame " + std::to_string(number);
  return grey;
}

cv::Mat read_background(FrameSource& source, const std::string& background, int background_frame,
                        const std::string& command, std::string& name) {
  name = background;
  if (!background.empty()) return read_image(background);
  if (background_frame >= 0) return source.frame(background_frame, &name);
  throw std::runtime_error(command + ": give a background image (--background) or frame (--background-frame)");
}

}  // namespace damsph::lab
