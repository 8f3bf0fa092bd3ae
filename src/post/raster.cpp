#include "post/raster.hpp"

#include <cmath>
#include <stdexcept>

namespace damsph {

GridSpec GridSpec::covering(double xmin, double ymin, double xmax, double ymax, double cell) {
  if (!(cell > 0) || !(xmax > xmin) || !(ymax > ymin))
    throw std::invalid_argument("a grid needs a positive cell size and xmax > xmin, ymax > ymin");
  GridSpec g;
  g.x0 = xmin;
  g.y0 = ymin;
  g.cell = cell;
  // A tolerance of 1e-9 cells keeps an exact multiple (3 m / 0.01 m) from
  // gaining a cell to rounding.
  g.nx = static_cast<int>(std::ceil((xmax - xmin) / cell - 1e-9));
  g.ny = static_cast<int>(std::ceil((ymax - ymin) / cell - 1e-9));
  return g;
}

double interpolate_valid(const Raster& r, double x, double y, double nodata) {
  const GridSpec& g = r.grid;
  if (g.nx <= 0 || g.ny <= 0 || !(x >= g.x0 && x <= g.x0 + g.nx * g.cell && y >= g.y0 && y <= g.y0 + g.ny * g.cell))
    return std::nan("");
  // Continuous index among the centres, clamped to the outermost ones.
  auto index = [](double u, double origin, double cell, int n, int& i0, double& f) {
    const double c = std::min(std::max((u - origin) / cell - 0.5, 0.0), static_cast<double>(n - 1));
    i0 = std::min(static_cast<int>(std::floor(c)), std::max(n - 2, 0));
    f = n > 1 ? c - i0 : 0.0;
  };
  int ix = 0, iy = 0;
  double fx = 0, fy = 0;
  index(x, g.x0, g.cell, g.nx, ix, fx);
  index(y, g.y0, g.cell, g.ny, iy, fy);
  const int ix1 = std::min(ix + 1, g.nx - 1), iy1 = std::min(iy + 1, g.ny - 1);
  const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const double v[4] = {r.at(ix, iy), r.at(ix1, iy), r.at(ix, iy1), r.at(ix1, iy1)};
  double sum = 0, weight = 0;
  for (int k = 0; k < 4; ++k)
    if (v[k] != nodata && std::isfinite(v[k]) && w[k] > 0) {
      sum += w[k] * v[k];
      weight += w[k];
    }
  // A point on a centre gives weight 1 to it alone: a neighbour without a
  // value then does not matter; a point among four empty centres has none.
  return weight > 1e-12 ? sum / weight : std::nan("");
}

}  // namespace damsph
