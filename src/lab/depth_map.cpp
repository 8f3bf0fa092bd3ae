#include "lab/depth_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "lab/calibration.hpp"
#include "lab/frame_normalisation.hpp"
#include "lab/frame_source.hpp"
#include "lab/opencv_support.hpp"

namespace damsph::lab {
namespace {

std::string size_text(const cv::Mat& m) { return std::to_string(m.cols) + " x " + std::to_string(m.rows) + " px"; }

// I / I0 as float; NaN where the background is 0.
cv::Mat ratio(const cv::Mat& frame, const cv::Mat& background) {
  cv::Mat f, b, r;
  frame.convertTo(f, CV_32F);
  background.convertTo(b, CV_32F);
  cv::divide(f, b, r);
  return r;
}

}  // namespace

std::size_t run_depth_maps(const DepthMapOptions& o, const std::function<void(const DepthMapFrame&)>& each,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  o.law.check();
  if (!(o.grid.cell > 0) || o.grid.nx <= 0 || o.grid.ny <= 0) throw std::runtime_error("lab depth: no grid");
  const Calibration calib = read_calibration(o.calibration);
  FrameSource source(o.frames, o.every);
  std::string bg_name;
  const cv::Mat background = read_background(source, o.background, o.background_frame, "lab depth", bg_name);
  if (background.cols != calib.width || background.rows != calib.height)
    throw std::runtime_error(bg_name + ": background of " + size_text(background) + "; the calibration is for " +
                             std::to_string(calib.width) + " x " + std::to_string(calib.height) + " px");
  const cv::Mat visible =
      visible_region(calib, o.masks.empty() ? std::vector<MaskPolygon>{} : read_masks(o.masks), o.masks);
  // Each cell centre -> undistorted px (visibility) -> raw px (sampling).
  const GridSpec& g = o.grid;
  cv::Mat map_x(g.ny, g.nx, CV_32F), map_y(g.ny, g.nx, CV_32F);
  std::vector<char> shown(g.size(), 0);
  std::vector<cv::Point3d> normalised;
  const double* k = calib.camera_matrix.data();
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      const auto p = world_to_undistorted(calib, g.centre_x(ix), g.centre_y(iy));
      const int u = cvRound(p[0]), v = cvRound(p[1]);
      shown[static_cast<std::size_t>(iy) * g.nx + ix] =
          u >= 0 && v >= 0 && u < visible.cols && v < visible.rows && visible.at<std::uint8_t>(v, u) != 0;
      normalised.emplace_back((p[0] - k[2]) / k[0], (p[1] - k[5]) / k[4], 1.0);
    }
  std::vector<cv::Point2d> raw;
  cv::projectPoints(normalised, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Matx33d(k),
                    cv::Mat(1, 5, CV_64F, const_cast<double*>(calib.distortion.data())), raw);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      const cv::Point2d& r = raw[static_cast<std::size_t>(iy) * g.nx + ix];
      map_x.at<float>(iy, ix) = static_cast<float>(r.x);
      map_y.at<float>(iy, ix) = static_cast<float>(r.y);
    }

  std::map<int, DepthMapFrame> ready;  // frames done but not yet handed to `each`
  int next_frame = 0;
  std::size_t done = 0;
  std::mutex mutex;
  for_each_frame_in_parallel(source, o.threads, [&](int number, const std::string& name, const cv::Mat& frame) {
    if (frame.size() != background.size())
      throw std::runtime_error(name + ": frame of " + size_text(frame) + "; the background is " + size_text(background));
    cv::Mat r = ratio(frame, background);
    if (o.smooth > 1) cv::blur(r, r, cv::Size(o.smooth, o.smooth));
    cv::Mat cells;
    cv::remap(r, cells, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(std::nan("")));
    DepthMapFrame d;
    d.frame = number;
    d.depth = Raster(g, o.nodata);
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        const std::size_t c = static_cast<std::size_t>(iy) * g.nx + ix;
        const float q = cells.at<float>(iy, ix);
        if (!shown[c] || !std::isfinite(q)) continue;
        DepthStatus status = DepthStatus::ok;
        d.depth.values[c] = o.law.depth(q > 0 ? -std::log(static_cast<double>(q)) : 1e300, &status);
        d.saturated += status == DepthStatus::saturated;
        d.dry += status == DepthStatus::dry;
      }
    std::lock_guard<std::mutex> lock(mutex);
    ready.emplace(number, std::move(d));
    // Hand out in order: frames are numbered 0, every, 2 every, ...
    while (!ready.empty() && ready.begin()->first == next_frame) {
      each(ready.begin()->second);
      ready.erase(ready.begin());
      next_frame += std::max(1, o.every);
      ++done;
      if (progress) progress(done, source.count());
    }
  });
  return done;
}

std::vector<DepthSample> depth_samples(const std::vector<std::string>& images, const std::vector<double>& depths,
                                       const std::string& background) {
  if (images.size() != depths.size()) throw std::runtime_error("lab depth: one known depth per calibration image");
  const cv::Mat bg = read_image(background);
  std::vector<DepthSample> out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat f = read_image(images[i]);
    if (f.size() != bg.size())
      throw std::runtime_error(images[i] + ": image of " + size_text(f) + "; the background is " + size_text(bg));
    const cv::Mat r = ratio(f, bg);
    std::vector<float> a;
    a.reserve(r.total());
    for (int y = 0; y < r.rows; ++y)
      for (int x = 0; x < r.cols; ++x) {
        const float q = r.at<float>(y, x);
        if (q > 0 && std::isfinite(q)) a.push_back(-std::log(q));
      }
    if (a.empty()) throw std::runtime_error(images[i] + ": no pixel with light");
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    out.push_back({depths[i], a[a.size() / 2]});
  }
  return out;
}

}  // namespace damsph::lab
