// What rank 0 of a parallel run sends the others once it has read the case
// (src/parallel/settings_packing, byte_stream): the resolved settings of
// the shipped cases come back field for field, motion tables and gauges
// included, and a cut message is an error, not a run with made-up settings.
#include <gtest/gtest.h>

#include <cstring>

#include "parallel/settings_packing.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

std::vector<std::byte> packed(const SolverSettings& s) {
  ByteWriter out;
  out(s);
  return out.bytes();
}

SolverSettings unpacked(const std::vector<std::byte>& bytes) {
  SolverSettings s;
  ByteReader in(bytes);
  in(s);
  EXPECT_TRUE(in.at_end());
  return s;
}

// Repacking what was unpacked gives the same bytes: every field written is
// read back into its own place (settings_packing.cpp's size checks make
// sure no field is left out of the list).
void expect_round_trip(const SolverSettings& s) {
  const std::vector<std::byte> bytes = packed(s);
  const SolverSettings back = unpacked(bytes);
  EXPECT_EQ(packed(back), bytes);
  EXPECT_EQ(back.dp, s.dp);
  EXPECT_EQ(back.h, s.h);
  EXPECT_EQ(back.speed_of_sound, s.speed_of_sound);
  EXPECT_EQ(back.step_algorithm, s.step_algorithm);
  EXPECT_EQ(std::memcmp(&back.domain_max, &s.domain_max, sizeof(Point3)), 0);
  ASSERT_EQ(back.motions.size(), s.motions.size());
  for (std::size_t m = 0; m < s.motions.size(); ++m) {
    EXPECT_EQ(back.motions[m].mk, s.motions[m].mk);
    ASSERT_EQ(back.motions[m].segments.size(), s.motions[m].segments.size());
    for (std::size_t k = 0; k < s.motions[m].segments.size(); ++k) {
      EXPECT_EQ(back.motions[m].segments[k].type, s.motions[m].segments[k].type);
      EXPECT_EQ(back.motions[m].segments[k].table_time, s.motions[m].segments[k].table_time);
      EXPECT_EQ(back.motions[m].segments[k].table_values, s.motions[m].segments[k].table_values);
    }
  }
  ASSERT_EQ(back.gauges.size(), s.gauges.size());
  for (std::size_t g = 0; g < s.gauges.size(); ++g) {
    EXPECT_EQ(back.gauges[g].name, s.gauges[g].name);
    EXPECT_EQ(back.gauges[g].compute_dt, s.gauges[g].compute_dt);
  }
}

TEST(ParallelSettings, ShippedCasesComeBackFieldForField) {
  // Coarse dp: the settings, not the particles, are under test.
  for (const auto& [name, dp] : std::vector<std::pair<std::string, double>>{
           {"cases/dambreak-2d.xml", 0}, {"cases/turin-flat-reduced.xml", 0.03}, {"cases/spheric-dambreak-3d.xml", 0.04}}) {
    SCOPED_TRACE(name);
    const testing_support::LoadedCase c = testing_support::load_case(testing_support::source_path(name), dp);
    expect_round_trip(c.settings);
  }
}

TEST(ParallelSettings, MotionTablesAndEveryGaugeTypeComeBack) {
  SolverSettings s;
  s.dp = 0.005, s.h = 0.0071, s.boundary = 2, s.slip_mode = 3, s.shifting = 3, s.bed_manning = 0.0093;
  MotionSpec m;
  m.mkbound = 3, m.mk = 14, m.start = 0.1, m.finish = 2;
  MotionSegment table;
  table.type = MotionSegment::Type::RectilinearFile;
  table.table_file = "gate.csv";
  table.table_time = {0, 0.05, 0.095};
  table.table_values = {std::vector<double>{0, 0, 0}, std::vector<double>{}, std::vector<double>{0, 0.02, 0.04}};
  MotionSegment turn;
  turn.type = MotionSegment::Type::RotationSinusoidal, turn.axis_p2 = Point3{0, 1, 0}, turn.phase = Point3{1, 2, 3};
  m.segments = {table, turn};
  s.motions = {m, MotionSpec{}};
  for (GaugeSpec::Type type : {GaugeSpec::Type::Velocity, GaugeSpec::Type::Swl, GaugeSpec::Type::MaxZ}) {
    GaugeSpec g;
    g.type = type, g.name = "gauge " + std::to_string(static_cast<int>(type)), g.point2 = Point3{1, 2, 3};
    s.gauges.push_back(g);
  }
  expect_round_trip(s);
}

TEST(ParallelSettings, ACutMessageIsAnError) {
  SolverSettings s;
  s.gauges.resize(2);
  const std::vector<std::byte> bytes = packed(s);
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}, bytes.size() / 2, bytes.size() - 1}) {
    const std::vector<std::byte> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep));
    SolverSettings back;
    ByteReader in(cut);
    EXPECT_THROW(in(back), std::runtime_error) << keep << " of " << bytes.size() << " bytes";
  }
}

}  // namespace
}  // namespace damsph
