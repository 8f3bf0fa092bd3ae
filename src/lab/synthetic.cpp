#include "lab/synthetic.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include <omp.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lab/opencv_support.hpp"
#include "post/map_envelope.hpp"

namespace damsph::lab {
namespace fs = std::filesystem;
namespace {

struct Camera {
  cv::Matx33d k;
  cv::Mat dist;
  cv::Matx33d r;  // world -> camera
  cv::Vec3d t;
};

// The disc's view: an oblique camera 1.3 m above the floor, behind and to
// the side of the breach, looking at (0.4, 0, 0); other views shift the
// target and scale the eye's offset from it.
const cv::Vec3d kDiscEye(0.25, -0.45, 1.3), kDiscTarget(0.4, 0.0, 0.0);

cv::Vec3d view_target(const SyntheticSetup& s) { return {s.view_x, s.view_y, 0.0}; }
// A floor point of the disc's view moved to the setup's view.
cv::Point3d in_view(const SyntheticSetup& s, double x, double y) {
  return {s.view_x + s.view_scale * (x - kDiscTarget[0]), s.view_y + s.view_scale * (y - kDiscTarget[1]), 0.0};
}

Camera camera_of(const SyntheticSetup& s) {
  Camera c;
  const double f = 0.95 * s.width;
  c.k = cv::Matx33d(f, 0, 0.5 * s.width + 3.2, 0, f, 0.5 * s.height - 2.7, 0, 0, 1);
  c.dist = (cv::Mat_<double>(1, 5) << -0.11, 0.035, 0.0008, -0.0006, 0.0);
  const cv::Vec3d target = view_target(s), eye = target + s.view_scale * (kDiscEye - kDiscTarget), up(1, 0, 0);
  const cv::Vec3d z = cv::normalize(target - eye);
  const cv::Vec3d x = cv::normalize(z.cross(up));
  const cv::Vec3d y = z.cross(x);
  c.r = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
  c.t = -(c.r * eye);
  return c;
}

cv::Vec3d rotation_vector(const cv::Matx33d& r) {
  cv::Vec3d v;
  cv::Rodrigues(r, v);
  return v;
}

// Normalised ray (x, y, 1) of every raw pixel (plus an offset in px).
cv::Mat rays(const Camera& c, int w, int h, double du, double dv) {
  std::vector<cv::Point2d> px;
  px.reserve(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) px.emplace_back(u + du, v + dv);
  std::vector<cv::Point2d> n;
  cv::undistortPoints(px, n, c.k, c.dist, cv::noArray(), cv::noArray(), undistort_criteria());
  return cv::Mat(n, true).reshape(2, h);
}

// Intersects the ray with the plane of a pose (r, t): plane coordinates (X, Y).
bool on_plane(const cv::Matx33d& r, const cv::Vec3d& t, const cv::Point2d& ray, double& X, double& Y) {
  const cv::Vec3d d(ray.x, ray.y, 1);
  const cv::Matx33d a(r(0, 0), r(0, 1), -d[0], r(1, 0), r(1, 1), -d[1], r(2, 0), r(2, 1), -d[2]);
  cv::Vec3d sol;
  if (!cv::solve(a, -t, sol)) return false;
  X = sol[0];
  Y = sol[1];
  return sol[2] > 0;
}

void write_image(const std::string& path, const cv::Mat& m) {
  if (!cv::imwrite(path, m)) throw std::runtime_error(path + ": cannot write the image");
}

// Light field: falls off towards the corners.
double light_at(const SyntheticSetup& s, int u, int v) {
  const double cx = 0.5 * s.width, cy = 0.5 * s.height;
  const double r2 = ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / (cx * cx + cy * cy);
  return s.light * (s.sixteen_bit ? 1.0 : 200.0 / 40000.0) * (1 - s.light_falloff * r2);
}

// A frame of the water depth(x, y) (m) under the light field, with noise;
// depths beyond the law's monotone branch as its end.
template <class Depth>
cv::Mat render(const SyntheticSetup& s, const cv::Mat& world, const Depth& depth, std::mt19937& rng) {
  std::normal_distribution<double> gauss(0, 1);
  const int type = s.sixteen_bit ? CV_16U : CV_8U;
  const double top = s.sixteen_bit ? 65535 : 255, deepest = s.law.peak_depth();
  cv::Mat out(s.height, s.width, type);
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const cv::Point2d p = world.at<cv::Point2d>(v, u);
      const double h = std::min(depth(p.x, p.y), deepest);
      double i = light_at(s, u, v) * std::exp(-s.law.attenuation(h)) * (1 + s.noise * gauss(rng));
      i = std::min(top, std::max(0.0, std::round(i)));
      if (type == CV_16U) out.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(i);
      else out.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(i);
    }
  return out;
}

// A chessboard with a white margin of one square on a grey ground, 3 x 3
// samples a pixel.
cv::Mat render_board(const SyntheticSetup& s, const Camera& c, const cv::Matx33d& r, const cv::Vec3d& t) {
  cv::Mat sum(s.height, s.width, CV_64F, cv::Scalar(0));
  const double q = s.board.square;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const cv::Mat ray = rays(c, s.width, s.height, (a - 1) / 3.0, (b - 1) / 3.0);
#pragma omp parallel for
      for (int v = 0; v < s.height; ++v)
        for (int u = 0; u < s.width; ++u) {
          double X = 0, Y = 0, value = 120;
          if (on_plane(r, t, ray.at<cv::Point2d>(v, u), X, Y)) {
            const double ix = std::floor(X / q) + 1, iy = std::floor(Y / q) + 1;  // squares -1 .. columns-1
            if (ix >= -1 && ix <= s.board.columns + 1 && iy >= -1 && iy <= s.board.rows + 1) {
              const bool square = ix >= 0 && ix <= s.board.columns && iy >= 0 && iy <= s.board.rows;
              value = square && (static_cast<long>(ix + iy) % 2 == 0) ? 25 : 230;
            }
          }
          sum.at<double>(v, u) += value / 9;
        }
    }
  cv::Mat out;
  sum.convertTo(out, CV_8U);
  return out;
}

}  // namespace

Calibration synthetic_camera(const SyntheticSetup& s) {
  const Camera c = camera_of(s);
  Calibration out;
  out.width = s.width;
  out.height = s.height;
  for (int i = 0; i < 9; ++i) out.camera_matrix[i] = c.k.val[i];
  for (int i = 0; i < 5; ++i) out.distortion[i] = c.dist.at<double>(0, i);
  // World plane z = 0 -> undistorted px: K [r1 r2 t]; its inverse maps px to m.
  const cv::Matx33d m(c.r(0, 0), c.r(0, 1), c.t[0], c.r(1, 0), c.r(1, 1), c.t[1], c.r(2, 0), c.r(2, 1), c.t[2]);
  cv::Matx33d h = (c.k * m).inv();
  h = h * (1.0 / h(2, 2));
  for (int i = 0; i < 9; ++i) out.pixel_to_world[i] = h.val[i];
  return out;
}

double synthetic_radius(const SyntheticSetup& s, double t) { return s.r0 + s.speed * t; }

double flood_depth(const Raster& depth, double x, double y) {
  const double h = interpolate_valid(depth, x, y, kMapNoData);
  return std::isnan(h) ? 0.0 : std::max(h, 0.0);
}

void view_covering(SyntheticSetup& s, const GridSpec& g) {
  s.view_x = g.x0 + 0.5 * g.nx * g.cell;
  s.view_y = g.y0 + 0.5 * g.ny * g.cell;
  std::vector<cv::Point3d> edge;
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 2; ++j)
      if (i != 1 || j != 1) edge.emplace_back(g.x0 + 0.5 * i * g.nx * g.cell, g.y0 + 0.5 * j * g.ny * g.cell, 0.0);
  const double margin = 0.03 * s.width;
  auto fits = [&](double scale) {
    s.view_scale = scale;
    const Camera c = camera_of(s);
    for (const cv::Point3d& p : edge)
      if ((c.r * cv::Vec3d(p.x, p.y, p.z) + c.t)[2] <= 0) return false;  // behind the camera
    std::vector<cv::Point2d> px;
    cv::projectPoints(edge, rotation_vector(c.r), c.t, c.k, c.dist, px);
    for (const cv::Point2d& q : px)
      if (q.x < margin || q.y < margin || q.x > s.width - 1 - margin || q.y > s.height - 1 - margin) return false;
    return true;
  };
  double lo = 1e-3, hi = 1e3;
  if (!fits(hi)) throw std::runtime_error("lab synthetic: no camera distance shows the whole map");
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    if (fits(mid)) hi = mid; else lo = mid;
  }
  s.view_scale = hi;
}

double synthetic_depth(const SyntheticSetup& s, double x, double y, double t) {
  if (x < 0) return std::abs(y) < s.wall_half_width && x > -0.08 ? s.h0 : 0;
  const double r = std::hypot(x, y), big_r = synthetic_radius(s, t);
  if (r >= big_r) return 0;
  const double q = r / big_r;
  return s.h_edge + (s.h0 - s.h_edge) * (1 - q * q);
}

namespace {

// The text files of the scene: ground points, masks, the truth (the camera
// as a calibration file, and the disc or the maps of the frames). Returns
// the number of files.
int write_scene_files(const std::string& folder, const SyntheticSetup& s, const Camera& c, const Calibration& truth,
                      const SyntheticFlood* flood) {
  int files = 0;
  // Ground points: a grid of marks on the floor, projected with the lens.
  {
    std::ofstream g(fs::path(folder) / "ground_points.txt");
    g << "# u v (raw px)  x y (m): marks on the floor\n";
    std::vector<cv::Point3d> marks;
    for (double x : {0.1, 0.45, 0.8})
      for (double y : {-0.35, 0.0, 0.35}) marks.push_back(in_view(s, x, y));
    std::vector<cv::Point2d> px;
    cv::projectPoints(marks, rotation_vector(c.r), c.t, c.k, c.dist, px);
    for (std::size_t i = 0; i < marks.size(); ++i)
      g << cv::format("%.4f %.4f %.4f %.4f\n", px[i].x, px[i].y, marks[i].x, marks[i].y);
    ++files;
  }
  {
    std::ofstream m(fs::path(folder) / "masks.txt");
    if (flood) {
      m << "# none: the depth maps of a simulation have no wall to hide\n";
    } else {
      m << "# the reservoir's wall and gate (x < 0), in metres on the floor\n";
      m << cv::format("world %.3f %.3f  0 %.3f  0 %.3f  %.3f %.3f\n", -0.1, -s.wall_half_width - 0.05,
                      -s.wall_half_width - 0.05, s.wall_half_width + 0.05, -0.1, s.wall_half_width + 0.05);
    }
    ++files;
  }
  {
    // The truth: the camera as a calibration file, and the disc.
    write_calibration((fs::path(folder) / "truth_calibration.yaml").string(), truth);
    std::ofstream disc(fs::path(folder) / "truth.txt");
    if (flood) {
      disc << "# the frames rendered from depth maps: frame k, the map it shows\n";
      for (std::size_t k = 0; k < flood->depth.size(); ++k)
        disc << "frame " << k << " " << (k < flood->sources.size() ? flood->sources[k] : std::string("?")) << "\n";
    } else disc << cv::format("# the synthetic disc: R(t) = r0 + speed t; h = h_edge + (h0 - h_edge)(1 - (r/R)^2)\n"
                       "fps %.6g\nr0 %.6g\nspeed %.6g\nh0 %.6g\nh_edge %.6g\nnoise %.6g\n",
                       s.fps, s.r0, s.speed, s.h0, s.h_edge, s.noise);
    files += 2;
  }
  return files;
}

}  // namespace

int write_synthetic(const std::string& folder, const SyntheticSetup& s, const SyntheticFlood* flood) {
  const Camera c = camera_of(s);
  const Calibration truth = synthetic_camera(s);
  fs::create_directories(fs::path(folder) / "frames");
  int files = 0;
  std::mt19937 rng(s.seed);
  // Chessboards: tilted poses 0.75 .. 0.95 m in front of the camera, their
  // centres on a 3 x 3 pattern over the field of view, so that the corners
  // of the image (where the distortion is largest) are seen too.
  if (s.boards > 0) fs::create_directories(fs::path(folder) / "chessboard");
  const double fx = c.k(0, 0);
  for (int k = 0; k < s.boards; ++k) {
    const double ax = 0.3 * std::sin(1.3 * k), ay = 0.3 * std::cos(0.9 * k + 0.4), az = 0.2 * std::sin(0.7 * k);
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(ax, ay, az), r);
    const double w = s.board.columns * s.board.square, hgt = s.board.rows * s.board.square;
    const double dist = std::max(w, hgt) * fx / (0.5 * s.width) * (1 + 0.08 * std::sin(1.1 * k));
    const double reach_x = 0.5 * s.width / fx * dist - 0.72 * w, reach_y = 0.5 * s.height / fx * dist - 0.8 * hgt;
    const cv::Vec3d centre((k % 3 - 1) * std::max(0.0, reach_x), ((k / 3) % 3 - 1) * std::max(0.0, reach_y), dist);
    const cv::Vec3d t = centre - r * cv::Vec3d(0.5 * (w - s.board.square), 0.5 * (hgt - s.board.square), 0);
    write_image((fs::path(folder) / "chessboard" / cv::format("board_%02d.png", k)).string(), render_board(s, c, r, t));
    ++files;
  }
  files += write_scene_files(folder, s, c, truth, flood);
  // World (x, y) of every raw pixel centre.
  const cv::Mat ray = rays(c, s.width, s.height, 0, 0);
  cv::Mat world(s.height, s.width, CV_64FC2);
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      double X = 0, Y = 0;
      on_plane(c.r, c.t, ray.at<cv::Point2d>(v, u), X, Y);
      world.at<cv::Point2d>(v, u) = cv::Point2d(X, Y);
    }
  const std::string ext = s.sixteen_bit ? ".tif" : ".png";
  if (!cv::imwrite((fs::path(folder) / ("background" + ext)).string(),
                   render(s, world, [](double, double) { return 0.0; }, rng),
                   {cv::IMWRITE_TIFF_COMPRESSION, 1}))
    throw std::runtime_error((fs::path(folder) / ("background" + ext)).string() + ": cannot write the image");
  ++files;
  // Uniform layers of known depth, to calibrate the Lambert-Beer law from.
  fs::create_directories(fs::path(folder) / "known");
  for (double h : {0.005, 0.01, 0.02, 0.03}) {
    const std::string path = (fs::path(folder) / "known" / cv::format("depth_%.3f", h)).string() + ext;
    if (!cv::imwrite(path, render(s, world, [h](double, double) { return h; }, rng), {cv::IMWRITE_TIFF_COMPRESSION, 1}))
      throw std::runtime_error(path + ": cannot write the image");
    ++files;
  }
  bool failed = false;
  const int frames = flood ? static_cast<int>(flood->depth.size()) : s.frames;
#pragma omp parallel for schedule(dynamic) reduction(|| : failed)
  for (int n = 0; n < frames; ++n) {
    std::mt19937 frame_rng(s.seed * 7919u + static_cast<unsigned>(n) + 1u);
    const double t = n / s.fps;
    const cv::Mat f = flood ? render(s, world, [&](double x, double y) { return flood_depth(flood->depth[n], x, y); },
                                     frame_rng)
                            : render(s, world, [&](double x, double y) { return synthetic_depth(s, x, y, t); },
                                     frame_rng);
    // Uncompressed TIFF, as lab cameras write them (OpenCV's default, LZW, decodes 7 times slower).
    failed = failed || !cv::imwrite((fs::path(folder) / "frames" / cv::format("frame_%05d", n)).string() + ext, f,
                                    {cv::IMWRITE_TIFF_COMPRESSION, 1});
  }
  if (failed) throw std::runtime_error((fs::path(folder) / "frames").string() + ": cannot write the frames");
  return files + frames;
}

}  // namespace damsph::lab
