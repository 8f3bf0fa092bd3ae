// The summary that opens `damsph report`: every number of it recomputed from
// the CSV files it names, on a small synthetic run taken through the real
// `damsph flow`, `depth`, `hazard` and `front`. A block of water 0.2 x 0.2 m,
// two particles (0.02 m) deep, crosses x = 0 at 1 m/s: the 800 particles
// (8e-4 m3) enter the flow box [0, 0.3] m by 0.25 s: 200 in the first output
// interval (0.1 s), 600 in the second (0.15 s): 0.004 m3/s, the peak.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "io/run_directory.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing_support::run_damsph;
namespace fs = std::filesystem;

/// A CSV as rows of cells, '#' lines skipped; quoted cells ("1,234") kept whole.
std::vector<std::vector<std::string>> read_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

/// Columns by name (without the unit in brackets) -> cells.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  explicit Table(const std::string& path) {
    auto all = read_rows(path);
    if (all.empty()) ADD_FAILURE() << path << " is empty or missing";
    else {
      for (const std::string& h : all[0]) names.push_back(h.substr(0, h.find(" [")));
      rows.assign(all.begin() + 1, all.end());
    }
  }
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  std::string at(std::size_t row, const std::string& name) const {
    const std::size_t k = col(name);
    return k < rows[row].size() ? rows[row][k] : "";
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(at(row, name)); }
};

class AppReportSummary : public testing::IoTest {
 protected:
  void SetUp() override {
    testing::IoTest::SetUp();
    run_ = path("run");
    const RunDirectory dir = RunDirectory::create(run_, false);
    const double times[] = {0, 0.1, 0.25, 0.3};  // uneven output intervals
    for (int k = 0; k < 4; ++k) {
      SnapshotData s = testing::uniform_layer(0.01, 0.015, -0.25 + times[k], 0, 20, 20, 2, 0, 1000, {1, 0, 0});
      add_walls(s);
      testing::write_run_snapshot(dir, k, times[k], s);
    }
    // Two sessions (a resume restarts the wall clock): 1.5 s + 0.75 s.
    testing::write_text(run_ + "/steps.csv",
                        "step,time [s],dt [s],particles,excluded,wall [s]\n"
                        "1,0.1,0.1,1000,0,0.5\n2,0.2,0.1,1000,0,1.0\n3,0.25,0.05,1000,0,1.5\n"
                        "4,0.3,0.05,999,1,0.25\n5,0.3,0.0001,999,1,0.75\n");
    testing::write_text(run_ + "/resolved.txt", "# resolved\ndimension = 3\ndp = 0.01\nh = 0.015\n");
    testing::write_text(path("boxes.txt"), "BOX @breach\n0 -0.1 -0.05\n0.3 0.3 0.5\n");
    // In-run gauges: a water level, and a velocity gauge wet at 0.1 and
    // 0.3 s (horizontal speeds 1.0 and 1.3 m/s; 5 m/s while dry, not counted).
    fs::create_directories(run_ + "/gauges");
    testing::write_text(run_ + "/gauges/G7.csv",
                        "time [s],swl_x [m],swl_y [m],swl_z [m]\n0,-0.1,0.05,0.02\n0.1,-0.1,0.05,0.018\n"
                        "0.2,-0.1,0.05,0.021\n0.3,-0.1,0.05,0.015\n");
    testing::write_text(run_ + "/gauges/V1.csv",
                        "time [s],vx [m/s],vy [m/s],vz [m/s],kernel_sum [-],wet [-]\n0,0,0,0,0,0\n"
                        "0.1,0.6,0.8,5,0.9,1\n0.2,3,4,0,0.2,0\n0.3,1.2,0.5,0,1,1\n");
  }

  // A side wall along y = -0.005 (6 layers: taller than a floor) and a
  // gate of moving particles at x = -0.06, as the report draws them.
  static void add_walls(SnapshotData& s) {
    auto add = [&](double x, double y, double z, ParticleKind kind) {
      s.position.push_back({x, y, z});
      s.velocity.push_back({0, 0, 0});
      s.density.push_back(1000);
      s.pressure.push_back(0);
      s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
      s.mk.push_back(kind == ParticleKind::FixedBound ? 11 : 12);
      s.kind.push_back(kind);
    };
    for (int i = 0; i < 80; ++i)
      for (int k = 0; k < 6; ++k) add(-0.255 + 0.01 * i, -0.005, 0.005 + 0.01 * k, ParticleKind::FixedBound);
    for (int j = 0; j < 4; ++j) add(-0.06, 0.085 + 0.01 * j, 0.03, ParticleKind::MovingBound);
  }

  void analyse() {
    const std::string grid = " --grid 0,0,0.6,0.2,0.02";
    for (const std::string& command :
         {"flow " + run_ + " --boxes " + path("boxes.txt"), "depth " + run_ + grid,
          "hazard " + run_ + grid + " --scale 30 --point 0.02,0.1 --point 0.22,0.1 --point 0.55,0.1 --no-plots",
          "front " + run_ + " -o " + run_ + "/front --region 0 0 0.6 0.2 --no-plot"}) {
      const auto r = run_damsph(command);
      ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    }
  }

  std::string run_;
};

// Each quantity of the summary, recomputed from its source CSV.
double recompute(const std::string& run, const std::string& q, const std::string& source) {
  if (q == "run.dp") {
    std::ifstream in(run + "/" + source);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("dp = ", 0) == 0) return std::stod(line.substr(5));
    ADD_FAILURE() << "no dp in " << source;
    return NAN;
  }
  const Table t(run + "/" + source);
  if (source == "steps.csv") {
    const std::size_t last = t.rows.size() - 1;
    if (q == "run.particles") return t.number(last, "particles");
    if (q == "run.steps") return t.number(last, "step");
    if (q == "run.simulated_time") return t.number(last, "time");
    if (q == "run.excluded") return t.number(last, "excluded");
    if (q == "run.wall_time") {  // the last wall clock of each session, summed
      double total = 0;
      for (std::size_t k = 0; k < t.rows.size(); ++k)
        if (k == last || t.number(k + 1, "wall") < t.number(k, "wall")) total += t.number(k, "wall");
      return total;
    }
  }
  if (source == "flow/flow_breach.csv") {
    double volume = 0, peak = -1, peak_time = 0;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const double q_in = t.number(k, "inflow");
      if (k > 0) volume += q_in * (t.number(k, "time") - t.number(k - 1, "time"));
      if (q_in > peak) peak = q_in, peak_time = t.number(k, "time");
    }
    if (q == "breach.volume_released") return volume;
    if (q == "breach.peak_discharge") return peak;
    if (q == "breach.peak_time") return peak_time;
    if (q == "breach.end_time") return t.number(t.rows.size() - 1, "time");
  }
  if (source == "hazard/points_envelope.csv" && q.rfind("point.", 0) == 0) {
    const std::string name = q.substr(6, q.find('.', 6) - 6), column = q.substr(q.find('.', 6) + 1);
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      if (t.at(k, "point") == name) return t.number(k, column);
  }
  if (source == "hazard/areas.csv" && q.rfind("area.", 0) == 0) {
    // area.SCHEME.CLASS.(model|prototype|share)
    const std::string what = q.substr(q.rfind('.') + 1), key = q.substr(5, q.rfind('.') - 5);
    const std::string scheme = key.substr(0, key.find('.'));
    const std::string name = scheme == "wetted" ? "any" : key.substr(key.find('.') + 1);
    double wet_cells = 0;
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      if (t.at(k, "scheme") == "wetted") wet_cells = t.number(k, "cells");
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      if (t.at(k, "scheme") == scheme && t.at(k, "class") == name) {
        if (what == "model") return t.number(k, "area_model");
        if (what == "prototype") return t.number(k, "area_prototype");
        if (what == "share") return 100 * t.number(k, "cells") / wet_cells;
      }
  }
  if (source.rfind("gauges/", 0) == 0 && q.rfind("gauge.", 0) == 0) {
    const std::string what = q.substr(q.rfind('.') + 1);
    double top = -1e300, low = 1e300, first = -9999, fastest = -9999;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      if (what == "x") return t.number(0, "swl_x");
      if (what == "y") return t.number(0, "swl_y");
      if (what.find("level") != std::string::npos) {
        top = std::max(top, t.number(k, "swl_z"));
        low = std::min(low, t.number(k, "swl_z"));
      } else if (t.number(k, "wet") == 1) {
        if (first == -9999) first = t.number(k, "time");
        fastest = std::max(fastest, std::hypot(t.number(k, "vx"), t.number(k, "vy")));
      }
    }
    if (what == "max_level") return top;
    if (what == "min_level") return low;
    if (what == "last_level") return t.number(t.rows.size() - 1, "swl_z");
    if (what == "arrival_time") return first;
    if (what == "max_speed") return fastest;
  }
  ADD_FAILURE() << "a quantity the test does not know: " << q << " from " << source;
  return NAN;
}

std::string strip_commas(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ','), s.end());
  return s;
}

TEST_F(AppReportSummary, EveryNumberIsItsSourceCsvsAndLinksToIt) {
  analyse();
  const std::string out = path("elsewhere") + "/page.html";  // links must reach back into the run
  const auto r = run_damsph("report " + run_ + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = testing::read_text(out);
  const auto summary = read_rows(path("elsewhere") + "/page_summary.csv");
  ASSERT_GT(summary.size(), 1u);
  ASSERT_EQ(summary[0], (std::vector<std::string>{"quantity", "value", "unit", "source", "text"}));
  std::set<std::string> seen;
  for (std::size_t k = 1; k < summary.size(); ++k) {
    const auto& row = summary[k];
    ASSERT_EQ(row.size(), 5u);
    const std::string& q = row[0];
    SCOPED_TRACE(q);
    EXPECT_TRUE(seen.insert(q).second) << "twice";
    const std::string& source = row[3];
    ASSERT_TRUE(fs::exists(run_ + "/" + source)) << source;
    // The value: the source recomputed; classes are the source's text.
    if (q.rfind("point.", 0) == 0 &&
        (q.find(".resba") != std::string::npos || q.find(".clausen_clark") != std::string::npos ||
         q.find(".arr2019") != std::string::npos || q.find(".defra") != std::string::npos ||
         q.find(".swiss") != std::string::npos)) {
      const Table t(run_ + "/" + source);
      const std::string name = q.substr(6, q.find('.', 6) - 6), column = q.substr(q.find('.', 6) + 1);
      for (std::size_t i = 0; i < t.rows.size(); ++i) {
        if (t.at(i, "point") == name) {
          EXPECT_EQ(row[1], t.at(i, column));
        }
      }
      EXPECT_EQ(row[4], row[1]);
    } else {
      const double expected = recompute(run_, q, source);
      EXPECT_NEAR(std::stod(row[1]), expected, 1e-12 * std::max(1.0, std::abs(expected)));
      // The page's text is the value to three significant digits, or "dry".
      if (expected == -9999) {
        EXPECT_EQ(row[4], "dry");
      } else {
        EXPECT_NEAR(std::stod(strip_commas(row[4])), expected, 0.006 * std::abs(expected) + 1e-15) << row[4];
      }
    }
    // On the page: the text, a link to the source relative to the page.
    const std::string href = fs::relative(fs::path(run_) / source, path("elsewhere")).string();
    const std::string link = "data-q=\"" + q + "\" href=\"" + href + "\">" + row[4] + "</a>";
    EXPECT_NE(page.find(link), std::string::npos) << link;
  }
  // Known by construction: the block through the box, the two sessions.
  auto value = [&](const std::string& q) {
    for (const auto& row : summary)
      if (row[0] == q) return std::stod(row[1]);
    ADD_FAILURE() << "no " << q;
    return std::nan("");
  };
  EXPECT_NEAR(value("breach.volume_released"), 8e-4, 1e-15);
  EXPECT_NEAR(value("breach.peak_discharge"), 0.004, 1e-15);
  EXPECT_NEAR(value("breach.peak_time"), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(value("run.wall_time"), 2.25);
  EXPECT_EQ(value("run.particles"), 999);
  EXPECT_EQ(value("point.P1.arrival_time_model"), 0.1);  // the block reaches x = 0.05 m at 0.1 s
  EXPECT_NEAR(value("point.P2.arrival_time_model"), 0.3, 1e-15);  // 0.02 m beyond the block at 0.25 s
  EXPECT_EQ(value("point.P3.arrival_time_model"), -9999);
  EXPECT_EQ(value("gauge.G7.max_level"), 0.021);
  EXPECT_EQ(value("gauge.G7.last_level"), 0.015);
  EXPECT_EQ(value("gauge.V1.arrival_time"), 0.1);
  EXPECT_NEAR(value("gauge.V1.max_speed"), 1.3, 1e-15);
  // Complete: every point's numbers and every class with area.
  for (const char* p : {"P1", "P2", "P3"})
    for (const char* c : {"x_model", "arrival_time_model", "arrival_time_prototype", "max_depth_model",
                          "max_depth_prototype", "max_speed_model", "max_speed_prototype",
                          "max_unit_discharge_model", "max_unit_discharge_prototype", "resba",
                          "clausen_clark", "arr2019", "defra", "swiss"})
      EXPECT_TRUE(seen.count(std::string("point.") + p + "." + c)) << p << " " << c;
  const Table areas(run_ + "/hazard/areas.csv");
  for (std::size_t k = 0; k < areas.rows.size(); ++k) {
    const std::string key = areas.at(k, "scheme") == "wetted" ? "area.wetted."
                                                               : "area." + areas.at(k, "scheme") + "." + areas.at(k, "class") + ".";
    EXPECT_EQ(seen.count(key + "prototype"), areas.number(k, "cells") > 0 ? 1u : 0u) << key;
  }
  for (const char* q : {"run.dp", "run.simulated_time", "run.wall_time", "breach.volume_released",
                        "breach.peak_discharge", "area.wetted.model"})
    EXPECT_TRUE(seen.count(q)) << q;
  // The summary opens the page; the fronts leave out the dry first instant
  // and say so; the flood is an animation.
  const std::size_t first_section = page.find("<section");
  EXPECT_EQ(page.find("<h2>Summary</h2>"), page.find('>', first_section) + 1);
  EXPECT_NE(page.find("The 1 instant without water on the plain"), std::string::npos);
  EXPECT_NE(page.find("data:image/gif;base64,"), std::string::npos);
}

TEST_F(AppReportSummary, ASourceNotAsDamsphWritesItIsAnError) {
  analyse();
  testing::write_text(run_ + "/flow/flow_breach.csv", "time [s],volume [m3]\n0,0\n0.1,0.001\n");
  const auto r = run_damsph("report " + run_);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("flow_breach.csv: no column 'inflow'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(run_ + "/report.html"));
}

}  // namespace
}  // namespace damsph
