#include "lab/calibration.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "lab/opencv_support.hpp"

namespace damsph::lab {
namespace {

std::array<double, 2> apply_h(const std::array<double, 9>& h, double u, double v) {
  const double w = h[6] * u + h[7] * v + h[8];
  return {(h[0] * u + h[1] * v + h[2]) / w, (h[3] * u + h[4] * v + h[5]) / w};
}

std::array<double, 9> inverse(const std::array<double, 9>& h) {
  cv::Matx33d m(h.data());
  const cv::Matx33d inv = m.inv();
  std::array<double, 9> out{};
  for (int k = 0; k < 9; ++k) out[k] = inv.val[k];
  return out;
}

}  // namespace

Calibration calibrate_intrinsics(const std::vector<std::string>& images, const ChessboardSpec& board,
                                 std::vector<std::string>* skipped) {
  if (board.columns < 2 || board.rows < 2 || !(board.square > 0))
    throw std::runtime_error("chessboard: needs at least 2 x 2 inner corners and a square > 0");
  const cv::Size pattern(board.columns, board.rows);
  std::vector<cv::Point3f> model;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.columns; ++c)
      model.emplace_back(static_cast<float>(c * board.square), static_cast<float>(r * board.square), 0.f);
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (const std::string& path : images) {
    const cv::Mat gray = to_gray8(read_image(path));
    if (size.width == 0) size = gray.size();
    if (gray.size() != size)
      throw std::runtime_error(path + ": image of " + std::to_string(gray.cols) + " x " + std::to_string(gray.rows) +
                               " px; the first chessboard image is " + std::to_string(size.width) + " x " +
                               std::to_string(size.height));
    std::vector<cv::Point2f> corners;
    const bool found = cv::findChessboardCorners(
        gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!found) {
      if (skipped) skipped->push_back(path);
      continue;
    }
    cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    image_points.push_back(corners);
    object_points.push_back(model);
  }
  if (image_points.size() < 3)
    throw std::runtime_error("chessboard found in " + std::to_string(image_points.size()) + " of " +
                             std::to_string(images.size()) + " images; calibration needs at least 3 views");
  cv::Mat k, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const int flags = board.fit_k3 ? 0 : cv::CALIB_FIX_K3;
  const double rms = cv::calibrateCamera(object_points, image_points, size, k, dist, rvecs, tvecs, flags);
  Calibration c;
  c.width = size.width;
  c.height = size.height;
  for (int i = 0; i < 9; ++i) c.camera_matrix[i] = k.at<double>(i / 3, i % 3);
  for (int i = 0; i < 5; ++i) c.distortion[i] = dist.at<double>(0, i);
  c.reprojection_rms = rms;
  c.views = static_cast<int>(image_points.size());
  c.pixel_to_world = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return c;
}

std::vector<GroundPoint> read_ground_points(const std::string& path, int width, int height) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the ground points file");
  std::vector<GroundPoint> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::string first;
    if (!(s >> first)) continue;
    s.clear();
    s.str(line);
    GroundPoint p;
    std::string rest;
    if (!(s >> p.u >> p.v >> p.x >> p.y) || (s >> rest))
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected four numbers 'u v x y' (pixel u v, world x y in m)");
    if (width > 0 && (p.u < -0.5 || p.v < -0.5 || p.u > width - 0.5 || p.v > height - 0.5))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": pixel (" + std::to_string(p.u) + ", " +
                               std::to_string(p.v) + ") lies outside the " + std::to_string(width) + " x " +
                               std::to_string(height) + " image");
    out.push_back(p);
  }
  if (out.size() < 4)
    throw std::runtime_error(path + ": " + std::to_string(out.size()) +
                             " ground points; the plane mapping needs at least 4");
  return out;
}

void fit_ground_plane(Calibration& calib, const std::vector<GroundPoint>& points) {
  if (points.size() < 4)
    throw std::runtime_error(std::to_string(points.size()) + " ground points; the plane mapping needs at least 4");
  std::vector<cv::Point2d> raw, world;
  for (const GroundPoint& p : points) {
    raw.emplace_back(p.u, p.v);
    world.emplace_back(p.x, p.y);
  }
  const cv::Matx33d k(calib.camera_matrix.data());
  const cv::Mat dist(1, 5, CV_64F, calib.distortion.data());
  std::vector<cv::Point2d> undistorted;
  cv::undistortPoints(raw, undistorted, k, dist, cv::noArray(), k, undistort_criteria());
  const cv::Mat h = cv::findHomography(undistorted, world, 0);
  if (h.empty()) throw std::runtime_error("ground points: no plane mapping fits them (are they collinear?)");
  for (int i = 0; i < 9; ++i) calib.pixel_to_world[i] = h.at<double>(i / 3, i % 3);
  double sum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto w = apply_h(calib.pixel_to_world, undistorted[i].x, undistorted[i].y);
    sum += (w[0] - points[i].x) * (w[0] - points[i].x) + (w[1] - points[i].y) * (w[1] - points[i].y);
  }
  calib.ground_rms = std::sqrt(sum / static_cast<double>(points.size()));
  calib.ground_points = static_cast<int>(points.size());
}

void write_calibration(const std::string& path, const Calibration& c) {
  const std::string tmp = path + ".tmp.yaml";
  {
    cv::FileStorage fs(tmp, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw std::runtime_error(path + ": cannot write the calibration file");
    fs << "description" << "damsph lab calibration: camera matrix K (px), distortion k1 k2 p1 p2 k3, "
                           "homography undistorted px -> world m";
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "camera_matrix" << cv::Mat(3, 3, CV_64F, const_cast<double*>(c.camera_matrix.data()));
    fs << "distortion" << cv::Mat(1, 5, CV_64F, const_cast<double*>(c.distortion.data()));
    fs << "pixel_to_world" << cv::Mat(3, 3, CV_64F, const_cast<double*>(c.pixel_to_world.data()));
    fs << "reprojection_rms_px" << c.reprojection_rms << "views" << c.views;
    fs << "ground_rms_m" << c.ground_rms << "ground_points" << c.ground_points;
  }
  std::filesystem::rename(tmp, path);
}

Calibration read_calibration(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such calibration file");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a calibration file (" + e.err + ")");
  }
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot read the calibration file");
  Calibration c;
  auto matrix = [&](const char* key, double* out, int n) {
    cv::Mat m;
    fs[key] >> m;
    if (m.empty() || static_cast<int>(m.total()) != n)
      throw std::runtime_error(path + ": calibration file lacks '" + key + "' (" + std::to_string(n) + " numbers)");
    m.convertTo(m, CV_64F);
    for (int i = 0; i < n; ++i) out[i] = m.at<double>(i / m.cols, i % m.cols);
  };
  if (fs["image_width"].empty() || fs["image_height"].empty())
    throw std::runtime_error(path + ": calibration file lacks 'image_width' / 'image_height'");
  fs["image_width"] >> c.width;
  fs["image_height"] >> c.height;
  matrix("camera_matrix", c.camera_matrix.data(), 9);
  matrix("distortion", c.distortion.data(), 5);
  matrix("pixel_to_world", c.pixel_to_world.data(), 9);
  fs["reprojection_rms_px"] >> c.reprojection_rms;
  fs["views"] >> c.views;
  fs["ground_rms_m"] >> c.ground_rms;
  fs["ground_points"] >> c.ground_points;
  return c;
}

std::array<double, 2> undistorted_to_world(const Calibration& c, double u, double v) {
  return apply_h(c.pixel_to_world, u, v);
}

std::array<double, 2> world_to_undistorted(const Calibration& c, double x, double y) {
  return apply_h(inverse(c.pixel_to_world), x, y);
}

std::array<double, 2> raw_pixel_to_world(const Calibration& c, double u, double v) {
  const cv::Matx33d k(c.camera_matrix.data());
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(c.distortion.data()));
  std::vector<cv::Point2d> in{{u, v}}, out;
  cv::undistortPoints(in, out, k, dist, cv::noArray(), k, undistort_criteria());
  return undistorted_to_world(c, out[0].x, out[0].y);
}

std::array<double, 2> world_to_raw_pixel(const Calibration& c, double x, double y) {
  const auto p = world_to_undistorted(c, x, y);
  const double* k = c.camera_matrix.data();
  // Normalised coordinates, then the distortion model forward.
  const double xn = (p[0] - k[2]) / k[0], yn = (p[1] - k[5]) / k[4];
  std::vector<cv::Point3d> obj{{xn, yn, 1.0}};
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Matx33d(c.camera_matrix.data()),
                    cv::Mat(1, 5, CV_64F, const_cast<double*>(c.distortion.data())), img);
  return {img[0].x, img[0].y};
}

}  // namespace damsph::lab
