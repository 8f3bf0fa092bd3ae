// Water depths of an experiment against those of a model at one instant:
// cell by cell on the experiment's grid, and the experiment's depth where
// the model is sampled (points, the stations of a line). The difference is
// always experiment - model (positive where the experiment is deeper).
#pragma once

#include <cstddef>
#include <vector>

#include "post/line_profile.hpp"
#include "post/raster.hpp"

namespace damsph {

struct DepthDifference {
  /// m: experiment - model per cell; kMapNoData where the experiment has no
  /// value (masked, outside the camera's view) or where both are dry (depth
  /// not above the wet depth), which would only compare zeros.
  Raster difference;
  std::size_t compared = 0;        // cells with a difference
  std::size_t wet_experiment = 0, wet_model = 0, wet_both = 0;  // among the cells the experiment sees
  double mean = 0, rms = 0, max_abs = 0;  // m, over the compared cells (NaN if none)
};

/// `experiment` (kMapNoData where it has no value) and `model` on the same
/// grid; std::invalid_argument otherwise or for wet_depth < 0.
DepthDifference depth_difference(const Raster& experiment, const Raster& model, double wet_depth);

/// The experiment's depth at (x, y): interpolate_valid among its cells; NaN
/// where it has none.
double experiment_depth_at(const Raster& experiment, double x, double y);

/// The experiment's depth at a line's station: the mean over the station's
/// samples (as post/line_profile.hpp averages the model's) of those with a
/// value; NaN where none has.
double experiment_depth_at(const Raster& experiment, const ProfileStation& station);

}  // namespace damsph
