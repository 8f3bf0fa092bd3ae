// The laboratory pipeline (src/lab) against synthetic frames of known truth
// (lab/synthetic.hpp): a pinhole camera with known intrinsics, distortion
// and an oblique pose, chessboards from several poses, an analytic
// spreading disc rendered through Lambert-Beer under an uneven light field
// with noise. Nothing here is a committed image: the tests render them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli_support.hpp"
#include "post_support.hpp"
#include "lab/calibration.hpp"
#include "lab/depth_map.hpp"
#include "lab/fronts.hpp"
#include "lab/lambert_beer.hpp"
#include "lab/synthetic.hpp"

namespace fs = std::filesystem;
using namespace damsph;
using namespace damsph::lab;
using testing_support::fresh_directory;
using testing_support::run_damsph;
using testing_support::write_text;

namespace {

SyntheticSetup small_setup() {
  SyntheticSetup s;
  s.width = 480;
  s.height = 360;
  s.frames = 8;
  s.boards = 12;
  s.board = {9, 6, 0.04};
  return s;
}

// The synthetic data set and its calibration, made once per test process.
struct LabData {
  SyntheticSetup setup = small_setup();
  std::string dir, calib;
  Calibration calibration;
};

const LabData& lab_data() {
  static LabData d = [] {
    LabData x;
    x.dir = fresh_directory("lab");
    write_synthetic(x.dir, x.setup);
    std::vector<std::string> boards;
    for (const auto& e : fs::directory_iterator(fs::path(x.dir) / "chessboard")) boards.push_back(e.path().string());
    std::sort(boards.begin(), boards.end());
    x.calibration = calibrate_intrinsics(boards, x.setup.board);
    fit_ground_plane(x.calibration, read_ground_points(x.dir + "/ground_points.txt"));
    x.calib = x.dir + "/calib.yaml";
    write_calibration(x.calib, x.calibration);
    return x;
  }();
  return d;
}

double px_distance(const Calibration& truth, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  const auto pa = world_to_undistorted(truth, a[0], a[1]), pb = world_to_undistorted(truth, b[0], b[1]);
  return std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
}

}  // namespace

TEST(LabLambertBeer, RootRoundTripsOnTheMonotoneBranch) {
  const LambertBeer law;  // the thesis' defaults
  EXPECT_NEAR(law.peak_depth(), std::exp(-(law.a + law.b) / law.a) * 0.01, 1e-15);
  for (double h = 0.0002; h < law.peak_depth(); h *= 1.3) {
    DepthStatus st{};
    EXPECT_NEAR(law.depth(law.attenuation(h), &st), h, 1e-9 * law.peak_depth()) << h;
    EXPECT_EQ(st, DepthStatus::ok);
  }
  DepthStatus st{};
  EXPECT_EQ(law.depth(-0.1, &st), 0.0);
  EXPECT_EQ(st, DepthStatus::dry);
  EXPECT_EQ(law.depth(10.0, &st), law.peak_depth());
  EXPECT_EQ(st, DepthStatus::saturated);
  // a and b back from exact samples.
  std::vector<DepthSample> samples;
  for (double h : {0.005, 0.01, 0.02, 0.03}) samples.push_back({h, law.attenuation(h)});
  LambertBeer start;
  start.a = 0;
  start.b = 1;
  const LambertBeer fit = fit_lambert_beer(samples, start);
  EXPECT_NEAR(fit.a, law.a, 1e-12);
  EXPECT_NEAR(fit.b, law.b, 1e-12);
  LambertBeer bad;
  bad.a = 0.1;
  EXPECT_THROW(bad.check(), std::invalid_argument);
}

TEST(LabCalibration, RecoversTheCameraFromChessboardsAndGroundPoints) {
  const LabData& d = lab_data();
  const Calibration truth = synthetic_camera(d.setup);
  const Calibration& c = d.calibration;
  std::printf("reprojection error %.4f px over %d views; fx %.3f (true %.3f), cx %.3f (true %.3f), k1 %.5f (true %.5f); "
              "ground %.3f mm RMS\n",
              c.reprojection_rms, c.views, c.camera_matrix[0], truth.camera_matrix[0], c.camera_matrix[2],
              truth.camera_matrix[2], c.distortion[0], truth.distortion[0], 1000 * c.ground_rms);
  EXPECT_LT(c.reprojection_rms, 0.5);
  EXPECT_GE(c.views, 8);
  EXPECT_NEAR(c.camera_matrix[0], truth.camera_matrix[0], 0.01 * truth.camera_matrix[0]);
  EXPECT_NEAR(c.camera_matrix[4], truth.camera_matrix[4], 0.01 * truth.camera_matrix[4]);
  // Pixel -> world through the recovered calibration, against the truth,
  // over the floor the camera sees: well under a pixel (about 3 mm here).
  double worst = 0;
  for (int v = 20; v < d.setup.height; v += 40)
    for (int u = 20; u < d.setup.width; u += 40) {
      const auto a = raw_pixel_to_world(c, u, v), b = raw_pixel_to_world(truth, u, v);
      worst = std::max(worst, px_distance(truth, a, b));
    }
  std::printf("pixel -> world: worst %.3f px against the truth\n", worst);
  EXPECT_LT(worst, 0.5);
  // The file round trip.
  const Calibration r = read_calibration(d.calib);
  EXPECT_EQ(r.width, c.width);
  EXPECT_EQ(r.camera_matrix, c.camera_matrix);
  EXPECT_EQ(r.pixel_to_world, c.pixel_to_world);
}

// Fronts of 16-bit TIFF frames against the true disc edge: every front
// point within 2 px of it (the points near the mask are cut by the
// extraction, edge_margin); the wetted area within the edge's pixel ring.
TEST(LabFronts, RecoverTheDiscEdgeWithinTwoPixels) {
  const LabData& d = lab_data();
  const Calibration truth = synthetic_camera(d.setup);
  FrontsOptions o;
  o.frames = d.dir + "/frames";
  o.calibration = d.calib;
  o.background = d.dir + "/background.tif";
  o.masks = d.dir + "/masks.txt";
  o.threads = 2;
  const FrontsRun run = run_fronts(o);
  ASSERT_EQ(run.fronts.size(), static_cast<std::size_t>(d.setup.frames));
  double worst = 0, sum = 0;
  std::size_t points = 0;
  for (const FrontLines& f : run.fronts) {
    ASSERT_TRUE(f.found) << f.frame;
    const double t = f.frame / d.setup.fps, radius = synthetic_radius(d.setup, t);
    for (const auto& line : f.lines)
      for (const auto& p : line) {
        const double r = std::hypot(p[0], p[1]);
        const std::array<double, 2> q{p[0] * radius / r, p[1] * radius / r};
        const double e = px_distance(truth, p, q);
        worst = std::max(worst, e);
        sum += e;
        ++points;
      }
    const double area = M_PI * radius * radius / 2;
    EXPECT_NEAR(f.wetted_area, area, 0.08 * area) << "frame " << f.frame;
  }
  std::printf("front: %zu points, mean %.3f px, worst %.3f px from the true edge\n", points, sum / static_cast<double>(points), worst);
  ASSERT_GT(points, 100u);
  EXPECT_LT(worst, 2.0);
}

TEST(LabFronts, ReadEightBitFramesAndAGivenThreshold) {
  const std::string dir = fresh_directory("lab8");
  SyntheticSetup s = small_setup();
  s.sixteen_bit = false;
  s.boards = 0;
  s.frames = 3;
  s.noise = 0.01;
  write_synthetic(dir, s);
  Calibration truth = synthetic_camera(s);
  write_calibration(dir + "/truth_calib.yaml", truth);
  FrontsOptions o;
  o.frames = dir + "/frames";
  o.calibration = dir + "/truth_calib.yaml";
  o.background = dir + "/background.png";
  o.masks = dir + "/masks.txt";
  o.settings.threshold = 0.12;
  const FrontsRun run = run_fronts(o);
  ASSERT_EQ(run.fronts.size(), 3u);
  for (const FrontLines& f : run.fronts) {
    ASSERT_TRUE(f.found);
    const double radius = synthetic_radius(s, f.frame / s.fps);
    for (const auto& line : f.lines)
      for (const auto& p : line) {
        const double r = std::hypot(p[0], p[1]);
        EXPECT_LT(px_distance(truth, p, {p[0] * radius / r, p[1] * radius / r}), 2.0);
      }
  }
}

// Depths against the true disc, away from its edge (2 cells) and the mask:
// the bound is derived from the noise: I and I0 each carry relative noise
// sigma, so A = -ln(I/I0) carries sqrt(2) sigma and h carries
// sqrt(2) sigma / A'(h); bilinear sampling only lowers it. Every cell within
// 5 of those standard deviations plus 0.3 mm (calibration, sampling).
TEST(LabDepth, RecoversTheDiscDepthWithinTheNoiseBound) {
  const LabData& d = lab_data();
  DepthMapOptions o;
  o.frames = d.dir + "/frames";
  o.calibration = d.calib;
  o.background = d.dir + "/background.tif";
  o.masks = d.dir + "/masks.txt";
  o.grid = GridSpec::covering(-0.1, -0.4, 0.5, 0.4, 0.005);
  o.threads = 2;
  double worst_ratio = 0, sum2 = 0;
  std::size_t cells = 0;
  const LambertBeer& law = o.law;
  const double sigma_a = std::sqrt(2.0) * d.setup.noise;
  run_depth_maps(o, [&](const DepthMapFrame& f) {
    const double t = f.frame / d.setup.fps, radius = synthetic_radius(d.setup, t);
    for (int iy = 0; iy < o.grid.ny; ++iy)
      for (int ix = 0; ix < o.grid.nx; ++ix) {
        const double x = o.grid.centre_x(ix), y = o.grid.centre_y(iy);
        const double h = f.depth.at(ix, iy);
        if (h == o.nodata) continue;
        const double r = std::hypot(x, y);
        if (x < 0.01 || std::abs(r - radius) < 2 * o.grid.cell) continue;
        const double truth = synthetic_depth(d.setup, x, y, t);
        const double hu = std::max(truth, 0.0005) / law.unit;
        const double slope = law.factor * (law.a * std::log(hu) + law.b + law.a) / law.unit;  // dA/dh, 1/m
        const double sigma_h = sigma_a / slope;
        const double err = std::abs(h - truth);
        worst_ratio = std::max(worst_ratio, (err - 0.0003) / sigma_h);
        sum2 += err * err;
        ++cells;
        EXPECT_LE(err, 5 * sigma_h + 0.0003) << "frame " << f.frame << " at " << x << ", " << y << " true " << truth;
      }
  });
  std::printf("depth: %zu cells, RMS error %.3f mm (sigma of the noise at 3 cm depth: %.3f mm)\n", cells,
              1000 * std::sqrt(sum2 / static_cast<double>(cells)),
              1000 * sigma_a / (law.factor * (law.a * std::log(3.0) + law.b + law.a) / law.unit));
  EXPECT_GT(cells, 1000u);
}

TEST(LabInput, BadFilesNameTheFileAndLine) {
  const LabData& d = lab_data();
  const std::string dir = fresh_directory("lab-bad");
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string three = write_text(dir + "/three.txt", "1 2 0 0\n3 4 1 0\n# c\n5 6 0 1\n");
  EXPECT_NE(message([&] { read_ground_points(three); }).find("three.txt: 3 ground points"), std::string::npos);
  const std::string bad = write_text(dir + "/bad.txt", "1 2 0 0\n3 4 x 0\n");
  EXPECT_NE(message([&] { read_ground_points(bad); }).find("bad.txt:2:"), std::string::npos);
  const std::string masks = write_text(dir + "/masks.txt", "# walls\npixel 10 10 50 10 50 50\npixel 10 10 5000 10 50 50\n");
  FrontsOptions o;
  o.frames = d.dir + "/frames";
  o.calibration = d.calib;
  o.background = d.dir + "/background.tif";
  o.masks = masks;
  EXPECT_NE(message([&] { run_fronts(o); }).find("masks.txt:3: vertex (5000"), std::string::npos);
  // A frame of another size.
  fs::create_directories(dir + "/frames");
  fs::copy(d.dir + "/frames/frame_00000.tif", dir + "/frames/frame_00000.tif");
  cv::imwrite(dir + "/frames/frame_00001.tif", cv::Mat(100, 100, CV_16U, cv::Scalar(1000)));
  o.frames = dir + "/frames";
  o.masks.clear();
  const std::string m = message([&] { run_fronts(o); });
  EXPECT_NE(m.find("frame_00001.tif: frame of 100 x 100 px"), std::string::npos) << m;
  o.calibration = dir + "/missing.yaml";
  EXPECT_NE(message([&] { run_fronts(o); }).find("missing.yaml: no such calibration file"), std::string::npos);
}

TEST(LabCli, CommandsRunAndFailWithAClearMessage) {
  const LabData& d = lab_data();
  const std::string out = fresh_directory("lab-cli");
  auto r = run_damsph("lab fronts " + d.dir + "/frames -c " + d.calib + " --background " + d.dir +
                      "/background.tif --masks " + d.dir + "/masks.txt --every 3 -q -o " + out + "/fronts");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames/s"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/fronts/fronts.csv"));
  EXPECT_TRUE(fs::exists(out + "/fronts/overlays/front_00003.png"));
  // damsph front reads the fronts as experimental ones.
  r = run_damsph("lab depth " + d.dir + "/frames -c " + d.calib + " --background " + d.dir +
                 "/background.tif --grid 0,-0.3,0.4,0.3,0.01 --every 4 --geotiff -q -o " + out + "/depth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/depth/instants/depth_0004.csv"));
  EXPECT_TRUE(fs::exists(out + "/depth/instants/depth_0004.tif"));
  EXPECT_TRUE(fs::exists(out + "/depth/envelope.tif"));
  r = run_damsph("lab calibrate " + d.dir + "/chessboard --ground-points " + out + "/none.txt --square 0.04 -o " + out +
                 "/c.yaml");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("none.txt: cannot open"), std::string::npos) << r.output;
  r = run_damsph("lab fronts " + out + "/nothing -c " + d.calib + " --background-frame 0 -o " + out + "/f2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("nothing: no such frames folder"), std::string::npos) << r.output;
}

// A video file (MJPG in AVI, 8 bit) instead of a folder, the background
// taken from its first frame (dry: the frames are rendered with water, so
// frame 0 of a separate dry video is used here as the background image).
TEST(LabFronts, ReadAVideoFile) {
  const std::string dir = fresh_directory("lab-video");
  SyntheticSetup s = small_setup();
  s.sixteen_bit = false;
  s.boards = 0;
  s.frames = 4;
  write_synthetic(dir, s);
  cv::VideoWriter video(dir + "/frames.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), s.fps,
                        cv::Size(s.width, s.height), false);
  if (!video.isOpened()) GTEST_SKIP() << "this OpenCV writes no MJPG video";
  for (int n = 0; n < s.frames; ++n) video.write(cv::imread(dir + cv::format("/frames/frame_%05d.png", n), cv::IMREAD_GRAYSCALE));
  video.release();
  const Calibration truth = synthetic_camera(s);
  write_calibration(dir + "/truth_calib.yaml", truth);
  FrontsOptions o;
  o.frames = dir + "/frames.avi";
  o.calibration = dir + "/truth_calib.yaml";
  o.background = dir + "/background.png";
  o.masks = dir + "/masks.txt";
  const FrontsRun run = run_fronts(o);
  ASSERT_EQ(run.fronts.size(), 4u);
  for (const FrontLines& f : run.fronts) {
    ASSERT_TRUE(f.found);
    const double radius = synthetic_radius(s, f.frame / s.fps);
    const double area = M_PI * radius * radius / 2;
    EXPECT_NEAR(f.wetted_area, area, 0.1 * area) << f.frame;  // JPEG's loss: a looser bound
  }
}

// OpenCV stays in src/lab: no other source names its headers, and the lab
// headers that other layers include are free of them.
TEST(LabLayer, OpenCvStaysInSrcLab) {
  const fs::path src = fs::path(DAMSPH_SOURCE_DIR) / "src";
  std::set<std::string> included;  // lab headers included from outside src/lab
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string text = testing_support::read_text(e.path().string());
    const bool in_lab = e.path().parent_path().filename() == "lab";
    if (!in_lab) {
      EXPECT_EQ(text.find("opencv2/"), std::string::npos) << e.path();
      for (std::size_t at = text.find("#include \"lab/"); at != std::string::npos; at = text.find("#include \"lab/", at + 1))
        included.insert(text.substr(at + 10, text.find('"', at + 10) - at - 10));
    }
  }
  EXPECT_FALSE(included.empty());
  for (const std::string& h : included)
    EXPECT_EQ(testing_support::read_text((src / h).string()).find("opencv2/"), std::string::npos) << h;
}

// The data rows of a damsph CSV ('#' comment lines skipped) as numbers
// (empty cells NaN), after checking its header.
std::vector<std::vector<double>> csv_rows(const std::string& path, const std::string& header) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<double>> rows;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      EXPECT_EQ(line, header) << path;
      header_seen = true;
      continue;
    }
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    if (!line.empty() && line.back() == ',') v.push_back(std::nan(""));
    rows.push_back(v);
  }
  EXPECT_TRUE(header_seen) << path;
  return rows;
}

// `damsph lab compare` against a run of a uniform 2 cm layer over the
// camera's floor: the fronts are compared by `damsph front`, the depths of
// the experiment (the disc) and the model (2 cm) per frame on the
// experiment's grid, at a point and along a line.
//
// The experiment's depth at a point is interpolated among its cells; the
// bound, 1 mm, is that of the depth test (5 sigma of the noise, 0.25 mm at
// 2-3 cm, plus 0.3 mm of calibration and sampling) plus the bilinear
// interpolation's error on the disc's parabola, h'' cell^2 / 8 =
// 2 (h0 - h_edge) / R^2 x (1 cm)^2 / 8 < 0.1 mm, rounded up. The model's
// depth of the uniform layer of 4 dp, away from its edge, is within 2 mm
// of 4 dp (the kernel's discretisation, as in the column-field tests).
TEST(LabCli, CompareAgainstARun) {
  const LabData& d = lab_data();
  const std::string out = fresh_directory("lab-compare");
  const RunDirectory dir = RunDirectory::create(out + "/run", false);
  const double dp = 0.005;
  // The first snapshot sets the front's map (the particles' extent); the
  // later ones, smaller, have a front inside it.
  for (int k = 0; k < 3; ++k)
    damsph::testing::write_run_snapshot(dir, k, 0.1 * k,
                                        k == 0 ? damsph::testing::uniform_layer(dp, 1.5 * dp, 0, -0.3, 80, 120, 4, 0, 1000, {1, 0, 0})
                                               : damsph::testing::uniform_layer(dp, 1.5 * dp, 0, -0.15, 40, 60, 4, 0, 1000, {1, 0, 0}));
  auto r = run_damsph("lab depth " + d.dir + "/frames -c " + d.calib + " --background " + d.dir +
                      "/background.tif --grid 0,-0.3,0.4,0.3,0.01 --every 4 -q -o " + out + "/depth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("lab fronts " + d.dir + "/frames -c " + d.calib + " --background " + d.dir + "/background.tif --masks " +
                 d.dir + "/masks.txt --no-overlays -q -o " + out + "/fronts");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("lab compare " + out + "/run --fronts " + out + "/fronts/fronts.csv --depth " + out +
                 "/depth --point 0.1,0 --line 0.02,0,0.35,0 --impact 0 0 --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The default folder, RUN/lab-compare, which the run's report shows.
  const std::string compare = out + "/run/lab-compare";
  EXPECT_TRUE(fs::exists(compare + "/front/front_comparison.csv")) << r.output;
  EXPECT_TRUE(fs::exists(compare + "/sectors/sectors.csv")) << r.output;

  const auto points = csv_rows(compare + "/depth_points.csv",
                               "instant,experiment time [s],model time [s],x [m],y [m],experiment depth [m],"
                               "model depth [m],experiment - model [m]");
  ASSERT_EQ(points.size(), 2u);  // frames 0 and 4
  for (const auto& v : points) {
    ASSERT_EQ(v.size(), 8u);
    EXPECT_NEAR(v[5], synthetic_depth(d.setup, 0.1, 0, v[1]), 0.001) << v[0];
    EXPECT_NEAR(v[6], 4 * dp, 0.002) << v[0];
    EXPECT_DOUBLE_EQ(v[7], v[5] - v[6]);
  }
  // Along the line: stations every 2 mm, each the mean over the band.
  const auto line = csv_rows(compare + "/depth/line_1.csv",
                             "instant,experiment time [s],model time [s],s [m],x [m],y [m],experiment depth [m],"
                             "model depth [m],experiment - model [m]");
  ASSERT_EQ(line.size(), 2 * 166u);  // 0.33 m / 0.002 m + 1 stations, two frames
  int checked = 0;
  for (const auto& v : line) {
    const double t = v[1], x = v[4], radius = synthetic_radius(d.setup, t);
    EXPECT_NEAR(v[3], x - 0.02, 1e-12);
    EXPECT_DOUBLE_EQ(v[8], v[6] - v[7]);
    // Away from the disc's edge (the band's half-width and a cell) for the
    // experiment, and from the model layer's edge (x = 0.2 m after t = 0, 0.4 m before) for the model.
    if (std::abs(x - radius) > 0.0075 + 0.01) {
      EXPECT_NEAR(v[6], synthetic_depth(d.setup, x, 0, t), 0.001) << "x " << x << ", t " << t;
      ++checked;
    }
    const double layer_end = v[2] == 0 ? 0.4 : 0.2;
    if (x < layer_end - 0.02 && x > 0.03) {
      EXPECT_NEAR(v[7], 4 * dp, 0.002) << "x " << x << ", t " << t;
    }
  }
  EXPECT_GT(checked, 250);
  // The maps: per frame, experiment - model on the experiment's grid,
  // cells dry in both left out.
  const auto summary = csv_rows(compare + "/depth/difference.csv",
                                "instant,experiment time [s],model time [s],compared cells,experiment wet cells,"
                                "model wet cells,wet in both,mean difference [m],rms difference [m],"
                                "max abs difference [m]");
  ASSERT_EQ(summary.size(), 2u);
  const auto cells = csv_rows(compare + "/depth/difference_0004.csv",
                              "x [m],y [m],experiment_depth [m],model_depth [m],experiment_minus_model [m]");
  ASSERT_EQ(cells.size(), 40u * 60u);
  std::size_t compared = 0;
  for (const auto& v : cells) {
    if (v[2] == -9999 || (v[2] <= 0.001 && v[3] <= 0.001)) {
      EXPECT_EQ(v[4], -9999) << v[0] << ", " << v[1];
      continue;
    }
    ++compared;
    EXPECT_DOUBLE_EQ(v[4], v[2] - v[3]);
    // Inside both (the disc of radius 0.196 m, the layer x < 0.2, |y| < 0.15):
    // within the sum of the two bounds above, 1 + 2 mm.
    if (std::hypot(v[0], v[1]) < 0.17 && v[0] > 0.02 && v[0] < 0.18 && std::abs(v[1]) < 0.13) {
      EXPECT_NEAR(v[4], synthetic_depth(d.setup, v[0], v[1], 4 / d.setup.fps) - 4 * dp, 0.003) << v[0] << ", " << v[1];
    }
  }
  EXPECT_EQ(static_cast<double>(compared), summary[1][3]);
  EXPECT_GT(compared, 300u);
  // The figures (scripts/plot_lab_compare.py, as damsph lab compare runs it without --no-plot).
  const std::string plot = "/usr/bin/python3 " + std::string(DAMSPH_SOURCE_DIR) + "/scripts/plot_lab_compare.py " +
                           compare + "/depth > " + out + "/plot.log 2>&1";
  ASSERT_EQ(std::system(plot.c_str()), 0) << testing_support::read_text(out + "/plot.log");
  for (const char* png : {"depth_difference.png", "difference_summary.png", "line_1.png"})
    EXPECT_TRUE(fs::exists(compare + "/depth/" + png)) << png;

  // The experiment's hazard filed with the comparison, where the report looks for it.
  r = run_damsph("hazard --experiment " + out + "/depth --no-plots -o " + compare + "/hazard");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("report " + out + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = testing_support::read_text(out + "/run/report.html");
  EXPECT_NE(page.find("Experiment against the model"), std::string::npos);
  EXPECT_NE(page.find("Hazard of the experiment"), std::string::npos);
  EXPECT_NE(page.find("Fronts: model against experiment per camera frame"), std::string::npos);
  EXPECT_NE(page.find("Depth differences, experiment - model, per frame"), std::string::npos);
  EXPECT_NE(page.find("depth_difference.png: experiment - model depth"), std::string::npos);
  EXPECT_NE(page.find("Depths along lines"), std::string::npos);
  EXPECT_NE(page.find("Depths at points"), std::string::npos);
  // Bad lines are refused with what to fix.
  r = run_damsph("lab compare " + out + "/run --depth " + out + "/depth --line 0,0,0,0 --overwrite --no-plot");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--line"), std::string::npos) << r.output;
}

// Lambert-Beer calibrated from images of known uniform depth: a and b come
// back close to the law the frames were rendered with.
TEST(LabCli, DepthCalibratedFromImagesOfKnownDepth) {
  const LabData& d = lab_data();
  const std::string out = fresh_directory("lab-known");
  std::string known;
  for (const char* h : {"0.005", "0.010", "0.020", "0.030"})
    known += std::string(" --known ") + d.dir + "/known/depth_" + h + ".tif:" + h;
  const auto r = run_damsph("lab depth " + d.dir + "/frames -c " + d.calib + " --background " + d.dir +
                            "/background.tif --grid 0,-0.3,0.4,0.3,0.01 --every 8 -q --a 0 --b 1" + known + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double a = 0, b = 0;
  const auto at = r.output.find("a = ");
  ASSERT_NE(at, std::string::npos) << r.output;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, "a = %lf, b = %lf", &a, &b), 2) << r.output;
  EXPECT_NEAR(a, LambertBeer{}.a, 0.005) << r.output;
  EXPECT_NEAR(b, LambertBeer{}.b, 0.005) << r.output;
}
