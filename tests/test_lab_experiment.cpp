// The experiment as a flood map: frames rendered from a simulation's depth
// maps (`damsph lab synthetic --depth-maps`) and recovered by the lab's depth
// pipeline, and the hazard of an experiment (`damsph hazard --experiment`)
// with the front celerity as its speed, on the spreading disc whose speed
// is known. Nothing here is a committed image: the tests render them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/map_input.hpp"
#include "cli_support.hpp"
#include "post_support.hpp"
#include "io/geotiff.hpp"
#include "lab/calibration.hpp"
#include "lab/depth_map.hpp"
#include "lab/synthetic.hpp"
#include "post/hazard_classes.hpp"
#include "post/map_envelope.hpp"
#include "post/raster_file.hpp"

namespace fs = std::filesystem;
using namespace damsph;
using namespace damsph::lab;
using testing_support::fresh_directory;
using testing_support::run_damsph;
using testing_support::write_text;

namespace {

// The noise bound of LabDepth.RecoversTheDiscDepthWithinTheNoiseBound: I
// and I0 each carry relative noise sigma, so A = -ln(I/I0) carries
// sqrt(2) sigma and h carries sqrt(2) sigma / A'(h); every cell within 5 of
// those standard deviations plus 0.3 mm (calibration, sampling).
double depth_bound(const LambertBeer& law, double noise, double truth) {
  const double hu = std::max(truth, 0.0005) / law.unit;
  const double slope = law.factor * (law.a * std::log(hu) + law.b + law.a) / law.unit;  // dA/dh, 1/m
  return 5 * std::sqrt(2.0) * noise / slope + 0.0003;
}

// A simulated flood: an elliptic mound of water spreading from the breach
// side, 3 cm deep at most, with a wet/dry edge, and a corner of cells with
// no value (rendered dry).
Raster flood_map(const GridSpec& g, double scale) {
  Raster r(g);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      const double x = g.centre_x(ix), y = g.centre_y(iy);
      const double q = std::pow((x - 0.22) / (0.3 * scale), 2) + std::pow(y / (0.2 * scale), 2);
      r.at(ix, iy) = ix < 4 && iy < 4 ? kMapNoData : std::max(0.0, 0.03 * (1 - q));
    }
  return r;
}

struct Recovery {
  std::size_t cells = 0, seen = 0, total = 0;
  double rms = 0, worst_ratio = 0;  // worst error / bound
};

// lab depth on the frames of `lab` (the truth camera), against the maps.
Recovery recover(const std::string& lab, const std::vector<Raster>& truth, const SyntheticSetup& s) {
  DepthMapOptions o;
  o.frames = lab + "/frames";
  o.calibration = lab + "/truth_calibration.yaml";
  o.background = lab + "/background.tif";
  o.masks = lab + "/masks.txt";
  o.grid = truth.front().grid;
  o.threads = 2;
  Recovery r;
  double sum2 = 0;
  run_depth_maps(o, [&](const DepthMapFrame& f) {
    const Raster& t = truth.at(static_cast<std::size_t>(f.frame));
    const GridSpec& g = o.grid;
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        ++r.total;
        const double h = f.depth.at(ix, iy);
        if (h == o.nodata) continue;
        ++r.seen;
        // Away from the wet/dry edge and the empty corner: 2 cells, as the disc's test.
        bool edge = false;
        const double here = t.at(ix, iy);
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const int jx = std::clamp(ix + dx, 0, g.nx - 1), jy = std::clamp(iy + dy, 0, g.ny - 1);
            const double there = t.at(jx, jy);
            edge = edge || there == kMapNoData || (there > 0) != (here > 0);
          }
        if (edge) continue;
        const double truth_h = flood_depth(t, g.centre_x(ix), g.centre_y(iy));
        const double err = std::abs(h - truth_h), bound = depth_bound(s.law, s.noise, truth_h);
        r.worst_ratio = std::max(r.worst_ratio, err / bound);
        sum2 += err * err;
        ++r.cells;
        EXPECT_LE(err, bound) << "frame " << f.frame << " at " << g.centre_x(ix) << ", " << g.centre_y(iy);
      }
  });
  r.rms = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(r.cells, 1)));
  return r;
}

}  // namespace

// Frames rendered from depth maps as `damsph depth` writes them (its CSV
// instants, and a GeoTIFF), through Lambert-Beer, the light field, noise
// and the pinhole camera with distortion: lab depth gets the maps back
// within the noise bound of the disc's test, over a camera view that
// `lab synthetic` widened to show the whole map.
TEST(LabSyntheticFlood, RendersDepthMapsThatLabDepthRecovers) {
  const std::string dir = fresh_directory("lab-flood");
  const GridSpec g = GridSpec::covering(0.0, -0.35, 0.7, 0.35, 0.01);
  const std::vector<Raster> maps{flood_map(g, 0.7), flood_map(g, 1.0)};
  fs::create_directories(dir + "/sim/instants");
  fs::create_directories(dir + "/tif");
  for (std::size_t k = 0; k < maps.size(); ++k)
    write_raster_csv(dir + "/sim/instants/depth_000" + std::to_string(k) + ".csv", g, {{"depth", "m", &maps[k]}});
  write_geotiff(dir + "/tif/depth_0041.tif", model_geogrid(g), {{"depth [m]", maps[1].values}}, kMapNoData);
  SyntheticSetup s;
  s.width = 480;
  s.height = 360;
  auto r = run_damsph("lab synthetic --depth-maps " + dir + "/sim --boards 0 --width 480 --height 360 -o " + dir + "/lab");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 frames of 480 x 360 px from the depth maps"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/lab/frames/frame_00001.tif"));
  EXPECT_NE(testing_support::read_text(dir + "/lab/truth.txt").find("depth_0001.csv (instant 1)"), std::string::npos);
  const Recovery csv = recover(dir + "/lab", maps, s);
  std::printf("flood from CSV maps: %zu of %zu cells seen, %zu compared: RMS %.3f mm, worst %.2f of the bound\n", csv.seen,
              csv.total, csv.cells, 1000 * csv.rms, csv.worst_ratio);
  EXPECT_GT(csv.seen, csv.total * 97 / 100);  // the view covers the map (3 % margin)
  EXPECT_GT(csv.cells, 2000u);
  // The GeoTIFF: one map, frame 0.
  r = run_damsph("lab synthetic --depth-maps " + dir + "/tif/depth_0041.tif --boards 0 --width 480 --height 360 -o " +
                 dir + "/lab-tif");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Recovery tif = recover(dir + "/lab-tif", {maps[1]}, s);
  std::printf("flood from a GeoTIFF map: %zu cells compared: RMS %.3f mm, worst %.2f of the bound\n", tif.cells,
              1000 * tif.rms, tif.worst_ratio);
  EXPECT_GT(tif.cells, 1500u);
  // Bad maps name the file and line.
  write_text(dir + "/bad.csv", "x [m],y [m],depth [m]\n0.005,0.005,0.01\n0.015,0.005,oops\n");
  r = run_damsph("lab synthetic --depth-maps " + dir + "/bad.csv --boards 0 -o " + dir + "/lab-bad");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.csv:3: column 3 is 'oops', not a number"), std::string::npos) << r.output;
  write_text(dir + "/speed.csv", "x [m],y [m],speed [m/s]\n0.005,0.005,0.01\n0.015,0.005,0.02\n");
  r = run_damsph("lab synthetic --depth-maps " + dir + "/speed.csv --boards 0 -o " + dir + "/lab-bad2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("speed.csv: no map named 'depth' (it has 'speed [m/s]')"), std::string::npos) << r.output;
}

// The loop a lab would run to test its pipeline on a simulated flood: a
// run saved at the camera's rate (snapshot N at N / fps, as the thesis'
// runs), `damsph depth` of it, frames rendered from those maps, `damsph lab
// depth` of the frames, and `damsph lab compare` of that experiment against
// the same run: the differences are the pipeline's own error, within the
// noise bound above wherever the model's map is smooth on the scale of a
// cell (the layer's edge, smoothed over the kernel's 2h = 1.5 cm, is left
// out: 2 cells around any cell whose neighbours differ from it by more than 1 mm).
TEST(LabSyntheticFlood, ClosesTheLoopThroughDamsphDepthAndLabCompare) {
  const std::string dir = fresh_directory("lab-loop");
  const RunDirectory run = RunDirectory::create(dir + "/run", false);
  const double dp = 0.005, fps = 41.388;
  for (int k = 0; k < 3; ++k)
    damsph::testing::write_run_snapshot(
        run, k, k / fps, damsph::testing::uniform_layer(dp, 1.5 * dp, 0, -0.15, 36 + 8 * k, 60, 3 + k, 0, 1000, {1, 0, 0}));
  auto r = run_damsph("depth " + dir + "/run --grid 0,-0.2,0.4,0.2,0.01 --line 0,0,0.3,0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("lab synthetic --depth-maps " + dir + "/run/depth --boards 0 --width 480 --height 360 -o " + dir + "/lab");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("lab depth " + dir + "/lab/frames -c " + dir + "/lab/truth_calibration.yaml --background " + dir +
                 "/lab/background.tif --grid 0,-0.2,0.4,0.2,0.01 -q -o " + dir + "/lab/depth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("lab compare " + dir + "/run --depth " + dir + "/lab/depth --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SyntheticSetup s;
  std::size_t compared = 0;
  double worst_ratio = 0;
  for (int k = 0; k < 3; ++k) {
    const RasterFile f = read_raster_file(dir + "/run/lab-compare/depth/difference_000" + std::to_string(k) + ".csv");
    const Raster &model = f.band("model_depth"), &diff = f.band("experiment_minus_model");
    const GridSpec& g = f.grid;
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        bool edge = false;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const int jx = std::clamp(ix + dx, 0, g.nx - 1), jy = std::clamp(iy + dy, 0, g.ny - 1);
            for (int ey = -1; ey <= 1; ++ey)
              for (int ex = -1; ex <= 1; ++ex) {
                const int kx = std::clamp(jx + ex, 0, g.nx - 1), ky = std::clamp(jy + ey, 0, g.ny - 1);
                edge = edge || std::abs(model.at(kx, ky) - model.at(jx, jy)) > 0.001;
              }
          }
        if (edge || diff.at(ix, iy) == kMapNoData) continue;
        const double bound = depth_bound(s.law, s.noise, model.at(ix, iy));
        worst_ratio = std::max(worst_ratio, std::abs(diff.at(ix, iy)) / bound);
        EXPECT_LE(std::abs(diff.at(ix, iy)), bound) << "frame " << k << " at " << g.centre_x(ix) << ", " << g.centre_y(iy);
        ++compared;
      }
  }
  std::printf("loop run -> depth -> frames -> lab depth -> compare: %zu wet cells within %.2f of the bound\n", compared,
              worst_ratio);
  EXPECT_GT(compared, 600u);
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// {column: values} of a damsph CSV (no comment lines).
std::map<std::string, std::vector<std::string>> read_columns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  std::map<std::string, std::vector<std::string>> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (std::size_t k = 0; k < names.size(); ++k) out[names[k]].push_back(k < cells.size() ? cells[k] : "");
  }
  return out;
}

double num(const std::string& s) { return s.empty() ? std::nan("") : std::stod(s); }

}  // namespace

// The hazard of the synthetic experiment: the disc spreads at 1.2 m/s, so
// the front celerity from its depth maps must be 1.2 m/s (the bounds of
// PostFrontCelerity for the fitting radius used; the camera's edge, sampled
// to a fraction of a pixel, is shifted alike in every frame and leaves the
// slope alone), and the hazard maps are those of that speed
// and the depths: max speed = celerity, max u*y = celerity x max depth, the
// prototype by Froude (x sqrt(30), x 30^1.5) and its RESBA class.
TEST(LabHazard, OfTheSpreadingDiscWithItsFrontCelerity) {
  const std::string dir = fresh_directory("lab-hazard");
  SyntheticSetup s;
  s.width = 480;
  s.height = 360;
  s.frames = 8;
  s.boards = 0;
  write_synthetic(dir, s);
  const double cell = 0.005;
  auto r = run_damsph("lab depth " + dir + "/frames -c " + dir + "/truth_calibration.yaml --background " + dir +
                      "/background.tif --masks " + dir + "/masks.txt --grid -0.05,-0.35,0.4,0.35," +
                      std::to_string(cell) + " -q -o " + dir + "/depth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("hazard --experiment " + dir + "/depth --scale 30 --no-plots --point 0.15,0 --point 0.9,0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The fitting radius: the front's travel between frames, 1.2 m/s / 41.388 Hz = 2.9 cm (more than 4 cells).
  double radius = 0;
  const auto fitted = r.output.find("fitted within ");
  ASSERT_NE(fitted, std::string::npos) << r.output;
  ASSERT_EQ(std::sscanf(r.output.c_str() + fitted, "fitted within %lf", &radius), 1) << r.output;
  EXPECT_NEAR(radius, s.speed / s.fps, 0.1 * s.speed / s.fps) << r.output;
  const std::string out = dir + "/depth/hazard";
  for (const char* f : {"hazard_envelope.csv", "hazard_model.tif", "hazard_prototype.tif", "points.csv", "celerity.csv",
                        "celerity.tif"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;

  auto c = read_columns(out + "/celerity.csv");
  auto h = read_columns(out + "/hazard_envelope.csv");
  ASSERT_EQ(c["x [m]"].size(), h["x [m]"].size());
  // Bounds: those of PostFrontCelerity for this radius, every cell within
  // 0.85 cell / R (15 % here), the RMS under 3 % (its bound for 4 cells,
  // which holds a fortiori for the wider window); cells within a window of
  // the first and last fronts and of the mask left out.
  const double v = s.speed, t_last = (s.frames - 1) / s.fps, margin = radius;
  const double r_first = synthetic_radius(s, 0), r_last = synthetic_radius(s, t_last);
  double worst = 0, sum2 = 0;
  std::size_t n = 0, estimated = 0;
  for (std::size_t k = 0; k < c["x [m]"].size(); ++k) {
    const double x = num(c["x [m]"][k]), y = num(c["y [m]"][k]), rr = std::hypot(x, y);
    const double u = num(c["celerity [m/s]"][k]);
    const double max_speed = num(h["max_speed_model [m/s]"][k]), max_depth = num(h["max_depth_model [m]"][k]);
    const double max_q = num(h["max_unit_discharge_model [m2/s]"][k]);
    if (u == kMapNoData) {
      EXPECT_EQ(num(h["max_speed_prototype [m/s]"][k]), kMapNoData) << x << ", " << y;  // no class made up
      continue;
    }
    ++estimated;
    // The hazard maps are those of the celerity: the same numbers.
    EXPECT_DOUBLE_EQ(max_speed, u) << x << ", " << y;
    EXPECT_NEAR(max_q, u * max_depth, 1e-12) << x << ", " << y;
    EXPECT_NEAR(num(h["max_speed_prototype [m/s]"][k]), u * std::sqrt(30.0), 1e-9);
    const double q_prototype = num(h["max_unit_discharge_prototype [m2/s]"][k]);
    EXPECT_NEAR(q_prototype, max_q * std::pow(30.0, 1.5), 1e-9);
    EXPECT_EQ(num(h["resba_loss [%]"][k]), static_cast<int>(resba_class(q_prototype)));
    // Against the disc: away from the first and last fronts and the mask (x < 0).
    if (rr < r_first + margin || rr > r_last - margin || x < margin) continue;
    const double e = u / v - 1;
    worst = std::max(worst, std::abs(e));
    sum2 += e * e;
    ++n;
    const double deepest = synthetic_depth(s, x, y, t_last);  // the depth grows at every point
    EXPECT_NEAR(max_depth, deepest, depth_bound(s.law, s.noise, deepest)) << x << ", " << y;
  }
  std::printf("experiment celerity: %zu cells estimated, %zu against the disc's 1.2 m/s: RMS %.2f %%, worst %.2f %%\n",
              estimated, n, 100 * std::sqrt(sum2 / static_cast<double>(n)), 100 * worst);
  const double worst_bound = 0.85 * cell / radius;
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, worst_bound);
  EXPECT_LT(std::sqrt(sum2 / static_cast<double>(n)), 0.03);
  // The table: P1 at the last frame (the nearest to 0.99 s), P2 outside the camera's view.
  auto p = read_columns(out + "/points.csv");
  ASSERT_EQ(p["point"].size(), 2u);
  EXPECT_NEAR(num(p["time_model [s]"][0]), t_last, 1e-9);
  const double h1 = synthetic_depth(s, 0.15, 0, t_last);
  EXPECT_NEAR(num(p["depth_model [m]"][0]), h1, depth_bound(s.law, s.noise, h1));
  EXPECT_NEAR(num(p["speed_model [m/s]"][0]), v, worst_bound * v);
  EXPECT_EQ(p["resba"][1], "no estimate");
  // From the fronts of lab fronts instead of the depth maps: the same speed,
  // away from the mask by more: lab fronts cuts a front 2 px (--edge-margin)
  // short of a mask, here at x = 1.2 cm, and the straight segment closing
  // the cut front leaves a strip along the mask that is never wet, which
  // biases the cells within a fitting radius of it. The fronts add
  // their own position error to the grid's (LabFronts: 0.4 px mean, 1.3 px
  // worst; about 1 mm RMS and 3 mm worst at this camera's 2 to 2.5 mm per
  // pixel): the RMS position error grows from cell / sqrt(12) = 1.4 mm to
  // 1.75 mm and the bound of the RMS with it, 3 % x 1.75 / 1.4 = 3.7 %; the
  // worst from 2.5 to 5.5 mm, and its bound to 1.70 x 5.5 mm / R = 32 %.
  r = run_damsph("lab fronts " + dir + "/frames -c " + dir + "/truth_calibration.yaml --background " + dir +
                 "/background.tif --masks " + dir + "/masks.txt --no-overlays -q -o " + dir + "/fronts");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_damsph("hazard --experiment " + dir + "/depth --fronts " + dir + "/fronts/fronts.csv --no-plots -o " + dir +
                 "/hazard-fronts");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  c = read_columns(dir + "/hazard-fronts/celerity.csv");
  worst = 0;
  sum2 = 0;
  n = 0;
  for (std::size_t k = 0; k < c["x [m]"].size(); ++k) {
    const double x = num(c["x [m]"][k]), y = num(c["y [m]"][k]), rr = std::hypot(x, y);
    const double u = num(c["celerity [m/s]"][k]);
    if (u == kMapNoData || rr < r_first + margin || rr > r_last - margin || x < 0.012 + margin + cell) continue;
    worst = std::max(worst, std::abs(u / v - 1));
    sum2 += (u / v - 1) * (u / v - 1);
    ++n;
  }
  std::printf("experiment celerity from the fronts: %zu cells: RMS %.2f %%, worst %.2f %%\n", n,
              100 * std::sqrt(sum2 / static_cast<double>(n)), 100 * worst);
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, 1.70 * 0.0055 / radius);
  EXPECT_LT(std::sqrt(sum2 / static_cast<double>(n)), 0.037);
}

TEST(LabHazard, RefusesWhatAnExperimentCannotTake) {
  const std::string dir = fresh_directory("lab-hazard-bad");
  auto r = run_damsph("hazard --scale 30");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("give a run directory, or --experiment"), std::string::npos) << r.output;
  fs::create_directories(dir + "/empty");
  r = run_damsph("hazard --experiment " + dir + "/empty");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("empty: no depth_NNNN.csv or .tif maps"), std::string::npos) << r.output;
  fs::create_directories(dir + "/maps/instants");
  const GridSpec g = GridSpec::covering(0, 0, 0.1, 0.1, 0.01);
  const Raster a(g, 0.0), b(GridSpec::covering(0, 0, 0.2, 0.1, 0.01), 0.0);
  write_raster_csv(dir + "/maps/instants/depth_0000.csv", g, {{"depth", "m", &a}});
  write_raster_csv(dir + "/maps/instants/depth_0001.csv", b.grid, {{"depth", "m", &b}});
  r = run_damsph("hazard --experiment " + dir + "/maps --grid 0,0,1,1,0.1");
  EXPECT_NE(r.output.find("--grid: the experiment's maps keep the grid"), std::string::npos) << r.output;
  r = run_damsph("hazard --experiment " + dir + "/maps --no-plots");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("depth_0001.csv: a grid of 20 x 10 cells"), std::string::npos) << r.output;
}
