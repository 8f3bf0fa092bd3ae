// drawpoint(s), drawline, drawsphere and the transforms of the geometry
// script (move, rotate, scale, matrixreset/save/load) against node sets
// worked out by hand, on small lattices (dp 0.1), and their malformed input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"

namespace damsph {
namespace {

using Nodes = std::set<std::array<long, 3>>;

const char* unit_3d = R"(<pointmin x="0" y="0" z="0"/><pointmax x="1" y="1" z="1"/>)";
const char* plane_2d = R"(<pointmin x="0" y="0.5" z="0"/><pointmax x="1" y="0.5" z="1"/>)";

// The mainlist starts on line 2 of the file.
std::string case_text(const std::string& mainlist, const std::string& definition) {
  return "<case><casedef><geometry><definition dp=\"0.1\">" + definition +
         "</definition><commands><mainlist><setdrawmode mode=\"full\"/>\n" + mainlist +
         "\n</mainlist></commands></geometry></casedef></case>";
}

InitialParticles build(const std::string& mainlist, const std::string& definition = unit_3d) {
  return build_particles(read_case_text(case_text(mainlist, definition), "draw.xml"));
}

// Node indices (i, j, k) of the particles (j = 0 in the 2D plane y = 0.5).
Nodes nodes_of(const InitialParticles& p) {
  Nodes nodes;
  for (const Point3& x : p.position) {
    nodes.insert({std::lround(x[0] / 0.1), std::lround(x[1] / 0.1), std::lround(x[2] / 0.1)});
  }
  return nodes;
}

Nodes nodes_2d(const InitialParticles& p) {
  Nodes nodes;
  for (const Point3& x : p.position) {
    EXPECT_EQ(x[1], 0.5);
    nodes.insert({std::lround(x[0] / 0.1), 0, std::lround(x[2] / 0.1)});
  }
  return nodes;
}

// The CaseError of reading and building the case ("" if none).
std::string error_of(const std::string& mainlist, const std::string& definition = unit_3d) {
  try {
    build(mainlist, definition);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

::testing::AssertionResult fails_at(const std::string& message, int line, const std::string& part) {
  const std::string head = "draw.xml:" + std::to_string(line) + ": error: ";
  if (message.rfind(head, 0) != 0 || message.find(part) == std::string::npos) {
    return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << head
                                         << "\" or \"" << part << "\"";
  }
  return ::testing::AssertionSuccess();
}

const std::string fluid = R"(<setmkfluid mk="0"/>)";
const std::string bound = R"(<setmkbound mk="0"/>)";

// ---- drawpoint, drawpoints -------------------------------------------------

TEST(CaseDrawPoint, NearestNodeOfEachPoint) {
  // (0.12, 0.26, 0.349) -> node (1, 3, 3); the child form and the attribute form agree.
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawpoint x="0.12" y="0.26" z="0.349"/>)")),
            (Nodes{{1, 3, 3}}));
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawpoint><point x="0.12" y="0.26" z="0.349"/></drawpoint>)")),
            (Nodes{{1, 3, 3}}));
  // Ties round up: x = 0.25 (2.5 dp) -> node 3.
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawpoint x="0.25" y="0" z="0"/>)")), (Nodes{{3, 0, 0}}));
}

TEST(CaseDrawPoint, SeveralPointsOverwriteAndOutsideIsClipped) {
  const auto p = build(fluid + R"(<drawpoints><point x="0" y="0" z="0"/><point x="0.5" y="0.51" z="1"/>)"
                               R"(<point x="0.02" y="0.01" z="0.03"/><point x="1.2" y="0" z="0"/></drawpoints>)" +
                       bound + R"(<drawpoint x="0.5" y="0.5" z="1"/>)");
  // Two distinct nodes on the lattice; the bound point overwrites the second.
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(nodes_of(p), (Nodes{{0, 0, 0}, {5, 5, 10}}));
  EXPECT_EQ(p.mk[0], 11);  // bound first
  std::vector<CaseWarning> warnings;
  build_particles(read_case_text(case_text(fluid + R"(<drawpoint x="1.2" y="0" z="0"/>)", unit_3d),
                                 "draw.xml"), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].message.find("drew nothing"), std::string::npos);
}

TEST(CaseDrawPoint, TwoDimensionalIgnoresY) {
  const auto p = build(fluid + R"(<drawpoints><point x="0.31" y="7" z="0.44"/><point x="0.3" y="-1" z="0.4"/>)"
                               R"(<point x="0.9" y="0" z="0.06"/></drawpoints>)",
                       plane_2d);
  EXPECT_EQ(nodes_2d(p), (Nodes{{3, 0, 4}, {9, 0, 1}}));
  EXPECT_EQ(p.size(), 2u);
}

TEST(CaseDrawPoint, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpoint/>"), 3, "<drawpoint> needs x, y, z"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n\n<drawpoint x=\"a\" y=\"0\" z=\"0\"/>"), 4,
                       "attribute x of <drawpoint> is \"a\""));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpoint x=\"0\" z=\"0\"/>"), 3, "missing attribute y"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpoints></drawpoints>"), 3, "no <point"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpoints>\n<point x=\"0\" y=\"zero\" z=\"0\"/></drawpoints>"),
                       4, "attribute y of <point>"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpoints><size x=\"0\" y=\"0\" z=\"0\"/></drawpoints>"), 3,
                       "<size> in <drawpoints> is not supported"));
  EXPECT_TRUE(fails_at(error_of("\n<drawpoint x=\"0\" y=\"0\" z=\"0\"/>"), 3, "before any setmkfluid"));
}

// ---- drawline --------------------------------------------------------------

TEST(CaseDrawLine, AxisLineAndDiagonal) {
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawline><point x="0.1" y="0.2" z="0.3"/>)"
                                   R"(<point x="0.5" y="0.2" z="0.3"/></drawline>)")),
            (Nodes{{1, 2, 3}, {2, 2, 3}, {3, 2, 3}, {4, 2, 3}, {5, 2, 3}}));
  // A 45-degree diagonal: only the diagonal nodes, no staircase.
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawline><point x="0" y="0" z="0"/>)"
                                   R"(<point x="0.3" y="0.3" z="0"/></drawline>)")),
            (Nodes{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 3, 0}}));
  // A space diagonal.
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawline><point x="0.2" y="0.2" z="0.2"/>)"
                                   R"(<point x="0.4" y="0.4" z="0.4"/></drawline>)")),
            (Nodes{{2, 2, 2}, {3, 3, 3}, {4, 4, 4}}));
}

TEST(CaseDrawLine, TwoDimensionalPolylineAndShallowSlope) {
  // Polyline (0,0) -> (0.3,0) -> (0.3,0.2): the shared corner once.
  const auto corner = build(bound + R"(<drawline><point x="0" y="0" z="0"/><point x="0.3" y="0" z="0"/>)"
                                    R"(<point x="0.3" y="0" z="0.2"/></drawline>)",
                            plane_2d);
  EXPECT_EQ(nodes_2d(corner), (Nodes{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {3, 0, 1}, {3, 0, 2}}));
  EXPECT_EQ(corner.size(), 6u);
  // Slope 1/4 from (0,0) to (0.4,0.1): 17 steps of 0.4/17 in x; x in [0.15, 0.25)
  // (node column 2) has samples with z below and above 0.05, so both (2,0) and (2,1).
  EXPECT_EQ(nodes_2d(build(bound + R"(<drawline><point x="0" y="0" z="0"/>)"
                                   R"(<point x="0.4" y="0" z="0.1"/></drawline>)",
                           plane_2d)),
            (Nodes{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 1}, {3, 0, 1}, {4, 0, 1}}));
}

TEST(CaseDrawLine, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawline><point x=\"0\" y=\"0\" z=\"0\"/></drawline>"), 3,
                       "two or more <point"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawline/>"), 3, "it has 0"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawline><point x=\"0\" y=\"0\" z=\"0\"/>\n"
                                        "<point x=\"0.1\" y=\"0\"/></drawline>"),
                       4, "missing attribute z of <point>"));
}

// ---- drawsphere ------------------------------------------------------------

const std::string sphere = R"(<drawsphere radius="0.2"><point x="0.5" y="0.5" z="0.5"/></drawsphere>)";

TEST(CaseDrawSphere, SolidAndFace3D) {
  // Radius 2 dp on a node: i^2 + j^2 + k^2 <= 4: 1 + 6 + 12 + 8 + 6 = 33 nodes.
  const auto solid = build(fluid + sphere);
  EXPECT_EQ(solid.size(), 33u);
  for (const auto& n : nodes_of(solid)) {
    const long i = n[0] - 5, j = n[1] - 5, k = n[2] - 5;
    EXPECT_LE(i * i + j * j + k * k, 4);
  }
  EXPECT_EQ(build(fluid + R"(<setdrawmode mode="solid"/>)" + sphere).size(), 33u);
  // Face: all but the centre and its 6 neighbours (their neighbours are all inside).
  const auto face = build(bound + R"(<setdrawmode mode="face"/>)" + sphere);
  EXPECT_EQ(face.size(), 26u);
  const Nodes face_nodes = nodes_of(face);
  EXPECT_EQ(face_nodes.count({5, 5, 5}), 0u);
  EXPECT_EQ(face_nodes.count({6, 5, 5}), 0u);
  EXPECT_EQ(face_nodes.count({7, 5, 5}), 1u);
  EXPECT_EQ(face_nodes.count({6, 6, 5}), 1u);
}

TEST(CaseDrawSphere, OffNodeCentreAndTinyRadius) {
  // Centre (0.25, 0.25, 0.25), radius 0.09: the 8 nodes at distance sqrt(3) 0.05 = 0.0866.
  const auto p = build(fluid + R"(<drawsphere radius="0.09"><point x="0.25" y="0.25" z="0.25"/></drawsphere>)");
  EXPECT_EQ(nodes_of(p), (Nodes{{2, 2, 2}, {3, 2, 2}, {2, 3, 2}, {3, 3, 2},
                                {2, 2, 3}, {3, 2, 3}, {2, 3, 3}, {3, 3, 3}}));
  // Radius 0 on a node: that node.
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawsphere radius="0"><point x="0.3" y="0.3" z="0.3"/></drawsphere>)")),
            (Nodes{{3, 3, 3}}));
}

TEST(CaseDrawSphere, TwoDimensionalDisc) {
  // The centre's y is moved onto the plane: a disc of radius 2 dp, 13 nodes; face: the ring of 8.
  const std::string disc = R"(<drawsphere radius="0.2"><point x="0.5" y="3" z="0.5"/></drawsphere>)";
  const auto solid = build(fluid + disc, plane_2d);
  EXPECT_EQ(solid.size(), 13u);
  for (const auto& n : nodes_2d(solid)) {
    const long i = n[0] - 5, k = n[2] - 5;
    EXPECT_LE(i * i + k * k, 4);
  }
  const auto face = build(fluid + R"(<setdrawmode mode="face"/>)" + disc, plane_2d);
  EXPECT_EQ(nodes_2d(face), (Nodes{{3, 0, 5}, {7, 0, 5}, {5, 0, 3}, {5, 0, 7},
                                   {4, 0, 4}, {6, 0, 4}, {4, 0, 6}, {6, 0, 6}}));
}

TEST(CaseDrawSphere, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawsphere radius=\"0.1\"/>"), 3, "exactly one <point"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawsphere><point x=\"0\" y=\"0\" z=\"0\"/></drawsphere>"), 3,
                       "missing attribute radius"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawsphere radius=\"r\"><point x=\"0\" y=\"0\" z=\"0\"/></drawsphere>"),
                       3, "attribute radius of <drawsphere> is \"r\""));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawsphere radius=\"-1\"><point x=\"0\" y=\"0\" z=\"0\"/></drawsphere>"),
                       3, "negative"));
}

// ---- transforms ------------------------------------------------------------

const std::string box_body = R"(<point x="0.1" y="0.2" z="0.3"/><size x="0.4" y="0.3" z="0.2"/>)";
std::string box(const std::string& fill) {
  return "<drawbox><boxfill>" + fill + "</boxfill>" + box_body + "</drawbox>";
}

Nodes block(long i0, long i1, long j0, long j1, long k0, long k1) {
  Nodes nodes;
  for (long i = i0; i <= i1; ++i)
    for (long j = j0; j <= j1; ++j)
      for (long k = k0; k <= k1; ++k) nodes.insert({i, j, k});
  return nodes;
}

TEST(CaseDrawTransform, MoveAndScaleKeepTheNearestNodeRule) {
  // Box nodes x 1..5, y 2..5, z 3..5, moved by (0.2, 0, -0.1).
  EXPECT_EQ(nodes_of(build(R"(<move x="0.2" y="0" z="-0.1"/>)" + fluid + box("solid"))),
            block(3, 7, 2, 5, 2, 4));
  // Scale x 2: x from 0.2 to 1.0.
  EXPECT_EQ(nodes_of(build(R"(<scale x="2" y="1" z="1"/>)" + fluid + box("solid"))),
            block(2, 10, 2, 5, 3, 5));
  // Scale x -1 after a move of 0.6: x from 0.5 to 0.1 mirrored; its left face is at x = 0.5.
  EXPECT_EQ(nodes_of(build(R"(<move x="0.6" y="0" z="0"/><scale x="-1" y="1" z="1"/>)" + fluid + box("left"))),
            block(5, 5, 2, 5, 3, 5));
  // Points, polylines, cylinder axes, sphere centres and fillbox seeds move too.
  const std::string move = R"(<move x="0.2" y="0.1" z="0"/>)";
  EXPECT_EQ(nodes_of(build(move + fluid + R"(<drawpoint x="0.1" y="0.2" z="0.3"/>)")), (Nodes{{3, 3, 3}}));
  EXPECT_EQ(nodes_of(build(move + fluid + R"(<drawline><point x="0" y="0" z="0"/><point x="0" y="0" z="0.2"/></drawline>)")),
            (Nodes{{2, 1, 0}, {2, 1, 1}, {2, 1, 2}}));
  EXPECT_EQ(nodes_of(build(move + fluid + R"(<drawcylinder radius="0.01"><point x="0" y="0" z="0.1"/>)"
                                          R"(<point x="0" y="0" z="0.2"/></drawcylinder>)")),
            (Nodes{{2, 1, 1}, {2, 1, 2}}));
  const auto moved_sphere = nodes_of(build(move + fluid + sphere));
  EXPECT_EQ(moved_sphere.size(), 33u);
  EXPECT_EQ(*moved_sphere.begin(), (std::array<long, 3>{5, 6, 5}));  // centre (7, 6, 5), lowest x 5
  // fillbox: the box and the seed move; the seed (0.1, 0.1, 0.1) unmoved would be outside.
  EXPECT_EQ(nodes_of(build(R"(<move x="0.5" y="0.5" z="0.5"/>)" + fluid +
                           R"(<fillbox x="0.1" y="0.1" z="0.1"><modefill>void</modefill>)"
                           R"(<point x="0" y="0" z="0"/><size x="0.2" y="0.1" z="0.1"/></fillbox>)")),
            block(5, 7, 5, 6, 5, 6));
}

TEST(CaseDrawTransform, RotateTurnsClockwiseAsGenCase) {
  // JMatrix4::MatrixRot: 90 about +z takes (0.3, 0, 0) to (0, -0.3, 0); then moved by (0.5, 0.5, 0).
  EXPECT_EQ(nodes_of(build(R"(<move x="0.5" y="0.5" z="0"/><rotate ang="90" x="0" y="0" z="1"/>)" + fluid +
                           R"(<drawpoint x="0.3" y="0" z="0"/>)")),
            (Nodes{{5, 2, 0}}));
  // 90 about +y takes (0.3, 0, 0) to (0, 0, 0.3); about +x, (0, 0.3, 0) to (0, 0, -0.3).
  EXPECT_EQ(nodes_of(build(R"(<move x="0.5" y="0.5" z="0.5"/><rotate ang="90" x="0" y="1" z="0"/>)" + fluid +
                           R"(<drawpoint x="0.3" y="0" z="0"/>)")),
            (Nodes{{5, 5, 8}}));
  EXPECT_EQ(nodes_of(build(R"(<move x="0.5" y="0.5" z="0.5"/><rotate ang="90" x="1" y="0" z="0"/>)" + fluid +
                           R"(<drawpoint x="0" y="0.3" z="0"/>)")),
            (Nodes{{5, 5, 2}}));
}

TEST(CaseDrawTransform, RotatedBoxUsesTheInverseTransform) {
  // move (0, 1, 0) then rotate 90 about z (the rotation acts first):
  // (x, y, z) -> (y, 1 - x, z): x 0.2..0.5, y 0.5..0.9, z 0.3..0.5.
  const std::string turn = R"(<move x="0" y="1" z="0"/><rotate ang="90" x="0" y="0" z="1"/>)";
  EXPECT_EQ(nodes_of(build(turn + fluid + box("solid"))), block(2, 5, 5, 9, 3, 5));
  // Faces follow the box: its bottom stays at z = 0.3; its left (x = 0.1) is now y = 0.9;
  // its front (y = 0.2) is now x = 0.2.
  EXPECT_EQ(nodes_of(build(turn + bound + box("bottom"))), block(2, 5, 5, 9, 3, 3));
  EXPECT_EQ(nodes_of(build(turn + bound + box("left"))), block(2, 5, 9, 9, 3, 5));
  EXPECT_EQ(nodes_of(build(turn + bound + box("front"))), block(2, 2, 5, 9, 3, 5));
  EXPECT_EQ(build(turn + bound + box("all")).size(), 60u - 2u * 3u * 1u);
  // The other order moves the box to y < 0: nothing on the lattice.
  EXPECT_EQ(build(R"(<rotate ang="90" x="0" y="0" z="1"/><move x="0" y="1" z="0"/>)" + fluid + box("solid")).size(),
            0u);
  // A line turned with it: (0, 0, 0)-(0.3, 0, 0) -> (0, 1, 0)-(0, 0.7, 0).
  EXPECT_EQ(nodes_of(build(turn + fluid + R"(<drawline><point x="0" y="0" z="0"/><point x="0.3" y="0" z="0"/></drawline>)")),
            (Nodes{{0, 7, 0}, {0, 8, 0}, {0, 9, 0}, {0, 10, 0}}));
}

// A square of side 0.3 centred on (0.5, 0.5) turned 45 degrees about y: the
// nodes with |i| + |k| <= 2 about node (5, 5), 13 of them (|i| + |k| = 3 is
// 0.3 > 0.15 sqrt(2) = 0.212 from the centre along the diagonal).
const std::string diamond_turn = R"(<move x="0.5" y="0" z="0.5"/><rotate ang="45" x="0" y="1" z="0"/>)";
const std::string square = R"(<point x="-0.15" y="-1" z="-0.15"/><size x="0.3" y="2" z="0.3"/>)";
Nodes diamond() {
  Nodes nodes;
  for (long i = -2; i <= 2; ++i)
    for (long k = -2; k <= 2; ++k)
      if (std::abs(i) + std::abs(k) <= 2) nodes.insert({5 + i, 0, 5 + k});
  return nodes;
}

TEST(CaseDrawTransform, TwoDimensionalRotatedBoxAndFill) {
  const auto p = build(diamond_turn + fluid + "<drawbox><boxfill>solid</boxfill>" + square + "</drawbox>",
                       plane_2d);
  EXPECT_EQ(nodes_2d(p), diamond());
  // Filling the same turned box from its centre (0, 0, 0) in its own coordinates.
  const auto filled = build(diamond_turn + fluid + R"(<fillbox x="0" y="0" z="0"><modefill>void</modefill>)" +
                                square + "</fillbox>",
                            plane_2d);
  EXPECT_EQ(nodes_2d(filled), diamond());
  // Faces: all four sides are the diamond's outer ring (|i| + |k| = 2), 8 nodes.
  const auto ring = build(diamond_turn + bound + "<drawbox><boxfill>all</boxfill>" + square + "</drawbox>",
                          plane_2d);
  EXPECT_EQ(ring.size(), 8u);
  for (const auto& n : nodes_2d(ring)) EXPECT_EQ(std::abs(n[0] - 5) + std::abs(n[2] - 5), 2);
}

TEST(CaseDrawTransform, MatrixSaveLoadReset) {
  const std::string point = R"(<drawpoint x="0.1" y="0.1" z="0.1"/>)";
  // save, move, draw (moved), load (unmoved), draw.
  EXPECT_EQ(nodes_of(build(fluid + "<matrixsave/>" + R"(<move x="0.3" y="0" z="0"/>)" + point +
                           "<matrixload/>" + point)),
            (Nodes{{4, 1, 1}, {1, 1, 1}}));
  // Nested saves restore in reverse order.
  const std::string move = R"(<move x="0.1" y="0" z="0"/>)";
  EXPECT_EQ(nodes_of(build(fluid + move + "<matrixsave/>" + move + "<matrixsave/>" + move + point +
                           "<matrixload/>" + R"(<drawpoint x="0.1" y="0.5" z="0.1"/>)" + "<matrixload/>" +
                           R"(<drawpoint x="0.1" y="0.8" z="0.1"/>)")),
            (Nodes{{4, 1, 1}, {3, 5, 1}, {2, 8, 1}}));
  EXPECT_EQ(nodes_of(build(fluid + move + R"(<rotate ang="30" x="1" y="1" z="0"/>)" + "<matrixreset/>" + point)),
            (Nodes{{1, 1, 1}}));
  // The transforms are kept in the command list.
  // (case_text's mainlist starts with setdrawmode full.)
  const CaseSpec spec = read_case_text(case_text(fluid + move + point, unit_3d), "draw.xml");
  ASSERT_EQ(spec.commands.size(), 4u);
  EXPECT_EQ(spec.commands[2].type, GeometryCommand::Type::Move);
  EXPECT_EQ(spec.commands[3].transform.m[0][3], 0.1);
}

TEST(CaseDrawTransform, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of("\n<move x=\"0.1\" y=\"0\"/>"), 3, "missing attribute z of <move>"));
  EXPECT_TRUE(fails_at(error_of("\n<rotate ang=\"ninety\" x=\"0\" y=\"0\" z=\"1\"/>"), 3,
                       "attribute ang of <rotate> is \"ninety\""));
  EXPECT_TRUE(fails_at(error_of("\n<rotate x=\"0\" y=\"0\" z=\"1\"/>"), 3, "missing attribute ang"));
  EXPECT_TRUE(fails_at(error_of("\n\n<rotate ang=\"10\" x=\"0\" y=\"0\" z=\"0\"/>"), 4, "axis"));
  EXPECT_TRUE(fails_at(error_of("\n<scale x=\"1\" y=\"0\" z=\"1\"/>"), 3, "<scale> y is 0"));
  EXPECT_TRUE(fails_at(error_of("\n<scale x=\"1\" y=\"1,5\" z=\"1\"/>"), 3, "attribute y of <scale>"));
  EXPECT_TRUE(fails_at(error_of("<matrixsave/>\n<matrixload/>\n<matrixload/>"), 4, "<matrixsave/> before it"));
  EXPECT_TRUE(fails_at(error_of("\n<move x=\"0\" y=\"0\" z=\"0\"><point x=\"0\" y=\"0\" z=\"0\"/></move>"), 3,
                       "<point> in <move> is not supported"));
  // Commands damsph does not draw are still errors.
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpyramid/>"), 3, "<drawpyramid> is not supported"));
}

}  // namespace
}  // namespace damsph
