// `damsph lab depth`: water depth maps of camera frames by Lambert-Beer, in
// the files `damsph depth` writes for a simulation (instants/depth_NNNN.csv
// and .tif, envelope.csv and .tif), so that experiment and model read alike.
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/lab_jobs.hpp"
#include "app/map_input.hpp"
#include "app/progress.hpp"
#include "io/geotiff.hpp"
#include "post/map_envelope.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

void prepare_folder(const std::string& dir, bool overwrite) {
  if (fs::exists(dir) && !fs::is_directory(dir)) throw std::runtime_error(dir + ": exists and is not a folder");
  if (fs::is_directory(dir) && !fs::is_empty(dir) && !overwrite)
    throw std::runtime_error(dir + ": not empty (--overwrite writes into it)");
  fs::create_directories(fs::path(dir) / "instants");
}

// "IMAGE:DEPTH" -> the pair; the depth after the last ':'.
std::pair<std::string, double> known_depth(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw std::runtime_error("--known '" + text + "': expected IMAGE:DEPTH_M");
  try {
    return {text.substr(0, colon), std::stod(text.substr(colon + 1))};
  } catch (const std::exception&) {
    throw std::runtime_error("--known '" + text + "': the depth after ':' is not a number (m)");
  }
}

int run(const LabDepthOptions& o) {
  lab::DepthMapOptions d = o.depth;
  if (o.grid.empty()) throw std::runtime_error("--grid xmin,ymin,xmax,ymax,cell (m) is required");
  const std::vector<double> g = parse_numbers(o.grid, 5, "--grid");
  d.grid = GridSpec::covering(g[0], g[1], g[2], g[3], g[4]);
  d.nodata = kMapNoData;
  if (!o.known.empty()) {
    if (d.background.empty()) throw std::runtime_error("--known needs --background (the image of depth 0)");
    std::vector<std::string> images;
    std::vector<double> depths;
    for (const std::string& k : o.known) {
      const auto [image, depth] = known_depth(k);
      images.push_back(image);
      depths.push_back(depth);
    }
    d.law = lab::fit_lambert_beer(lab::depth_samples(images, depths, d.background), d.law);
    std::cout << fmt::format("damsph lab depth: calibrated from {} images of known depth: a = {:.5f}, b = {:.5f}\n",
                             images.size(), d.law.a, d.law.b);
  }
  d.law.check();
  prepare_folder(o.output_dir, o.overwrite);
  Raster max_depth(d.grid, kMapNoData), arrival(d.grid, kMapNoData);
  const double wet = 0.001;  // m: the arrival time's wet depth
  Progress bar(0, 1, !o.quiet, stderr);
  bool started = false;
  int saturated = 0;
  const std::size_t frames = lab::run_depth_maps(
      d,
      [&](const lab::DepthMapFrame& f) {
        const double t = f.frame / o.fps;
        const std::string stem = (fs::path(o.output_dir) / "instants" / fmt::format("depth_{:04d}", f.frame)).string();
        write_raster_csv(stem + ".csv", d.grid, {{"depth", "m", &f.depth}});
        if (o.geotiff) write_geotiff(stem + ".tif", model_geogrid(d.grid), {{"depth [m]", f.depth.values}}, kMapNoData);
        for (std::size_t c = 0; c < f.depth.values.size(); ++c) {
          const double h = f.depth.values[c];
          if (h == kMapNoData) continue;
          if (max_depth.values[c] == kMapNoData || h > max_depth.values[c]) max_depth.values[c] = h;
          if (h > wet && arrival.values[c] == kMapNoData) arrival.values[c] = t;
        }
        saturated += f.saturated;
      },
      [&](std::size_t done, std::size_t total) {
        if (!started) { bar = Progress(0, static_cast<double>(total), !o.quiet, stderr); started = true; }
        bar.update_items(done, "frames");
      });
  bar.finish();
  const std::string stem = (fs::path(o.output_dir) / "envelope").string();
  write_raster_csv(stem + ".csv", d.grid, {{"max_depth", "m", &max_depth}, {"arrival_time", "s", &arrival}});
  write_geotiff(stem + ".tif", model_geogrid(d.grid),
                {{"max depth [m]", max_depth.values}, {"arrival time [s]", arrival.values}}, kMapNoData);
  std::cout << fmt::format(
      "damsph lab depth: {} frames on a {} x {} grid of {} m cells; Lambert-Beer a = {}, b = {}, factor {}, "
      "unit {} m (monotone up to {:.4f} m); {} cell-frames saturated -> {}\n",
      frames, d.grid.nx, d.grid.ny, d.grid.cell, d.law.a, d.law.b, d.law.factor, d.law.unit, d.law.peak_depth(),
      saturated, o.output_dir);
  return 0;
}

}  // namespace

int lab_depth_job(const LabDepthOptions& options) {
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "damsph lab depth: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
