// Map files read back (post/raster_file), interpolation among cells with a
// value, the exact distance transform against brute force, and the front
// celerity (post/front_celerity) of fronts whose speed is known: a disc
// spreading at a constant speed, and one slowing down as R = k sqrt(t + t0).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "app/map_input.hpp"
#include "cli_support.hpp"
#include "io/geotiff.hpp"
#include "post/depth_comparison.hpp"
#include "post/distance_transform.hpp"
#include "post/front_celerity.hpp"
#include "post/map_envelope.hpp"
#include "post/raster_file.hpp"

namespace damsph {
namespace {

using testing_support::fresh_directory;
using testing_support::write_text;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(PostRasterFile, ReadsBackTheCsvAndGeoTiffOfTheMapJobs) {
  const std::string dir = fresh_directory("raster-file");
  const GridSpec g = GridSpec::covering(-0.3, 0.1, 0.2, 0.4, 0.01);
  Raster depth(g), speed(g);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      depth.at(ix, iy) = (ix + 3 * iy) % 7 == 0 ? kMapNoData : 0.001 * ix + 0.0001 * iy;
      speed.at(ix, iy) = 0.5 * ix - 0.25 * iy;
    }
  write_raster_csv(dir + "/depth_0003.csv", g, {{"depth", "m", &depth}, {"speed", "m/s", &speed}});
  write_geotiff(dir + "/depth_0005.tif", model_geogrid(g), {{"depth [m]", depth.values}}, kMapNoData);
  for (const std::string name : {"/depth_0003.csv", "/depth_0005.tif"}) {
    const RasterFile f = read_raster_file(dir + name);
    EXPECT_EQ(f.grid.nx, g.nx) << name;
    EXPECT_EQ(f.grid.ny, g.ny) << name;
    EXPECT_NEAR(f.grid.x0, g.x0, 1e-9) << name;
    EXPECT_NEAR(f.grid.y0, g.y0, 1e-9) << name;
    EXPECT_NEAR(f.grid.cell, g.cell, 1e-12) << name;
    const Raster& d = f.band("depth");
    for (std::size_t k = 0; k < g.size(); ++k)
      EXPECT_NEAR(d.values[k], depth.values[k], depth.values[k] == kMapNoData ? 0 : 1e-7) << name << " " << k;
  }
  EXPECT_DOUBLE_EQ(read_raster_file(dir + "/depth_0003.csv").band("speed").at(4, 2), 1.5);
  // A CSV with comments, a missing row (no value) and rows in any order.
  write_text(dir + "/small.csv", "# a comment\nx [m],y [m],depth [m]\n0.25,0.75,2\n# between\n0.75,0.25,3\n0.25,0.25,1\n");
  const RasterFile s = read_raster_file(dir + "/small.csv");
  EXPECT_EQ(s.grid.nx, 2);
  EXPECT_EQ(s.grid.ny, 2);
  EXPECT_DOUBLE_EQ(s.grid.cell, 0.5);
  EXPECT_DOUBLE_EQ(s.bands[0].at(0, 0), 1);
  EXPECT_DOUBLE_EQ(s.bands[0].at(1, 0), 3);
  EXPECT_DOUBLE_EQ(s.bands[0].at(0, 1), 2);
  EXPECT_EQ(s.bands[0].at(1, 1), kMapNoData);
  // Errors name the file and the line.
  write_text(dir + "/bad1.csv", "x [m],y [m],depth [m]\n0.25,0.25,1\n0.75,0.25,x\n");
  EXPECT_NE(error_of([&] { read_raster_file(dir + "/bad1.csv"); }).find("bad1.csv:3: column 3 is 'x'"),
            std::string::npos);
  write_text(dir + "/bad2.csv", "x [m],y [m],depth [m]\n0.25,0.25,1\n0.75,0.25,1\n1.25,0.25,1\n1.75,0.25,1\n0.6,0.25,1\n");
  EXPECT_NE(error_of([&] { read_raster_file(dir + "/bad2.csv"); }).find("bad2.csv:6: the centre (0.6, 0.25) is off the grid of 0.5 m cells"),
            std::string::npos)
      << error_of([&] { read_raster_file(dir + "/bad2.csv"); });
  write_text(dir + "/bad3.csv", "depth,x,y\n1,2,3\n");
  EXPECT_NE(error_of([&] { read_raster_file(dir + "/bad3.csv"); }).find("bad3.csv:1: the header must start"),
            std::string::npos);
  write_text(dir + "/bad4.csv", "x [m],y [m],depth [m]\n0.25,0.25,1\n0.25,0.25,2\n0.75,0.25,1\n");
  EXPECT_NE(error_of([&] { read_raster_file(dir + "/bad4.csv"); }).find("bad4.csv:3: the cell at (0.25, 0.25) is given twice"),
            std::string::npos);
  EXPECT_NE(error_of([&] { s.band("speed"); }).find("no map named 'speed' (it has 'depth [m]')"), std::string::npos);
  // A folder of instants, the CSV before the GeoTIFF of the same number.
  write_geotiff(dir + "/depth_0003.tif", model_geogrid(g), {{"depth [m]", depth.values}}, kMapNoData);
  const std::vector<MapInstantFile> maps = list_map_instants(dir);
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].number, 3);
  EXPECT_EQ(std::filesystem::path(maps[0].path).filename(), "depth_0003.csv");
  EXPECT_EQ(maps[1].number, 5);
  EXPECT_NE(error_of([&] { list_map_instants(dir + "/nowhere"); }).find("nowhere: no such folder"), std::string::npos);
}

TEST(PostRasterFile, InterpolatesAmongTheCellsThatHoldAValue) {
  GridSpec g;
  g.cell = 1;
  g.nx = 3;
  g.ny = 2;
  Raster r(g);
  for (int iy = 0; iy < 2; ++iy)
    for (int ix = 0; ix < 3; ++ix) r.at(ix, iy) = 2.0 * ix + 10.0 * iy;  // linear: reproduced exactly
  EXPECT_NEAR(interpolate_valid(r, 1.2, 0.9, kMapNoData), 2 * 0.7 + 10 * 0.4, 1e-12);
  EXPECT_NEAR(interpolate_valid(r, 0.1, 0.2, kMapNoData), 0.0, 1e-12);  // clamped at the edge's centres
  EXPECT_TRUE(std::isnan(interpolate_valid(r, 3.1, 0.5, kMapNoData)));  // off the grid
  r.at(2, 1) = kMapNoData;  // the weights of the other three renormalised
  const double fx = 0.5, fy = 0.5, w0 = (1 - fx) * (1 - fy), w1 = fx * (1 - fy), w2 = (1 - fx) * fy;
  EXPECT_NEAR(interpolate_valid(r, 2.0, 1.0, kMapNoData), (w0 * 2 + w1 * 4 + w2 * 12) / (w0 + w1 + w2), 1e-12);
  EXPECT_TRUE(std::isnan(interpolate_valid(r, 2.5, 1.5, kMapNoData)));  // on the empty centre
  // Depths compared cell by cell: cells dry in both and without an experiment value left out.
  Raster e(g, 0), m(g, 0);
  e.values = {0.01, 0.0, kMapNoData, 0.02, 0.0005, 0.03};
  m.values = {0.012, 0.004, 0.02, 0.0, 0.0002, 0.03};
  const DepthDifference d = depth_difference(e, m, 0.001);
  EXPECT_EQ(d.compared, 4u);
  EXPECT_EQ(d.wet_experiment, 3u);
  EXPECT_EQ(d.wet_model, 3u);
  EXPECT_EQ(d.wet_both, 2u);
  EXPECT_EQ(d.difference.values[2], kMapNoData);
  EXPECT_EQ(d.difference.values[4], kMapNoData);
  EXPECT_NEAR(d.difference.values[0], -0.002, 1e-15);
  EXPECT_NEAR(d.mean, (-0.002 - 0.004 + 0.02 + 0) / 4, 1e-15);
  EXPECT_NEAR(d.max_abs, 0.02, 1e-15);
}

TEST(PostDistanceTransform, IsTheExactDistanceOfBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    const int nx = 23 + trial, ny = 17;
    std::vector<char> set(static_cast<std::size_t>(nx) * ny, 0);
    for (char& c : set) c = rng() % 29 == 0;
    if (trial == 3) std::fill(set.begin(), set.end(), 0);
    const std::vector<double> d = squared_distance_to_set(set, nx, ny);
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        double best = std::numeric_limits<double>::infinity();
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            if (set[static_cast<std::size_t>(j) * nx + i]) best = std::min(best, double((i - x) * (i - x) + (j - y) * (j - y)));
        EXPECT_EQ(d[static_cast<std::size_t>(y) * nx + x], best) << trial << " " << x << " " << y;
      }
  }
}

// Wet masks of a disc of radius R(t) about (0, 0) on a 5 mm grid, at the
// camera's 41.388 frames/s, and the celerity measured from them.
struct DiscRun {
  GridSpec grid = GridSpec::covering(-0.45, -0.45, 0.45, 0.45, 0.005);
  FrontArrival arrival{grid};
  FrontCelerity celerity;
};

template <class Radius>
DiscRun disc_run(const Radius& radius, int frames) {
  DiscRun d;
  std::vector<CellState> state(d.grid.size());
  for (int n = 0; n < frames; ++n) {
    const double t = n / 41.388, r = radius(t);
    for (int iy = 0; iy < d.grid.ny; ++iy)
      for (int ix = 0; ix < d.grid.nx; ++ix)
        state[static_cast<std::size_t>(iy) * d.grid.nx + ix] =
            std::hypot(d.grid.centre_x(ix), d.grid.centre_y(iy)) < r ? CellState::wet : CellState::dry;
    d.arrival.add(t, state);
  }
  d.celerity = front_celerity(d.arrival, 4 * d.grid.cell);
  return d;
}

// The bounds. The interpolated arrival time carries the front's position
// error: the distances a and b run between cell centres, each off the
// distance to the edge by up to half a cell, and T = t0 + dt a / (a + b) is
// then off by at most (cell / 2) / c. A least-squares slope through errors
// bounded by e over a disc of radius R errs by at most
// e sum|x| / sum x^2 = e (4 R / 3 pi) / (R^2 / 4) = 1.70 e / R, so the
// celerity by at most 1.70 (cell / 2) / R = 21 % for R = 4 cells: the
// bound on every cell. The errors are rather spread evenly over
// +-cell/2 (RMS cell / sqrt(12)) and partly independent between cells;
// for independent errors the slope's relative RMS would be
// (cell / sqrt(12)) / sqrt(sum x^2) = 0.29 / sqrt(N R^2 / 4) = 2.0 % (N =
// 49 cells in the window): the RMS over all cells must stay under 3 %, and
// the mean, over thousands of windows, under 1 %. Cells within a window of
// the first front (the disc at t = 0 is no arrival) or of the last are
// left out: their windows are cut.
template <class Speed>
void check_celerity(const DiscRun& d, double r_min, double r_max, const Speed& speed, const char* what) {
  double worst = 0, sum = 0, sum2 = 0;
  std::size_t n = 0;
  const double margin = 4 * d.grid.cell;
  for (int iy = 0; iy < d.grid.ny; ++iy)
    for (int ix = 0; ix < d.grid.nx; ++ix) {
      const double r = std::hypot(d.grid.centre_x(ix), d.grid.centre_y(iy));
      if (r < r_min + margin || r > r_max - margin) continue;
      const double c = d.celerity.speed.at(ix, iy);
      ASSERT_NE(c, kMapNoData) << what << " at r = " << r;
      const double e = c / speed(r) - 1;
      worst = std::max(worst, std::abs(e));
      sum += e;
      sum2 += e * e;
      ++n;
      // The direction of travel: outwards.
      const double vx = d.celerity.velocity_x.at(ix, iy), vy = d.celerity.velocity_y.at(ix, iy);
      EXPECT_GT((vx * d.grid.centre_x(ix) + vy * d.grid.centre_y(iy)) / (c * r), 0.98) << what << " at r = " << r;
    }
  std::printf("%s: %zu cells, celerity against the truth: mean %+.2f %%, RMS %.2f %%, worst %.2f %%\n", what, n,
              100 * sum / static_cast<double>(n), 100 * std::sqrt(sum2 / static_cast<double>(n)), 100 * worst);
  EXPECT_GT(n, 2000u);
  EXPECT_LT(worst, 0.21) << what;
  EXPECT_LT(std::sqrt(sum2 / static_cast<double>(n)), 0.03) << what;
  EXPECT_LT(std::abs(sum / static_cast<double>(n)), 0.01) << what;
}

TEST(PostFrontCelerity, OfADiscSpreadingAtAConstantSpeed) {
  const double r0 = 0.08, v = 1.2;
  const int frames = 10;
  const DiscRun d = disc_run([&](double t) { return r0 + v * t; }, frames);
  check_celerity(d, r0, r0 + v * (frames - 1) / 41.388, [&](double) { return v; }, "constant speed");
  // Wet at the first instant: no time of arrival, no celerity.
  EXPECT_EQ(d.arrival.interpolated()[d.grid.size() / 2 + d.grid.nx / 2], 0);
  EXPECT_EQ(d.celerity.speed.values[d.grid.size() / 2 + d.grid.nx / 2], kMapNoData);
}

TEST(PostFrontCelerity, OfADiscSlowingDownAsTheSquareRootOfTime) {
  // R = k sqrt(t + t0): dR/dt = k^2 / (2 R), from 2.0 m/s at R = 0.1 m down to 0.5 m/s at 0.4 m.
  const double k = std::sqrt(0.4), t0 = 0.1 * 0.1 / 0.4;
  const int frames = 16;
  const DiscRun d = disc_run([&](double t) { return k * std::sqrt(t + t0); }, frames);
  check_celerity(d, 0.1, k * std::sqrt((frames - 1) / 41.388 + t0), [&](double r) { return k * k / (2 * r); },
                 "R = k sqrt(t + t0)");
  EXPECT_THROW(front_celerity(d.arrival, 0.001), std::invalid_argument);
}

}  // namespace
}  // namespace damsph
