// Maps over time (src/post/map_envelope, line_profile, column sampler):
// envelopes of a known series, the arrival of a layer that appears at known
// times, profiles of a known linear field, the sampler against the grid maps.
#include <gtest/gtest.h>

#include <cmath>

#include "post/column_fields.hpp"
#include "post/hazard_maps.hpp"
#include "post/line_profile.hpp"
#include "post/map_envelope.hpp"
#include "post/snapshot_series.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing::fields_of;

using testing::uniform_layer;

TEST(PostMapEnvelope, IsTheMaximumOfAKnownSeriesAndTheFirstWetInstant) {
  GridSpec g;
  g.cell = 1;
  g.nx = 4;
  g.ny = 1;
  MapEnvelope env(g, 0.01);
  // Cell 0 wet from t = 0, cell 1 from t = 0.2, cell 2 only touched by 0.005
  // (under the threshold), cell 3 never.
  env.add(0.0, fields_of(g, {0.02, 0.0, 0.005, 0}, {1.0, 0, 9.0, 0}));
  env.add(0.1, fields_of(g, {0.05, 0.01, 0.0, 0}, {0.5, 7.0, 0, 0}));  // 0.01 is not > 0.01
  env.add(0.2, fields_of(g, {0.03, 0.04, 0.004, 0}, {2.0, 1.5, 3, 0}));
  EXPECT_EQ(env.instants, 3);
  const std::vector<double> max_depth{0.05, 0.04, 0.005, 0}, max_speed{2.0, 1.5, 0, 0},
      max_q{0.06, 0.06, 0, 0}, arrival{0.0, 0.2, kMapNoData, kMapNoData};
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(env.max_depth.values[k], max_depth[k]) << k;
    EXPECT_DOUBLE_EQ(env.max_speed.values[k], max_speed[k]) << k;  // wet instants only
    EXPECT_DOUBLE_EQ(env.max_unit_discharge.values[k], max_q[k]) << k;
    EXPECT_DOUBLE_EQ(env.arrival_time.values[k], arrival[k]) << k;
  }
  EXPECT_THROW(MapEnvelope(g, 0), std::invalid_argument);
}

class PostMapSeries : public testing::IoTest {};

TEST_F(PostMapSeries, ArrivalTimeOfALayerThatAdvancesAtKnownTimes) {
  const double dp = 0.01, h = 1.5 * dp;
  const RunDirectory dir = RunDirectory::create(path("run"), false);
  // Snapshot k (t = 0.1 k) holds a two-layer sheet over x in [0, 0.2 (k+1)).
  for (int k = 0; k < 3; ++k)
    testing::write_run_snapshot(dir, k, 0.1 * k,
                                uniform_layer(dp, h, 0, 0, 20 * (k + 1), 20, 2, 0, 1000, {1, 0, 0}));
  const auto series = list_snapshots(dir.path());
  const RunConstants run = read_run_constants(series[0].path);
  const GridSpec grid = GridSpec::covering(0, 0, 0.8, 0.2, 0.02);
  MapEnvelope env(grid, dp);  // the default threshold, one dp; the sheet is 2 dp deep
  for (const auto& e : series) env.add(e.time, column_fields(read_snapshot(e.path), run, grid));
  int checked = 0;
  for (int ix = 0; ix < grid.nx; ++ix) {
    const double x = grid.centre_x(ix);
    // Within 2h of a sheet's edge the kernel's smoothing decides; elsewhere
    // the answer is exact: the sheet's front passes x between snapshots.
    bool near_edge = false;
    for (double edge : {0.2, 0.4, 0.6}) near_edge |= std::abs(x - edge) < 2 * h;
    if (near_edge) continue;
    const double expected = x < 0.2 ? 0.0 : x < 0.4 ? 0.1 : x < 0.6 ? 0.2 : kMapNoData;
    EXPECT_DOUBLE_EQ(env.arrival_time.at(ix, 5), expected) << x;
    ++checked;
  }
  EXPECT_GT(checked, 25);
}

TEST(PostLineProfile, StationsAndBandOfTheThesis) {
  const LineSpec l = LineSpec::parse("0,0.35,1,0.35");  // default band 0.0075, step 0.002
  const auto st = profile_stations(l);
  ASSERT_EQ(st.size(), 501u);  // s = 0, 0.002, ..., 1.000
  EXPECT_NEAR(st.back().s, 1.0, 1e-12);
  ASSERT_EQ(st[10].samples.size(), 8u);  // the thesis' eight points
  EXPECT_NEAR(st[10].samples[0][1], 0.35 - 0.007, 1e-15);
  EXPECT_NEAR(st[10].samples[7][1], 0.35 + 0.007, 1e-15);
  EXPECT_NEAR(st[10].samples[3][0], 0.02, 1e-15);
  EXPECT_THROW(LineSpec::parse("0,0,0,0"), std::invalid_argument);
  EXPECT_THROW(LineSpec::parse("0,0,1"), std::invalid_argument);
  EXPECT_THROW(LineSpec::parse("0,0,1,x"), std::invalid_argument);
  EXPECT_THROW(LineSpec::parse("0,0,1,1,0.01,0"), std::invalid_argument);
}

TEST(PostLineProfile, ProfileOfALinearFieldAcrossADiagonalLine) {
  // A raster of f = 2 + 3x - 5y: bilinear interpolation between centres is
  // exact for it, and the band's samples lie symmetric about each station,
  // so the band mean is f at the station (to rounding).
  const GridSpec g = GridSpec::covering(0, 0, 1, 1, 0.01);
  Raster depth(g);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) depth.at(ix, iy) = 2 + 3 * g.centre_x(ix) - 5 * g.centre_y(iy);
  LineSpec l;
  l.x1 = 0.1;
  l.y1 = 0.2;
  l.x2 = 0.8;
  l.y2 = 0.9;
  l.half_width = 0.03;
  l.step = 0.01;
  const auto st = profile_stations(l);
  const auto values = line_profile(st, [&](double x, double y) {
    ColumnValue v;
    v.depth = sample_bilinear(depth, x, y);
    v.velocity_x = 1;
    return v;
  });
  ASSERT_EQ(values.size(), st.size());
  for (std::size_t k = 0; k < st.size(); ++k) {
    EXPECT_NEAR(values[k].depth, 2 + 3 * st[k].x - 5 * st[k].y, 1e-12) << k;
    EXPECT_NEAR(values[k].unit_discharge, values[k].depth, 1e-12);
  }
  // Along the line the field falls by (3 - 5) / sqrt(2) per metre.
  const double slope = (values.back().depth - values.front().depth) / (st.back().s - st.front().s);
  EXPECT_NEAR(slope, -2 / std::sqrt(2.0), 1e-10);
}

TEST(PostLineProfile, SamplerOfAUniformLayerGivesItsDepthAlongALine) {
  const double dp = 0.01, h = 1.5 * dp;
  const SnapshotData s = uniform_layer(dp, h, 0, 0, 60, 40, 4, 0, 1000, {0.3, -0.2, 0});
  RunConstants run;
  run.dimension = 3;
  run.dp = dp;
  run.h = h;
  const ColumnSampler sampler(s, run);
  const auto st = profile_stations(LineSpec::parse("0.1,0.2,0.5,0.2,0.0075,0.002"));
  const auto values = line_profile(st, [&](double x, double y) { return sampler.at(x, y); });
  for (const ProfileValue& v : values) {
    // The lattice-sum error of the 2D kernel, under 1 % (test_post_column_fields).
    EXPECT_NEAR(v.depth, 4 * dp, 0.01 * 4 * dp);
    EXPECT_NEAR(v.velocity_x, 0.3, 1e-12);
    EXPECT_NEAR(v.speed, std::hypot(0.3, 0.2), 1e-12);
  }
  // The sampler and the grid maps are the same sums.
  const GridSpec g = GridSpec::covering(0, 0, 0.6, 0.4, 0.05);
  const ColumnFields f = column_fields(s, run, g);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      EXPECT_EQ(f.depth.at(ix, iy), sampler.at(g.centre_x(ix), g.centre_y(iy)).depth);
}

TEST(PostHazardMaps, EnvelopeClassesAndNoDataWhereNeverWet) {
  GridSpec g;
  g.cell = 1;
  g.nx = 2;
  g.ny = 1;
  HazardSettings s;
  s.scale.length = 30;
  s.has_exposure = true;
  s.exposure = Exposure::E2;
  HazardEnvelope h(g, 0.001, s);
  // Cell 0: d = 0.02 m at u = 1 m/s, then d = 0.01 m at u = 2 m/s; cell 1 dry.
  h.add(0.0, fields_of(g, {0.02, 0}, {1.0, 0}));
  h.add(0.5, fields_of(g, {0.01, 0}, {2.0, 0}));
  const HazardEnvelope::Maps m = h.maps();
  const double L15 = 30 * std::sqrt(30.0);
  EXPECT_DOUBLE_EQ(m.depth.values[0], 0.6);
  EXPECT_DOUBLE_EQ(m.speed.values[0], 2 * std::sqrt(30.0));
  EXPECT_DOUBLE_EQ(m.unit_discharge.values[0], 0.02 * L15);  // both instants give 0.02 model
  EXPECT_DOUBLE_EQ(m.arrival_time.values[0], 0.0);
  // HR per instant (urban): 0.6 (5.48 + 0.5) + 1 vs 0.3 (10.95 + 0.5) + 1; the max.
  const double hr0 = 0.6 * (std::sqrt(30.0) + 0.5) + 1, hr1 = 0.3 * (2 * std::sqrt(30.0) + 0.5) + 1;
  EXPECT_NEAR(m.hazard_rating.values[0], std::max(hr0, hr1), 1e-12);
  EXPECT_EQ(m.resba.values[0], 70);  // u*y = 3.29 m2/s
  EXPECT_DOUBLE_EQ(m.risk.values[0], 1.4);
  for (const Raster* r : {&m.depth, &m.arrival_time, &m.resba, &m.arr2019, &m.risk})
    EXPECT_EQ(r->values[1], kMapNoData);
}

TEST(PostHazardMaps, ExposureZonesOverTheUniformGrade) {
  HazardSettings s;
  EXPECT_FALSE(exposure_at(s, 0, 0).has_value());  // no grade: no risk
  s.has_exposure = true;
  s.exposure = Exposure::E1;
  s.zones.push_back(ExposureZone::parse("E3:0,0,1,1"));
  s.zones.push_back(ExposureZone::parse("E2:0.5,0.5,2,2"));  // later: wins in the overlap
  EXPECT_EQ(*exposure_at(s, -0.1, 0.5), Exposure::E1);
  EXPECT_EQ(*exposure_at(s, 0.0, 0.0), Exposure::E3);  // edges belong to the zone
  EXPECT_EQ(*exposure_at(s, 0.25, 0.75), Exposure::E3);
  EXPECT_EQ(*exposure_at(s, 0.75, 0.75), Exposure::E2);
  EXPECT_EQ(*exposure_at(s, 1.5, 1.5), Exposure::E2);
  EXPECT_THROW(ExposureZone::parse("E3:0,0,1"), std::invalid_argument);
  EXPECT_THROW(ExposureZone::parse("E5:0,0,1,1"), std::invalid_argument);
  EXPECT_THROW(ExposureZone::parse("E3:1,0,0,1"), std::invalid_argument);
  EXPECT_THROW(ExposureZone::parse("0,0,1,1"), std::invalid_argument);
  // On a map: cells of 1 m at x = 0.5 (E3 zone) and 1.5 (uniform E1), both V70.
  GridSpec g;
  g.cell = 1;
  g.nx = 2;
  g.ny = 1;
  s.zones.pop_back();
  HazardEnvelope h(g, 0.001, s);
  h.add(0.0, fields_of(g, {1.0, 1.0}, {4.0, 4.0}));  // u*y = 4: V70
  const HazardEnvelope::Maps m = h.maps();
  EXPECT_DOUBLE_EQ(m.risk.values[0], 0.7 * 3);
  EXPECT_DOUBLE_EQ(m.risk.values[1], 0.7 * 1);
}

}  // namespace
}  // namespace damsph
