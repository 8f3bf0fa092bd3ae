// A frame made ready for the wet/dry decision: normalised against the
// background, n = (background - frame) / background (0 dry, towards 1 where
// the dyed water absorbs the light; an uneven light field cancels), stored
// as 8 bits (n * 255, clamped to [0, 1]), undistorted to the calibration's
// camera matrix, and the masked pixels (and those the undistortion brings in
// from outside the frame) set to 0.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "lab/calibration.hpp"
#include "lab/masks.hpp"

namespace damsph::lab {

class FrameNormaliser {
 public:
  /// `background` 8- or 16-bit of the calibration's size (else
  /// std::runtime_error naming `background_name`); `masks` checked against
  /// the image (a vertex outside it: std::runtime_error naming `masks_name`
  /// and the line).
  FrameNormaliser(const Calibration& calib, const cv::Mat& background, const std::string& background_name,
                  const std::vector<MaskPolygon>& masks, const std::string& masks_name);
  /// The normalised, undistorted, masked 8-bit image of `frame` (its size
  /// checked: std::runtime_error naming `frame_name`).
  cv::Mat normalise(const cv::Mat& frame, const std::string& frame_name) const;
  /// 255 where the floor is seen (not masked, inside the frame), undistorted pixels.
  const cv::Mat& visible() const { return visible_; }

 private:
  cv::Mat inverse_background_;  // CV_32F, 1 / background (0 where the background is 0)
  int background_depth_ = CV_16U;
  cv::Mat map1_, map2_;         // undistortion maps (fixed point)
  cv::Mat visible_;             // CV_8U
};

/// The masks rasterised in undistorted pixels: 255 visible, 0 hidden.
cv::Mat visible_region(const Calibration& calib, const std::vector<MaskPolygon>& masks, const std::string& masks_name);

}  // namespace damsph::lab
