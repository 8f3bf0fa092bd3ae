// Synthetic laboratory data of known truth, for the tests and the user
// guide's pictures (`damsph lab synthetic`): a pinhole camera with known
// intrinsics, lens distortion and an oblique pose over the floor plane,
// chessboards seen from several poses, marked ground points, a wall mask,
// and frames of an analytic spreading water disc rendered through
// Lambert-Beer under an uneven light field with Gaussian noise.
//
// The disc: centre at the breach (0, 0), water only downstream (x >= 0),
// radius R(t) = r0 + speed t, depth h = h_edge + (h0 - h_edge)(1 - (r/R)^2)
// inside (a bore of height h_edge at the front, like a real dam-break
// front), 0 outside. Behind the wall (-0.08 < x < 0, |y| < wall_half_width)
// a reservoir of depth h0 that the mask (-0.1 < x < 0) must hide.
//
// Or a simulated flood: frames rendered from depth maps on world grids
// (the maps `damsph depth` writes, post/raster_file.hpp), the depth at a
// pixel's floor point interpolated bilinearly among the map's cells (0 off
// the map and in cells without a value), through the same law, light field,
// noise and camera, the camera moved back (view_scale) and aimed at the
// map's centre so that it sees the whole map.
#pragma once

#include <string>
#include <vector>

#include "lab/calibration.hpp"
#include "lab/lambert_beer.hpp"
#include "post/raster.hpp"

namespace damsph::lab {

struct SyntheticSetup {
  int width = 640, height = 480;
  bool sixteen_bit = true;      // frames as 16-bit TIFF (else 8-bit PNG)
  double light = 40000;         // intensity at the image centre (16-bit counts; scaled for 8 bit)
  double light_falloff = 0.35;  // relative drop of the light field at the image corners
  double noise = 0.004;         // Gaussian noise, relative to the local light (frames and background)
  int frames = 12;
  double fps = 41.388;          // the thesis' camera
  double r0 = 0.08, speed = 1.2;   // m, m/s: the disc's radius R(t)
  double h0 = 0.03, h_edge = 0.006;  // m
  double wall_half_width = 0.25;   // m
  LambertBeer law;
  int boards = 12;              // chessboard views (0: none)
  ChessboardSpec board{9, 6, 0.05};
  unsigned seed = 1;
  /// The floor point the camera looks at (m), and its distance from it as a
  /// multiple of the disc's view (camera 1.3 m above the floor).
  double view_x = 0.4, view_y = 0.0, view_scale = 1.0;
};

/// Depth maps to render instead of the disc: frame k of the output is
/// depth[k] (m; kMapNoData where a cell has no value), from `sources[k]`.
struct SyntheticFlood {
  std::vector<Raster> depth;
  std::vector<std::string> sources;  // for truth.txt: the file and instant of each frame
};

/// m: the flood's depth at (x, y) (the rendering's rule above).
double flood_depth(const Raster& depth, double x, double y);

/// Aims the camera of `setup` at the centre of `grid` and moves it back
/// until every corner and edge midpoint of the grid is in the frame, 3 % of
/// its width from the border. std::runtime_error if no distance does.
void view_covering(SyntheticSetup& setup, const GridSpec& grid);

/// The camera of the setup as a calibration (the truth the pipeline should recover).
Calibration synthetic_camera(const SyntheticSetup& setup);
/// m: the true depth at (x, y) at time t.
double synthetic_depth(const SyntheticSetup& setup, double x, double y, double t);
/// m: the disc's radius at time t.
double synthetic_radius(const SyntheticSetup& setup, double t);

/// Writes into `folder`: chessboard/board_NN.png, ground_points.txt,
/// masks.txt, background.(tif|png), known/depth_H.(tif|png) (uniform
/// layers of depth H m: 0.005 0.01 0.02 0.03), frames/frame_NNNNN.(tif|png) at
/// t = N / fps, truth_calibration.yaml (the true camera, a calibration
/// file) and truth.txt (the disc). Returns the number of
/// files written. With `flood`, the frames are its maps (setup.frames is
/// ignored), masks.txt holds no polygon (a simulated floor has no wall to
/// hide) and truth.txt names the maps; depths beyond the law's monotone
/// branch are rendered at its end, h* (the pipeline reads them as saturated).
int write_synthetic(const std::string& folder, const SyntheticSetup& setup, const SyntheticFlood* flood = nullptr);

}  // namespace damsph::lab
