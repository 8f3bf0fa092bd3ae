// Each drawing primitive of the geometry script against particle sets counted
// by hand, on small lattices (dp 0.1 unless said otherwise).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"

namespace damsph {
namespace {

const char* unit_3d = R"(<pointmin x="0" y="0" z="0"/><pointmax x="1" y="1" z="1"/>)";
const char* plane_2d = R"(<pointmin x="0" y="0.5" z="0"/><pointmax x="1" y="0.5" z="1"/>)";

std::string case_text(const std::string& mainlist, const std::string& definition = unit_3d,
                      const std::string& casedef_tail = "") {
  return "<case><casedef><geometry><definition dp=\"0.1\">" + definition +
         "</definition><commands><mainlist><setdrawmode mode=\"full\"/>\n" + mainlist + "\n</mainlist></commands></geometry>" +
         casedef_tail + "</casedef></case>";
}

std::string box(const std::string& fill, const std::string& point, const std::string& size) {
  return "<drawbox><boxfill>" + fill + "</boxfill><point " + point + "/><size " + size +
         "/></drawbox>";
}

InitialParticles build(const std::string& mainlist, const std::string& definition = unit_3d,
                       const std::string& casedef_tail = "") {
  return build_particles(read_case_text(case_text(mainlist, definition, casedef_tail), "prim.xml"));
}

std::size_t count_mk(const InitialParticles& p, int mk) {
  return static_cast<std::size_t>(std::count(p.mk.begin(), p.mk.end(), mk));
}

// Node indices (i, j, k) of the particles, for exact set comparisons.
std::set<std::array<long, 3>> nodes_of(const InitialParticles& p, double dp = 0.1,
                                       Point3 origin = {0, 0, 0}) {
  std::set<std::array<long, 3>> nodes;
  for (const Point3& x : p.position) {
    nodes.insert({std::lround((x[0] - origin[0]) / dp), std::lround((x[1] - origin[1]) / dp),
                  std::lround((x[2] - origin[2]) / dp)});
  }
  return nodes;
}

const std::string box_point = R"(x="0.1" y="0.2" z="0.3")";
const std::string box_size = R"(x="0.4" y="0.3" z="0.2")";  // 4 x 3 x 2 intervals

TEST(CasePrimitives, SolidBoxIsAllNodesBetweenItsBounds) {
  const auto p = build("<setmkfluid mk=\"0\"/>" + box("solid", box_point, box_size));
  ASSERT_EQ(p.size(), 5u * 4u * 3u);
  const auto nodes = nodes_of(p);
  EXPECT_EQ(*nodes.begin(), (std::array<long, 3>{1, 2, 3}));
  EXPECT_EQ(*nodes.rbegin(), (std::array<long, 3>{5, 5, 5}));
  EXPECT_EQ(count_mk(p, 1), p.size());  // mkfluid 0 is mk 1
  for (const auto k : p.kind) EXPECT_EQ(k, ParticleKind::Fluid);
}

TEST(CasePrimitives, BoxBoundsGoToTheNearestNode) {
  // x from 0.04 to 0.26: nodes round(0.4) = 0 to round(2.6) = 3.
  const auto p = build("<setmkfluid mk=\"0\"/>" +
                       box("solid", R"(x="0.04" y="0" z="0")", R"(x="0.22" y="0" z="0")"));
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(*nodes_of(p).rbegin(), (std::array<long, 3>{3, 0, 0}));
}

TEST(CasePrimitives, BoxFaces) {
  const auto face_count = [&](const std::string& fill) {
    return build("<setmkbound mk=\"0\"/>" + box(fill, box_point, box_size)).size();
  };
  EXPECT_EQ(face_count("bottom"), 5u * 4u);
  EXPECT_EQ(face_count("bottom | top"), 2u * 5u * 4u);
  EXPECT_EQ(face_count("left"), 4u * 3u);
  EXPECT_EQ(face_count("front|back"), 2u * 5u * 3u);
  EXPECT_EQ(face_count("left | right | front | back | bottom | top"), 60u - 3u * 2u * 1u);
  EXPECT_EQ(face_count("all"), 54u);
  const auto p = build("<setmkbound mk=\"0\"/>" + box("right", box_point, box_size));
  for (const auto& n : nodes_of(p)) EXPECT_EQ(n[0], 5);  // x = 0.5
  EXPECT_EQ(count_mk(p, 11), p.size());                   // mkbound 0 is mk 11
}

TEST(CasePrimitives, TwoDimensionalCaseUsesThePlane) {
  // pointmin.y == pointmax.y: a 2D case; the box's y extent does not matter.
  const std::string mainlist = "<setmkfluid mk=\"0\"/>" +
                               box("solid", R"(x="0" y="-3" z="0")", R"(x="0.4" y="7" z="0.2")");
  const CaseSpec spec = read_case_text(case_text(mainlist, plane_2d), "plane.xml");
  EXPECT_TRUE(spec.two_d);
  const auto p = build_particles(spec);
  ASSERT_EQ(p.size(), 5u * 3u);
  for (const Point3& x : p.position) EXPECT_EQ(x[1], 0.5);
  // Front and back faces are ignored in 2D; left is a line of nodes.
  const auto faces = build("<setmkbound mk=\"0\"/>" +
                               box("left | front | back", R"(x="0" y="0" z="0")", R"(x="0.4" y="0" z="0.2")"),
                           plane_2d);
  EXPECT_EQ(faces.size(), 3u);
}

TEST(CasePrimitives, FillBoxStopsAtWalls) {
  // 2D: a wall at x = 0.5 from z = 0 to 0.5; filling from x = 0.2 covers only x < 0.5.
  const std::string wall = "<setmkbound mk=\"0\"/>" +
                           box("solid", R"(x="0.5" y="0" z="0")", R"(x="0" y="0" z="0.5")");
  const std::string fill =
      R"(<setmkfluid mk="0"/><fillbox x="0.2" y="0" z="0.2"><modefill>void</modefill>)"
      R"(<point x="0" y="0" z="0"/><size x="1" y="0" z="0.5"/></fillbox>)";
  const auto p = build(wall + fill, plane_2d);
  EXPECT_EQ(count_mk(p, 11), 6u);
  EXPECT_EQ(count_mk(p, 1), 5u * 6u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mk[i] == 1) {
      EXPECT_LT(p.position[i][0], 0.45);
    }
  }
}

TEST(CasePrimitives, FillBoxFillsAnOpenTank3D) {
  // A tank 0.4 x 0.3 x 0.2 without a top; the fill box is the tank's box.
  const std::string tank = "<setmkbound mk=\"0\"/>" +
                           box("bottom | left | right | front | back", box_point, box_size);
  const std::string fill =
      "<setmkfluid mk=\"0\"/><fillbox x=\"0.3\" y=\"0.35\" z=\"0.4\"><modefill>void</modefill>"
      "<point " + box_point + "/><size " + box_size + "/></fillbox>";
  const auto p = build(tank + fill);
  const std::size_t walls = 5 * 4 + 2 * 4 * 2 + 2 * 3 * 2;  // bottom, left/right, front/back above it
  EXPECT_EQ(count_mk(p, 11), walls);
  EXPECT_EQ(count_mk(p, 1), 60u - walls);  // every other node of the box, top layer included
}

TEST(CasePrimitives, ThinCylinderIsALineOfNodes) {
  const auto p = build(R"(<setmkbound mk="2"/><drawcylinder radius="0.01">)"
                       R"(<point x="0.2" y="0.3" z="0"/><point x="0.2" y="0.3" z="0.5"/></drawcylinder>)");
  ASSERT_EQ(p.size(), 6u);
  for (const auto& n : nodes_of(p)) {
    EXPECT_EQ(n[0], 2);
    EXPECT_EQ(n[1], 3);
  }
  EXPECT_EQ(count_mk(p, 13), 6u);
}

TEST(CasePrimitives, SolidAndFaceCylinder) {
  // Radius 2 dp about a z axis over 4 dp: 13 nodes per layer (i^2 + j^2 <= 4), 5 layers.
  const std::string cylinder = R"(<setmkbound mk="0"/><drawcylinder radius="0.2">)"
                               R"(<point x="0.5" y="0.5" z="0.2"/><point x="0.5" y="0.5" z="0.6"/></drawcylinder>)";
  EXPECT_EQ(build(cylinder).size(), 65u);
  // Face mode: end layers (13 each) and the ring of 8 on the 3 middle layers.
  EXPECT_EQ(build(R"(<setdrawmode mode="face"/>)" + cylinder).size(), 2u * 13u + 3u * 8u);
}

TEST(CasePrimitives, LaterDrawsOverwriteEarlierOnes) {
  const std::string fluid = "<setmkfluid mk=\"0\"/>" + box("solid", box_point, box_size);
  const std::string wall = "<setmkbound mk=\"0\"/>" + box("bottom", box_point, box_size);
  const auto wall_last = build(fluid + wall);
  EXPECT_EQ(count_mk(wall_last, 11), 20u);
  EXPECT_EQ(count_mk(wall_last, 1), 40u);
  const auto fluid_last = build(wall + fluid);
  EXPECT_EQ(count_mk(fluid_last, 11), 0u);
  EXPECT_EQ(count_mk(fluid_last, 1), 60u);
}

TEST(CasePrimitives, SetMkVoidErases) {
  const auto p = build("<setmkfluid mk=\"0\"/>" + box("solid", box_point, box_size) + "<setmkvoid/>" +
                       box("solid", R"(x="0.1" y="0.2" z="0.3")", R"(x="0.1" y="0.3" z="0.2")"));
  EXPECT_EQ(p.size(), 60u - 2u * 4u * 3u);
}

TEST(CasePrimitives, MkNumbersAndDisabledCommands) {
  const std::string two = "<setmkfluid mk=\"2\"/>" + box("solid", box_point, box_size) +
                          "<setmkbound mk=\"4\"/>" + box("top", box_point, box_size) +
                          "<_drawbox><boxfill>solid</boxfill></_drawbox>";
  const auto p = build(two);
  EXPECT_EQ(count_mk(p, 3), 40u);   // mkfluid 2 -> mk 3
  EXPECT_EQ(count_mk(p, 15), 20u);  // mkbound 4 -> 4 + fluidcount 10 + 1
  const auto q = build_particles(read_case_text(
      "<case><casedef><mkconfig boundcount=\"50\" fluidcount=\"5\"/>" +
          case_text(two).substr(std::string("<case><casedef>").size()),
      "mk.xml"));
  EXPECT_EQ(count_mk(q, 10), 20u);  // mkbound 4 -> 4 + 5 + 1
}

TEST(CasePrimitives, BoundariesFirstAndMovingKind) {
  const std::string motion =
      R"(<motion><objreal ref="1"><begin mov="1" start="0"/><mvrect id="1" duration="1">)"
      R"(<vel x="0" y="0" z="1"/></mvrect></objreal></motion>)";
  const auto p = build("<setmkfluid mk=\"0\"/>" + box("solid", box_point, box_size) +
                           "<setmkbound mk=\"1\"/>" + box("top", box_point, box_size) +
                           "<setmkbound mk=\"0\"/>" + box("bottom", box_point, box_size),
                       unit_3d, motion);
  ASSERT_EQ(p.size(), 60u);
  // Fixed (mk 11), then moving (mk 12), then fluid (mk 1).
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleKind expected = i < 20 ? ParticleKind::FixedBound
                                  : i < 40 ? ParticleKind::MovingBound : ParticleKind::Fluid;
    EXPECT_EQ(p.kind[i], expected) << i;
  }
  EXPECT_EQ(p.mk[0], 11);
  EXPECT_EQ(p.mk[20], 12);
  EXPECT_EQ(p.mk[40], 1);
  EXPECT_EQ(p.velocity.size(), 60u);
}

TEST(CasePrimitives, ClippedShapesAreReported) {
  std::vector<CaseWarning> warnings;
  const CaseSpec spec = read_case_text(
      case_text("\n<setmkfluid mk=\"0\"/>\n" + box("solid", R"(x="0.8" y="0" z="0")", R"(x="1" y="0.1" z="0.1")")),
      "clip.xml");
  const auto p = build_particles(spec, &warnings);
  EXPECT_EQ(p.size(), 3u * 2u * 2u);  // x nodes 8..10 only
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].where.line, 4);
  EXPECT_NE(warnings[0].message.find("beyond the <definition>"), std::string::npos);
  // x nodes 8..18 (0.8 to 1.8), 11 to 18 outside: 8 x 2 x 2 fluid particles lost.
  EXPECT_NE(warnings[0].message.find("32 of its fluid particles lie outside it"), std::string::npos)
      << warnings[0].message;
}

}  // namespace
}  // namespace damsph
