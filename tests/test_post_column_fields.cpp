// Depth-integrated fields (src/post/column_fields): a uniform layer has a
// known depth and velocity; the depth integrates to the water's volume.
#include <gtest/gtest.h>

#include <cmath>

#include "io/io_error.hpp"
#include "post/column_fields.hpp"
#include "post/snapshot_series.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing::uniform_layer;

RunConstants constants(double dp, double h) { return testing::column_constants(dp, h); }

TEST(PostColumnFields, UniformLayerHasItsDepthAndVelocity) {
  const double dp = 0.01, h = 1.5 * dp;
  // 4 layers over 0.6 x 0.4 m at rest density: depth 4 dp = 0.04 m.
  const SnapshotData s = uniform_layer(dp, h, 0, 0, 60, 40, 4, 0, 1000, {0.3, -0.2, 0.05});
  const GridSpec grid = GridSpec::covering(0, 0, 0.6, 0.4, 0.05);
  const ColumnFields f = column_fields(s, constants(dp, h), grid);
  int checked = 0;
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      const double x = grid.centre_x(ix), y = grid.centre_y(iy);
      if (x < 2 * h || x > 0.6 - 2 * h || y < 2 * h || y > 0.4 - 2 * h) continue;  // full support
      // The lattice sum sum_j dp^2 W2 differs from 1 by the kernel's
      // discretisation error, under 1 % for 2h = 3 dp (Quinlan et al.
      // 2006; for h = 1.5 dp it is -0.31 % to +0.51 % depending on where the
      // point sits in the lattice cell, computed by summing the lattice).
      EXPECT_NEAR(f.depth.at(ix, iy), 4 * dp, 0.01 * 4 * dp) << x << " " << y;
      // Shepard-normalised averages of a constant are exact (to rounding).
      EXPECT_NEAR(f.velocity_x.at(ix, iy), 0.3, 1e-12);
      EXPECT_NEAR(f.velocity_y.at(ix, iy), -0.2, 1e-12);
      EXPECT_NEAR(f.speed.at(ix, iy), std::hypot(0.3, 0.2), 1e-12);
      EXPECT_NEAR(f.unit_discharge.at(ix, iy), f.speed.at(ix, iy) * f.depth.at(ix, iy), 1e-15);
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

// A symmetric half run (RunConstants::mirror_y0) is mapped as the full run:
// the half y > 0 of a layer on y in [-0.2, 0.2] with v_y = +0.2 on y > 0 and
// -0.2 on y < 0 (flowing away from the axis) gives the full layer's depth and
// velocity on, near and across the plane, to round-off of the reordered sums.
TEST(PostColumnFields, SymmetricHalfIsMappedAsTheFullRun) {
  const double dp = 0.01, h = 1.5 * dp;
  SnapshotData full = uniform_layer(dp, h, 0, -0.2, 40, 40, 3, 0, 1000, {0.3, 0.2, 0});
  for (std::size_t i = 0; i < full.size(); ++i)
    if (full.position[i][1] < 0) full.velocity[i][1] = -0.2;
  const SnapshotData half = uniform_layer(dp, h, 0, 0, 40, 20, 3, 0, 1000, {0.3, 0.2, 0});
  RunConstants mirrored = constants(dp, h);
  mirrored.mirror_y0 = true;
  const ColumnSampler a(full, constants(dp, h)), b(half, mirrored), plain(half, constants(dp, h));
  for (const double y : {0.0, 0.004, 0.02, -0.013, -0.1}) {
    const ColumnValue va = a.at(0.2, y), vb = b.at(0.2, y);
    EXPECT_NEAR(vb.depth, va.depth, 1e-15) << y;
    EXPECT_NEAR(vb.velocity_x, va.velocity_x, 1e-14) << y;
    EXPECT_NEAR(vb.velocity_y, va.velocity_y, 1e-14) << y;
  }
  EXPECT_NEAR(b.at(0.2, 0.0).velocity_y, 0.0, 1e-14);  // the two halves cancel on the axis
  EXPECT_NEAR(b.at(0.2, 0.0).depth, 3 * dp, 0.01 * 3 * dp);  // the layer's depth, as inside
  EXPECT_LT(plain.at(0.2, 0.0).depth, 0.6 * 3 * dp);  // without the image: about half
}

TEST(PostColumnFields, DepthIntegratesToTheVolume) {
  const double dp = 0.01, h = 1.5 * dp;
  // A compressed layer (rho 1010): volume m / rho each.
  const SnapshotData s = uniform_layer(dp, h, 0.1, 0.2, 20, 10, 3, 0, 1010, {0, 0, 0});
  const double volume = 20 * 10 * 3 * (1000 * dp * dp * dp / 1010);
  // Cells of h/3 over the water plus the kernel support all round.
  const double cell = h / 3;
  const GridSpec grid = GridSpec::covering(0.1 - 3 * h, 0.2 - 3 * h, 0.3 + 3 * h, 0.3 + 3 * h, cell);
  const ColumnFields f = column_fields(s, constants(dp, h), grid);
  double sum = 0;
  for (double d : f.depth.values) sum += d * cell * cell;
  // Midpoint quadrature of a C2 kernel with 6 cells per support radius:
  // error O((cell/h)^2) of a few 1e-3 at most.
  EXPECT_NEAR(sum, volume, 0.005 * volume);
}

TEST(PostColumnFields, DryCellsAreZeroAndFiltersApply) {
  const double dp = 0.01, h = 1.5 * dp;
  SnapshotData s = uniform_layer(dp, h, 0, 0, 10, 10, 2, 0, 1000, {1, 0, 0});
  s.kind[0] = ParticleKind::FixedBound;  // a wall particle never counts
  const GridSpec grid = GridSpec::covering(0, 0, 0.5, 0.1, 0.01);
  ColumnOptions upper;
  upper.z_min = dp;  // the second layer only
  const ColumnFields all = column_fields(s, constants(dp, h), grid);
  const ColumnFields top = column_fields(s, constants(dp, h), grid, upper);
  // Beyond x = 0.1 + 2h no particle reaches: dry, speed 0.
  EXPECT_EQ(all.depth.at(40, 5), 0.0);
  EXPECT_EQ(all.speed.at(40, 5), 0.0);
  // Inside, the one-layer field is half the two-layer one (same lattice).
  EXPECT_NEAR(top.depth.at(5, 5), 0.5 * all.depth.at(5, 5), 1e-12);
  SnapshotData flat = s;
  flat.header.dimension = 2;
  RunConstants c2 = constants(dp, h);
  c2.dimension = 2;
  EXPECT_THROW(column_fields(flat, c2, grid), std::invalid_argument);
}

TEST(PostColumnFields, WaterOutsideTheClipBoxDoesNotReachIn) {
  const double dp = 0.01, h = 1.5 * dp;
  // A reservoir of water for x < 0 behind a wall at x = 0, nothing beyond.
  const SnapshotData s = uniform_layer(dp, h, -0.2, 0, 20, 10, 3, 0, 1000, {0, 0, 0});
  const GridSpec grid = GridSpec::covering(0, 0, 0.1, 0.1, 0.005);
  const ColumnFields open = column_fields(s, constants(dp, h), grid);
  ColumnOptions clip;
  clip.x_min = 0;
  const ColumnFields clipped = column_fields(s, constants(dp, h), grid, clip);
  // Without the clip the kernel carries the reservoir 2h = 0.03 m past the
  // wall; with it the map downstream of the wall is dry.
  EXPECT_GT(open.depth.at(0, 10), 0.001);
  for (double d : clipped.depth.values) EXPECT_EQ(d, 0.0);
}

class PostSnapshotSeries : public testing::IoTest {};

TEST_F(PostSnapshotSeries, ListsByTimeAndReadsTheConstants) {
  const RunDirectory dir = RunDirectory::create(path("run"), false);
  const SnapshotData s = uniform_layer(0.02, 0.03, 0, 0, 2, 2, 1, 0, 1000, {0, 0, 0});
  for (int k = 0; k < 4; ++k) testing::write_run_snapshot(dir, k, 0.1 * k, s, 998);
  const auto all = list_snapshots(dir.path());
  ASSERT_EQ(all.size(), 4u);
  EXPECT_DOUBLE_EQ(all[2].time, 0.2);
  const auto window = list_snapshots(dir.path(), 0.05, 0.25);
  ASSERT_EQ(window.size(), 2u);
  EXPECT_EQ(window[0].index, 1);
  EXPECT_EQ(nearest_snapshot(all, 0.26).index, 3);  // 0.3 is nearer than 0.2
  EXPECT_EQ(nearest_snapshot(all, 0.24).index, 2);
  const RunConstants c = read_run_constants(all[0].path);
  EXPECT_EQ(c.dimension, 3);
  EXPECT_DOUBLE_EQ(c.rho0, 998);
  EXPECT_EQ(c.kernel, 2);
  EXPECT_DOUBLE_EQ(c.particle_mass(), 998 * 0.02 * 0.02 * 0.02);
  EXPECT_THROW(list_snapshots(path("nothing-here")), IoError);
}

}  // namespace
}  // namespace damsph
