// `damsph lab depth` as a library function: the water depth of every frame
// on a regular world grid (post/raster.hpp's GridSpec), from the ratio
// I / I0 of frame and background through Lambert-Beer (lambert_beer.hpp).
// Each grid cell's centre is mapped to its raw pixel (homography, then the
// lens), where the ratio is interpolated bilinearly; cells that fall on a
// mask or outside the frame get no value (`nodata`). Plain types only.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lab/lambert_beer.hpp"
#include "post/raster.hpp"

namespace damsph::lab {

struct DepthMapOptions {
  std::string frames, calibration, background, masks;
  int background_frame = -1;
  int every = 1;
  LambertBeer law;
  GridSpec grid;      // cell > 0 required
  int smooth = 1;     // px: box filter of the ratio before sampling (1: none)
  int threads = 0;
  double nodata = -9999;
};

struct DepthMapFrame {
  int frame = 0;
  Raster depth;          // m; nodata where hidden
  int saturated = 0;     // cells without a root (set to the branch's end)
  int dry = 0;
};

/// Calls `each` once per frame, in frame order, from one thread; returns the
/// number of frames. progress(done, total) as in run_fronts.
std::size_t run_depth_maps(const DepthMapOptions& options, const std::function<void(const DepthMapFrame&)>& each,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The attenuation -ln(I/I0) averaged (median) over the visible pixels of
/// each calibration image against the background, for fit_lambert_beer.
/// `images` and `depths` pair up (m).
std::vector<DepthSample> depth_samples(const std::vector<std::string>& images, const std::vector<double>& depths,
                                       const std::string& background);

}  // namespace damsph::lab
