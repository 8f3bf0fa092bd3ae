// The numbers of a hazard summary (src/post/hazard_summary): wetted areas per
// class of a map whose classes are known by hand, and the envelopes at
// points against the maps' envelopes at the same places.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "post/hazard_summary.hpp"
#include "post/snapshot_series.hpp"
#include "post_support.hpp"

namespace damsph {
namespace {

using testing::fields_of;

TEST(PostHazardSummary, AreasPerClassOfAMapOfKnownClasses) {
  GridSpec g;
  g.cell = 0.5;  // 0.25 m2 a cell; 225 m2 at 1:30
  g.nx = 3;
  g.ny = 2;
  HazardSettings s;
  s.scale.length = 30;
  HazardEnvelope h(g, 0.003, s);
  // Two cells of d = 0.005 m at u = 0.1 m/s (prototype 0.15 m, 0.55 m/s,
  // 0.08 m2/s: H1, V0, inundation, HR 0.16 low, Swiss low); one of d = 0.1 m
  // at u = 1 m/s (3 m, 5.5 m/s, 16 m2/s: H6, V100, total destruction, HR 18.9
  // danger for all, Swiss high); one touched by 0.002 m (under the wet depth)
  // and two dry cells: in no class.
  h.add(0.0, fields_of(g, {0, 0.005, 0.005, 0.1, 0.002, 0}, {0, 0.1, 0.1, 1.0, 3.0, 0}));
  const std::vector<ClassArea> areas = class_areas(h.maps(), s.scale);
  ASSERT_EQ(areas.size(), 4u + 3u + 6u + 4u + 3u + 1u);  // every class of every convention, then "wetted"
  std::map<std::string, std::size_t> cells;
  std::map<std::string, std::size_t> per_scheme;
  for (const ClassArea& a : areas) {
    cells[a.scheme + "/" + a.name] = a.cells;
    if (a.scheme != "wetted") per_scheme[a.scheme] += a.cells;
    EXPECT_DOUBLE_EQ(a.area_model, 0.25 * static_cast<double>(a.cells)) << a.scheme << " " << a.name;
    EXPECT_DOUBLE_EQ(a.area_prototype, 900 * a.area_model) << a.scheme << " " << a.name;
  }
  const std::map<std::string, std::size_t> expected{
      {"resba/V0", 2},           {"resba/V30", 0},          {"resba/V70", 0},
      {"resba/V100", 1},         {"clausen_clark/inundation", 2},
      {"clausen_clark/partial damage", 0},                  {"clausen_clark/total destruction", 1},
      {"arr2019/H1", 2},         {"arr2019/H2", 0},         {"arr2019/H3", 0},
      {"arr2019/H4", 0},         {"arr2019/H5", 0},         {"arr2019/H6", 1},
      {"defra/low", 2},          {"defra/danger for some", 0}, {"defra/danger for most", 0},
      {"defra/danger for all", 1}, {"swiss/low", 2},        {"swiss/moderate", 0},
      {"swiss/high", 1},         {"wetted/any", 3}};
  EXPECT_EQ(cells, expected);
  for (const auto& [scheme, n] : per_scheme) EXPECT_EQ(n, 3u) << scheme;  // each adds up to the wetted area
  EXPECT_EQ(areas.back().scheme, "wetted");
  EXPECT_DOUBLE_EQ(areas.back().area_prototype, 675);
  EXPECT_EQ(areas[3].code, 100);  // RESBA's code is its loss %, as in hazard_envelope.csv
}

// A sheet 0.02 m deep at u = 1 m/s over [0, 0.2 (k + 1)) x [0, 0.2) at t = 0.1 k.
SnapshotData sheet(int k) { return testing::uniform_layer(0.01, 0.015, 0, 0, 20 * (k + 1), 20, 2, 0, 1000, {1, 0, 0}); }

TEST(PostHazardSummary, PointEnvelopesAreTheMapsEnvelopesAtThePoints) {
  RunConstants run;
  run.dimension = 3;
  run.dp = 0.01;
  run.h = 0.015;
  HazardSettings s;
  s.scale.length = 30;
  s.has_exposure = true;
  s.exposure = Exposure::E1;
  s.zones.push_back(ExposureZone::parse("E3:0,0,0.2,0.2"));
  const GridSpec g = GridSpec::covering(0, 0, 0.8, 0.2, 0.02);
  // Points at the centres of cells (4, 4), (24, 4) and (35, 4).
  PointEnvelope points({{0.09, 0.09}, {0.49, 0.09}, {0.71, 0.09}}, 0.01, s);
  HazardEnvelope maps(g, 0.01, s);
  for (int k = 0; k < 3; ++k) {
    const ColumnSampler sampler(sheet(k), run);
    points.add(0.1 * k, sampler);
    maps.add(0.1 * k, column_fields(sampler, g));
  }
  const std::vector<PointEnvelope::Row> rows = points.rows();
  ASSERT_EQ(rows.size(), 3u);
  const HazardEnvelope::Maps m = maps.maps();
  const MapEnvelope& e = maps.envelope();
  const int cells[] = {4 * g.nx + 4, 4 * g.nx + 24, 4 * g.nx + 35};
  for (int p = 0; p < 3; ++p) {
    const std::size_t c = static_cast<std::size_t>(cells[p]);
    SCOPED_TRACE(p);
    EXPECT_EQ(rows[p].max_depth, e.max_depth.values[c]);
    EXPECT_EQ(rows[p].wet, e.arrival_time.values[c] != kMapNoData);
    if (!rows[p].wet) continue;
    EXPECT_EQ(rows[p].max_speed, e.max_speed.values[c]);
    EXPECT_EQ(rows[p].max_unit_discharge, e.max_unit_discharge.values[c]);
    EXPECT_EQ(rows[p].arrival_time, e.arrival_time.values[c]);
    EXPECT_EQ(rows[p].arrival_time_prototype, m.arrival_time.values[c]);
    EXPECT_EQ(rows[p].prototype.depth, m.depth.values[c]);
    EXPECT_EQ(rows[p].prototype.hazard_rating, m.hazard_rating.values[c]);
    EXPECT_EQ(static_cast<int>(rows[p].prototype.resba), m.resba.values[c]);
    EXPECT_EQ(rows[p].prototype.arr2019, m.arr2019.values[c]);
    EXPECT_EQ(rows[p].prototype.defra, m.defra.values[c]);
    EXPECT_EQ(rows[p].prototype.swiss, m.swiss.values[c]);
    EXPECT_EQ(rows[p].prototype.risk, m.risk.values[c]);  // the grade of the point, as of its cell
  }
  // Known values: the first point is under the sheet from t = 0, the second
  // from t = 0.2 s, the third never; 0.02 m at 1 m/s is 3.3 m2/s at 1:30, V70.
  EXPECT_EQ(rows[0].arrival_time, 0.0);
  EXPECT_EQ(rows[1].arrival_time, 0.2);
  EXPECT_DOUBLE_EQ(rows[1].arrival_time_prototype, 0.2 * std::sqrt(30.0));
  EXPECT_FALSE(rows[2].wet);
  EXPECT_EQ(rows[2].arrival_time, kMapNoData);
  EXPECT_NEAR(rows[0].max_depth, 0.02, 0.0002);
  EXPECT_NEAR(rows[0].max_speed, 1.0, 1e-12);
  EXPECT_EQ(rows[0].prototype.resba, ResbaClass::V70);
  EXPECT_DOUBLE_EQ(rows[0].prototype.risk, 0.7 * 3);  // in the E3 zone
  EXPECT_DOUBLE_EQ(rows[1].prototype.risk, 0.7 * 1);  // outside: the uniform E1
  EXPECT_THROW(PointEnvelope({}, 0.01, s), std::invalid_argument);
}

}  // namespace
}  // namespace damsph
