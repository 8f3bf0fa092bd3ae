#include "lab/front_extraction.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace damsph::lab {

FrontExtractor::FrontExtractor(const Calibration& calib, const cv::Mat& visible, const FrontSettings& settings)
    : calib_(calib), settings_(settings) {
  cv::Mat hidden;
  cv::bitwise_not(visible, hidden);
  // The frame's border counts as hidden: what runs out of the picture is not front.
  cv::rectangle(hidden, cv::Rect(0, 0, hidden.cols, hidden.rows), cv::Scalar(255), 1);
  const int m = std::max(0, settings.edge_margin);
  cv::dilate(hidden, near_hidden_, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * m + 1, 2 * m + 1)));
  const auto s = world_to_undistorted(calib, settings.breach[0], settings.breach[1]);
  seed_ = cv::Point2d(s[0], s[1]);
}

FrameFront FrontExtractor::extract(const cv::Mat& normalised) const {
  FrameFront out;
  // A median filter: it removes the noise's specks and keeps a step edge
  // where it is (a box filter would move it unless the threshold sits at
  // half the step).
  cv::Mat smooth = normalised;
  if (settings_.smooth > 1) cv::medianBlur(normalised, smooth, settings_.smooth | 1);
  cv::Mat binary;
  if (settings_.threshold >= 0) {
    const double t = settings_.threshold * 255.0;
    cv::threshold(smooth, binary, t, 255, cv::THRESH_BINARY);
    out.threshold = settings_.threshold;
  } else {
    out.threshold = cv::threshold(smooth, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU) / 255.0;
  }
  // The seed: the breach pixel, else the nearest wet pixel within the radius.
  const cv::Point centre(cvRound(seed_.x), cvRound(seed_.y));
  const int r = settings_.seed_radius;
  cv::Point seed(-1, -1);
  double best = 1e300;
  for (int y = std::max(0, centre.y - r); y <= std::min(binary.rows - 1, centre.y + r); ++y) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(y);
    for (int x = std::max(0, centre.x - r); x <= std::min(binary.cols - 1, centre.x + r); ++x) {
      if (!row[x]) continue;
      const double d = std::hypot(x - seed_.x, y - seed_.y);
      if (d <= r && d < best) { best = d; seed = cv::Point(x, y); }
    }
  }
  if (seed.x < 0) return out;
  // The water connected to the seed, then its outer boundary (holes filled).
  cv::Rect box;
  cv::floodFill(binary, seed, cv::Scalar(128), &box, cv::Scalar(0), cv::Scalar(0), 4);
  const cv::Rect padded = (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, binary.cols, binary.rows);
  cv::Mat component = binary(padded) == 128;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(component, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, padded.tl());
  if (contours.empty()) return out;
  std::size_t largest = 0;
  for (std::size_t k = 1; k < contours.size(); ++k)
    if (contours[k].size() > contours[largest].size()) largest = k;
  out.found = true;
  out.outline = contours[largest];
  out.wet_pixels = cv::countNonZero(component);
  // The outline runs through the centres of the edge's wet pixels; the edge
  // itself lies half a pixel further out, between them and the dry ones:
  // each point moves 0.5 px along the outward normal (the tangent from the
  // points two before and two after, the side from the loop's orientation).
  const std::size_t n = out.outline.size();
  double orientation = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point& a = out.outline[i];
    const cv::Point& b = out.outline[(i + 1) % n];
    orientation += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  const double side = orientation >= 0 ? 1.0 : -1.0;
  std::vector<std::array<double, 2>> world;
  world.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point& p = out.outline[i];
    const cv::Point d = out.outline[(i + 2) % n] - out.outline[(i + n - 2) % n];
    const double len = std::hypot(d.x, d.y);
    double u = p.x, v = p.y;
    if (n >= 5 && len > 0) {
      u += 0.5 * side * d.y / len;
      v -= 0.5 * side * d.x / len;
    }
    world.push_back(undistorted_to_world(calib_, u, v));
  }
  double area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = world[i];
    const auto& b = world[(i + 1) % n];
    area += a[0] * b[1] - b[0] * a[1];
  }
  out.wetted_area = std::abs(area) / 2;
  // Front pieces: the runs of the outline away from hidden pixels.
  std::vector<bool> keep(out.outline.size());
  std::size_t first_cut = out.outline.size();
  for (std::size_t i = 0; i < out.outline.size(); ++i) {
    keep[i] = near_hidden_.at<std::uint8_t>(out.outline[i]) == 0;
    if (!keep[i] && first_cut == out.outline.size()) first_cut = i;
  }
  if (first_cut == out.outline.size()) {
    out.lines.push_back(world);
    out.closed.push_back(true);
    return out;
  }
  std::vector<std::array<double, 2>> piece;
  for (std::size_t k = 1; k <= out.outline.size(); ++k) {
    const std::size_t i = (first_cut + k) % out.outline.size();
    if (keep[i]) {
      piece.push_back(world[i]);
    } else if (!piece.empty()) {
      if (piece.size() >= 2) { out.lines.push_back(piece); out.closed.push_back(false); }
      piece.clear();
    }
  }
  return out;
}

cv::Mat front_overlay(const cv::Mat& normalised, const cv::Mat& visible, const FrameFront& front, double scale) {
  // Scaled first, coloured and drawn on the small picture: the full-size
  // frame is never copied.
  cv::Mat small, hidden, colour;
  if (scale != 1.0) {
    cv::resize(normalised, small, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::resize(visible, hidden, small.size(), 0, 0, cv::INTER_NEAREST);
  } else {
    small = normalised.clone();
    hidden = visible;
  }
  cv::bitwise_not(hidden, hidden);
  small.setTo(cv::Scalar(40), hidden);
  cv::cvtColor(small, colour, cv::COLOR_GRAY2BGR);
  if (front.found) {
    std::vector<cv::Point> outline;
    outline.reserve(front.outline.size());
    // Fixed-point coordinates (4 fractional bits) keep the scaled line smooth.
    for (const cv::Point& p : front.outline) outline.emplace_back(cvRound(p.x * scale * 16), cvRound(p.y * scale * 16));
    cv::polylines(colour, std::vector<std::vector<cv::Point>>{outline}, true, cv::Scalar(0, 60, 255), 1, cv::LINE_AA, 4);
  }
  return colour;
}

}  // namespace damsph::lab
