// `damsph depth` and `damsph hazard` end to end on a synthetic run: a sheet
// two particles deep (0.02 m) that advances at known times with u = 1 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_support.hpp"
#include "io/geotiff.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing_support::run_damsph;
namespace fs = std::filesystem;

struct Csv {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::getline(in, c.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    c.rows.push_back(cells);
  }
  return c;
}

class CliMaps : public testing::IoTest {
 protected:
  void SetUp() override {
    testing::IoTest::SetUp();
    const RunDirectory dir = RunDirectory::create(path("run"), false);
    const double dp = 0.01;
    for (int k = 0; k < 3; ++k)
      testing::write_run_snapshot(
          dir, k, 0.1 * k, testing::uniform_layer(dp, 1.5 * dp, 0, 0, 20 * (k + 1), 20, 2, 0, 1000, {1, 0, 0}));
  }
  const std::string grid = " --grid 0,0,0.8,0.2,0.02";
};

TEST_F(CliMaps, DepthWritesEnvelopesInstantsAndProfilesWithUnits) {
  const auto r = run_damsph("depth " + path("run") + grid +
                            " --times 0.19 --line 0,0.1,0.8,0.1,0.0075,0.002 --geotiff");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = path("run") + "/depth";
  const Csv env = read_csv(out + "/envelope.csv");
  EXPECT_EQ(env.header,
            "x [m],y [m],max_depth [m],max_speed [m/s],max_unit_discharge [m2/s],arrival_time [s]");
  ASSERT_EQ(env.rows.size(), 400u);  // 40 x 10 cells
  // Cell (15, 5): x = 0.31 m, reached by the sheet of t = 0.1; (35, 5): never.
  EXPECT_EQ(env.rows[5 * 40 + 15][0], "0.31");
  EXPECT_EQ(std::stod(env.rows[5 * 40 + 15][5]), 0.1);
  EXPECT_EQ(std::stod(env.rows[5 * 40 + 35][5]), -9999);
  EXPECT_TRUE(fs::exists(out + "/instants/depth_0002.csv"));  // nearest to 0.19
  EXPECT_TRUE(fs::exists(out + "/instants/depth_0002.tif"));
  EXPECT_FALSE(fs::exists(out + "/instants/depth_0000.csv"));
  EXPECT_EQ(read_csv(out + "/instants/depth_0002.csv").header,
            "x [m],y [m],depth [m],velocity_x [m/s],velocity_y [m/s],speed [m/s],unit_discharge [m2/s]");
  const Csv line = read_csv(out + "/profiles/line_1.csv");
  EXPECT_EQ(line.header,
            "time [s],s [m],x [m],y [m],depth [m],velocity_x [m/s],velocity_y [m/s],speed [m/s],"
            "unit_discharge [m2/s]");
  ASSERT_EQ(line.rows.size(), 401u);  // one instant, s = 0 ... 0.8 every 0.002
  // At s = 0.3 (station 150) the sheet of t = 0.2 is 0.02 m deep: the lattice
  // sum's error, under 1 % (test_post_column_fields).
  EXPECT_NEAR(std::stod(line.rows[150][4]), 0.02, 0.0002);
  EXPECT_NEAR(std::stod(line.rows[150][7]), 1.0, 1e-12);
  const GeoTiffContent tif = read_geotiff(out + "/envelope.tif");
  EXPECT_EQ(tif.nx, 40);
  EXPECT_EQ(tif.ny, 10);
  EXPECT_EQ(tif.bands.size(), 4u);
  // Writing again needs --overwrite.
  const auto again = run_damsph("depth " + path("run") + grid);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
}

TEST_F(CliMaps, HazardTableAndPrototypeGeoTiff) {
  const auto r = run_damsph("hazard " + path("run") + grid +
                            " --scale 30 --epsg 32632 --origin 500000,4990000 --point 0.1,0.1 --point 0.7,0.1"
                            " --time 0.2 --exposure E3 --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = path("run") + "/hazard";
  const Csv t = read_csv(out + "/points.csv");
  EXPECT_EQ(t.header,
            "point,x_model [m],y_model [m],x_prototype [m],y_prototype [m],time_model [s],"
            "time_prototype [s],depth_model [m],speed_model [m/s],unit_discharge_model [m2/s],"
            "depth_prototype [m],speed_prototype [m/s],unit_discharge_prototype [m2/s],"
            "defra_hazard_rating [-],resba,clausen_clark,arr2019,defra,swiss,risk_index [-]");
  ASSERT_EQ(t.rows.size(), 2u);
  // The second point is never reached: no class, no risk.
  EXPECT_EQ(t.rows[1][14], "dry");
  EXPECT_EQ(t.rows[1][18], "dry");
  EXPECT_EQ(t.rows[1].size(), 19u);  // the empty last cell has no text
  const auto& p = t.rows[0];
  EXPECT_DOUBLE_EQ(std::stod(p[3]), 500003);  // 500000 + 30 x 0.1
  EXPECT_DOUBLE_EQ(std::stod(p[5]), 0.2);
  // 0.02 m to the lattice sum's 1 % -> 0.6 m; u = sqrt(30) m/s;
  // u*y = 0.02 x 164.3 = 3.29 m2/s: V70, partial damage (u >= 2), ARR H6
  // (u > 4), Swiss high (u*y > 2), Defra HR = 0.6 (5.48 + 0.5) + 1 = 4.6: all.
  EXPECT_NEAR(std::stod(p[10]), 0.6, 0.006);
  EXPECT_NEAR(std::stod(p[11]), std::sqrt(30.0), 1e-9);
  EXPECT_EQ(p[14], "V70");
  EXPECT_EQ(p[15], "partial damage");
  EXPECT_EQ(p[16], "H6");
  EXPECT_EQ(p[17], "danger for all");
  EXPECT_EQ(p[18], "high");
  EXPECT_DOUBLE_EQ(std::stod(p[19]), 2.1);  // 0.7 x 3
  const GeoTiffContent proto = read_geotiff(out + "/hazard_prototype.tif");
  EXPECT_DOUBLE_EQ(proto.transform[0], 500000);
  EXPECT_DOUBLE_EQ(proto.transform[1], 0.6);
  EXPECT_DOUBLE_EQ(proto.transform[3], 4990000 + 30 * 0.2);
  EXPECT_NE(proto.projection_wkt.find("32632"), std::string::npos);
  EXPECT_EQ(proto.bands.size(), 11u);
  EXPECT_TRUE(fs::exists(out + "/hazard_model.tif"));
  const Csv env = read_csv(out + "/hazard_envelope.csv");
  EXPECT_EQ(env.header.substr(0, 40), "x [m],y [m],max_depth_model [m],max_spee");
  EXPECT_FALSE(fs::exists(out + "/hazard_resba_loss.png"));
}

// A reservoir 3 particles deep against a wall one particle thick at
// x = 0.005 m, on a floor, nothing downstream: every map of `damsph hazard`
// and `damsph depth` (envelopes, arrival times, profiles) leaves the far side
// of the wall dry, as test_post_wall_occlusion.cpp shows for the sums.
TEST_F(CliMaps, MapsLeaveTheFarSideOfAWallDry) {
  const RunDirectory dir = RunDirectory::create(path("walled"), false);
  const double dp = 0.01;
  for (int k = 0; k < 2; ++k) {
    SnapshotData s = testing::uniform_layer(dp, 1.5 * dp, -0.2, -0.1, 20, 20, 3, 0, 1000, {0.5, 0, 0});
    testing::add_wall_and_floor(s, dp, 0.5 * dp, -0.15, 0.15, 6, 0, -0.25, 0.2);
    testing::write_run_snapshot(dir, k, 0.1 * k, s);
  }
  const std::string g = " --grid -0.24,-0.12,0.1,0.12,0.005";
  ASSERT_EQ(run_damsph("hazard " + path("walled") + g + " --scale 30 --no-plots").exit_code, 0);
  ASSERT_EQ(run_damsph("depth " + path("walled") + g + " --line -0.1,0,0.1,0,0.0075,0.005").exit_code, 0);
  const Csv env = read_csv(path("walled") + "/hazard/hazard_envelope.csv");
  int far = 0, near = 0;
  for (const auto& row : env.rows) {
    const double x = std::stod(row[0]), y = std::stod(row[1]), depth = std::stod(row[2]);
    if (x > 0.005) {
      ++far;
      EXPECT_EQ(depth, 0.0) << x << " " << y;
    } else if (x < -0.035 && x > -0.165 && std::abs(y) < 0.065) {
      ++near;  // the reservoir beyond 2h of its edges: 3 dp, to the lattice sum's 1 %
      EXPECT_NEAR(depth, 0.03, 0.0003) << x << " " << y;
    }
  }
  EXPECT_GT(far, 500);
  EXPECT_GT(near, 500);
  const Csv depth_env = read_csv(path("walled") + "/depth/envelope.csv");
  for (const auto& row : depth_env.rows) {
    if (std::stod(row[0]) > 0.005) {
      EXPECT_EQ(std::stod(row[5]), -9999) << "arrival at x = " << row[0];
    }
  }
  const Csv line = read_csv(path("walled") + "/depth/profiles/line_1.csv");
  int beyond = 0;
  for (const auto& row : line.rows)
    if (std::stod(row[2]) > 0.005) {
      ++beyond;
      EXPECT_EQ(std::stod(row[4]), 0.0) << "profile at x = " << row[2];
    }
  EXPECT_GT(beyond, 10);
}

TEST_F(CliMaps, HazardPointEnvelopesAndAreasPerClassAgreeWithTheMaps) {
  const auto r = run_damsph("hazard " + path("run") + grid +
                            " --scale 30 --point 0.11,0.11 --point 0.51,0.11 --point 0.71,0.11 --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = path("run") + "/hazard";
  const Csv p = read_csv(out + "/points_envelope.csv");
  EXPECT_EQ(p.header,
            "point,x_model [m],y_model [m],x_prototype [m],y_prototype [m],arrival_time_model [s],"
            "arrival_time_prototype [s],max_depth_model [m],max_speed_model [m/s],"
            "max_unit_discharge_model [m2/s],max_depth_prototype [m],max_speed_prototype [m/s],"
            "max_unit_discharge_prototype [m2/s],defra_hazard_rating [-],resba,clausen_clark,arr2019,"
            "defra,swiss,risk_index [-]");
  ASSERT_EQ(p.rows.size(), 3u);
  // The points are cell centres of the grid: the maps' envelope rows there.
  const Csv env = read_csv(out + "/hazard_envelope.csv");
  ASSERT_EQ(env.rows.size(), 400u);
  const std::size_t cell[] = {5 * 40 + 5, 5 * 40 + 25, 5 * 40 + 35};
  for (int k = 0; k < 2; ++k) {
    const auto& e = env.rows[cell[k]];
    SCOPED_TRACE(k);
    // (The same sums at the same place; the point's coordinate and the
    // cell centre may differ in the last bit.)
    auto same = [](const std::string& a, const std::string& b) {
      EXPECT_NEAR(std::stod(a), std::stod(b), 1e-9 * std::abs(std::stod(b))) << a << " vs " << b;
    };
    EXPECT_EQ(p.rows[k][5], e[5]);  // arrival, model: a snapshot's time
    same(p.rows[k][6], e[9]);       // arrival, prototype
    same(p.rows[k][7], e[2]);       // max depth, model
    same(p.rows[k][8], e[3]);       // max speed, model
    same(p.rows[k][12], e[8]);      // max u*y, prototype
    EXPECT_EQ(p.rows[k][16], "H" + e[13]);  // ARR class
  }
  EXPECT_EQ(std::stod(p.rows[0][5]), 0.0);  // under the sheet from the start
  EXPECT_EQ(std::stod(p.rows[1][5]), 0.2);  // reached at the third snapshot
  EXPECT_EQ(p.rows[0][14], "V70");          // 0.02 m at 1 m/s: 3.3 m2/s at 1:30
  EXPECT_EQ(std::stod(p.rows[2][5]), -9999);  // never reached
  EXPECT_EQ(p.rows[2][14], "dry");
  EXPECT_EQ(p.rows[2][18], "dry");
  // Areas: each class's cells counted again from the map's class columns.
  const Csv a = read_csv(out + "/areas.csv");
  EXPECT_EQ(a.header, "scheme,class,code [-],cells [-],area_model [m2],area_prototype [m2]");
  const std::map<std::string, std::size_t> column{
      {"resba", 11}, {"clausen_clark", 12}, {"arr2019", 13}, {"defra", 14}, {"swiss", 15}};
  std::size_t wet = 0;
  for (const auto& e : env.rows) wet += e[5] != "-9999";
  EXPECT_GT(wet, 200u);  // about 30 x 10 cells
  ASSERT_EQ(a.rows.size(), 21u);
  std::map<std::string, std::size_t> sum;
  for (const auto& row : a.rows) {
    SCOPED_TRACE(row[0] + " " + row[1]);
    std::size_t n = 0;
    if (row[0] == "wetted") {
      n = wet;
    } else {
      for (const auto& e : env.rows) n += e[column.at(row[0])] == row[2];
      sum[row[0]] += n;
    }
    EXPECT_EQ(std::stoul(row[3]), n);
    EXPECT_NEAR(std::stod(row[4]), 0.0004 * static_cast<double>(n), 1e-15);
    EXPECT_NEAR(std::stod(row[5]), 900 * 0.0004 * static_cast<double>(n), 1e-12);
  }
  for (const auto& [scheme, n] : sum) EXPECT_EQ(n, wet) << scheme;
}

TEST_F(CliMaps, HazardDrawsPngMapsWhenPythonIsThere) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const auto r = run_damsph("hazard " + path("run") + grid + " --scale 30 -o " + path("h"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  if (r.output.find("warning") != std::string::npos) GTEST_SKIP() << r.output;  // no matplotlib
  for (const char* name : {"max_depth_prototype", "resba_loss", "arr2019_class", "defra_class"})
    EXPECT_TRUE(fs::exists(path("h") + "/hazard_" + name + ".png")) << name;
}

TEST_F(CliMaps, WithoutThePlotScriptTheMapsAreStillWrittenAndItExitsZero) {
  ::setenv("DAMSPH_PYTHON", path("no-scripts-here").c_str(), 1);
  const auto r = run_damsph("hazard " + path("run") + grid + " -o " + path("h"));
  ::unsetenv("DAMSPH_PYTHON");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: no figures"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("plot_hazard.py"), std::string::npos) << r.output;  // the command to run
  EXPECT_TRUE(fs::exists(path("h") + "/hazard_prototype.tif"));
  EXPECT_TRUE(fs::exists(path("h") + "/points.csv"));
}

TEST_F(CliMaps, BadInputIsAClearError) {
  auto r = run_damsph("depth " + path("run") + " --grid 0,0,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--grid"), std::string::npos) << r.output;
  r = run_damsph("depth " + path("run") + grid + " --line 0,0,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("two distinct points"), std::string::npos) << r.output;
  r = run_damsph("hazard " + path("run") + grid + " --point 1 --no-plots");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--point"), std::string::npos) << r.output;
  r = run_damsph("hazard " + path("nothing"));
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
}  // namespace damsph
