// Reading images with OpenCV inside src/lab (this header, like every lab
// header that names cv:: types, is included only by src/lab and the tests).
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace damsph::lab {

/// One grey image as stored: 8- or 16-bit single channel (colour images are
/// converted to grey by OpenCV's weights). std::runtime_error naming the
/// file when it is missing or not an image.
cv::Mat read_image(const std::string& path);

/// Iterations of cv::undistortPoints to 1e-10 px (its default, 5
/// iterations, leaves errors of 0.1 px near the corners of a wide lens).
cv::TermCriteria undistort_criteria();

/// An 8-bit copy (16-bit scaled by 1/257).
cv::Mat to_gray8(const cv::Mat& image);

}  // namespace damsph::lab
