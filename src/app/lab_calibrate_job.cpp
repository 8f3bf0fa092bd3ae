// `damsph lab calibrate`: camera intrinsics and distortion from chessboard
// images, the floor's plane mapping from marked ground points, one file.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/lab_jobs.hpp"
#include "lab/calibration.hpp"
#include "lab/frame_files.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

int run(const LabCalibrateOptions& o) {
  if (fs::exists(o.output) && !o.overwrite)
    throw std::runtime_error(o.output + ": exists already (--overwrite replaces it)");
  std::vector<std::string> images;
  for (const std::string& p : o.chessboards) {
    if (fs::is_directory(p)) {
      for (const std::string& f : lab::list_frames(p)) images.push_back(f);
    } else if (fs::is_regular_file(p)) {
      images.push_back(p);
    } else {
      throw std::runtime_error(p + ": no such chessboard image or folder");
    }
  }
  std::vector<std::string> skipped;
  lab::Calibration c = lab::calibrate_intrinsics(images, {o.columns, o.rows, o.square, o.fit_k3}, &skipped);
  for (const std::string& s : skipped)
    std::cerr << fmt::format("damsph lab calibrate: warning: no {} x {} chessboard found in {}\n", o.columns, o.rows, s);
  const auto points = lab::read_ground_points(o.ground_points, c.width, c.height);
  lab::fit_ground_plane(c, points);
  if (!o.output.empty() && fs::path(o.output).has_parent_path()) fs::create_directories(fs::path(o.output).parent_path());
  lab::write_calibration(o.output, c);
  std::cout << fmt::format(
      "damsph lab calibrate: {} x {} px camera from {} chessboard views: reprojection error {:.3f} px (RMS); "
      "fx {:.2f} fy {:.2f} cx {:.2f} cy {:.2f} px, distortion k1 {:.5f} k2 {:.5f} p1 {:.5f} p2 {:.5f} k3 {:.5f}; "
      "floor plane from {} ground points: {:.2f} mm RMS -> {}\n",
      c.width, c.height, c.views, c.reprojection_rms, c.camera_matrix[0], c.camera_matrix[4], c.camera_matrix[2],
      c.camera_matrix[5], c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3], c.distortion[4],
      c.ground_points, 1000 * c.ground_rms, o.output);
  return 0;
}

}  // namespace

int lab_calibrate_job(const LabCalibrateOptions& options) {
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "damsph lab calibrate: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
