// Points files (MeasureTool) and boxes files (FlowTool) of post/, and the
// flow through a box of particles moving at a set velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/io_error.hpp"
#include "post/flow_boxes.hpp"
#include "post/points_file.hpp"
#include "post/snapshot_series.hpp"

namespace damsph {
namespace {

/// The message of the IoError that parsing `text` throws ("" if none).
template <class Parse>
std::string error_of(Parse&& parse, const std::string& text) {
  try {
    parse(text, "in.txt");
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(PostPointsFile, ListAndGrids) {
  const std::vector<Point3> p = parse_points(
      "# gauges\n"
      "POINTS\n0 0 1\n1, 0.5, -5   # a comment\n\n"
      "pointslist\n0 0 0\n1 0 0\n10 1 1\n"
      "POINTSENDLIST\n0 0 0\n0.1 0.2 0\n0.3 0.4 0\n",
      "in.txt");
  ASSERT_EQ(p.size(), 2u + 10u + 12u);
  EXPECT_EQ(p[0], (Point3{0, 0, 1}));
  EXPECT_EQ(p[1], (Point3{1, 0.5, -5}));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(p[2 + i], (Point3{1.0 * i, 0, 0}));
  // POINTSENDLIST: x 0..0.3 (4 points, x fastest), y 0..0.4 (3), z one.
  EXPECT_EQ(p[12], (Point3{0, 0, 0}));
  EXPECT_NEAR(p[15][0], 0.3, 1e-15);
  EXPECT_NEAR(p[16][1], 0.2, 1e-15);
  EXPECT_NEAR(p[23][0], 0.3, 1e-15);
  EXPECT_NEAR(p[23][1], 0.4, 1e-15);
}

TEST(PostPointsFile, MalformedInputNamesFileAndLine) {
  auto parse = [](const std::string& t, const std::string& f) { return parse_points(t, f); };
  EXPECT_NE(error_of(parse, "POINTS\n1 2\n").find("in.txt:2: error: expected a point as three numbers"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTS\n1 2 x\n").find("in.txt:2: error: 'x'"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTSLIST\n0 0 0\n1 1 1\n2 0 1\n").find("in.txt:4: error: the counts"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTSLIST\n0 0 0\n1 1 1\n2.5 1 1\n").find("in.txt:4:"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTSLIST\n0 0 0\n1 1 1\n").find("in.txt:1: error: POINTSLIST needs three lines"), std::string::npos);
  EXPECT_NE(error_of(parse, "\n\nGRID\n0 0 0\n").find("in.txt:3: error: expected POINTS"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTS\n0 0 0\nMOVE 1 0 0\n").find("in.txt:3: error: MOVE"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTSENDLIST\n0 0 0\n0 1 1\n1 1 1\n").find("in.txt:4: error: POINTSENDLIST: a step of 0"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTSENDLIST\n0 0 0\n1 1 1\n-1 1 1\n").find("behind"), std::string::npos);
  EXPECT_NE(error_of(parse, "POINTS\n").find("in.txt:1: error: POINTS is followed by no point"), std::string::npos);
  EXPECT_NE(error_of(parse, "# nothing\n").find("defines no point"), std::string::npos);
  EXPECT_EQ(parse_point_option("0.5,0,0.25", "--point"), (Point3{0.5, 0, 0.25}));
  EXPECT_THROW(parse_point_option("0.5,0", "--point"), IoError);
}

// The run's constants as every post-processing tool reads them from a
// snapshot: the kernel, rho0 and the symmetry plane from /Parameters as the
// solver writes them, the particle mass as the solver computes it; a
// snapshot without them is an error naming the file.
TEST(PostRunConstants, FromHeaderAndParameters) {
  SnapshotHeader head;
  head.dimension = 3;
  head.dp = 0.013;
  head.h = 0.0225;
  const KeyValues solver = {{"rho0", "1000"}, {"Kernel", "1 (cubic spline)"}, {"Symmetry", "1 (plane y = 0)"}};
  const RunConstants c = run_constants(head, solver, "part_0001.h5");
  EXPECT_EQ(c.kernel, 1);
  EXPECT_EQ(c.rho0, 1000);
  EXPECT_TRUE(c.mirror_y0);
  EXPECT_EQ(c.particle_mass(), 1000 * (0.013 * 0.013 * 0.013));  // the solver's mass_fluid
  EXPECT_FALSE(run_constants(head, {{"rho0", "1000"}, {"Kernel", "2 (Wendland C2)"}}, "f").mirror_y0);
  head.dimension = 2;
  EXPECT_FALSE(run_constants(head, solver, "f").mirror_y0);  // no symmetry plane in 2D
  const auto message = [&](const KeyValues& kv) {
    try {
      run_constants(head, kv, "part_0001.h5");
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"Kernel", "2"}}).find("part_0001.h5: the snapshot has no parameter 'rho0'"), std::string::npos);
  EXPECT_NE(message({{"rho0", "1000"}}).find("no parameter 'Kernel'"), std::string::npos);
  EXPECT_NE(message({{"rho0", "1000"}, {"Kernel", "3"}}).find("unknown Kernel 3"), std::string::npos);
  EXPECT_NE(message({{"rho0", "water"}, {"Kernel", "2"}}).find("rho0 = 'water' is not a number"), std::string::npos);
  EXPECT_NE(message({{"rho0", "-5"}, {"Kernel", "2"}}).find("rho0 = -5 is not positive"), std::string::npos);
  head.h = 0;
  EXPECT_NE(message(solver).find("h or dp is not positive"), std::string::npos);
}

TEST(PostFlowBoxes, FileFormsAndErrors) {
  const std::vector<FlowZone> zones = parse_flow_boxes(
      "BOX @gate\n0 0 0\n1 2 3\n"
      // The same unit cube as eight corners (FlowTool's order), rotated 45
      // degrees about z: bottom 1 2 3 4, then top 5 6 7 8 above them.
      "BOX @turned\n0 0 0\n0.7071067811865476 0.7071067811865476 0\n0 1.4142135623730951 0\n"
      "-0.7071067811865476 0.7071067811865476 0\n0 0 1\n0.7071067811865476 0.7071067811865476 1\n"
      "0 1.4142135623730951 1\n-0.7071067811865476 0.7071067811865476 1\n"
      "BOX @gate\n5 5 5\n6 6 6\n",
      "in.txt");
  ASSERT_EQ(zones.size(), 2u);
  EXPECT_EQ(zones[0].name, "gate");
  EXPECT_EQ(zones[0].boxes.size(), 2u);  // same name: one zone
  EXPECT_TRUE(zones[0].contains({0.5, 1.5, 2.5}));
  EXPECT_TRUE(zones[0].contains({5.5, 5.5, 5.5}));
  EXPECT_FALSE(zones[0].contains({3, 3, 3}));
  EXPECT_TRUE(zones[1].contains({0, 0.7, 0.5}));       // the centre
  EXPECT_FALSE(zones[1].contains({0.6, 0.1, 0.5}));    // inside the unrotated square, outside the turned one
  EXPECT_TRUE(zones[1].contains({0.3, 0.35, 0.5}));
  EXPECT_FALSE(zones[1].contains({0, 0.7, 1.1}));

  auto parse = [](const std::string& t, const std::string& f) { return parse_flow_boxes(t, f); };
  EXPECT_NE(error_of(parse, "BOX gate\n0 0 0\n1 1 1\n").find("in.txt:1: error: write the box as 'BOX @name'"), std::string::npos);
  EXPECT_NE(error_of(parse, "BOX @a\n0 0 0\n1 1 1\n2 2 2\n").find("in.txt:1: error: BOX @a has 3 points"), std::string::npos);
  EXPECT_NE(error_of(parse, "BOX @a\n1 0 0\n0 1 1\n").find("in.txt:1: error: the box's first point must be its minimum"), std::string::npos);
  EXPECT_NE(error_of(parse, "BOX @a\n0 0 0\n1 1\n").find("in.txt:3: error: expected a corner"), std::string::npos);
  EXPECT_NE(error_of(parse, "0 0 0\n").find("in.txt:1: error: expected 'BOX @name'"), std::string::npos);
  // Corners listed in the wrong order: a face is not planar.
  EXPECT_NE(error_of(parse, "BOX @a\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n").find("in.txt:1: error:"),
            std::string::npos);
}

// A block of particles (60 x 10 x 5 at dp = 0.01, density rho0: volume dp^3
// each) moves at u = 0.5 m/s in x through the box 0.2 <= x <= 0.3 that
// spans its whole cross-section A = 0.1 x 0.05 m. Between outputs 0.04 s
// apart it moves 2 dp, so while the box is inside the block two layers
// (2 x 10 x 5 = 100 particles) enter and 100 leave, and the flow is exactly
// u A = 2.5e-3 m3/s. Over the run every particle enters once and leaves once.
TEST(PostFlowBoxes, ParticlesAtASetVelocityGiveTheKnownFlow) {
  const std::vector<FlowZone> zones = parse_flow_boxes("BOX @box\n0.2 0 0\n0.3 0.1 0.05\n", "in.txt");
  FlowCounter counter(zones[0]);
  const double dp = 0.01, u = 0.5, dt = 0.04;
  std::size_t entered = 0, left = 0, full = 0;
  for (int n = 0; n <= 50; ++n) {
    FluidSample s;
    s.dimension = 3;
    s.dp = dp;
    s.h = 1.7 * dp;
    s.mass = 1000 * dp * dp * dp;
    s.time = n * dt;
    std::uint32_t id = 0;
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 60; ++i) {
          s.position.push_back({(i + 0.5) * dp - 0.6 + u * s.time, (j + 0.5) * dp, (k + 0.5) * dp});
          s.velocity.push_back({u, 0, 0});
          s.density.push_back(1000);
          s.pressure.push_back(0);
          s.id.push_back(id++);
        }
    const FlowRow row = counter.add(s);
    EXPECT_EQ(row.time, s.time);
    entered += row.entered;
    left += row.left;
    const double front_before = -0.005 + u * (n - 1) * dt, back_now = -0.595 + u * s.time;
    if (n > 0 && front_before > 0.3 && back_now < 0.2) {  // the box inside the block
      ++full;
      EXPECT_EQ(row.entered, 100u) << n;
      EXPECT_EQ(row.left, 100u) << n;
      EXPECT_EQ(row.particles, 500u) << n;
      // Sums of 100 equal volumes: round-off only.
      EXPECT_NEAR(row.inflow, u * 0.1 * 0.05, 1e-12) << n;
      EXPECT_NEAR(row.outflow, u * 0.1 * 0.05, 1e-12) << n;
      EXPECT_NEAR(row.volume, 0.1 * 0.1 * 0.05, 1e-12) << n;
      EXPECT_NEAR(row.entry_speed, u, 1e-15);
    }
    if (n == 0) {
      EXPECT_EQ(row.entered + row.left, 0u);
    }
  }
  EXPECT_GT(full, 20u);
  EXPECT_EQ(entered, 3000u);
  EXPECT_EQ(left, 3000u);
}

}  // namespace
}  // namespace damsph
