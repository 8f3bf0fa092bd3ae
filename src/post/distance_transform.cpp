#include "post/distance_transform.hpp"

#include <limits>
#include <stdexcept>

namespace damsph {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One line of f (n samples, `stride` apart) replaced by
// min_q ((p - q)^2 + f(q)): the lower envelope of the parabolas rooted at
// the finite samples (Felzenszwalb & Huttenlocher 2012, algorithm DT(f)).
void transform_line(double* f, int n, std::ptrdiff_t stride, std::vector<int>& v, std::vector<double>& z,
                    std::vector<double>& out) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = f[q * stride];
    if (fq == kInf) continue;
    double s = -kInf;
    while (k >= 0) {
      const int p = v[k];
      s = ((fq + static_cast<double>(q) * q) - (f[p * stride] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  if (k < 0) return;  // no finite sample: the line stays +inf
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double d = q - v[j];
    out[q] = d * d + f[v[j] * stride];
  }
  for (int q = 0; q < n; ++q) f[q * stride] = out[q];
}

}  // namespace

std::vector<double> squared_distance_to_set(const std::vector<char>& in_set, int nx, int ny) {
  if (nx < 0 || ny < 0 || in_set.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny))
    throw std::invalid_argument("squared_distance_to_set: the set does not have nx * ny cells");
  std::vector<double> d(in_set.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = in_set[k] ? 0.0 : kInf;
  const int n = nx > ny ? nx : ny;
  std::vector<int> v(static_cast<std::size_t>(n) + 1);
  std::vector<double> z(static_cast<std::size_t>(n) + 2), out(static_cast<std::size_t>(n));
  for (int iy = 0; iy < ny; ++iy) transform_line(d.data() + static_cast<std::ptrdiff_t>(iy) * nx, nx, 1, v, z, out);
  for (int ix = 0; ix < nx; ++ix) transform_line(d.data() + ix, ny, nx, v, z, out);
  return d;
}

}  // namespace damsph
