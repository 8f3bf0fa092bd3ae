#include "lab/fronts.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>

#include <omp.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lab/calibration.hpp"
#include "lab/frame_normalisation.hpp"
#include "lab/frame_source.hpp"
#include "lab/front_extraction.hpp"
#include "lab/opencv_support.hpp"

namespace damsph::lab {
namespace fs = std::filesystem;

FrontsRun run_fronts(const FrontsOptions& o, const std::function<void(std::size_t, std::size_t)>& progress) {
  const Calibration calib = read_calibration(o.calibration);
  FrameSource source(o.frames, o.every);
  std::string bg_name;
  const cv::Mat background = read_background(source, o.background, o.background_frame, "lab fronts", bg_name);
  const std::vector<MaskPolygon> masks = o.masks.empty() ? std::vector<MaskPolygon>{} : read_masks(o.masks);
  const FrameNormaliser normaliser(calib, background, bg_name, masks, o.masks);
  const FrontExtractor extractor(calib, normaliser.visible(), o.settings);
  // An integer reduction (1/k) takes the fast path of INTER_AREA.
  const double scale = o.overlay_scale > 0 ? o.overlay_scale : 1.0 / std::ceil(calib.width / 800.0);
  if (!o.overlay_dir.empty()) fs::create_directories(o.overlay_dir);

  FrontsRun run;
  run.width = calib.width;
  run.height = calib.height;
  std::vector<FrontLines> results;
  std::mutex results_mutex;
  std::atomic<std::size_t> done{0};
  const auto start = std::chrono::steady_clock::now();
  for_each_frame_in_parallel(source, o.threads, [&](int number, const std::string& name, const cv::Mat& frame) {
    const cv::Mat n = normaliser.normalise(frame, name);
    FrameFront f = extractor.extract(n);
    f.frame = number;
    if (!o.overlay_dir.empty()) {
      const std::string png = (fs::path(o.overlay_dir) / cv::format("front_%05d.png", number)).string();
      if (!cv::imwrite(png, front_overlay(n, normaliser.visible(), f, scale), {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw std::runtime_error(png + ": cannot write the overlay");
    }
    {
      std::lock_guard<std::mutex> lock(results_mutex);
      results.push_back(static_cast<FrontLines&&>(std::move(f)));
    }
    const std::size_t d = ++done;
    if (progress && omp_get_thread_num() == 0) progress(d, source.count());
  });
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress(done, source.count());
  std::sort(results.begin(), results.end(), [](const FrontLines& a, const FrontLines& b) { return a.frame < b.frame; });
  run.fronts = std::move(results);
  run.frames = run.fronts.size();
  return run;
}

}  // namespace damsph::lab
