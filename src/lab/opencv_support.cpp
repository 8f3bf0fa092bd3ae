#include "lab/opencv_support.hpp"

#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace damsph::lab {

cv::Mat read_image(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such image file");
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot read the image (" + e.err + ")");
  }
  if (m.empty()) throw std::runtime_error(path + ": not an image OpenCV can read");
  if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
  else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2GRAY);
  if (m.depth() != CV_8U && m.depth() != CV_16U)
    throw std::runtime_error(path + ": only 8- and 16-bit images are read (this one has OpenCV depth " +
                             std::to_string(m.depth()) + ")");
  return m;
}

cv::TermCriteria undistort_criteria() {
  return cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-10);
}

cv::Mat to_gray8(const cv::Mat& image) {
  if (image.depth() == CV_8U) return image;
  cv::Mat out;
  image.convertTo(out, CV_8U, 1.0 / 257.0);
  return out;
}

}  // namespace damsph::lab
