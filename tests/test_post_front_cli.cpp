// `damsph front` and `damsph sectors` end to end on a synthetic run: a
// one-layer disc of water whose radius grows linearly, compared with its
// exact circles as the "experiment".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "post/front_curves.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing_support::read_text;
using testing_support::run_damsph;

constexpr double pi = 3.14159265358979323846;
constexpr double dp = 0.01, frame = 0.02416, centre = 0.5;
double radius(int k) { return 0.1 + 0.05 * k; }  // m: 0.05 m per frame, 2.07 m/s

/// One layer of particles on the dp lattice whose centres lie within r of
/// (0.5, 0.5): its area is pi r^2 to the lattice's raggedness.
SnapshotData disc(double r) {
  SnapshotData s = testing::uniform_layer(dp, 1.5 * dp, 0, 0, 100, 100, 1, 0, 1000, {0, 0, 0});
  SnapshotData d = s;
  d.position.clear(), d.velocity.clear(), d.density.clear(), d.pressure.clear();
  d.id.clear(), d.mk.clear(), d.kind.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::hypot(s.position[i][0] - centre, s.position[i][1] - centre) >= r) continue;
    d.position.push_back(s.position[i]);
    d.velocity.push_back({1, 0, 0});
    d.density.push_back(1000);
    d.pressure.push_back(0);
    d.id.push_back(static_cast<std::uint32_t>(d.id.size()));
    d.mk.push_back(1);
    d.kind.push_back(ParticleKind::Fluid);
  }
  testing::add_boundary(d, {0.05, 0.05, 0.005});  // a wall particle, which never counts as water
  return d;
}

class PostFrontCli : public testing::IoTest {
 protected:
  /// Snapshots k = 0..6 at k * 0.02416 s (all but `skip`), and the exact
  /// circles as experimental fronts.
  void make_run(int skip = -1) {
    const RunDirectory dir = RunDirectory::create(path("run"), false);
    for (int k = 0; k <= 6; ++k)
      if (k != skip) testing::write_run_snapshot(dir, k, frame * k, disc(radius(k)));
    std::ofstream exp(path("exp.csv"));
    exp << "instant,time [s],polyline,x [m],y [m]\n";
    for (int k = 0; k <= 6; ++k)
      for (int j = 0; j <= 360; ++j) {  // point 360 repeats point 0: closed
        const double a = 2 * pi * (j % 360) / 360;
        exp << fmt::format("{},{},0,{},{}\n", k, frame * k, centre + radius(k) * std::cos(a),
                           centre + radius(k) * std::sin(a));
      }
  }
};

TEST_F(PostFrontCli, DiscFrontMatchesItsCircle) {
  make_run();
  const auto r = run_damsph(fmt::format("front {} -o {} --fps 41.388 --experiment {} "
                                        "--region 0 0 1 1 --cell 0.005 --no-plot",
                                        path("run"), path("out"), path("exp.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const std::vector<FrontInstant> fronts = read_front_csv(path("out/front.csv"));
  ASSERT_EQ(fronts.size(), 7u);
  for (const FrontInstant& f : fronts) {
    EXPECT_DOUBLE_EQ(f.time, frame * f.instant);  // the snapshot's time
    ASSERT_EQ(f.lines.size(), 1u);
    EXPECT_TRUE(f.lines[0].closed);
    // The dp/2 depth contour of a one-layer sheet lies on the sheet's edge
    // (by symmetry of the kernel at a straight edge); the lattice disc's
    // edge is ragged by dp/2 round the circle: allow dp/2 plus the cell.
    for (const Point2& p : f.lines[0].points)
      EXPECT_NEAR(std::hypot(p[0] - centre, p[1] - centre), radius(f.instant), 0.5 * dp + 0.005)
          << f.instant;
  }
  // The comparison: one row per experimental instant.
  const std::string cmp = read_text(path("out/front_comparison.csv"));
  EXPECT_EQ(cmp.substr(0, cmp.find('\n')),
            "instant,model time [s],experiment time [s],mean distance [m],max distance [m],"
            "model wet area [m2],experiment wet area [m2],intersection [m2],union [m2],iou");
  std::ifstream in(path("out/front_comparison.csv"));
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    double v[10];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1],
                          &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]),
              10)
        << line;
    const double R = radius(static_cast<int>(v[0]));
    EXPECT_LE(v[3], 0.5 * dp);          // mean distance: within the raggedness
    EXPECT_LE(v[4], 0.5 * dp + 0.005);  // max: as the points above
    // Areas differ by at most the band of +-(dp/2 + cell) round the circle,
    // 2 pi R (dp/2 + cell); the IoU by that over the area.
    const double band = 2 * pi * R * (0.5 * dp + 0.005);
    EXPECT_NEAR(v[5], pi * R * R, band);
    EXPECT_NEAR(v[6], pi * R * R, band);
    EXPECT_GE(v[9], 1 - band / (pi * R * R));
    ++rows;
  }
  EXPECT_EQ(rows, 7);
  EXPECT_NE(read_text(path("out/front_instants.csv")).find("part_0003.h5"), std::string::npos);

  // Without --overwrite the folder's front.csv is kept.
  const auto again = run_damsph(fmt::format("front {} -o {} --no-plot", path("run"), path("out")));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
}

TEST_F(PostFrontCli, SectorsOfTheExactAndModelFronts) {
  make_run();
  ASSERT_EQ(run_damsph(fmt::format("front {} -o {} --fps 41.388 --region 0 0 1 1 --cell 0.005 "
                                   "--no-plot",
                                   path("run"), path("out")))
                .exit_code,
            0);
  const auto r = run_damsph(fmt::format("sectors {} {} --labels exp sph --impact 0.5 0.5 "
                                        "--axis 0 1 -o {} --no-plot",
                                        path("exp.csv"), path("out/front.csv"), path("sec")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path("sec/sectors.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "source,sector,centre angle [deg],instant,time [s],reach [m],"
                  "cumulative distance [m],speed [m/s],rolling speed [m/s]");
  int exact_rows = 0, model_rows = 0;
  while (std::getline(in, line)) {
    char source[8];
    int sector, instant;
    double angle, t, reach;
    ASSERT_GE(std::sscanf(line.c_str(), "%3[a-z],%d,%lf,%d,%lf,%lf", source, &sector, &angle,
                          &instant, &t, &reach),
              6)
        << line;
    if (std::string(source) == "exp") {
      // Vertices on the circle: the reach is the radius (rounding of the
      // printed points); the rolling speed is 0.05 m per frame exactly for
      // linear growth, where there is a previous frame in the window.
      EXPECT_NEAR(reach, radius(instant), 1e-9);
      const double rolling = std::stod(line.substr(line.rfind(',') + 1));
      EXPECT_NEAR(rolling, 0.05 / frame, 1e-6);
      ++exact_rows;
    } else {
      EXPECT_NEAR(reach, radius(instant), 0.5 * dp + 0.005);  // as in DiscFrontMatchesItsCircle
      ++model_rows;
    }
  }
  EXPECT_EQ(exact_rows, 11 * 7);
  EXPECT_EQ(model_rows, 11 * 7);

  // Bad input: a label short, a malformed front file (named with its line).
  const auto labels = run_damsph(fmt::format("sectors {} {} --labels exp --impact 0.5 0.5 -o {} "
                                             "--no-plot --overwrite",
                                             path("exp.csv"), path("out/front.csv"), path("sec")));
  EXPECT_EQ(labels.exit_code, 1);
  EXPECT_NE(labels.output.find("1 labels for 2 front files"), std::string::npos) << labels.output;
  std::ofstream(path("bad.csv")) << "instant,time [s],polyline,x [m],y [m]\n0,0,0,x,0.5\n";
  const auto bad = run_damsph(fmt::format("sectors {} --impact 0.5 0.5 -o {} --no-plot --overwrite",
                                          path("bad.csv"), path("sec")));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find(path("bad.csv") + ":2: column 4 (x)"), std::string::npos) << bad.output;
}

TEST_F(PostFrontCli, FarSnapshotAndBadExperimentAreReported) {
  make_run(3);
  const auto r = run_damsph(fmt::format("front {} -o {} --fps 41.388 --instants 3 "
                                        "--region 0 0 1 1 --no-plot",
                                        path("run"), path("out")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("instant 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("more than half a frame away"), std::string::npos) << r.output;
  // Without a Python the figures are skipped with a warning; the CSV files stand.
  ::setenv("DAMSPH_PYTHON", "/nonexistent/python3", 1);
  const auto no_python = run_damsph(fmt::format("front {} -o {} --instants 2 --region 0 0 1 1 "
                                                "--overwrite",
                                                path("run"), path("out")));
  ::unsetenv("DAMSPH_PYTHON");
  EXPECT_EQ(no_python.exit_code, 0) << no_python.output;
  EXPECT_NE(no_python.output.find("warning: no figures"), std::string::npos) << no_python.output;
  EXPECT_EQ(read_front_csv(path("out/front.csv")).size(), 1u);
  std::ofstream(path("bad.csv")) << "instant,time [s],polyline,x [m],y [m]\n0,0,0,0.5,0.5\n0,0,0,0.5\n";
  const auto bad = run_damsph(fmt::format("front {} -o {} --experiment {} --no-plot --overwrite",
                                          path("run"), path("out"), path("bad.csv")));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find(path("bad.csv") + ":3:"), std::string::npos) << bad.output;
}

TEST_F(PostFrontCli, HalfDiscAtTheWallGivesAnOpenFront) {
  // Water 3 layers deep over the half disc x >= 0, r < 0.3 about (0, 0.5)
  // (a flood spreading from a breach at the wall x = 0), mapped from the wall
  // on: the outline's piece along the map's edge is not front, so the front
  // is one open arc from wall to wall.
  const RunDirectory dir = RunDirectory::create(path("run"), false);
  SnapshotData s = testing::uniform_layer(dp, 1.5 * dp, 0, 0, 100, 100, 3, 0, 1000, {0, 0, 0});
  SnapshotData d = s;
  d.position.clear(), d.velocity.clear(), d.density.clear(), d.pressure.clear();
  d.id.clear(), d.mk.clear(), d.kind.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::hypot(s.position[i][0], s.position[i][1] - 0.5) >= 0.3) continue;
    d.position.push_back(s.position[i]);
    d.velocity.push_back({0.5, 0, 0});
    d.density.push_back(1000);
    d.pressure.push_back(0);
    d.id.push_back(static_cast<std::uint32_t>(d.id.size()));
    d.mk.push_back(1);
    d.kind.push_back(ParticleKind::Fluid);
  }
  testing::write_run_snapshot(dir, 0, 0.1, d);
  // The experiment: the open semicircle, closed along the wall for its area.
  std::ofstream exp(path("exp.csv"));
  exp << "instant,time [s],polyline,x [m],y [m]\n";
  for (int j = 0; j <= 180; ++j) {
    const double a = pi * (j - 90) / 180;
    exp << fmt::format("0,0.1,0,{},{}\n", 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a));
  }
  exp.close();
  const double cell = 0.005, h = 1.5 * dp;
  const auto r = run_damsph(fmt::format("front {} -o {} --experiment {} --region 0 0 1 1 "
                                        "--cell {} --no-plot",
                                        path("run"), path("out"), path("exp.csv"), cell));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<FrontInstant> fronts = read_front_csv(path("out/front.csv"));
  ASSERT_EQ(fronts.size(), 1u);
  ASSERT_EQ(fronts[0].lines.size(), 1u);
  const Polyline& arc = fronts[0].lines[0];
  EXPECT_FALSE(arc.closed);
  // Its ends are the first crossings inside the map, within a cell of the wall.
  EXPECT_LE(arc.points.front()[0], 1.5 * cell);
  EXPECT_LE(arc.points.back()[0], 1.5 * cell);
  // The water's edge is at r = 0.3 to the lattice's raggedness dp/2; the
  // dp/2 contour of 3 dp of water lies outside it (half the depth, 1.5 dp,
  // is on the edge) but within the kernel's support 2h, each to a cell.
  for (const Point2& p : arc.points) {
    const double rr = std::hypot(p[0], p[1] - 0.5);
    EXPECT_GE(rr, 0.3 - 0.5 * dp - cell);
    EXPECT_LE(rr, 0.3 + 0.5 * dp + 2 * h + cell);
  }
  // The wetted areas: both half discs, the experiment's closed along the
  // wall; they differ by the band between the edge and the contour.
  std::ifstream in(path("out/front_comparison.csv"));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  const double iou = std::stod(line.substr(line.rfind(',') + 1));
  const double half = pi * 0.3 * 0.3 / 2;
  const double band = pi * 0.3 * (0.5 * dp + 2 * h + cell);
  EXPECT_GE(iou, 1 - band / half);
  EXPECT_LT(iou, 1.0);
}

}  // namespace
}  // namespace damsph
