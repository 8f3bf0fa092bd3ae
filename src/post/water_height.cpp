#include "post/water_height.hpp"

#include <algorithm>
#include <cmath>

namespace damsph {

double HeightSeries::at(double t) const {
  if (time.empty()) return 0;
  if (t <= time.front()) return height.front();
  const auto it = std::lower_bound(time.begin(), time.end(), t);
  if (it == time.end()) return height.back();
  const std::size_t k = static_cast<std::size_t>(it - time.begin());
  const double w = (t - time[k - 1]) / (time[k] - time[k - 1]);
  return height[k - 1] + w * (height[k] - height[k - 1]);
}

double HeightError::rms() const { return count > 0 ? std::sqrt(sum / count) : 0; }

HeightError& HeightError::operator+=(const HeightError& other) {
  sum += other.sum;
  count += other.count;
  return *this;
}

HeightError water_height_error(const HeightSeries& sim, const HeightSeries& data, double window0,
                               double window1, double depth) {
  HeightError e;
  for (std::size_t k = 0; k < data.time.size(); ++k) {
    const double t = data.time[k];
    if (t < window0 || t > window1) continue;
    const double d = (sim.at(t) - data.height[k]) / depth;
    e.sum += d * d;
    ++e.count;
  }
  return e;
}

}  // namespace damsph
