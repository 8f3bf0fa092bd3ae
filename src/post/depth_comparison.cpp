#include "post/depth_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "post/map_envelope.hpp"

namespace damsph {

DepthDifference depth_difference(const Raster& experiment, const Raster& model, double wet_depth) {
  const GridSpec& g = experiment.grid;
  if (model.grid.nx != g.nx || model.grid.ny != g.ny || model.values.size() != experiment.values.size())
    throw std::invalid_argument("depth_difference: the model's map is on another grid than the experiment's");
  if (!(wet_depth >= 0)) throw std::invalid_argument("depth_difference: the wet depth must not be negative");
  DepthDifference d;
  d.difference = Raster(g, kMapNoData);
  double sum = 0, sum2 = 0, worst = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double e = experiment.values[k], m = model.values[k];
    if (e == kMapNoData || !std::isfinite(e) || m == kMapNoData || !std::isfinite(m)) continue;
    const bool wet_e = e > wet_depth, wet_m = m > wet_depth;
    d.wet_experiment += wet_e;
    d.wet_model += wet_m;
    d.wet_both += wet_e && wet_m;
    if (!wet_e && !wet_m) continue;
    const double diff = e - m;
    d.difference.values[k] = diff;
    ++d.compared;
    sum += diff;
    sum2 += diff * diff;
    worst = std::max(worst, std::abs(diff));
  }
  const double n = static_cast<double>(d.compared);
  d.mean = d.compared ? sum / n : std::nan("");
  d.rms = d.compared ? std::sqrt(sum2 / n) : std::nan("");
  d.max_abs = d.compared ? worst : std::nan("");
  return d;
}

double experiment_depth_at(const Raster& experiment, double x, double y) {
  return interpolate_valid(experiment, x, y, kMapNoData);
}

double experiment_depth_at(const Raster& experiment, const ProfileStation& station) {
  double sum = 0;
  int n = 0;
  for (const auto& p : station.samples) {
    const double h = experiment_depth_at(experiment, p[0], p[1]);
    if (std::isnan(h)) continue;
    sum += h;
    ++n;
  }
  return n ? sum / n : std::nan("");
}

}  // namespace damsph
