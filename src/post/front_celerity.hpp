// The speed of a wave front over the plain, from when it reaches each cell:
// the arrival time T(x, y), interpolated between the instants at which the
// wet area is known (camera frames), and the front celerity
//
//     c = 1 / |grad T|,   travelling along grad T / |grad T|,
//
// the speed of the wet/dry edge along its normal (T is the front's
// time of arrival, so its level lines are the fronts). A camera gives depths
// but no velocities; at the tip of a front the water moves with the edge,
// so c is an estimate of the flow speed there, and only there. Its limits
// (docs/theory.md, "Front celerity"): behind the tip the flow speed differs
// (lower in Ritter's dry-bed solution at later times, higher where bed
// friction holds the tip back); where the front stops, bounces off a wall
// or two fronts meet, c means nothing; it needs a few cells of front
// travel per window to be resolved.
//
// Arrival between instants: a cell dry at t_{n-1} and wet at t_n is reached
// at
//     T = t_{n-1} + (t_n - t_{n-1}) a / (a + b),
// a its distance to the wet area of t_{n-1} and b its distance to the dry
// area of t_n (both from the cell centre to the nearest centre, less half a
// cell: the edge lies between centres), i.e. the front is taken to move at
// a constant speed between the two instants. Cells wet at the first instant,
// cells where water first appears, and cells without a known wet area before
// or a dry one after have no interpolated time and are left out of the fit.
//
// The gradient: a least-squares plane T = T0 + gx (x - xc) + gy (y - yc)
// through the interpolated times of the cells within `radius` of the cell
// (at least `min_cells` of them, not all on a line): the smoothing of the
// estimate. On a field whose second derivatives are constant, a full
// (symmetric) window gives the exact gradient at its centre.
//
// Its error: a and b are each off the true distance by up to half a cell,
// so T by up to (cell / 2) / c, and the slope of a plane through errors
// bounded by e over a disc of radius R by at most 1.70 e / R (e sum|x| /
// sum x^2 with sum|x| / sum x^2 = 16 / (3 pi R)): at most 0.85 cell / R of
// c (21 % for R = 4 cells). The errors of the cells between two fronts
// share the fronts' quantisation, so they average out only over windows
// that span more than one front-to-front band: a radius of at least the
// front's travel between instants (travel()).
#pragma once

#include <vector>

#include "post/raster.hpp"

namespace damsph {

/// What an instant says of a cell.
enum class CellState : signed char { unseen = -1, dry = 0, wet = 1 };

class FrontArrival {
 public:
  explicit FrontArrival(const GridSpec& grid);
  /// The state of every cell (grid.size() values of CellState, row by row)
  /// at `time`; instants in increasing time. A cell wet once has arrived:
  /// drying later does not change its time.
  void add(double time, const std::vector<CellState>& state);

  /// s: the interpolated arrival time; the instant's own time where it
  /// cannot be interpolated; kMapNoData where never wet.
  const Raster& time() const { return time_; }
  /// 1 where the arrival time is interpolated (see above): the cells the
  /// gradient is fitted to.
  const std::vector<char>& interpolated() const { return interpolated_; }
  int instants() const { return instants_; }
  /// m: the median over the interpolated cells of the front's travel
  /// between the two instants around their arrival (a + b, in m); 0 if none.
  double travel() const;

 private:
  Raster time_;
  std::vector<char> interpolated_;
  std::vector<double> travel_;  // m, one per interpolated cell
  std::vector<CellState> previous_;
  double previous_time_ = 0;
  int instants_ = 0;
};

struct FrontCelerity {
  Raster speed;       // m/s: 1 / |grad T|; kMapNoData where not estimated
  Raster velocity_x;  // m/s: the front's velocity, grad T / |grad T|^2; kMapNoData likewise
  Raster velocity_y;
  Raster cells;       // cells in the cell's fit (0 where not estimated)
};

/// The celerity at every interpolated cell of `arrival` whose window of
/// `radius` (m) holds at least `min_cells` interpolated cells, not all on a
/// line, with a rising time (|grad T| > 0). std::invalid_argument for a
/// radius under one cell or min_cells < 3.
FrontCelerity front_celerity(const FrontArrival& arrival, double radius, int min_cells = 6);

}  // namespace damsph
