// drawtriangle, drawquadri, drawpolygon, drawtrianglesstrip/fan, drawprism
// and drawfilestl against node sets counted by hand on small lattices
// (dp 0.1, nodes at multiples of 0.1), and their malformed input. The rules
// (damsph's, GenCase's are not public) are in src/case/impl/surfaces.hpp.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"

namespace damsph {
namespace {

using Nodes = std::set<std::array<long, 3>>;

const char* unit_3d = R"(<pointmin x="0" y="0" z="0"/><pointmax x="1" y="1" z="1"/>)";
const char* plane_2d = R"(<pointmin x="0" y="0.5" z="0"/><pointmax x="1" y="0.5" z="1"/>)";

// The mainlist starts on line 2 of the file; lists (if any) come before it on line 1.
std::string case_text(const std::string& mainlist, const std::string& definition,
                      const std::string& lists = "") {
  return "<case><casedef><geometry><definition dp=\"0.1\">" + definition + "</definition><commands>" +
         lists + "<mainlist><setdrawmode mode=\"full\"/>\n" + mainlist + "\n</mainlist></commands></geometry></casedef></case>";
}

InitialParticles build(const std::string& mainlist, const std::string& definition = unit_3d) {
  return build_particles(read_case_text(case_text(mainlist, definition), "draw.xml"));
}

// Node indices (i, j, k) of the particles; in 2D j = 0 (plane y = 0.5).
Nodes nodes_of(const InitialParticles& p, bool two_d = false) {
  Nodes nodes;
  for (const Point3& x : p.position) {
    nodes.insert({std::lround(x[0] / 0.1), two_d ? 0 : std::lround(x[1] / 0.1), std::lround(x[2] / 0.1)});
  }
  EXPECT_EQ(nodes.size(), p.size()) << "two particles on one node";
  return nodes;
}

std::string error_of(const std::string& mainlist, const std::string& definition = unit_3d) {
  try {
    build(mainlist, definition);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

::testing::AssertionResult fails_at(const std::string& message, int line, const std::string& part,
                                    const std::string& file = "draw.xml") {
  const std::string head = file + ":" + std::to_string(line) + ": error: ";
  if (message.rfind(head, 0) != 0 || message.find(part) == std::string::npos) {
    return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << head << "\" or \""
                                         << part << "\"";
  }
  return ::testing::AssertionSuccess();
}

std::string point(double x, double y, double z) {
  return "<point x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" z=\"" + std::to_string(z) + "\"/>";
}

std::string shape(const std::string& name, const std::vector<std::array<double, 3>>& points,
                  const std::string& attributes = "") {
  std::string text = "<" + name + attributes + ">";
  for (const auto& p : points) text += point(p[0], p[1], p[2]);
  return text + "</" + name + ">";
}

const std::string fluid = R"(<setmkfluid mk="0"/>)";
const std::string bound = R"(<setmkbound mk="0"/>)";

// The nodes (i, j, k) with i, j, k in the inclusive ranges for which keep(i, j, k).
template <class Keep>
Nodes nodes_where(std::array<long, 2> ri, std::array<long, 2> rj, std::array<long, 2> rk, Keep keep) {
  Nodes nodes;
  for (long i = ri[0]; i <= ri[1]; ++i)
    for (long j = rj[0]; j <= rj[1]; ++j)
      for (long k = rk[0]; k <= rk[1]; ++k)
        if (keep(i, j, k)) nodes.insert({i, j, k});
  return nodes;
}

// ---- drawtriangle, drawquadri, drawpolygon, strips and fans -----------------

TEST(CaseDrawTriangle, HorizontalTriangleIsOneNodePerLine) {
  // Legs 0.3 along x and y at z = 0.2: the nodes i + j <= 3 (edges included), k = 2: 10.
  const Nodes expected = nodes_where({0, 3}, {0, 3}, {2, 2}, [](long i, long j, long) { return i + j <= 3; });
  EXPECT_EQ(nodes_of(build(fluid + shape("drawtriangle", {{0, 0, 0.2}, {0.3, 0, 0.2}, {0, 0.3, 0.2}}))),
            expected);
  // At z = 0.25 (half-way between node planes) the plane rounds up to k = 3.
  const Nodes up = nodes_where({0, 3}, {0, 3}, {3, 3}, [](long i, long j, long) { return i + j <= 3; });
  EXPECT_EQ(nodes_of(build(fluid + shape("drawtriangle", {{0, 0, 0.25}, {0.3, 0, 0.25}, {0, 0.3, 0.25}}))), up);
}

TEST(CaseDrawTriangle, TiltedPlaneGetsTheNearestNodeOfEachLine) {
  // Plane x = z through (0,0,0), (0.3,0,0.3), (0,0.3,0): normal along (-1,0,1),
  // a tie, so the lines run along x; over (y, z) with j + k <= 3 the node x = z.
  const Nodes expected = nodes_where({0, 3}, {0, 3}, {0, 3}, [](long i, long j, long k) { return i == k && j + k <= 3; });
  EXPECT_EQ(nodes_of(build(fluid + shape("drawtriangle", {{0, 0, 0}, {0.3, 0, 0.3}, {0, 0.3, 0}}))), expected);
}

TEST(CaseDrawQuadri, ShallowSlopeHasNoGapAlongItsLines) {
  // z = x / 3 from x = 0 to 0.3, y 0 to 0.1: lines along z at i = 0..3 cross at
  // k = i/3 = 0, 0.33, 0.67, 1 -> nodes k = 0, 0, 1, 1 (for j = 0 and 1).
  const auto p = build(fluid + shape("drawquadri", {{0, 0, 0}, {0.3, 0, 0.1}, {0.3, 0.1, 0.1}, {0, 0.1, 0}}));
  Nodes expected;
  for (long j = 0; j <= 1; ++j)
    for (const auto& [i, k] : std::vector<std::array<long, 2>>{{0, 0}, {1, 0}, {2, 1}, {3, 1}}) expected.insert({i, j, k});
  EXPECT_EQ(nodes_of(p), expected);
}

TEST(CaseDrawPolygon, NonConvexPolygonAndTwoDimensionalArea) {
  // An L at z = 0: the 5 x 5 nodes of [0, 0.4]^2 less the notch x, y > 0.2 (4 nodes): 21.
  const std::vector<std::array<double, 3>> l_shape{{0.4, 0.2, 0}, {0.2, 0.2, 0}, {0.2, 0.4, 0},
                                                   {0, 0.4, 0},   {0, 0, 0},     {0.4, 0, 0}};
  const Nodes l_nodes = nodes_where({0, 4}, {0, 4}, {0, 0}, [](long i, long j, long) { return i <= 2 || j <= 2; });
  EXPECT_EQ(nodes_of(build(fluid + shape("drawpolygon", l_shape))), l_nodes);
  // In 2D the polygon lies in the x-z plane whatever its y: the triangle
  // (0,0), (0.4,0), (0,0.4) fills the 15 nodes i + k <= 4.
  const auto flat = build(fluid + shape("drawtriangle", {{0, 0.3, 0}, {0.4, -2, 0}, {0, 7, 0.4}}), plane_2d);
  EXPECT_EQ(nodes_of(flat, true), nodes_where({0, 4}, {0, 0}, {0, 4}, [](long i, long, long k) { return i + k <= 4; }));
}

TEST(CaseDrawPolygon, StripFanAndWire) {
  // Four triangles of a strip (and of a fan) covering [0, 0.4] x [0, 0.2] at z = 0: 15 nodes.
  const Nodes rectangle = nodes_where({0, 4}, {0, 2}, {0, 0}, [](long, long, long) { return true; });
  EXPECT_EQ(nodes_of(build(fluid + shape("drawtrianglesstrip", {{0, 0, 0}, {0, 0.2, 0}, {0.2, 0, 0}, {0.2, 0.2, 0},
                                                                {0.4, 0, 0}, {0.4, 0.2, 0}}))),
            rectangle);
  EXPECT_EQ(nodes_of(build(fluid + shape("drawtrianglesfan", {{0, 0, 0}, {0.4, 0, 0}, {0.4, 0.2, 0}, {0, 0.2, 0}}))),
            rectangle);
  // Wire: only the three edges of the triangle of the first test (the
  // hypotenuse as drawline draws a diagonal): 9 nodes, no (1, 1).
  const auto wire = build(fluid + R"(<setdrawmode mode="wire"/>)" +
                          shape("drawtriangle", {{0, 0, 0.2}, {0.3, 0, 0.2}, {0, 0.3, 0.2}}));
  EXPECT_EQ(nodes_of(wire), (Nodes{{0, 0, 2}, {1, 0, 2}, {2, 0, 2}, {3, 0, 2}, {0, 1, 2}, {0, 2, 2}, {0, 3, 2},
                                   {2, 1, 2}, {1, 2, 2}}));
}

TEST(CaseDrawPolygon, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawtriangle", {{0, 0, 0}, {1, 0, 0}})), 3,
                       "exactly three <point"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n\n" + shape("drawtriangle", {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}})), 4,
                       "lie on one line"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawquadri", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}})), 3,
                       "exactly four <point"));
  // A polygon whose fourth point is 0.1 m off the plane of the others.
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawpolygon", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}})),
                       3, "off the plane"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawpolygon>" + point(0, 0, 0) + point(1, 0, 0) + point(0, 1, 0) +
                                "<size x=\"1\" y=\"1\" z=\"1\"/></drawpolygon>"),
                       3, "<size> in <drawpolygon> is not supported"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawtrianglesstrip>" + point(0, 0, 0) + "\n<point x=\"1\" y=\"0\"/>" +
                                point(0, 1, 0) + "</drawtrianglesstrip>"),
                       4, "missing attribute z of <point>"));
  EXPECT_TRUE(fails_at(error_of("\n" + shape("drawtriangle", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})), 3,
                       "before any setmkfluid"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n<drawtriangle><point x=\"0\" y=\"0\" z=\"0\"/><point x=\"1e200\" y=\"0\" z=\"0\"/>"
                                        "<point x=\"0\" y=\"1e200\" z=\"0\"/></drawtriangle>"),
                       3, "too far apart"));
  // A strip (not checked for planarity) that far out draws nothing and does not crash.
  EXPECT_EQ(build(fluid + "<drawtrianglesstrip><point x=\"0\" y=\"0\" z=\"0\"/><point x=\"1e200\" y=\"0\" z=\"1e200\"/>"
                          "<point x=\"0\" y=\"1e200\" z=\"-1e200\"/></drawtrianglesstrip>")
                .size(),
            0u);
}

// ---- drawprism ----------------------------------------------------------------

std::string box_prism(const std::string& attributes = "") {
  // The box [0, 0.3] x [0, 0.2] x [0, 0.4] as a prism: square base, top at z = 0.4.
  return shape("drawprism", {{0, 0, 0}, {0.3, 0, 0}, {0.3, 0.2, 0}, {0, 0.2, 0},
                             {0, 0, 0.4}, {0.3, 0, 0.4}, {0.3, 0.2, 0.4}, {0, 0.2, 0.4}},
               attributes);
}

TEST(CaseDrawPrism, BoxPrismMatchesDrawbox) {
  const Nodes all = nodes_where({0, 3}, {0, 2}, {0, 4}, [](long, long, long) { return true; });  // 60
  const auto on_surface = [](long i, long j, long k) { return i == 0 || i == 3 || j == 0 || j == 2 || k == 0 || k == 4; };
  EXPECT_EQ(nodes_of(build(fluid + box_prism())), all);
  EXPECT_EQ(nodes_of(build(fluid + R"(<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/>)"
                                   R"(<size x="0.3" y="0.2" z="0.4"/></drawbox>)")),
            all);
  // Solid: the inside and the nodes on the surface (all 60 lie inside or on it).
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="solid"/>)" + box_prism())), all);
  // Face: the 54 surface nodes (60 less the 2 x 1 x 3 inner ones).
  const Nodes surface = nodes_where({0, 3}, {0, 2}, {0, 4}, on_surface);
  ASSERT_EQ(surface.size(), 54u);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + box_prism())), surface);
  // mask hides faces 1 and 2 (the two polygons): their 2 inner nodes each go.
  const Nodes open = nodes_where({0, 3}, {0, 2}, {0, 4}, [](long i, long j, long) {
    return i == 0 || i == 3 || j == 0 || j == 2;
  });
  ASSERT_EQ(open.size(), 50u);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + box_prism(" mask=\"1 | 2\""))), open);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + box_prism(" mask=\"3\""))), open);  // bits 0 and 1
  // mask 4 = bit 2 hides face 3, the side from point 1 to point 2 (y = 0):
  // its nodes not on another face (i = 1..2, k = 1..3) go: 54 - 6.
  const Nodes no_front = nodes_where({0, 3}, {0, 2}, {0, 4}, [&](long i, long j, long k) {
    return on_surface(i, j, k) && !(j == 0 && i >= 1 && i <= 2 && k >= 1 && k <= 3);
  });
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + box_prism(" mask=\"4\""))), no_front);
}

TEST(CaseDrawPrism, TriangularPrismFullFaceWire) {
  // Base triangle (0,0), (0.4,0), (0,0.4) in x-z at y = 0, extruded to y = 0.2.
  const std::string prism = shape("drawprism", {{0, 0, 0}, {0.4, 0, 0}, {0, 0, 0.4}, {0, 0.2, 0}, {0.4, 0.2, 0}, {0, 0.2, 0.4}});
  const Nodes solid = nodes_where({0, 4}, {0, 2}, {0, 4}, [](long i, long, long k) { return i + k <= 4; });  // 45
  EXPECT_EQ(nodes_of(build(fluid + prism)), solid);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="solid"/>)" + prism)), solid);
  // Face: both end triangles (15 each) and the 12 boundary nodes at j = 1.
  const Nodes faces = nodes_where({0, 4}, {0, 2}, {0, 4}, [](long i, long j, long k) {
    return i + k <= 4 && (j != 1 || i == 0 || k == 0 || i + k == 4);
  });
  ASSERT_EQ(faces.size(), 42u);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + prism)), faces);
  // Wire: the edges of the end triangles (12 each) and 3 nodes of the
  // lateral edges at j = 1; no diagonal of the side quadrilaterals.
  const Nodes wire = nodes_where({0, 4}, {0, 2}, {0, 4}, [](long i, long j, long k) {
    const bool edge = i == 0 || k == 0 || i + k == 4;
    const bool corner = (i == 0 && k == 0) || (i == 4 && k == 0) || (i == 0 && k == 4);
    return i + k <= 4 && (j == 1 ? corner : edge);
  });
  ASSERT_EQ(wire.size(), 27u);
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="wire"/>)" + prism)), wire);
}

TEST(CaseDrawPrism, NonConvexBaseAndOffNodeBounds) {
  // The L of the polygon test (its fan from the first point overlaps itself
  // with opposite signs) extruded from z = 0 to 0.2: 21 x 3 nodes, notch empty.
  const auto p = build(fluid + R"(<setdrawmode mode="solid"/>)" +
                       shape("drawprism", {{0.4, 0.2, 0}, {0.2, 0.2, 0}, {0.2, 0.4, 0}, {0, 0.4, 0}, {0, 0, 0}, {0.4, 0, 0},
                                           {0.4, 0.2, 0.2}, {0.2, 0.2, 0.2}, {0.2, 0.4, 0.2}, {0, 0.4, 0.2}, {0, 0, 0.2}, {0.4, 0, 0.2}}));
  EXPECT_EQ(nodes_of(p), nodes_where({0, 4}, {0, 4}, {0, 2}, [](long i, long j, long) { return i <= 2 || j <= 2; }));
  // A box prism from 0.04 to 0.26 on each axis: solid is what lies inside
  // (nodes 1..2); full adds each face's nodes on the nearest plane (0 or 3)
  // over the lines that cross the face, so not the edges and corners, which
  // lie on lines that pass beside the faces (drawbox would draw all 4^3).
  const std::string off = shape("drawprism", {{0.04, 0.04, 0.04}, {0.26, 0.04, 0.04}, {0.26, 0.26, 0.04}, {0.04, 0.26, 0.04},
                                              {0.04, 0.04, 0.26}, {0.26, 0.04, 0.26}, {0.26, 0.26, 0.26}, {0.04, 0.26, 0.26}});
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="solid"/>)" + off)),
            nodes_where({1, 2}, {1, 2}, {1, 2}, [](long, long, long) { return true; }));
  const Nodes full = nodes_where({0, 3}, {0, 3}, {0, 3}, [](long i, long j, long k) {
    return (i == 0 || i == 3) + (j == 0 || j == 3) + (k == 0 || k == 3) <= 1;
  });
  ASSERT_EQ(full.size(), 32u);  // 8 inside + 6 faces x 4
  EXPECT_EQ(nodes_of(build(fluid + off)), full);
}

TEST(CaseDrawPrism, TwoDimensionalCutByThePlane) {
  // The triangular prism from y = 0 to y = 1 cut by the plane y = 0.5: the
  // triangle's 15 nodes (solid), its 12 boundary nodes (face); the end
  // triangles at y = 0 and y = 1 are off the plane.
  const std::string prism = shape("drawprism", {{0, 0, 0}, {0.4, 0, 0}, {0, 0, 0.4}, {0, 1, 0}, {0.4, 1, 0}, {0, 1, 0.4}});
  EXPECT_EQ(nodes_of(build(fluid + prism, plane_2d), true),
            nodes_where({0, 4}, {0, 0}, {0, 4}, [](long i, long, long k) { return i + k <= 4; }));
  EXPECT_EQ(nodes_of(build(fluid + R"(<setdrawmode mode="face"/>)" + prism, plane_2d), true),
            nodes_where({0, 4}, {0, 0}, {0, 4}, [](long i, long, long k) { return i + k <= 4 && (i == 0 || k == 0 || i + k == 4); }));
}

TEST(CaseDrawPrism, MalformedInput) {
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawprism", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}})), 3,
                       "an even number (6 or more)"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawprism", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                                                   {1, 0, 1}, {0, 1, 1}, {0, 0, 2}})),
                       3, "needs an even number"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + shape("drawprism", {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0},
                                                                   {0, 0, 1}, {1, 0, 1}, {0, 1, 1}})),
                       3, "the first polygon of <drawprism> lie on one line"));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n\n" + box_prism(" mask=\"top\"")), 4, "mask \"top\""));
  EXPECT_TRUE(fails_at(error_of(fluid + "\n" + box_prism(" mask=\"0 | 2\"")), 3, "faces are numbered from 1"));
  // A face beyond the prism's 6 is a warning, not an error.
  const auto spec = read_case_text(case_text(fluid + "\n" + box_prism(" mask=\"1 | 7\""), unit_3d), "draw.xml");
  int found = 0;
  for (const CaseWarning& warning : spec.warnings) {
    if (warning.message.find("mask face 7") == std::string::npos) continue;
    ++found;
    EXPECT_EQ(warning.where.line, 3);
  }
  EXPECT_EQ(found, 1);
}

// ---- drawfilestl ----------------------------------------------------------------

// The 12 triangles of the cube [lo, hi]^3, outward.
std::vector<std::array<std::array<double, 3>, 3>> cube(double lo, double hi) {
  std::vector<std::array<std::array<double, 3>, 3>> t;
  const auto c = [&](int x, int y, int z) { return std::array<double, 3>{x ? hi : lo, y ? hi : lo, z ? hi : lo}; };
  const int quads[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                              {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
                              {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  for (const auto& q : quads) {
    const auto v = [&](int i) { return c(q[i][0], q[i][1], q[i][2]); };
    t.push_back({v(0), v(1), v(2)});
    t.push_back({v(0), v(2), v(3)});
  }
  return t;
}

class CaseDrawFileStl : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("damsph_stl_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder_ / "parts");
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  void write_ascii(const std::string& name, const std::vector<std::array<std::array<double, 3>, 3>>& triangles) {
    std::ofstream out(folder_ / name);
    out << "solid cube\n";
    for (const auto& t : triangles) {
      out << "  facet normal 0 0 0\n    outer loop\n";
      for (const auto& v : t) out << "      vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid cube\n";
  }
  void write_binary(const std::string& name, const std::vector<std::array<std::array<double, 3>, 3>>& triangles) {
    std::ofstream out(folder_ / name, std::ios::binary);
    char header[80] = "solid but binary";  // a binary header may start with "solid" too
    out.write(header, 80);
    const auto count = static_cast<std::uint32_t>(triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : triangles) {
      float values[12] = {0, 0, 0};
      for (int v = 0; v < 3; ++v)
        for (int d = 0; d < 3; ++d) values[3 + 3 * v + d] = static_cast<float>(t[v][d]);
      out.write(reinterpret_cast<const char*>(values), 48);
      out.write("\0\0", 2);
    }
  }
  // Builds the case file written into the folder (so that file= is relative to it).
  InitialParticles build_file(const std::string& mainlist) {
    const std::filesystem::path path = folder_ / "case.xml";
    std::ofstream(path) << case_text(mainlist, unit_3d);
    return build_particles(read_case(path.string()));
  }
  std::string error_file(const std::string& mainlist) {
    try {
      build_file(mainlist);
    } catch (const CaseError& error) {
      return error.what();
    }
    return "";
  }
  std::string case_path() const { return (folder_ / "case.xml").string(); }

  std::filesystem::path folder_;
};

TEST_F(CaseDrawFileStl, SurfaceAndAutofillAsciiAndBinary) {
  // The cube [0.1, 0.3]^3: 26 surface nodes, 27 with its inside.
  write_ascii("parts/cube.stl", cube(0.1, 0.3));
  write_binary("cube_binary.stl", cube(0.1, 0.3));
  const Nodes filled = nodes_where({1, 3}, {1, 3}, {1, 3}, [](long, long, long) { return true; });
  Nodes surface = filled;
  surface.erase({2, 2, 2});
  EXPECT_EQ(nodes_of(build_file(bound + R"(<drawfilestl file="parts/cube.stl"/>)")), surface);
  EXPECT_EQ(nodes_of(build_file(bound + R"(<drawfilestl file="parts/cube.stl" autofill="true"/>)")), filled);
  EXPECT_EQ(nodes_of(build_file(bound + R"(<drawfilestl file="cube_binary.stl" autofill="true"/>)")), filled);
  // An absolute path works from anywhere.
  EXPECT_EQ(nodes_of(build_file(bound + "<drawfilestl file=\"" + (folder_ / "cube_binary.stl").string() + "\"/>")),
            surface);
}

TEST_F(CaseDrawFileStl, ScaleRotateMoveInThatOrder) {
  write_ascii("cube.stl", cube(0.1, 0.3));
  // Scale 2 then move 0.1: [0.3, 0.7]^3, 125 nodes with autofill.
  EXPECT_EQ(nodes_of(build_file(bound + R"(<drawfilestl file="cube.stl" autofill="true">)"
                                        R"(<drawmove x="0.1" y="0.1" z="0.1"/><drawscale x="2" y="2" z="2"/></drawfilestl>)")),
            nodes_where({3, 7}, {3, 7}, {3, 7}, [](long, long, long) { return true; }));
  // angz 90 turns clockwise seen from +z as <rotate> does ((x, y) -> (y, -x)),
  // then the move: x in [0.1, 0.3], y in [0.2, 0.4].
  EXPECT_EQ(nodes_of(build_file(bound + R"(<drawfilestl file="cube.stl" autofill="1">)"
                                        R"(<drawrotate angx="0" angy="0" angz="90"/><drawmove x="0" y="0.5" z="0"/></drawfilestl>)")),
            nodes_where({1, 3}, {2, 4}, {1, 3}, [](long, long, long) { return true; }));
  // The script's transform applies on top: move 0.5 along x first in the script.
  EXPECT_EQ(nodes_of(build_file(bound + R"(<move x="0.5" y="0" z="0"/><drawfilestl file="cube.stl" autofill="true"/>)")),
            nodes_where({6, 8}, {1, 3}, {1, 3}, [](long, long, long) { return true; }));
}

TEST_F(CaseDrawFileStl, LaterDrawsOverwrite) {
  // A water box over [0, 0.4]^3 (125 nodes), then the cube's 26 surface nodes as wall.
  write_ascii("cube.stl", cube(0.1, 0.3));
  const auto p = build_file(fluid + R"(<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.4" y="0.4" z="0.4"/></drawbox>)" +
                            bound + R"(<drawfilestl file="cube.stl"/>)");
  ASSERT_EQ(p.size(), 125u);
  std::size_t walls = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long x = std::lround(p.position[i][0] / 0.1), y = std::lround(p.position[i][1] / 0.1),
               z = std::lround(p.position[i][2] / 0.1);
    const bool on_cube = x >= 1 && x <= 3 && y >= 1 && y <= 3 && z >= 1 && z <= 3 && !(x == 2 && y == 2 && z == 2);
    EXPECT_EQ(p.mk[i] == 11, on_cube);
    walls += on_cube;
  }
  EXPECT_EQ(walls, 26u);
  // setmkvoid with autofill erases the 27 nodes of the cube.
  EXPECT_EQ(build_file(fluid + R"(<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.4" y="0.4" z="0.4"/></drawbox>)"
                               R"(<setmkvoid/><drawfilestl file="cube.stl" autofill="true"/>)")
                .size(),
            125u - 27u);
}

TEST_F(CaseDrawFileStl, TwoDimensionalCut) {
  write_ascii("cube.stl", cube(0.1, 0.3));
  const std::filesystem::path path = folder_ / "case.xml";
  // Plane y = 0.2 cuts the cube through its middle: the 3 x 3 square (autofill),
  // its 8 boundary nodes without.
  const std::string plane = R"(<pointmin x="0" y="0.2" z="0"/><pointmax x="1" y="0.2" z="1"/>)";
  std::ofstream(path) << case_text(bound + R"(<drawfilestl file="cube.stl" autofill="true"/>)", plane);
  EXPECT_EQ(nodes_of(build_particles(read_case(path.string())), true),
            nodes_where({1, 3}, {0, 0}, {1, 3}, [](long, long, long) { return true; }));
  std::ofstream(path) << case_text(bound + R"(<drawfilestl file="cube.stl"/>)", plane);
  EXPECT_EQ(build_particles(read_case(path.string())).size(), 8u);
}

TEST_F(CaseDrawFileStl, BadOrMissingFile) {
  const std::string file = case_path();
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="nothing.stl"/>)"), 3, "cannot open the STL file", file));
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl/>)"), 3, "has no file", file));
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="x.stl"><depth depthmin="1"/></drawfilestl>)"), 3,
                       "<depth> in <drawfilestl> is not supported", file));
  std::ofstream(folder_ / "bad.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n";
  EXPECT_TRUE(fails_at(error_file(bound + "\n\n" + R"(<drawfilestl file="bad.stl"/>)"), 4,
                       "bad.stl\" line 5: a vertex needs three numbers", file));
  std::ofstream(folder_ / "cut.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n";
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="cut.stl"/>)"), 3, "truncated", file));
  std::ofstream(folder_ / "empty.stl") << "solid x\nendsolid x\n";
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="empty.stl"/>)"), 3, "holds no triangle", file));
  // A binary file cut short: 84 + 50 n bytes no longer match its count.
  write_binary("short.stl", cube(0.1, 0.3));
  std::filesystem::resize_file(folder_ / "short.stl", 84 + 50 * 5);
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="short.stl"/>)"), 3, "truncated or not an STL", file));
  EXPECT_TRUE(fails_at(error_file(bound + "\n" + R"(<drawfilestl file="x.stl"><drawscale x="0" y="1" z="1"/></drawfilestl>)"), 3,
                       "<drawscale> x is 0", file));
}

// ---- later draws overwrite earlier ones, for every new shape --------------------

TEST(CaseDrawSurfaces, LaterDrawsOverwrite) {
  const std::string water = fluid + R"(<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.4" y="0.4" z="0.4"/></drawbox>)";
  const std::string shapes[] = {
      shape("drawtriangle", {{0, 0, 0.2}, {0.3, 0, 0.2}, {0, 0.3, 0.2}}),
      shape("drawpolygon", {{0, 0, 0.2}, {0.3, 0, 0.2}, {0.3, 0.3, 0.2}, {0, 0.3, 0.2}}),
      shape("drawquadri", {{0, 0, 0.2}, {0.3, 0, 0.2}, {0.3, 0.3, 0.2}, {0, 0.3, 0.2}}),
      box_prism()};
  for (const std::string& drawn : shapes) {
    const auto alone = nodes_of(build(bound + drawn));
    const auto p = build(water + bound + drawn);
    ASSERT_EQ(p.size(), 125u) << drawn;  // the 5^3 water nodes, each once
    std::size_t walls = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::array<long, 3> n{std::lround(p.position[i][0] / 0.1), std::lround(p.position[i][1] / 0.1),
                                  std::lround(p.position[i][2] / 0.1)};
      EXPECT_EQ(p.mk[i] == 11, alone.count(n) == 1) << drawn;  // mk 11: mkbound 0
      walls += p.mk[i] == 11;
    }
    EXPECT_EQ(walls, alone.size()) << drawn;
    // setmkvoid erases the same nodes.
    EXPECT_EQ(build(water + "<setmkvoid/>" + drawn).size(), 125u - alone.size()) << drawn;
  }
}

}  // namespace
}  // namespace damsph
