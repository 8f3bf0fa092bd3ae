#include "lab/lambert_beer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace damsph::lab {

void LambertBeer::check() const {
  if (!(a <= 0)) throw std::invalid_argument("Lambert-Beer: a must be <= 0 (got " + std::to_string(a) + ")");
  if (!(b > 0)) throw std::invalid_argument("Lambert-Beer: b must be > 0 (got " + std::to_string(b) + ")");
  if (!(factor > 0)) throw std::invalid_argument("Lambert-Beer: the campaign factor must be > 0");
  if (!(unit > 0)) throw std::invalid_argument("Lambert-Beer: the depth unit must be > 0");
}

double LambertBeer::attenuation(double depth_m) const {
  if (!(depth_m > 0)) return 0;
  const double h = depth_m / unit;
  return factor * h * (a * std::log(h) + b);
}

double LambertBeer::peak_depth() const {
  if (a == 0) return 1.0;
  return std::exp(-(a + b) / a) * unit;
}

double LambertBeer::depth(double A, DepthStatus* status) const {
  const double h_peak = peak_depth() / unit;
  auto set = [&](DepthStatus s) {
    if (status) *status = s;
  };
  if (!(A > 0)) {  // NaN (no light in the background) counts as dry too
    set(DepthStatus::dry);
    return 0;
  }
  const double a_peak = factor * h_peak * (a * std::log(h_peak) + b);
  if (A >= a_peak) {
    set(DepthStatus::saturated);
    return h_peak * unit;
  }
  // f(h) = c h (a ln h + b) - A rises on (0, h_peak]: f(0+) = -A < 0 < f(h_peak).
  double lo = 0, hi = h_peak;
  double h = std::min(A / (factor * b), 0.5 * h_peak);  // Beer's-law guess
  for (int it = 0; it < 100 && hi - lo > 1e-9 * h_peak; ++it) {
    const double f = factor * h * (a * std::log(h) + b) - A;
    if (f < 0) lo = h; else hi = h;
    const double df = factor * (a * std::log(h) + b + a);
    double next = h - f / df;
    if (!(df > 0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - h) < 1e-12 * h_peak) { h = next; break; }
    h = next;
  }
  set(DepthStatus::ok);
  return h * unit;
}

LambertBeer fit_lambert_beer(const std::vector<DepthSample>& samples, const LambertBeer& base) {
  // Least squares of y = a x + b with x = ln h, y = A / (c h).
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const DepthSample& s : samples) {
    if (!(s.depth > 0)) continue;
    const double h = s.depth / base.unit;
    const double x = std::log(h), y = s.attenuation / (base.factor * h);
    n += 1; sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  const double det = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(det) > 1e-12 * n * n))
    throw std::invalid_argument("Lambert-Beer calibration needs at least two images of different positive depths");
  LambertBeer out = base;
  out.a = (n * sxy - sx * sy) / det;
  out.b = (sy - out.a * sx) / n;
  return out;
}

}  // namespace damsph::lab
