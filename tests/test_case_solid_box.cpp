// GenCase's solid box in its default draw mode (no <setdrawmode>, or
// mode="solid") and its cylinders centred on a node, on node sets counted by
// hand; the 200 measured cases are in test_case_gencase_oracle.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "case/case_reader.hpp"
#include "case/impl/solid_box.hpp"
#include "case/particle_builder.hpp"

namespace damsph {
namespace {

using case_impl::IndexBox;
using case_impl::solid_box_nodes;
using Column = std::array<std::int64_t, 2>;
using Nodes = std::set<std::array<long, 3>>;

std::set<Column> columns_of(const case_impl::SolidBoxNodes& nodes) {
  return {nodes.face_columns.begin(), nodes.face_columns.end()};
}

TEST(CaseSolidBox, CubeKeepsItsInnerNodesAndTheDiagonalCorners) {
  // Node box 0..4 on each axis: inner 1..3; the section's diagonal runs
  // through the corners (0, 0) and (4, 4) (its other nodes are inner ones);
  // the next face nodes, (1, 0) and (0, 1), are 1 / sqrt(2) = 0.71 dp off it.
  const auto nodes = solid_box_nodes({{0, 0, 0}, {4, 4, 4}}, 0.1);
  EXPECT_EQ(nodes.inner.low, (case_impl::Index3{1, 1, 1}));
  EXPECT_EQ(nodes.inner.high, (case_impl::Index3{3, 3, 3}));
  EXPECT_EQ(columns_of(nodes), (std::set<Column>{{0, 0}, {4, 4}}));
  EXPECT_EQ(nodes.face_columns.size(), 2u);  // each once
}

TEST(CaseSolidBox, LongBoxKeepsMoreColumnsNearTheDiagonal) {
  // Node box 0..8 x 0..53: the face column (0, j) lies j 8 / sqrt(8^2 + 53^2)
  // = 0.149 j dp from the diagonal, within 0.6 dp for j <= 4; likewise
  // (8, 53 - j) at the other end: 10 columns (GenCase's case 26 has this box).
  const auto nodes = solid_box_nodes({{0, 0, 10}, {8, 53, 20}}, 0.013);
  std::set<Column> expected;
  for (std::int64_t j = 0; j <= 4; ++j) {
    expected.insert({0, j});
    expected.insert({8, 53 - j});
  }
  EXPECT_EQ(columns_of(nodes), expected);
  EXPECT_EQ(nodes.inner.low[2], 11);
  EXPECT_EQ(nodes.inner.high[2], 19);
}

TEST(CaseSolidBox, BoxWithoutAnInnerLayerDrawsNothing) {
  // Z1 - Z0 = 1: no node strictly between the top and bottom faces.
  const auto nodes = solid_box_nodes({{0, 0, 3}, {5, 5, 4}}, 0.1);
  EXPECT_GT(nodes.inner.low[2], nodes.inner.high[2]);
  EXPECT_TRUE(nodes.face_columns.empty());
}

TEST(CaseSolidBox, SlabOneNodeWideKeepsItsWholeRow) {
  // X0 = X1: every node of the section is on the diagonal's line.
  const auto nodes = solid_box_nodes({{2, 0, 0}, {2, 3, 3}}, 0.1);
  EXPECT_EQ(columns_of(nodes), (std::set<Column>{{2, 0}, {2, 1}, {2, 2}, {2, 3}}));
}

// The builder: a case on the unit cube at dp 0.1.
std::string case_text(const std::string& mainlist, bool two_d = false) {
  const std::string definition = two_d ? R"(<pointmin x="0" y="0.5" z="0"/><pointmax x="1" y="0.5" z="1"/>)"
                                       : R"(<pointmin x="0" y="0" z="0"/><pointmax x="1" y="1" z="1"/>)";
  return "<case><casedef><geometry><definition dp=\"0.1\">" + definition +
         "</definition><commands><mainlist>\n" + mainlist + "\n</mainlist></commands></geometry></casedef></case>";
}

Nodes nodes_of(const InitialParticles& p) {
  Nodes nodes;
  for (const Point3& x : p.position) {
    nodes.insert({std::lround(x[0] / 0.1), std::lround(x[1] / 0.1), std::lround(x[2] / 0.1)});
  }
  return nodes;
}

Nodes build(const std::string& mainlist, bool two_d = false) {
  return nodes_of(build_particles(read_case_text(case_text(mainlist, two_d), "box.xml")));
}

// x 0.12..0.51 -> nodes 1..5, y 0.18..0.62 -> 2..6, z 0.26..0.74 -> 3..7.
const std::string fluid_box = R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill>)"
                              R"(<point x="0.12" y="0.18" z="0.26"/><size x="0.39" y="0.44" z="0.48"/></drawbox>)";

TEST(CaseSolidBox, DefaultDrawModeDrawsTheRuleAndFullModeTheWholeNodeBox) {
  // Inner 2..4 x 3..5 x 4..6, and the corner columns (1, 2) and (5, 6) (the
  // 4 x 4 section is square: its diagonal passes no other face node within 0.6 dp).
  Nodes expected;
  for (long k = 4; k <= 6; ++k) {
    for (long i = 2; i <= 4; ++i)
      for (long j = 3; j <= 5; ++j) expected.insert({i, j, k});
    expected.insert({1, 2, k});
    expected.insert({5, 6, k});
  }
  EXPECT_EQ(build(fluid_box), expected);
  EXPECT_EQ(build(R"(<setdrawmode mode="solid"/>)" + fluid_box), expected);
  EXPECT_EQ(build(R"(<setdrawmode mode="full"/>)" + fluid_box).size(), 5u * 5u * 5u);
  // resetdraw goes back to GenCase's default.
  EXPECT_EQ(build(R"(<setdrawmode mode="full"/><resetdraw/>)" + fluid_box), expected);
}

TEST(CaseSolidBox, TwoDimensionalBoxKeepsTheNearestNodeRule) {
  // No GenCase data in 2D: the full-mode rule (x 1..5, z 3..7) is kept.
  EXPECT_EQ(build(fluid_box, true).size(), 5u * 5u);
}

TEST(CaseSolidBox, CylinderIsCentredOnTheNearestNode) {
  // Axis at (0.43, 0.52) -> node (4, 5); z 0.18..0.41 -> nodes 2..4. Radius
  // 1.5 dp about the node: i^2 + j^2 <= 2.25, 9 nodes a layer. The corner
  // (3, 4) is 1.77 dp from the axis as written: centred there, it would be out.
  const Nodes nodes = build(R"(<setmkfluid mk="0"/><drawcylinder radius="0.15">)"
                            R"(<point x="0.43" y="0.52" z="0.18"/><point x="0.43" y="0.52" z="0.41"/></drawcylinder>)");
  Nodes expected;
  for (long k = 2; k <= 4; ++k)
    for (long i = 3; i <= 5; ++i)
      for (long j = 4; j <= 6; ++j) expected.insert({i, j, k});
  EXPECT_EQ(nodes, expected);
}

TEST(CaseSolidBox, ShortCylinderOnOneLayerIsADisc) {
  // Both ends go to layer 3: one disc of radius 1 dp (5 nodes).
  const Nodes nodes = build(R"(<setmkfluid mk="0"/><drawcylinder radius="0.1">)"
                            R"(<point x="0.5" y="0.5" z="0.28"/><point x="0.5" y="0.5" z="0.33"/></drawcylinder>)");
  EXPECT_EQ(nodes, (Nodes{{5, 5, 3}, {4, 5, 3}, {6, 5, 3}, {5, 4, 3}, {5, 6, 3}}));
}

}  // namespace
}  // namespace damsph
