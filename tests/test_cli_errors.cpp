// Bad input through the program: each gives one clear message naming the
// file and line and what to fix, and a non-zero exit code.
#include <gtest/gtest.h>


#include "cli_support.hpp"
#include "case_text_support.hpp"

namespace damsph {
namespace {

using testing_support::fresh_directory;
using testing_support::run_damsph;
using testing_support::write_text;

// A valid 2D case; each test breaks one thing in it.
std::string good_case(const std::string& dp = "dp=\"0.02\"", const std::string& size_x = "0.4",
                      const std::string& extra_casedef = "", const std::string& domain = "") {
  return R"(<?xml version="1.0"?>
<case>
  <casedef>
    <constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/>
      <gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/>
      <speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
    <geometry>
      <definition )" + dp + R"( >
        <pointmin x="-0.05" y="0" z="-0.05"/><pointmax x="1" y="0" z="1"/>
      </definition>
      <commands><mainlist>
        <setmkfluid mk="0"/>
        <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x=")" + size_x + R"(" y="0" z="0.3"/></drawbox>
        <setmkbound mk="0"/>
        <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="0" z="0"/><size x="0.8" y="0" z="0.5"/></drawbox>
      </mainlist></commands>
    </geometry>
)" + extra_casedef + R"(
  </casedef>
  <execution>
    <parameters><parameter key="TimeMax" value="0.01"/><parameter key="TimeOut" value="0.005"/></parameters>
)" + domain + R"(
  </execution>
</case>
)";
}

/// Line of the first occurrence of `needle` in text (1-based).
using testing_support::line_of;

void expect_error(const std::string& name, const std::string& xml, int line, const std::string& hint) {
  const std::string dir = fresh_directory("cli-" + name);
  const std::string file = write_text(dir + "/" + name + ".xml", xml);
  for (const std::string command : {"build", "run"}) {
    const auto r = run_damsph(command + " " + file + " -o " + dir + "/out-" + command);
    EXPECT_NE(r.exit_code, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find(name + ".xml:" + std::to_string(line) + ": error:"), std::string::npos)
        << command << " output: " << r.output;
    EXPECT_NE(r.output.find(hint), std::string::npos) << command << " output: " << r.output;
    // One message, not a cascade.
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

TEST(CliErrors, MalformedXml) {
  std::string xml = good_case();
  xml.replace(xml.find("</mainlist>"), 11, "</mainlst>");
  expect_error("malformed", xml, line_of(xml, "</mainlst>"), "</mainlst>");
}

TEST(CliErrors, MissingDp) {
  const std::string xml = good_case("units_comment=\"m\"");
  expect_error("missing-dp", xml, line_of(xml, "<definition"), "dp");
}

TEST(CliErrors, NonPositiveDp) {
  const std::string xml = good_case("dp=\"-0.01\"");
  expect_error("negative-dp", xml, line_of(xml, "<definition"), "dp");
}

TEST(CliErrors, NonNumericAttribute) {
  const std::string xml = good_case("dp=\"0.02\"", "0.4x");
  expect_error("non-numeric", xml, line_of(xml, "0.4x"), "number");
}

TEST(CliErrors, MotionForMissingMk) {
  const std::string motion = R"(<motion><objreal ref="7"><begin mov="1" start="0"/>
      <mvrect id="1" duration="1"><vel x="1" y="0" z="0"/></mvrect></objreal></motion>)";
  const std::string xml = good_case("dp=\"0.02\"", "0.4", motion);
  expect_error("missing-mk", xml, line_of(xml, "<objreal"), "7");
}

TEST(CliErrors, DomainWithoutFluid) {
  const std::string domain = R"(<simulationdomain><posmin x="0.5" y="default" z="default"/>
      <posmax x="default" y="default" z="default"/></simulationdomain>)";
  const std::string xml = good_case("dp=\"0.02\"", "0.4", "", domain);
  expect_error("no-fluid", xml, line_of(xml, "<simulationdomain") , "fluid");
}

TEST(CliErrors, UnwritableOutputDirectory) {
  const std::string dir = fresh_directory("cli-unwritable");
  const std::string file = write_text(dir + "/case.xml", good_case("dp=\"0.02\""));
  write_text(dir + "/plain-file", "not a directory");
  for (const std::string command : {"build", "run"}) {
    const auto r = run_damsph(command + " " + file + " -o " + dir + "/plain-file/out");
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(dir + "/plain-file"), std::string::npos) << r.output;
  }
}

TEST(CliErrors, NonEmptyOutputDirectoryIsNotOverwritten) {
  const std::string dir = fresh_directory("cli-nonempty");
  const std::string file = write_text(dir + "/case.xml", good_case("dp=\"0.02\""));
  std::filesystem::create_directories(dir + "/out");
  write_text(dir + "/out/results.txt", "precious");
  const auto r = run_damsph("run " + file + " -o " + dir + "/out -q");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(testing_support::read_text(dir + "/out/results.txt"), "precious");
}

TEST(CliErrors, GoodCaseRunsAndSaysWhereOutputsAre) {
  const std::string dir = fresh_directory("cli-good");
  const std::string file = write_text(dir + "/case.xml", good_case("dp=\"0.02\""));
  const auto r = run_damsph("run " + file + " -o " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("particle-steps/s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("snapshots.xdmf"), std::string::npos) << r.output;
  const auto info = run_damsph("info " + dir + "/out");
  EXPECT_EQ(info.exit_code, 0) << info.output;
  const auto missing = run_damsph("info " + dir + "/nowhere");
  EXPECT_NE(missing.exit_code, 0);
}

}  // namespace
}  // namespace damsph
