#include "lab/frame_normalisation.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "lab/opencv_support.hpp"

namespace damsph::lab {
namespace {

std::string size_text(int w, int h) { return std::to_string(w) + " x " + std::to_string(h) + " px"; }

}  // namespace

cv::Mat visible_region(const Calibration& calib, const std::vector<MaskPolygon>& masks, const std::string& masks_name) {
  cv::Mat visible(calib.height, calib.width, CV_8U, cv::Scalar(255));
  const cv::Matx33d k(calib.camera_matrix.data());
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(calib.distortion.data()));
  for (const MaskPolygon& m : masks) {
    std::vector<cv::Point2d> raw;
    for (const auto& p : m.points) {
      if (m.world) {
        const auto r = world_to_raw_pixel(calib, p[0], p[1]);
        raw.emplace_back(r[0], r[1]);
      } else {
        raw.emplace_back(p[0], p[1]);
      }
      const cv::Point2d& r = raw.back();
      if (r.x < -0.5 || r.y < -0.5 || r.x > calib.width - 0.5 || r.y > calib.height - 0.5)
        throw std::runtime_error(masks_name + ":" + std::to_string(m.line) + ": vertex (" + std::to_string(p[0]) +
                                 ", " + std::to_string(p[1]) + ")" + (m.world ? " (world) at pixel (" +
                                 std::to_string(r.x) + ", " + std::to_string(r.y) + ")" : "") +
                                 " lies outside the " + size_text(calib.width, calib.height) + " image");
    }
    // Undistort the vertices, densified so that straight world edges stay
    // straight and distorted ones follow the lens.
    std::vector<cv::Point2d> dense;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const cv::Point2d a = raw[i], b = raw[(i + 1) % raw.size()];
      const int steps = std::max(1, static_cast<int>(cv::norm(b - a) / 8));
      for (int s = 0; s < steps; ++s) dense.push_back(a + (b - a) * (static_cast<double>(s) / steps));
    }
    std::vector<cv::Point2d> und;
    cv::undistortPoints(dense, und, k, dist, cv::noArray(), k, undistort_criteria());
    std::vector<cv::Point> poly;
    for (const auto& p : und) poly.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::fillPoly(visible, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(0), cv::LINE_8);
  }
  return visible;
}

FrameNormaliser::FrameNormaliser(const Calibration& calib, const cv::Mat& background,
                                 const std::string& background_name, const std::vector<MaskPolygon>& masks,
                                 const std::string& masks_name) {
  if (background.cols != calib.width || background.rows != calib.height)
    throw std::runtime_error(background_name + ": background of " + size_text(background.cols, background.rows) +
                             "; the calibration is for " + size_text(calib.width, calib.height));
  background_depth_ = background.depth();
  cv::Mat bg;
  background.convertTo(bg, CV_32F);
  inverse_background_.create(bg.size(), CV_32F);
  for (int y = 0; y < bg.rows; ++y) {
    const float* b = bg.ptr<float>(y);
    float* o = inverse_background_.ptr<float>(y);
    for (int x = 0; x < bg.cols; ++x) o[x] = b[x] > 0 ? 1.0f / b[x] : 0.0f;
  }
  const cv::Matx33d k(calib.camera_matrix.data());
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(calib.distortion.data()));
  cv::initUndistortRectifyMap(k, dist, cv::noArray(), k, bg.size(), CV_16SC2, map1_, map2_);
  visible_ = visible_region(calib, masks, masks_name);
  // Pixels the undistortion takes from outside the frame are hidden too.
  cv::Mat inside(bg.size(), CV_8U, cv::Scalar(255)), inside_u;
  cv::remap(inside, inside_u, map1_, map2_, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::bitwise_and(visible_, inside_u, visible_);
}

cv::Mat FrameNormaliser::normalise(const cv::Mat& frame, const std::string& frame_name) const {
  if (frame.size() != inverse_background_.size())
    throw std::runtime_error(frame_name + ": frame of " + size_text(frame.cols, frame.rows) +
                             "; the background is " + size_text(inverse_background_.cols, inverse_background_.rows));
  if (frame.depth() != background_depth_)
    throw std::runtime_error(frame_name + ": frame of " + (frame.depth() == CV_16U ? "16" : "8") +
                             " bits; the background has " + (background_depth_ == CV_16U ? "16" : "8"));
  // n = 255 (1 - frame / background), rounded and clamped to 0..255, in
  // OpenCV's vectorised passes (three of them beat one scalar loop).
  cv::Mat ratio, n;
  frame.convertTo(ratio, CV_32F);
  cv::multiply(ratio, inverse_background_, ratio);
  ratio.convertTo(n, CV_8U, -255.0, 255.0);
  cv::Mat u;
  cv::remap(n, u, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::bitwise_and(u, visible_, u);
  return u;
}

}  // namespace damsph::lab
