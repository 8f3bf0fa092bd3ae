// Water only on its own side of a wall (src/post/wall_occlusion, used by
// src/post/column_fields): a wall one particle thick leaves its far side dry,
// the maps keep the water's volume, and a sheet through a breach is mapped
// on both sides.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "post/column_fields.hpp"
#include "post/wall_occlusion.hpp"
#include "post_support.hpp"

namespace damsph {
namespace {

using testing::uniform_layer;

constexpr double kDp = 0.01;
constexpr double kH = 1.5 * kDp;

RunConstants constants() { return testing::column_constants(kDp, kH); }

void add_wall_and_floor(SnapshotData& s, double xw, double y0, double y1, int layers, double gap,
                        double x0, double x1) {
  testing::add_wall_and_floor(s, kDp, xw, y0, y1, layers, gap, x0, x1);
}
void add_boundary(SnapshotData& s, const Point3& p) { testing::add_boundary(s, p); }

std::vector<Point3> boundary_of(const SnapshotData& s) {
  std::vector<Point3> b;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] != ParticleKind::Fluid) b.push_back(s.position[i]);
  return b;
}

TEST(PostWallOcclusion, ALatticeWallBlocksEverySegmentThroughItAndNothingElse) {
  // The wall x = 0, y in [-0.2, 0.2], 8 layers (top layer at z = 0.065 m).
  SnapshotData s;
  add_wall_and_floor(s, 0, -0.2, 0.2, 8, 0, -0.1, 0.1);
  const double reach = 2 * kH;
  const WallOcclusion walls(boundary_of(s), kDp, reach);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int crossing = 0, beside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // A particle on the wall's left, 1 dp or more away, at any height of the
    // wall's layers and any lattice offset; a point within reach of it.
    const Point3 p{-kDp - u(rng) * 0.02, -0.1 + 0.2 * u(rng), 0.5 * kDp + u(rng) * 0.05};
    const double r = reach * std::sqrt(u(rng)), t = 6.283185307179586 * u(rng);
    const Vec<2> from{{p[0], p[1]}}, to{{p[0] + r * std::cos(t), p[1] + r * std::sin(t)}};
    std::vector<Vec<2>> near;
    walls.blockers(p, near);
    const bool hidden = walls.blocked(from, to, near.data(), near.size());
    if (to[0] > 0) {
      ++crossing;
      EXPECT_TRUE(hidden) << "segment through the wall from (" << p[0] << ", " << p[1] << ", " << p[2]
                          << ") to (" << to[0] << ", " << to[1] << ")";
    } else if (to[0] < -walls.block_radius()) {
      // Entirely on the particle's side, farther than the block radius from
      // the wall: nothing may hide it (the floor is below the slab).
      ++beside;
      EXPECT_FALSE(hidden);
    }
  }
  EXPECT_GT(crossing, 100);
  EXPECT_GT(beside, 500);

  // Above the top layer by more than dp / 2: the wall is overtopped, nothing hides.
  const Point3 over{-0.02, 0, 0.065 + 0.6 * kDp};
  std::vector<Vec<2>> near;
  walls.blockers(over, near);
  EXPECT_TRUE(near.empty());
}

TEST(PostWallOcclusion, ADiagonalStaircaseWallHasNoGaps) {
  // Nodes (i, i) dp apart on the diagonal, 6 layers: corner-touching nodes
  // leave gaps dp / sqrt 2 wide, which the 0.75 dp radius closes.
  SnapshotData s;
  for (int k = 0; k < 6; ++k)
    for (int i = -30; i <= 30; ++i) add_boundary(s, {i * kDp, i * kDp, (k - 0.5) * kDp});
  const WallOcclusion walls(boundary_of(s), kDp, 2 * kH);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int crossing = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = -0.1 + 0.2 * u(rng);
    const double off = kDp + 0.01 * u(rng);  // distance from the diagonal, on the side y < x
    const Point3 p{a + off / std::sqrt(2.0), a - off / std::sqrt(2.0), 0.5 * kDp + 0.03 * u(rng)};
    const double r = 2 * kH * std::sqrt(u(rng)), t = 6.283185307179586 * u(rng);
    const Vec<2> from{{p[0], p[1]}}, to{{p[0] + r * std::cos(t), p[1] + r * std::sin(t)}};
    if (to[1] <= to[0]) continue;  // not across
    ++crossing;
    std::vector<Vec<2>> near;
    walls.blockers(p, near);
    EXPECT_TRUE(walls.blocked(from, to, near.data(), near.size()));
  }
  EXPECT_GT(crossing, 100);
}

// The reservoir's case: water 3 layers deep for x < 0 against a wall one
// particle thick at x = dp / 2 (the lattice's next node: the gap GenCase
// leaves), 6 layers high and longer than the water (water can go round a
// wall's end), on a floor; nothing downstream.
SnapshotData reservoir_against_wall(double gap) {
  SnapshotData s = uniform_layer(kDp, kH, -0.2, -0.1, 20, 20, 3, 0, 1000, {0, 0, 0});
  add_wall_and_floor(s, 0.5 * kDp, -0.15, 0.15, 6, gap, -0.25, 0.2);
  return s;
}

TEST(PostWallOcclusion, WaterAgainstAWallLeavesItsFarSideDry) {
  const SnapshotData s = reservoir_against_wall(0);
  const GridSpec grid = GridSpec::covering(-0.25, -0.12, 0.1, 0.12, kH / 3);
  ColumnOptions through;
  through.walls_hide = false;
  const ColumnFields hidden = column_fields(s, constants(), grid);
  const ColumnFields old = column_fields(s, constants(), grid, through);
  int far_side = 0, leaked_before = 0;
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      if (grid.centre_x(ix) <= 0.5 * kDp) continue;  // the wall's line and beyond
      ++far_side;
      EXPECT_EQ(hidden.depth.at(ix, iy), 0.0) << grid.centre_x(ix) << " " << grid.centre_y(iy);
      EXPECT_EQ(hidden.speed.at(ix, iy), 0.0);
      leaked_before += old.depth.at(ix, iy) > 1e-4;
    }
  EXPECT_GT(far_side, 500);
  // Without the rule the kernel carried the water 2h - dp = 2 dp past the wall.
  EXPECT_GT(leaked_before, 100);
}

TEST(PostWallOcclusion, HiddenWaterKeepsItsVolume) {
  const SnapshotData s = reservoir_against_wall(0);
  const double volume = 20 * 20 * 3 * kDp * kDp * kDp;
  const double cell = kH / 3;
  // The water plus the kernel support all round (the wall side included).
  const GridSpec grid = GridSpec::covering(-0.2 - 3 * kH, -0.1 - 3 * kH, 3 * kH, 0.1 + 3 * kH, cell);
  const ColumnSampler sampler(s, constants());
  const ColumnFields f = column_fields(sampler, grid);
  double sum = 0;
  for (double d : f.depth.values) sum += d * cell * cell;
  // The same 0.5 % as the open layer (test_post_column_fields.cpp: midpoint
  // quadrature, 6 cells per support radius): the hidden particles' visible
  // fractions are taken on the grid's own points, so they add no error of
  // their own.
  EXPECT_NEAR(sum, volume, 0.005 * volume);
  // The same grid shifted by a third of a cell moves the wall's edge across
  // the cells: the volume holds as well.
  const GridSpec shifted = GridSpec::covering(grid.x0 + cell / 3, grid.y0, 3 * kH + cell, 0.1 + 3 * kH, cell);
  const ColumnFields g = column_fields(sampler, shifted);
  double shifted_sum = 0;
  for (double d : g.depth.values) shifted_sum += d * cell * cell;
  EXPECT_NEAR(shifted_sum, volume, 0.005 * volume);
  // A particle is partly hidden when a wall particle is within 2h + 0.75 dp
  // of it: those 1, 2 and 3 dp from the wall's line (4 dp > 3.75 dp): three
  // columns, 3 layers, 20 rows.
  EXPECT_EQ(sampler.partly_hidden(), 3u * 3u * 20u);
  EXPECT_EQ(sampler.left_unhidden(), 0u);
  // Inside, away from the wall and the other edges, the layer's depth as
  // without walls (1 %: the lattice sum of the kernel).
  EXPECT_NEAR(sampler.at(-0.1, 0).depth, 3 * kDp, 0.01 * 3 * kDp);
}

TEST(PostWallOcclusion, ASheetThroughABreachIsMappedOnBothSides) {
  // The wall has an opening 6 dp wide at |y| < 0.03; a sheet 2 layers deep
  // runs through it from the reservoir to x = 0.15.
  SnapshotData s = reservoir_against_wall(0.06);
  const SnapshotData sheet = uniform_layer(kDp, kH, 0, -0.03, 15, 6, 2, 0, 1000, {1, 0, 0});
  for (std::size_t i = 0; i < sheet.size(); ++i) {
    s.position.push_back(sheet.position[i]);
    s.velocity.push_back(sheet.velocity[i]);
    s.density.push_back(1000);
    s.pressure.push_back(0);
    s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
    s.mk.push_back(1);
    s.kind.push_back(ParticleKind::Fluid);
  }
  const ColumnSampler sampler(s, constants());
  // In the opening and downstream on the axis: the sheet's water is there,
  // as without walls (the opening holds no boundary particle).
  ColumnOptions through;
  through.walls_hide = false;
  const ColumnSampler open(s, constants(), through);
  for (const double x : {0.005, 0.03, 0.08}) EXPECT_GT(sampler.at(x, 0).depth, 1.5 * kDp) << x;
  // Farther than 2h + 2h + 0.75 dp from the wall no particle's disc is
  // hidden: the map is the one without walls, to the bit.
  EXPECT_EQ(sampler.at(0.08, 0).depth, open.at(0.08, 0).depth);
  EXPECT_EQ(sampler.at(0.08, 0).velocity_x, open.at(0.08, 0).velocity_x);
  // Upstream of the opening: the reservoir's water.
  EXPECT_GT(sampler.at(-0.02, 0).depth, 2.5 * kDp);
  // Downstream behind the solid part of the wall, beyond the sheet's reach:
  // dry, where the kernel used to bring the reservoir through.
  EXPECT_EQ(sampler.at(0.012, 0.08).depth, 0.0);
  EXPECT_GT(open.at(0.012, 0.08).depth, 1e-3);
}

}  // namespace
}  // namespace damsph
