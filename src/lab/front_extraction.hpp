// The wave front of one normalised, undistorted frame (frame_normalisation.hpp):
// smooth (median filter), binarise (Otsu's threshold, or a given one), keep the
// water connected to the breach, fill its holes (its outer boundary only is
// traced), trace the edge, and map it to metres through the calibration's
// homography. Edge pieces along hidden pixels (masks, outside the frame) are
// not front: the polyline is cut there.
#pragma once

#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "lab/calibration.hpp"
#include "lab/fronts.hpp"

namespace damsph::lab {

struct FrameFront : FrontLines {
  std::vector<cv::Point> outline;  // undistorted px: the whole outer boundary
};

class FrontExtractor {
 public:
  FrontExtractor(const Calibration& calib, const cv::Mat& visible, const FrontSettings& settings);
  FrameFront extract(const cv::Mat& normalised) const;
  /// The breach in undistorted pixels.
  cv::Point2d seed() const { return seed_; }

 private:
  Calibration calib_;
  FrontSettings settings_;
  cv::Mat near_hidden_;  // 255 within edge_margin of a hidden pixel
  cv::Point2d seed_;
};

/// An 8-bit colour picture of the normalised frame with the hidden pixels
/// darkened and the front drawn, scaled by `scale`.
cv::Mat front_overlay(const cv::Mat& normalised, const cv::Mat& visible, const FrameFront& front, double scale);

}  // namespace damsph::lab
