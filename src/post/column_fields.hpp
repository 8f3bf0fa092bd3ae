// Depth-integrated fields of a 3D snapshot on a horizontal grid: water depth,
// depth-averaged velocity and their product, the quantities of flood maps.
//
// The depth is the column integral of the SPH volume field: with particle
// volumes V_i = m / rho_i and a 2D kernel W2 of smoothing length h2 acting on
// horizontal distances,
//     d(x, y)  = sum_i V_i W2(|(x, y) - (x_i, y_i)|, h2),
//     u(x, y)  = sum_i V_i u_i W2(...) / sum_i V_i W2(...)   (where d > 0).
// Because sum_j dp^2 W2 = 1 on a lattice (to the kernel's discretisation
// error), a uniform layer of n particles of volume dp^3 gives d = n dp: the
// depth conserves the water's volume and needs no free-surface threshold,
// and it counts water resting on any bed (the floor of the plain, the
// reservoir's floor) the same way. W2 is the Wendland C2 kernel in 2D
// (Wendland 1995), whatever kernel the run used: it is a smoothing of the
// maps, of width 2 h2. See docs/theory.md.
//
// Walls: a particle counts only at the points it reaches without passing
// through boundary particles (post/wall_occlusion), and spreads its volume
// over the part of its disc it reaches, so the water behind a wall does not
// show on the wall's dry side and the maps keep the water's volume. A point
// with no fluid particle within 2 h2 that reaches it is dry (depth 0).
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "io/snapshot.hpp"
#include "neighbors/cell_grid.hpp"
#include "physics/kernels.hpp"
#include "post/raster.hpp"
#include "post/wall_occlusion.hpp"
#include "post/snapshot_series.hpp"

namespace damsph {

struct ColumnOptions {
  double h2 = 0;  // m: smoothing length of W2; 0 = the run's h
  /// Only fluid particles with z in [z_min, z_max] count (m), e.g. to leave
  /// out the reservoir's water above the plain's level: by default all.
  double z_min = -1e300, z_max = 1e300;
  /// Only fluid particles with (x, y) in [x_min, x_max] x [y_min, y_max]
  /// count (m): the water behind a wall outside the map (a reservoir) would
  /// otherwise reach 2 h2 into it through the kernel. By default all.
  double x_min = -1e300, x_max = 1e300, y_min = -1e300, y_max = 1e300;
  /// Walls hide water (see above). Off: the kernel reaches through walls,
  /// as maps did before (for comparisons only).
  bool walls_hide = true;
};

struct ColumnFields {
  Raster depth;        // m
  Raster velocity_x;   // m/s, depth-averaged (0 where dry)
  Raster velocity_y;   // m/s
  Raster speed;        // m/s: |(velocity_x, velocity_y)|
  Raster unit_discharge;  // m2/s: speed * depth (the hazard's u*y)
};

/// The column fields at one point of the plane.
struct ColumnValue {
  double depth = 0;                         // m
  double velocity_x = 0, velocity_y = 0;    // m/s, depth-averaged (0 where dry)
  double speed() const;                     // m/s
  double unit_discharge() const { return speed() * depth; }  // m2/s
};

/// The fluid particles of a snapshot prepared (filtered, projected on the
/// plane, sorted into cells of side 2 h2) so that the column fields can be
/// sampled at any points: the grid maps and the profiles along lines use the
/// same sums. std::invalid_argument if the snapshot is not 3D.
class ColumnSampler {
 public:
  ColumnSampler(const SnapshotData& snapshot, const RunConstants& run,
                const ColumnOptions& options = {});
  ColumnValue at(double x, double y) const;
  bool empty() const { return xy_.empty(); }
  /// Fluid particles whose disc a wall hides in part (their volume spread
  /// over the rest), and those left unhidden because a wall would hide
  /// nearly all of it (visible fraction under 1 %: a particle inside a wall).
  std::size_t partly_hidden() const;
  std::size_t left_unhidden() const;

  ColumnSampler(const ColumnSampler&) = delete;
  ColumnSampler& operator=(const ColumnSampler&) = delete;

  /// The sum at (x, y) with the particles' weights `weight` (volume over
  /// visible fraction) and, where hides[k] (null: nowhere), their blockers.
  ColumnValue sample(double x, double y, const double* weight, const char* hides) const;
  /// The weights for sampling at `grid`'s cell centres: each hidden
  /// particle's visible fraction measured on the grid's own points, so that
  /// the grid's sum keeps its volume (see column_fields).
  void grid_weights(const GridSpec& grid, std::vector<double>& weight, std::vector<char>& hides) const;

 private:
  WendlandC2<2> kernel_{};
  double support2_ = 0;
  CellGridShape<2> shape_{};
  CellGrid<2> cells_;
  std::vector<Vec<2>> xy_;  // sorted by cell
  std::vector<double> volume_, ux_, uy_;
  std::vector<char> hides_;     // walls may hide points from it (empty: no walls)
  WallOcclusion walls_;
  // For at(): volume / visible fraction on the polar rule, made at the first
  // call (a map on a grid needs only its grid's fractions).
  void point_weights() const;
  mutable std::once_flag point_once_;
  mutable std::vector<double> point_weight_;
  mutable std::vector<char> point_hides_;
  // Per sorted particle k, the boundary positions that can hide points from
  // it: blockers_[blocker_begin_[k] .. blocker_begin_[k + 1]) (empty when no
  // wall is near, or without walls).
  std::vector<std::uint32_t> blocker_begin_;
  std::vector<Vec<2>> blockers_;
  mutable std::size_t partly_hidden_ = 0, left_unhidden_ = 0;
};

/// The fields at the centres of `grid`'s cells. std::invalid_argument if the
/// snapshot is not 3D.
ColumnFields column_fields(const SnapshotData& snapshot, const RunConstants& run,
                           const GridSpec& grid, const ColumnOptions& options = {});
/// The same from particles already prepared (to sample the snapshot elsewhere too).
ColumnFields column_fields(const ColumnSampler& sampler, const GridSpec& grid);

}  // namespace damsph
