// A regular grid of values over the horizontal plane (x, y): the common
// currency of the map analyses (depth, velocity, hazard, wave front).
//
// Cell (ix, iy) covers [x0 + ix*cell, x0 + (ix+1)*cell) x [y0 + iy*cell, ...);
// its value stands for the cell's centre. Values are stored row by row from
// the south (iy = 0, smallest y) to the north: value(ix, iy) = values[iy*nx + ix].
// (GeoTIFF writers flip to north-up.)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace damsph {

struct GridSpec {
  double x0 = 0, y0 = 0;  // m: lower-left corner of cell (0, 0)
  double cell = 0;        // m: side of the square cells
  int nx = 0, ny = 0;

  double centre_x(int ix) const { return x0 + (ix + 0.5) * cell; }
  double centre_y(int iy) const { return y0 + (iy + 0.5) * cell; }
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  /// The grid of cells of side `cell` covering [xmin, xmax] x [ymin, ymax]
  /// (the last cell may stick out). Throws std::invalid_argument unless
  /// cell > 0 and xmax > xmin, ymax > ymin.
  static GridSpec covering(double xmin, double ymin, double xmax, double ymax, double cell);
};

struct Raster {
  GridSpec grid;
  std::vector<double> values;  // grid.size() values, south row first

  explicit Raster(const GridSpec& g = GridSpec{}, double fill = 0)
      : grid(g), values(g.size(), fill) {}
  double& at(int ix, int iy) { return values[static_cast<std::size_t>(iy) * grid.nx + ix]; }
  double at(int ix, int iy) const { return values[static_cast<std::size_t>(iy) * grid.nx + ix]; }
};

/// Bilinear interpolation between the cell centres of `r` over the cells
/// that hold a value (not `nodata`): the weights of the four centres around
/// (x, y) renormalised over those with a value. Between the outermost
/// centres and the grid's edge the value is that of the edge (clamped).
/// NaN outside the grid or where none of the four centres holds a value.
double interpolate_valid(const Raster& r, double x, double y, double nodata);

}  // namespace damsph
