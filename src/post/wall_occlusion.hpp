// Which map points a fluid particle may reach: water counts only on its own
// side of a wall.
//
// A map (depth, velocity, hazard) smooths each fluid particle over a disc of
// radius 2 h2 in the horizontal plane (post/column_fields). Without a rule
// for walls, the reservoir's water reaches 2 h2 past a wall thinner than
// that, and the map shows a band of deep water on the dry side of the dam
// face. The rule here: the particle at p reaches the map point (x, y) unless
// the horizontal segment from p to (x, y, p_z), at the particle's own height,
// passes through boundary particles. A boundary particle b blocks it when
//   |b_z - p_z| <= dp / 2      (b's layer is at the particle's height) and
//   the horizontal distance from b to the segment is < 0.75 dp.
// On GenCase's lattice a wall one particle thick has its particles dp apart
// in each row and each layer, so a horizontal segment through it passes
// within dp / 2 of a particle of the row at its height; 0.75 dp also closes
// the gaps of a diagonal staircase wall (dp / sqrt 2 = 0.707 dp between
// corner-touching nodes). The floor under the water is not in the slab (the
// water rests about one dp or more above the floor particles), so it blocks
// nothing on a plain; a bank that rises above the water's height does. Water
// above a wall's top layer (overtopping) and water in a breach (no boundary
// particle in the opening) pass. Boundary particles within 0.75 dp of p
// itself are left out of p's test: a particle pressed against a wall still
// reaches its own side.
//
// So that maps keep the water's volume, a particle whose disc is partly
// hidden spreads its volume over the visible part: its weight is divided by
// the visible fraction of its kernel (visible_fraction; on a map's grid,
// grid_visible_fraction, taken on the grid's own points). See
// docs/theory.md, "Depth maps".
#pragma once

#include <cstdint>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "physics/kernels.hpp"
#include "physics/particle_kind.hpp"
#include "post/raster.hpp"

namespace damsph {

class WallOcclusion {
 public:
  WallOcclusion() = default;
  /// `boundary`: the boundary particles' positions; dp the particle spacing;
  /// `reach`: the longest segment that will be tested (the map kernel's
  /// support 2 h2).
  WallOcclusion(const std::vector<Point3>& boundary, double dp, double reach);

  bool empty() const { return xy_.empty(); }
  double block_radius() const { return block_radius_; }

  /// The horizontal positions of the boundary particles that can block a
  /// segment of length <= reach from p (the slab at p's height, within
  /// reach + block radius, not within the block radius of p), appended to
  /// `out`. None: nothing can hide any point from p.
  void blockers(const Point3& p, std::vector<Vec<2>>& out) const;

  /// Whether the horizontal segment from `from` to `to` passes within the
  /// block radius of one of `blockers`.
  bool blocked(const Vec<2>& from, const Vec<2>& to, const Vec<2>* blockers, std::size_t n) const;

  /// The fraction of the 2D kernel's weight, over its disc around `from`,
  /// that `blockers` do not hide: exact along each of 360 rays (a ray is
  /// reached up to its first hit), averaged over the rays.
  double visible_fraction(const Vec<2>& from, const WendlandC2<2>& kernel, double support,
                          const Vec<2>* blockers, std::size_t n) const;
  /// The same fraction on the cell centres of `grid` (its lattice, within
  /// the support, inside the grid or not): the kernel's weights at the
  /// centres reached over those at all centres. A map on `grid` that divides
  /// the particle's volume by it sums to the volume a map without walls
  /// gives.
  double grid_visible_fraction(const Vec<2>& from, const WendlandC2<2>& kernel, double support,
                               const Vec<2>* blockers, std::size_t n, const GridSpec& grid) const;
  /// Where along the ray from + t (cx, cy), (cx, cy) a unit vector, the
  /// segment from `from` first comes within the block radius of a blocker
  /// (infinity: never).
  double first_hit(const Vec<2>& from, double cx, double cy, const Vec<2>* blockers, std::size_t n) const;

 private:
  double dp_ = 0, reach_ = 0, block_radius_ = 0;
  CellGridShape<2> shape_{};
  CellGrid<2> cells_;
  std::vector<Vec<2>> xy_;    // sorted by cell, then by z within a cell
  std::vector<double> z_;
};

}  // namespace damsph
