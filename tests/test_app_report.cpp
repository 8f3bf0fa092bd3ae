// `damsph report` and `damsph isosurface` end to end on a synthetic run
// folder: the page holds what the folder holds, and says what is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "cli_support.hpp"
#include "io/run_directory.hpp"
#include "post_support.hpp"
#include "test_io_support.hpp"

namespace damsph {
namespace {

using testing_support::run_damsph;

class AppReport : public testing::IoTest {
 protected:
  std::string make_run() {
    const RunDirectory dir = RunDirectory::create(path("run"), false);
    for (int k = 0; k < 2; ++k)
      testing::write_run_snapshot(
          dir, k, 0.1 * k,
          testing::uniform_layer(0.02, 0.03, 0, 0, 6, 5, 3, 0, 1000, {0.1 * k, 0, 0}));
    std::filesystem::create_directories(dir.file("gauges"));
    testing::write_text(dir.file("gauges/G7.csv"),
                        "time [s],elevation [m]\n0,0.4\n0.1,0.39\n0.2,0.37\n");
    return dir.path();
  }
};

TEST_F(AppReport, PageEmbedsWhatTheRunHas) {
  const std::string run = make_run();
  const auto r = run_damsph("report " + run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = testing::read_text(run + "/report.html");
  EXPECT_NE(page.find("<h2>Gauges</h2>"), std::string::npos);
  EXPECT_NE(page.find("Gauge G7"), std::string::npos);
  // The first and last snapshot side by side in one picture, and the gauge
  // plot, embedded (no file beside the page).
  const std::regex image("data:image/png;base64,");
  EXPECT_EQ(std::distance(std::sregex_iterator(page.begin(), page.end(), image), std::sregex_iterator()), 2);
  EXPECT_NE(page.find("at the first and the last snapshot"), std::string::npos);
  EXPECT_EQ(page.find("<img src=\"report"), std::string::npos);
  // What was not computed says which command computes it.
  EXPECT_NE(page.find("damsph flow RUN --boxes FILE"), std::string::npos);
}

TEST_F(AppReport, NotARunFolderIsAnError) {
  const auto r = run_damsph("report " + folder().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no snapshots"), std::string::npos) << r.output;
}

TEST_F(AppReport, IsosurfaceWritesASeries) {
  const std::string run = make_run();
  const auto r = run_damsph("isosurface " + run + " --from 0.05 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(run + "/isosurface/surface_0001.vtp"));
  EXPECT_FALSE(std::filesystem::exists(run + "/isosurface/surface_0000.vtp"));  // before --from
  const std::string pvd = testing::read_text(run + "/isosurface/isosurface.pvd");
  EXPECT_NE(pvd.find("file=\"surface_0001.vtp\""), std::string::npos) << pvd;
  EXPECT_EQ(pvd.find("surface_0000"), std::string::npos) << pvd;
}

}  // namespace
}  // namespace damsph
