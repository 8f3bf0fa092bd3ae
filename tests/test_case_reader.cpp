// Reading case XML: every bad input gives a CaseError with the file, the
// right line and a hint; unknown elements and keys give located warnings;
// constants, motions and the simulation domain are read as DualSPHysics does.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "case_text_support.hpp"

namespace damsph {
namespace {

// A small valid case, one element a line, so tests can find lines by text.
const char* valid_case = R"(<case>
<casedef>
<constantsdef>
<gravity x="0" y="0" z="-9.81"/>
<coefsound value="10"/>
</constantsdef>
<geometry>
<definition dp="0.1">
<pointmin x="0" y="0" z="0"/>
<pointmax x="1" y="1" z="1"/>
</definition>
<commands><mainlist><setdrawmode mode="full"/>
<setmkbound mk="0"/>
<drawbox><boxfill>bottom | left</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox>
<setmkfluid mk="0"/>
<drawbox><boxfill>solid</boxfill><point x="0.1" y="0.1" z="0.1"/><size x="0.3" y="0.3" z="0.3"/></drawbox>
</mainlist></commands>
</geometry>
<!--MOTION-->
</casedef>
<execution><parameters>
<parameter key="TimeMax" value="2"/>
<!--PARAMETERS-->
</parameters></execution>
</case>
)";

std::string with(const std::string& from, const std::string& to, std::string text = valid_case) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

using testing_support::line_of;

// Runs the whole case pipeline and returns the CaseError's message ("" if none).
std::string error_of(const std::string& text, double dp_override = 0) {
  try {
    CaseSpec spec = read_case_text(text, "bad.xml", dp_override);
    const InitialParticles particles = build_particles(spec);
    resolve_settings(spec, particles);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

void expect_error(const std::string& text, int line, const std::string& hint) {
  const std::string message = error_of(text);
  EXPECT_EQ(message.rfind("bad.xml:" + std::to_string(line) + ": error: ", 0), 0u) << message;
  EXPECT_NE(message.find(hint), std::string::npos) << message;
}

TEST(CaseReader, ValidCaseHasNoWarnings) {
  CaseSpec spec = read_case_text(valid_case, "good.xml");
  const InitialParticles particles = build_particles(spec);
  const SolverSettings s = resolve_settings(spec, particles);
  EXPECT_TRUE(spec.warnings.empty()) << format_warning(spec.warnings.front());
  EXPECT_EQ(spec.xml_text, valid_case);
  EXPECT_DOUBLE_EQ(s.time_max, 2);
  EXPECT_EQ(particles.size(), 11u * 11u + 11u * 10u + 4u * 4u * 4u);
}

TEST(CaseReader, CaseErrorFormat) {
  const CaseError error({"dir/case.xml", 12}, "something is wrong; fix it");
  EXPECT_STREQ(error.what(), "dir/case.xml:12: error: something is wrong; fix it");
  EXPECT_EQ(error.where.line, 12);
  EXPECT_EQ(format_warning({{"a.xml", 3}, "odd"}), "a.xml:3: warning: odd");
}

TEST(CaseReader, MalformedXml) {
  const std::string text = with("<setmkfluid mk=\"0\"/>", "<setmkfluid mk=\"0\">");
  expect_error(text, line_of(text, "</mainlist>"), "malformed XML");
}

TEST(CaseReader, MissingDp) {
  const std::string text = with("<definition dp=\"0.1\">", "<definition>");
  expect_error(text, line_of(text, "<definition>"), "add dp=");
  EXPECT_EQ(error_of(text, 0.1), "");  // an override stands in for it
}

TEST(CaseReader, DpNotPositive) {
  const std::string text = with("dp=\"0.1\"", "dp=\"-0.01\"");
  expect_error(text, line_of(text, "<definition"), "must be > 0");
  expect_error(with("dp=\"0.1\"", "dp=\"0\""), line_of(text, "<definition"), "must be > 0");
}

TEST(CaseReader, NonNumericAttribute) {
  const std::string text = with("<size x=\"0.3\"", "<size x=\"abc\"");
  expect_error(text, line_of(text, "x=\"abc\""), "expected a number");
  const std::string message = error_of(text);
  EXPECT_NE(message.find("attribute x of <size>"), std::string::npos) << message;
  expect_error(with("<size x=\"0.3\"", "<size x=\"0.3abc\""), line_of(text, "x=\"abc\""),
               "expected a number");
}

TEST(CaseReader, DomainWithoutFluid) {
  const std::string text =
      with("<!--PARAMETERS-->", "<simulationdomain>\n<posmin x=\"0.6\"/>\n</simulationdomain>");
  expect_error(text, line_of(text, "<simulationdomain>"), "holds no fluid particle");
}

TEST(CaseReader, ParticlesOutsideTheDomain) {
  const std::string text =
      with("<!--PARAMETERS-->", "<simulationdomain>\n<posmin z=\"0.2\"/>\n</simulationdomain>");
  expect_error(text, line_of(text, "<simulationdomain>"), "outside the simulation domain");
}

TEST(CaseReader, MotionForAnMkWithoutParticles) {
  const std::string text = with("<!--MOTION-->",
                                "<motion>\n<objreal ref=\"3\">\n<begin mov=\"1\" start=\"0\"/>\n"
                                "<wait id=\"1\" duration=\"1\"/>\n</objreal>\n</motion>");
  expect_error(text, line_of(text, "<objreal"), "has no boundary particles");
}

TEST(CaseReader, MissingPointminOrPointmax) {
  const std::string text = with("<pointmin x=\"0\" y=\"0\" z=\"0\"/>", "");
  expect_error(text, line_of(text, "<definition"), "<pointmin x=");
  const std::string text2 = with("<pointmax x=\"1\" y=\"1\" z=\"1\"/>", "");
  expect_error(text2, line_of(text2, "<definition"), "<pointmax x=");
}

TEST(CaseReader, UnknownBoxFace) {
  const std::string text = with("bottom | left", "bottom | lef");
  expect_error(text, line_of(text, "lef<"), "unknown boxfill face \"lef\"");
}

TEST(CaseReader, DrawBoxWithoutPoint) {
  const std::string text = with("<point x=\"0.1\" y=\"0.1\" z=\"0.1\"/>", "");
  expect_error(text, line_of(text, "<boxfill>solid"), "has no <point> element");
}

TEST(CaseReader, UnsupportedGeometryCommandIsAnError) {
  const std::string text = with("<setmkfluid mk=\"0\"/>",
                                "<setmkfluid mk=\"0\"/>\n<drawpyramid/>");
  expect_error(text, line_of(text, "<drawpyramid"), "<drawpyramid> is not supported");
  // Disabled with a leading '_', as in DualSPHysics, it is skipped.
  EXPECT_EQ(error_of(with("<setmkfluid mk=\"0\"/>", "<setmkfluid mk=\"0\"/><_drawsphere/>")), "");
}

TEST(CaseReader, OtherBadGeometry) {
  expect_error(with("<setmkfluid mk=\"0\"/>", "<setmkfluid mk=\"10\"/>"),
               line_of(valid_case, "<setmkfluid"), "raise fluidcount");
  expect_error(with("<constantsdef>", "<constantsdef><lattice bound=\"2\" fluid=\"1\"/>"),
               line_of(valid_case, "<constantsdef>"), "only cubic lattice 1 supported");
  expect_error(with("<setmkbound mk=\"0\"/>", "<setdrawmode mode=\"fancy\"/>"),
               line_of(valid_case, "<setmkbound"), "use full, solid, face or wire");
  expect_error(with("<setmkbound mk=\"0\"/>", ""), line_of(valid_case, "<drawbox>"),
               "draws before any setmkfluid");
  expect_error(with("<case>", "<caso>", with("</case>", "</caso>")), 1, "starts with <case>");
}

TEST(CaseReader, UnknownElementsWarn) {
  const std::string text =
      with("<gravity", "<gravityx/>\n<gravity", with("<!--MOTION-->", "<visualisation/>\n<notes/>"));
  CaseSpec spec = read_case_text(text, "warn.xml");
  ASSERT_EQ(spec.warnings.size(), 3u);
  EXPECT_EQ(spec.warnings[0].where.line, line_of(valid_case, "<gravity"));
  EXPECT_EQ(spec.warnings[0].message, "element <gravityx> in <constantsdef> is not supported and was ignored");
  EXPECT_NE(spec.warnings[1].message.find("<visualisation>"), std::string::npos);
  EXPECT_EQ(format_warning(spec.warnings[2]).rfind("warn.xml:" + std::to_string(line_of(text, "<notes")) +
                                                   ": warning: element <notes>", 0), 0u);
  // (<floatings> and <initials> change the result: errors, see test_case_dualsphysics5.cpp.)
}

TEST(CaseReader, ParametersUsedUnknownAndDisabled) {
  const std::string text = with("<!--PARAMETERS-->",
                                "<parameter key=\"#DtIni\" value=\"x\"/>\n"
                                "<parameter key=\"StepAlgorithm\" value=\"2\"/>\n"
                                "<parameter key=\"PosDouble\" value=\"1\"/>\n"
                                "<parameter key=\"Viscotreatment\" value=\"1\"/>\n"
                                "<parameter key=\"Visco\" value=\"0.01\"/>\n"
                                "<parameter key=\"DeltaSPH\" value=\"0.1\"/>\n"
                                "<parameter key=\"CFLnumber\" value=\"0.3\"/>");
  CaseSpec spec = read_case_text(text, "par.xml");
  EXPECT_EQ(spec.parameters.size(), 7u);  // #DtIni is not kept
  const SolverSettings s = resolve_settings(spec, build_particles(spec));
  EXPECT_EQ(s.step_algorithm, StepAlgorithm::Symplectic);
  EXPECT_DOUBLE_EQ(s.visco, 0.01);
  EXPECT_EQ(s.density_diffusion, 1);  // DeltaSPH > 0 without DensityDT: Molteni
  EXPECT_DOUBLE_EQ(s.density_diffusion_value, 0.1);
  EXPECT_DOUBLE_EQ(s.cfl, 0.3);
  const auto unused = unused_parameters(spec);
  ASSERT_EQ(unused.size(), 2u);
  EXPECT_EQ(unused[0].key, "PosDouble");
  EXPECT_EQ(unused[1].key, "Viscotreatment");
  ASSERT_EQ(spec.warnings.size(), 2u);
  EXPECT_EQ(spec.warnings[0].where.line, line_of(text, "PosDouble"));
  EXPECT_NE(spec.warnings[0].message.find("parameter PosDouble is not used by damsph"), std::string::npos);
  EXPECT_EQ(spec.warnings[1].where.line, line_of(text, "Viscotreatment"));
  EXPECT_NE(spec.warnings[1].message.find("did you mean ViscoTreatment?"), std::string::npos);
}

TEST(CaseReader, BadParameterValues) {
  const auto bad = [&](const std::string& parameter, const std::string& hint) {
    const std::string text = with("<!--PARAMETERS-->", parameter);
    expect_error(text, line_of(text, parameter), hint);
  };
  bad("<parameter key=\"Visco\" value=\"0.1abc\"/>", "parameter Visco is \"0.1abc\", expected a number");
  bad("<parameter key=\"TimeOut\" value=\"0\"/>", "parameter TimeOut is \"0\", out of range");
  bad("<parameter key=\"Kernel\" value=\"3\"/>", "use 1 (cubic spline) or 2 (Wendland)");
  bad("<parameter key=\"VerletSteps\" value=\"4.5\"/>", "expected a whole number");
  bad("<parameter key=\"RhopOutMax\" value=\"600\"/>", "RhopOutMax must be above RhopOutMin");
  expect_error(with("value=\"2\"", "value=\"-1\""), line_of(valid_case, "TimeMax"), "out of range");
}

TEST(CaseReader, LaminarSpsAndDensityDt) {
  const std::string text = with("<!--PARAMETERS-->",
                                "<parameter key=\"ViscoTreatment\" value=\"2\"/>\n"
                                "<parameter key=\"DensityDT\" value=\"2\"/>\n"
                                "<parameter key=\"DensityDTValue\" value=\"0.2\"/>\n"
                                "<parameter key=\"DeltaSPH\" value=\"0.1\"/>");
  CaseSpec spec = read_case_text(text, "sps.xml");
  const SolverSettings s = resolve_settings(spec, build_particles(spec));
  EXPECT_EQ(s.viscosity, 2);
  EXPECT_EQ(s.density_diffusion, 2);
  EXPECT_DOUBLE_EQ(s.density_diffusion_value, 0.2);
  ASSERT_EQ(spec.warnings.size(), 2u);
  EXPECT_NE(spec.warnings[0].message.find("SPS turbulence is not implemented"), std::string::npos);
  EXPECT_NE(spec.warnings[1].message.find("DeltaSPH is ignored"), std::string::npos);
  EXPECT_TRUE(unused_parameters(spec).empty());
}

TEST(CaseReader, ConstantsResolution) {
  // Fluid nodes z 1..4: hswl auto = 0.3; c0 = coefsound sqrt(g hswl); h = coefh sqrt(3) dp.
  CaseSpec spec = read_case_text(valid_case, "c.xml");
  SolverSettings s = resolve_settings(spec, build_particles(spec));
  EXPECT_NEAR(s.hswl, 0.3, 1e-12);
  EXPECT_NEAR(s.speed_of_sound, 10 * std::sqrt(9.81 * 0.3), 1e-12);
  EXPECT_NEAR(s.h, std::sqrt(3.0) * 0.1, 1e-15);
  EXPECT_NEAR(s.dt_min, 0.05 * s.h / s.speed_of_sound, 1e-15);
  // Given values, hdp.
  const std::string given = with("<coefsound value=\"10\"/>",
                                 "<hswl value=\"0.5\" auto=\"false\"/><speedsound value=\"30\" auto=\"false\"/>"
                                 "<hdp value=\"1.5\"/>");
  spec = read_case_text(given, "c.xml");
  s = resolve_settings(spec, build_particles(spec));
  EXPECT_DOUBLE_EQ(s.hswl, 0.5);
  EXPECT_DOUBLE_EQ(s.speed_of_sound, 30);
  EXPECT_NEAR(s.h, 0.15, 1e-15);
  expect_error(with("<coefsound value=\"10\"/>", "<coefh value=\"1\"/><hdp value=\"1.5\"/>"),
               line_of(valid_case, "<coefsound"), "keep one");
  // 2D: h = coefh sqrt(2 dp^2).
  spec = read_case_text(with("y=\"1\" z=\"1\"/>", "y=\"0\" z=\"1\"/>"), "c2.xml");
  s = resolve_settings(spec, build_particles(spec));
  EXPECT_EQ(s.dimension, 2);
  EXPECT_NEAR(s.h, std::sqrt(2.0) * 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(s.domain_min[1], 0);
  EXPECT_DOUBLE_EQ(s.domain_max[1], 0);
}

TEST(CaseReader, SimulationDomainExpressions) {
  const std::string text = with("<!--PARAMETERS-->",
                                "<simulationdomain>\n<posmin x=\"default - 0.5\" y=\"-2\" z=\"default\"/>\n"
                                "<posmax x=\"default + 10%\" y=\"default+0.25\" z=\"default + 50%\"/>\n"
                                "</simulationdomain>");
  CaseSpec spec = read_case_text(text, "d.xml");
  const SolverSettings s = resolve_settings(spec, build_particles(spec));
  // Particles span 0..1 on every axis.
  EXPECT_DOUBLE_EQ(s.domain_min[0], -0.5);
  EXPECT_DOUBLE_EQ(s.domain_min[1], -2);
  EXPECT_DOUBLE_EQ(s.domain_min[2], 0);
  EXPECT_DOUBLE_EQ(s.domain_max[0], 1.1);
  EXPECT_DOUBLE_EQ(s.domain_max[1], 1.25);
  EXPECT_DOUBLE_EQ(s.domain_max[2], 1.5);
  const std::string bad = with("default + 50%", "default * 2", text);
  expect_error(bad, line_of(bad, "<posmax"), "posmax z is \"default * 2\"");
  // Also accepted directly under <execution> (DualSPHysics 4 place).
  const std::string outer = with("</parameters>", "</parameters><simulationdomain><posmax z=\"3\"/></simulationdomain>");
  spec = read_case_text(outer, "d.xml");
  EXPECT_DOUBLE_EQ(resolve_settings(spec, build_particles(spec)).domain_max[2], 3);
}

TEST(CaseReader, MotionParsing) {
  const std::string motion = R"(<motion>
<objreal ref="0">
<begin mov="1" start="0.5" finish="3"/>
<mvrect id="1" duration="0.25" next="2"><vel x="0" y="0" z="0.154"/></mvrect>
<mvrot id="2" duration="0.1" next="3"><vel ang="900"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="1" z="0"/></mvrot>
<mvrotace id="3" duration="1" next="4" anglesunits="radians"><velini ang="1"/><ace ang="2"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrotace>
<mvrectace id="4" duration="0.5" next="1"><velini x="1" y="0" z="0"/><ace x="0" y="0" z="-1"/></mvrectace>
<wait id="5" duration="-1"/>
</objreal>
</motion>)";
  CaseSpec spec = read_case_text(with("<!--MOTION-->", motion), "m.xml");
  ASSERT_EQ(spec.motions.size(), 1u);
  const InitialParticles particles = build_particles(spec);
  const SolverSettings s = resolve_settings(spec, particles);
  ASSERT_EQ(s.motions.size(), 1u);
  const MotionSpec& m = s.motions[0];
  EXPECT_EQ(m.mkbound, 0);
  EXPECT_EQ(m.mk, 11);
  EXPECT_DOUBLE_EQ(m.start, 0.5);
  EXPECT_DOUBLE_EQ(m.finish, 3);
  EXPECT_EQ(m.first_segment, 1);
  ASSERT_EQ(m.segments.size(), 5u);
  using T = MotionSegment::Type;
  EXPECT_EQ(m.segments[0].type, T::Rectilinear);
  EXPECT_EQ(m.segments[0].next, 2);
  EXPECT_DOUBLE_EQ(m.segments[0].velocity[2], 0.154);
  EXPECT_EQ(m.segments[1].type, T::Rotation);
  EXPECT_NEAR(m.segments[1].angular_velocity, 900 * M_PI / 180, 1e-12);  // degrees by default
  EXPECT_EQ(m.segments[1].axis_p2, (Point3{0, 1, 0}));
  EXPECT_EQ(m.segments[2].type, T::RotationAccelerated);
  EXPECT_DOUBLE_EQ(m.segments[2].angular_velocity, 1);
  EXPECT_DOUBLE_EQ(m.segments[2].angular_acceleration, 2);
  EXPECT_EQ(m.segments[3].type, T::RectilinearAccelerated);
  EXPECT_EQ(m.segments[3].next, 1);  // a loop
  EXPECT_DOUBLE_EQ(m.segments[3].acceleration[2], -1);
  EXPECT_EQ(m.segments[4].type, T::Wait);
  EXPECT_EQ(m.segments[4].next, -1);
  EXPECT_EQ(m.segments[4].duration, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    EXPECT_EQ(particles.kind[i] == ParticleKind::MovingBound, particles.mk[i] == 11);
  }
}

TEST(CaseReader, BadMotions) {
  const auto motion = [](const std::string& body) {
    return with("<!--MOTION-->", "<motion>\n<objreal ref=\"0\">\n" + body + "\n</objreal>\n</motion>");
  };
  std::string text = motion("<begin mov=\"1\"/>\n<wait id=\"1\" duration=\"1\" next=\"7\"/>");
  expect_error(text, line_of(text, "<wait"), "next=\"7\" names no segment");
  text = motion("<begin mov=\"2\"/>\n<wait id=\"1\" duration=\"1\"/>");
  expect_error(text, line_of(text, "<begin"), "begin mov=\"2\" names no segment");
  text = motion("<begin mov=\"1\"/>\n<wait id=\"1\" duration=\"0\"/>");
  expect_error(text, line_of(text, "<wait"), "give a duration > 0");
  text = motion("<begin mov=\"1\"/>\n<mvnull id=\"1\" duration=\"1\"/>");
  expect_error(text, line_of(text, "<mvnull"), "motion <mvnull> is not supported");
  text = motion("<begin mov=\"1\"/>\n<mvrot id=\"1\" duration=\"1\" anglesunits=\"grad\"><vel ang=\"1\"/>"
                "<axisp1 x=\"0\" y=\"0\" z=\"0\"/><axisp2 x=\"0\" y=\"0\" z=\"1\"/></mvrot>");
  expect_error(text, line_of(text, "<mvrot"), "use degrees or radians");
  text = motion("<begin mov=\"1\"/>\n<mvrect id=\"1\" duration=\"1\"/>");
  expect_error(text, line_of(text, "<mvrect"), "has no <vel> element");
}

TEST(CaseReader, ReadCaseFromFile) {
  const std::string path = std::string(DAMSPH_SOURCE_DIR) + "/tests/data/case/dambreak3d.xml";
  const CaseSpec spec = read_case(path);
  EXPECT_EQ(spec.file, path);
  EXPECT_DOUBLE_EQ(spec.dp, 0.0085);
  EXPECT_DOUBLE_EQ(read_case(path, 0.02).dp, 0.02);
  EXPECT_EQ(spec.mk_bound_first, 11);
  EXPECT_EQ(spec.commands.size(), 14u);  // with its setshapemode and two shapeouts (kept for mDBC normals)
  try {
    read_case("/nonexistent/case.xml");
    FAIL();
  } catch (const CaseError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/nonexistent/case.xml:0: error: cannot open", 0), 0u);
  }
}

}  // namespace
}  // namespace damsph
