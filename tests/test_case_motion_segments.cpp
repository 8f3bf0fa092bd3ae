// Reading the circular, sinusoidal and table motions of a case: values and
// units as DualSPHysics reads them, table files relative to the case file,
// and every malformed input an error naming the file and line (the XML's for
// bad elements, the table's for bad rows).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "solver/motion_timeline.hpp"
#include "physics/kernels.hpp"
#include "test_io_support.hpp"
#include "case_text_support.hpp"

namespace damsph {
namespace {

using T = MotionSegment::Type;

// One element a line, so that tests find lines by text.
std::string case_with_motion(const std::string& segments) {
  return R"(<case>
<casedef>
<geometry>
<definition dp="0.1">
<pointmin x="0" y="0" z="0"/>
<pointmax x="1" y="1" z="1"/>
</definition>
<commands><mainlist>
<setmkbound mk="0"/>
<drawbox><boxfill>bottom</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox>
<setmkfluid mk="0"/>
<drawbox><boxfill>solid</boxfill><point x="0.1" y="0.1" z="0.1"/><size x="0.3" y="0.3" z="0.3"/></drawbox>
</mainlist></commands>
</geometry>
<motion>
<objreal ref="0">
<begin mov="1" start="0"/>
)" + segments + R"(
</objreal>
</motion>
</casedef>
<execution><parameters><parameter key="TimeMax" value="1"/></parameters></execution>
</case>
)";
}

using testing_support::line_of;

class CaseMotionSegments : public testing::IoTest {
 protected:
  /// Reads the case as if it were the file case.xml in this test's folder.
  CaseSpec read(const std::string& segments) {
    return read_case_text(case_with_motion(segments), path("case.xml"));
  }
  /// The CaseError's message ("" if none).
  std::string error_of(const std::string& segments) {
    try {
      read(segments);
    } catch (const CaseError& error) {
      return error.what();
    }
    return "";
  }
  /// An error at the XML line holding `part`, with the hint.
  void expect_xml_error(const std::string& segments, const std::string& part,
                        const std::string& hint) {
    const std::string message = error_of(segments);
    const int line = line_of(case_with_motion(segments), part);
    EXPECT_EQ(message.rfind(path("case.xml") + ":" + std::to_string(line) + ": error: ", 0), 0u)
        << message;
    EXPECT_NE(message.find(hint), std::string::npos) << message;
  }
  /// An error at line `line` of the table file `name`, with the hint.
  void expect_table_error(const std::string& segments, const std::string& name, int line,
                          const std::string& hint) {
    const std::string message = error_of(segments);
    EXPECT_EQ(message.rfind(path(name) + ":" + std::to_string(line) + ": error: ", 0), 0u)
        << message;
    EXPECT_NE(message.find(hint), std::string::npos) << message;
  }
};

constexpr double kDeg = kPi / 180;

TEST_F(CaseMotionSegments, CircularAndSinusoidalValuesAndUnits) {
  const CaseSpec spec = read(R"(<mvcir id="1" duration="2" next="2"><vel ang="90"/><ref x="1" y="0" z="0"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvcir>
<mvcirace id="2" duration="1" next="3" anglesunits="radians"><velini ang="0.5"/><ace ang="2"/><ref x="1" y="2" z="3"/><axisp1 x="0" y="0" z="0"/><axisp2 x="1" y="0" z="0"/></mvcirace>
<mvrectsinu id="3" duration="1" next="4"><freq x="1" y="2" z="0"/><ampl x="0.1" y="0.2" z="0"/><phase x="90" y="0" z="45"/></mvrectsinu>
<mvrectsinu id="4" duration="1" next="5" anglesunits="radians"><freq x="1" y="0" z="0"/><ampl x="0.1" y="0" z="0"/></mvrectsinu>
<mvrotsinu id="5" duration="1" next="6"><freq v="0.5"/><ampl v="30"/><phase v="180"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="1" z="0"/></mvrotsinu>
<mvcirsinu id="6" duration="1" next="7" anglesunits="radians"><freq v="2"/><ampl v="0.25"/><ref x="0" y="0" z="1"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="1" z="0"/></mvcirsinu>
<mvrectace id="7" duration="1" next="8"><ace x="1" y="0" z="0"/></mvrectace>
<mvrotace id="8" duration="1"><ace ang="10"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="1" z="0"/></mvrotace>)");
  ASSERT_EQ(spec.motions.size(), 1u);
  const auto& s = spec.motions[0].segments;
  ASSERT_EQ(s.size(), 8u);
  // Degrees by default, converted to rad (one rounding of x * pi/180).
  EXPECT_EQ(s[0].type, T::Circular);
  EXPECT_NEAR(s[0].angular_velocity, kPi / 2, 1e-15);
  EXPECT_EQ(s[0].reference, (Point3{1, 0, 0}));
  EXPECT_EQ(s[0].axis_p2, (Point3{0, 0, 1}));
  EXPECT_EQ(s[1].type, T::CircularAccelerated);
  EXPECT_EQ(s[1].angular_velocity, 0.5);
  EXPECT_EQ(s[1].angular_acceleration, 2.0);
  EXPECT_EQ(s[1].reference, (Point3{1, 2, 3}));
  EXPECT_EQ(s[2].type, T::RectilinearSinusoidal);
  EXPECT_EQ(s[2].frequency, (Point3{1, 2, 0}));
  EXPECT_EQ(s[2].amplitude, (Point3{0.1, 0.2, 0}));
  EXPECT_NEAR(s[2].phase[0], kPi / 2, 1e-15);
  EXPECT_NEAR(s[2].phase[2], 45 * kDeg, 1e-15);
  EXPECT_FALSE(s[2].phase_from_previous);
  EXPECT_EQ(s[3].type, T::RectilinearSinusoidal);
  EXPECT_TRUE(s[3].phase_from_previous);  // no <phase>
  EXPECT_EQ(s[4].type, T::RotationSinusoidal);
  EXPECT_EQ(s[4].frequency[0], 0.5);
  EXPECT_NEAR(s[4].amplitude[0], 30 * kDeg, 1e-15);
  EXPECT_NEAR(s[4].phase[0], kPi, 1e-15);
  EXPECT_EQ(s[5].type, T::CircularSinusoidal);
  EXPECT_EQ(s[5].amplitude[0], 0.25);  // radians as given
  EXPECT_TRUE(s[5].phase_from_previous);
  EXPECT_EQ(s[5].reference, (Point3{0, 0, 1}));
  // No velini: the previous segment's velocity (DualSPHysics' velprev).
  EXPECT_TRUE(s[6].velocity_from_previous);
  EXPECT_TRUE(s[7].velocity_from_previous);
  EXPECT_NEAR(s[7].angular_acceleration, 10 * kDeg, 1e-15);
  EXPECT_FALSE(s[1].velocity_from_previous);
}

TEST_F(CaseMotionSegments, TablesAreReadRelativeToTheCaseFile) {
  std::filesystem::create_directories(folder() / "motion");
  testing::write_text(path("motion/gate.csv"),
                      "# time; x; unused; z\n"
                      "0.0; 0.0; 9; 0.0\n"
                      "\n"
                      "0.5; 0.1; 9; -0.2\n"
                      "  1.0 , 0.3 , 9 , -0.2\n");
  testing::write_text(path("angles.txt"), "0 0\n1\t90\n2 45\n");
  const CaseSpec spec = read(R"(<mvrectfile id="1" duration="1" next="2"><file name="motion/gate.csv" fields="4" fieldtime="0" fieldx="1" fieldz="3"/></mvrectfile>
<mvrotfile id="2" duration="2" next="3"><file name="angles.txt"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrotfile>
<mvfile id="3" duration="1"><file name="motion/gate.csv" fields="4" fieldtime="0" fieldy="1"/></mvfile>)");
  const auto& s = spec.motions[0].segments;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].type, T::RectilinearFile);
  EXPECT_EQ(s[0].table_file, path("motion/gate.csv"));
  EXPECT_EQ(s[0].table_time, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(s[0].table_values[0], (std::vector<double>{0, 0.1, 0.3}));
  EXPECT_TRUE(s[0].table_values[1].empty());  // no fieldy: y stays
  EXPECT_EQ(s[0].table_values[2], (std::vector<double>{0, -0.2, -0.2}));
  EXPECT_EQ(s[1].type, T::RotationFile);
  ASSERT_EQ(s[1].table_values[0].size(), 3u);
  EXPECT_NEAR(s[1].table_values[0][1], kPi / 2, 1e-15);  // degrees by default
  EXPECT_EQ(s[2].type, T::RectilinearFile);  // DualSPHysics' older name
  EXPECT_EQ(s[2].table_values[1], (std::vector<double>{0, 0.1, 0.3}));
}

TEST_F(CaseMotionSegments, BadTableFilesNameTheirLine) {
  const auto rect = [](const std::string& name) {
    return "<mvrectfile id=\"1\" duration=\"1\"><file name=\"" + name +
           "\" fields=\"2\" fieldtime=\"0\" fieldx=\"1\"/></mvrectfile>";
  };
  // Missing file: line 0 of the file, and the element that names it.
  {
    const std::string message = error_of(rect("nowhere.csv"));
    EXPECT_EQ(message.rfind(path("nowhere.csv") + ":0: error: this motion table", 0), 0u) << message;
    EXPECT_NE(message.find("<mvrectfile> at " + path("case.xml")), std::string::npos) << message;
  }
  // A folder (or a device) is not read.
  std::filesystem::create_directories(folder() / "adir");
  expect_table_error(rect("adir"), "adir", 0, "is not a file that can be read");
  testing::write_text(path("count.csv"), "0 0\n1 1 1\n");
  expect_table_error(rect("count.csv"), "count.csv", 2, "this row has 3 values but");
  testing::write_text(path("text.csv"), "# t x\n0 0\n1 abc\n");
  expect_table_error(rect("text.csv"), "text.csv", 3, "(\"abc\") is not a number");
  testing::write_text(path("header.csv"), "time x\n0 0\n");
  expect_table_error(rect("header.csv"), "header.csv", 1, "a header line must start with #");
  testing::write_text(path("order.csv"), "0 0\n1 1\n1 2\n");
  expect_table_error(rect("order.csv"), "order.csv", 3, "times must increase");
  testing::write_text(path("one.csv"), "# only\n0 0\n");
  expect_table_error(rect("one.csv"), "one.csv", 2, "give at least two");
  testing::write_text(path("angles.txt"), "0 0\n1 2 3\n");
  expect_table_error("<mvrotfile id=\"1\" duration=\"1\"><file name=\"angles.txt\"/><axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"1\"/></mvrotfile>",
                     "angles.txt", 2, "fields=\"2\"");
}

TEST_F(CaseMotionSegments, BadElementsNameTheirXmlLine) {
  testing::write_text(path("ok.csv"), "0 0 0\n1 1 1\n");
  expect_xml_error("<mvrectfile id=\"1\" duration=\"1\"><file name=\"ok.csv\" fields=\"3\" fieldtime=\"0\" fieldx=\"3\"/></mvrectfile>",
                   "<file", "fieldx=\"3\" is not a column");
  expect_xml_error("<mvrectfile id=\"1\" duration=\"1\"><file name=\"ok.csv\" fields=\"3\" fieldtime=\"0\"/></mvrectfile>",
                   "<file", "names no position column");
  expect_xml_error("<mvrectfile id=\"1\" duration=\"1\"><file name=\"ok.csv\" fields=\"3\" fieldx=\"1\"/></mvrectfile>",
                   "<file", "has no fieldtime");
  expect_xml_error("<mvrectfile id=\"1\" duration=\"1\"><file fields=\"3\" fieldtime=\"0\" fieldx=\"1\"/></mvrectfile>",
                   "<file", "<file> has no name");
  expect_xml_error("<mvrectfile id=\"1\" duration=\"1\"></mvrectfile>", "<mvrectfile",
                   "has no <file> element");
  expect_xml_error("<mvrotsinu id=\"1\" duration=\"1\"><freq v=\"1\"/><axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"1\"/></mvrotsinu>",
                   "<mvrotsinu", "has no <ampl> element");
  expect_xml_error("<mvrotsinu id=\"1\" duration=\"1\"><freq v=\"x\"/><ampl v=\"1\"/><axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"1\"/></mvrotsinu>",
                   "<freq", "expected a number");
  expect_xml_error("<mvcir id=\"1\" duration=\"1\"><vel ang=\"1\"/><axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"1\"/></mvcir>",
                   "<mvcir", "has no <ref> element");
  expect_xml_error("<mvcirsinu id=\"1\" duration=\"1\"><freq v=\"1\"/><ampl v=\"1\"/><ref x=\"1\" y=\"0\" z=\"0\"/><axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"0\"/></mvcirsinu>",
                   "<mvcirsinu", "axisp1 and axisp2 are the same point");
  expect_xml_error("<mvrectsinu id=\"1\" duration=\"1\"><freq x=\"1\" y=\"0\" z=\"0\"/><ampl x=\"1\" y=\"0\" z=\"0\"/><velocity x=\"1\" y=\"0\" z=\"0\"/></mvrectsinu>",
                   "<velocity", "velocity");
  expect_xml_error("<mvrectsinu id=\"1\" duration=\"1\" anglesunits=\"turns\"><freq x=\"1\" y=\"0\" z=\"0\"/><ampl x=\"1\" y=\"0\" z=\"0\"/></mvrectsinu>",
                   "<mvrectsinu", "use degrees or radians");
}

TEST(ShippedCases, FraccarolloToroGateOpensLikeADoorDownstream) {
  const std::string file = std::string(DAMSPH_SOURCE_DIR) + "/cases/fraccarollo-toro.xml";
  CaseSpec spec = read_case(file);  // dp 0.02: x = 1 and y = 0.8, 1.2 are lattice nodes
  ASSERT_EQ(spec.motions.size(), 1u);
  // No warning: every element is understood, the six swl gauges of the
  // thesis' Table 5.1 included.
  EXPECT_TRUE(spec.warnings.empty()) << format_warning(spec.warnings.front());
  ASSERT_EQ(spec.gauges.size(), 6u);
  for (const GaugeSpec& g : spec.gauges) EXPECT_EQ(g.type, GaugeSpec::Type::Swl) << g.name;
  EXPECT_EQ(spec.gauges[0].name, "5A");
  const MotionSpec& gate = spec.motions[0];
  EXPECT_EQ(gate.mkbound, 1);
  // After 0.1 s the free edge (x = 1, y = 1.2) has swung to (1.4, 0.8): the
  // gate lies along +x over the downstream floor, hinged at y = 0.8. Halfway
  // (45 degrees) it is at (1 + 0.4 sin 45, 0.8 + 0.4 cos 45). Rounding of
  // Rodrigues' formula on coordinates <= 1.4: 1e-15.
  for (const double z : {0.05, 0.6}) {
    const double edge[3] = {1, 1.2, z};
    double x[3];
    motion_state_at(gate, 0.1).transform.apply(edge, x);
    EXPECT_NEAR(x[0], 1.4, 1e-15);
    EXPECT_NEAR(x[1], 0.8, 1e-15);
    EXPECT_NEAR(x[2], z, 1e-15);
    motion_state_at(gate, 0.05).transform.apply(edge, x);
    EXPECT_NEAR(x[0], 1 + 0.4 * std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(x[1], 0.8 + 0.4 * std::sqrt(0.5), 1e-15);
    // And stays open.
    motion_state_at(gate, 5.0).transform.apply(edge, x);
    EXPECT_NEAR(x[0], 1.4, 1e-15);
  }
  // The gate's particles are the moving ones, all in the front wall's gap.
  const InitialParticles p = build_particles(spec);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::MovingBound) continue;
    ++moving;
    EXPECT_NEAR(p.position[i][0], 1.0, 1e-9);
    EXPECT_GE(p.position[i][1], 0.8 - 1e-9);
    EXPECT_LE(p.position[i][1], 1.2 + 1e-9);
  }
  // 21 nodes across (y = 0.8 .. 1.2), 35 up (z = 0.02 .. 0.7; the z = 0 row
  // is the downstream floor drawn over it).
  EXPECT_EQ(moving, 21u * 35u);
}

}  // namespace
}  // namespace damsph
