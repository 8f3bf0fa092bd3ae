// The water-height metric of a 3D dam break against measured gauges
// (SPHERIC Test 2, Kleefsman et al. 2005, J. Comput. Phys. 206:363; the
// data in validation/data/kleefsman-2005_marin_water-heights.csv): the RMS
// of the simulated minus the measured water height over the measured
// samples of a time window, normalised by the initial water depth.
#pragma once

#include <vector>

namespace damsph {

/// A water-height series: time (s, increasing) and height (m).
struct HeightSeries {
  std::vector<double> time, height;
  /// The height at t, linearly interpolated; held at the first and last
  /// sample outside the series (an empty series reads 0).
  double at(double t) const;
};

/// sum and count of ((sim(t_k) - data_k) / depth)^2 over the data samples
/// with window0 <= t_k <= window1, sim interpolated at each t_k.
struct HeightError {
  double sum = 0;
  int count = 0;
  /// RMS((h_sim - h_data) / depth); 0 without samples.
  double rms() const;
  HeightError& operator+=(const HeightError& other);
};

HeightError water_height_error(const HeightSeries& sim, const HeightSeries& data, double window0,
                               double window1, double depth);

}  // namespace damsph
