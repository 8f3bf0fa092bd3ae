// The boundary normals of mDBC (GenCase's <normals>, InitialParticles::normal):
// each wall particle's vector to its ghost node, twice the vector to the
// wall's surface, against geometry computed by hand: a 2D and a 3D tank
// whose surface lies dp/2 inside the wall particles (as DualSPHysics'
// mDBC examples draw it), a cylinder, the distanceh limit, the analytic
// shapes (norplane...), and the forms damsph refuses, with their file:line.
// The rules: src/case/impl/wall_surfaces.hpp, boundary_normals.hpp and
// docs/case-format.md, "Normals (mDBC)".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case_text_support.hpp"

namespace damsph {
namespace {

std::string num(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string xyz(const char* name, double x, double y, double z) {
  return "<" + std::string(name) + " x=\"" + num(x) + "\" y=\"" + num(y) + "\" z=\"" + num(z) + "\"/>";
}

std::string box(const std::string& fill, double x0, double y0, double z0, double x1, double y1, double z1) {
  return "<drawbox><boxfill>" + fill + "</boxfill>" + xyz("point", x0, y0, z0) +
         xyz("size", x1 - x0, y1 - y0, z1 - z0) + "</drawbox>\n";
}

/// The list that records the walls' surfaces (as DualSPHysics' examples write it).
std::string geometry_list(const std::string& shapes) {
  return "<list name=\"GeometryForNormals\">\n<setactive drawpoints=\"0\" drawshapes=\"1\"/>\n"
         "<setshapemode>actual | bound</setshapemode>\n" + shapes +
         "<shapeout file=\"hdp\"/>\n<resetdraw/>\n</list>\n";
}

std::string norgeometry(double distanceh = 2) {
  return "<normals active=\"true\">\n<norgeometry>\n<geometryfile file=\"[CaseName]_hdp_Actual.vtk\"/>\n"
         "<distanceh v=\"" + num(distanceh) + "\"/>\n<maxsizeh v=\"0\"/>\n</norgeometry>\n</normals>\n";
}

std::string case_xml(double dp, const Point3& low, const Point3& high, const std::string& lists,
                     const std::string& mainlist, const std::string& normals) {
  return "<case><casedef>\n<constantsdef><coefh value=\"1\"/></constantsdef>\n<geometry>\n<definition dp=\"" +
         num(dp) + "\">" + xyz("pointmin", low[0], low[1], low[2]) + xyz("pointmax", high[0], high[1], high[2]) +
         "</definition>\n<commands>\n" + lists + "<mainlist><setdrawmode mode=\"full\"/>\n" + mainlist + "</mainlist>\n</commands>\n"
         "</geometry>\n" + normals + "</casedef></case>\n";
}

InitialParticles build(const std::string& text) { return build_particles(read_case_text(text, "normals.xml")); }

using testing_support::line_of;

void expect_error(const std::string& text, const std::string& at, const std::string& hint) {
  try {
    build(text);
    ADD_FAILURE() << "no error; expected \"" << hint << "\"";
  } catch (const CaseError& e) {
    const std::string head = "normals.xml:" + std::to_string(line_of(text, at)) + ": error: ";
    EXPECT_EQ(std::string(e.what()).rfind(head, 0), 0u) << e.what() << "\nexpected " << head;
    EXPECT_NE(std::string(e.what()).find(hint), std::string::npos) << e.what();
  }
}

/// A 2D tank (fluid from x0 to x1, from z0 up), walls of 4 layers at x <= x0,
/// x >= x1, z <= z0; its surface dp/2 inside them.
struct Tank2D {
  double dp, x0 = 0, x1 = 1, z0 = 0, top = 0.6;
  std::string text(double distanceh = 2, const std::string& extra = "") const {
    const double w = 3 * dp, d = dp / 2;
    const std::string shapes = "<setnormalinvert invert=\"true\"/>\n<setmkbound mk=\"0\"/>\n" +
                               box("bottom | left | right", x0 + d, 0, z0 + d, x1 - d, 0, top + w);
    const std::string mainlist = "<runlist name=\"GeometryForNormals\"/><setdrawmode mode=\"full\"/>\n<setmkfluid mk=\"0\"/>\n" +
                                 box("solid", x0, 0, z0, 0.4, 0, 0.3) + "<setmkbound mk=\"0\"/>\n" +
                                 box("solid", x0 - w, 0, z0 - w, x1 + w, 0, z0) +
                                 box("solid", x0 - w, 0, z0, x0, 0, top) + box("solid", x1, 0, z0, x1 + w, 0, top) +
                                 extra;
    return case_xml(dp, {x0 - 4 * dp, 0, z0 - 4 * dp}, {x1 + 4 * dp, 0, top + 4 * dp},
                    geometry_list(shapes), mainlist, norgeometry(distanceh));
  }
  /// The ghost vector by hand: twice the vector to the nearest point of the
  /// faces the particle is behind; zero beyond reach.
  Point3 expected(const Point3& p, double reach) const {
    const double left = x0 + dp / 2, right = x1 - dp / 2, bottom = z0 + dp / 2;
    const double dx = p[0] < left ? left - p[0] : p[0] > right ? right - p[0] : 0;
    const double dz = p[2] < bottom ? bottom - p[2] : 0;
    if (std::fabs(dx) > reach || std::fabs(dz) > reach) return {0, 0, 0};
    return {2 * dx, 0, 2 * dz};
  }
};

void expect_near(const Point3& got, const Point3& want, double tolerance, const Point3& at) {
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(got[d], want[d], tolerance) << "axis " << d << " of the particle at (" << at[0] << ", " << at[1]
                                            << ", " << at[2] << ")";
  }
}

TEST(CaseNormals, Tank2DWallsPointIntoTheTankAndCornersThroughTheCorner) {
  for (const double dp : {0.1, 0.05, 0.02}) {
    const Tank2D tank{dp};
    const InitialParticles p = build(tank.text());
    ASSERT_EQ(p.normal.size(), p.size());
    const double reach = 2 * std::sqrt(2.0) * dp;  // distanceh 2, h = sqrt(2) dp (coefh 1, 2D)
    std::size_t corner = 0, flat = 0, none = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == ParticleKind::Fluid) {
        expect_near(p.normal[i], {0, 0, 0}, 0, p.position[i]);
        continue;
      }
      const Point3 want = tank.expected(p.position[i], reach);
      expect_near(p.normal[i], want, 1e-9, p.position[i]);
      const bool zero = want[0] == 0 && want[2] == 0;
      (zero ? none : want[0] != 0 && want[2] != 0 ? corner : flat) += 1;
    }
    // Three layers reach the surface (0.5, 1.5, 2.5 dp < 2.83 dp); the fourth does not.
    EXPECT_EQ(corner, 2u * 9u) << dp;
    EXPECT_GT(flat, 0u);
    EXPECT_GT(none, 0u);
  }
}

TEST(CaseNormals, Tank2DCornerParticleIsMirroredThroughTheCorner) {
  const double dp = 0.1;
  const InitialParticles p = build(Tank2D{dp}.text());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    if (std::fabs(x[0] + dp) < 1e-9 && std::fabs(x[2] + 2 * dp) < 1e-9) {
      // The corner of the surface is (dp/2, dp/2): the ghost node is its mirror (2 dp, 3 dp).
      expect_near({x[0] + p.normal[i][0], 0, x[2] + p.normal[i][2]}, {2 * dp, 0, 3 * dp}, 1e-12, x);
      return;
    }
  }
  FAIL() << "no particle at (-dp, -2 dp)";
}

TEST(CaseNormals, FartherThanDistancehTimesHGetsNone) {
  const double dp = 0.05;
  const InitialParticles p = build(Tank2D{dp}.text(1));  // reach = h = 1.41 dp: only the first layer
  const double reach = std::sqrt(2.0) * dp;
  std::size_t with = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::Fluid) continue;
    expect_near(p.normal[i], Tank2D{dp}.expected(p.position[i], reach), 1e-9, p.position[i]);
    const double size = std::hypot(p.normal[i][0], p.normal[i][2]);
    if (size > 0) {
      ++with;
      EXPECT_LE(size, 2 * std::sqrt(2.0) * dp / 2 + 1e-9);  // the corner (dp/2, dp/2) at most
    }
  }
  EXPECT_GT(with, 0u);
}

TEST(CaseNormals, NormalsComeFromTheUnionOfTheRecordedSurfacesWhateverTheMk) {
  // A second boundary mk drawn over the tank's bottom (as a gate or a flexible
  // structure is in DualSPHysics' FSI examples) takes its normals from the
  // tank's surface: GenCase's geometry file has no mk of its own.
  const double dp = 0.05;
  const Tank2D tank{dp};
  const InitialParticles p = build(tank.text(2, "<setmkbound mk=\"3\"/>\n" + box("solid", 0.5, 0, -0.1, 0.6, 0, 0)));
  const double reach = 2 * std::sqrt(2.0) * dp;
  std::size_t gate = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mk[i] != 3 + 11) continue;
    ++gate;
    expect_near(p.normal[i], tank.expected(p.position[i], reach), 1e-9, p.position[i]);
  }
  EXPECT_EQ(gate, 3u * 3u);
}

TEST(CaseNormals, Box3DFacesEdgesAndCorners) {
  const double dp = 0.1, d = dp / 2, w = 3 * dp;
  const std::string shapes = "<setnormalinvert invert=\"true\"/>\n<setmkbound mk=\"0\"/>\n" +
                             box("bottom | left | right | front | back", d, d, d, 1 - d, 1 - d, 1.5);
  const std::string mainlist = "<runlist name=\"GeometryForNormals\"/><setdrawmode mode=\"full\"/>\n<setmkfluid mk=\"0\"/>\n" +
                               box("solid", 0, 0, 0, 1, 1, 0.5) + "<setmkbound mk=\"0\"/>\n" +
                               box("solid", -w, -w, -w, 1 + w, 1 + w, 0) + box("solid", -w, -w, 0, 0, 1 + w, 1) +
                               box("solid", 1, -w, 0, 1 + w, 1 + w, 1) + box("solid", 0, -w, 0, 1, 0, 1) +
                               box("solid", 0, 1, 0, 1, 1 + w, 1);
  const InitialParticles p = build(case_xml(dp, {-0.4, -0.4, -0.4}, {1.4, 1.4, 1.4}, geometry_list(shapes),
                                            mainlist, norgeometry()));
  const double reach = 2 * std::sqrt(3.0) * dp;  // h = sqrt(3) dp in 3D
  std::size_t corners = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::Fluid) continue;
    Point3 want{0, 0, 0};
    bool far = false;
    for (int a = 0; a < 3; ++a) {
      const double x = p.position[i][a];
      const double v = x < d ? d - x : (a < 2 && x > 1 - d) ? 1 - d - x : 0;
      far = far || std::fabs(v) > reach;
      want[a] = 2 * v;
    }
    if (far) want = {0, 0, 0};
    if (want[0] != 0 && want[1] != 0 && want[2] != 0) ++corners;
    expect_near(p.normal[i], want, 1e-9, p.position[i]);
  }
  EXPECT_EQ(corners, 4u * 27u);  // 3 x 3 x 3 particles reach each bottom corner of the surface
}

TEST(CaseNormals, CylinderNormalsAreRadial) {
  // A solid cylinder (the fluid outside it) whose surface lies dp/2 outside
  // its particles; the recorded cylinder is longer, so its end discs are
  // beyond reach of the particles.
  const double dp = 0.02, r = 0.1, c = 0.5;
  const auto cylinder = [&](double radius, double z0, double z1) {
    return "<drawcylinder radius=\"" + num(radius) + "\">" + xyz("point", c, c, z0) + xyz("point", c, c, z1) +
           "</drawcylinder>\n";
  };
  const std::string shape = cylinder(r + dp / 2, 0.1, 0.9), solid = cylinder(r, 0.3, 0.7);
  const InitialParticles p = build(case_xml(dp, {0, 0, 0}, {1, 1, 1}, geometry_list("<setmkbound mk=\"1\"/>\n" + shape),
                                            "<runlist name=\"GeometryForNormals\"/>\n<setmkbound mk=\"1\"/>\n" + solid,
                                            norgeometry()));
  const double reach = 2 * std::sqrt(3.0) * dp, surface = r + dp / 2;
  std::size_t with = 0, without = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    const double rho = std::hypot(x[0] - c, x[1] - c);
    Point3 want{0, 0, 0};
    if (rho > 0 && surface - rho <= reach) {
      const double s = 2 * (surface - rho) / rho;
      want = {(x[0] - c) * s, (x[1] - c) * s, 0};
    }
    (want[0] != 0 || want[1] != 0 ? with : without) += 1;
    expect_near(p.normal[i], want, 1e-9, x);
  }
  EXPECT_GT(with, 0u);
  EXPECT_GT(without, 0u);  // the core, deeper than reach
}

TEST(CaseNormals, Cylinder2DIsTheCircleOfThePlane) {
  const double dp = 0.02, r = 0.1, c = 0.5;
  const std::string cylinder = "<drawcylinder radius=\"" + num(r + dp / 2) + "\">" + xyz("point", c, -0.1, c) +
                               xyz("point", c, 0.1, c) + "</drawcylinder>\n";
  const std::string solid = "<drawcylinder radius=\"" + num(r) + "\">" + xyz("point", c, -0.1, c) +
                            xyz("point", c, 0.1, c) + "</drawcylinder>\n";
  const InitialParticles p = build(case_xml(dp, {0, 0, 0}, {1, 0, 1}, geometry_list("<setmkbound mk=\"0\"/>\n" + cylinder),
                                            "<runlist name=\"GeometryForNormals\"/>\n<setmkbound mk=\"0\"/>\n" + solid,
                                            norgeometry()));
  const double reach = 2 * std::sqrt(2.0) * dp, surface = r + dp / 2;
  ASSERT_GT(p.size(), 50u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    const double rho = std::hypot(x[0] - c, x[2] - c);
    Point3 want{0, 0, 0};
    if (rho > 0 && surface - rho <= reach) {
      const double s = 2 * (surface - rho) / rho;
      want = {(x[0] - c) * s, 0, (x[2] - c) * s};
    }
    expect_near(p.normal[i], want, 1e-9, x);
  }
}

TEST(CaseNormals, ConvexCornerOfAnObstacleTakesTheMeanOfItsTwoFaces) {
  // An obstacle box (fluid outside, normals not inverted): its corner
  // particle is dp/2 from both faces, and GenCase (JNormalsMarrone) then
  // takes the mean of the two perpendicular vectors.
  const double dp = 0.1;
  const std::string shapes = "<setmkbound mk=\"0\"/>\n" + box("solid", 0.25, 0, 0.25, 0.75, 0, 0.75);
  const InitialParticles p = build(case_xml(dp, {0, 0, 0}, {1, 0, 1}, geometry_list(shapes),
                                            "<runlist name=\"GeometryForNormals\"/>\n<setmkbound mk=\"0\"/>\n" +
                                                box("solid", 0.3, 0, 0.3, 0.7, 0, 0.7),
                                            norgeometry()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    if (std::fabs(x[0] - 0.7) < 1e-9 && std::fabs(x[2] - 0.7) < 1e-9) expect_near(p.normal[i], {0.05, 0, 0.05}, 1e-12, x);
    if (std::fabs(x[0] - 0.7) < 1e-9 && std::fabs(x[2] - 0.5) < 1e-9) expect_near(p.normal[i], {0.1, 0, 0}, 1e-12, x);
  }
}

TEST(CaseNormals, GenCase50FormAndTransformedShapes) {
  // <geometryfile> directly in <normals> (GenCase v5.0's template) reads as
  // <norgeometry>; a <move> before the shapes moves their surfaces too.
  const double dp = 0.1;
  const Tank2D tank{dp};
  std::string text = tank.text();
  const InitialParticles expected = build(text);
  const std::size_t from = text.find("<normals"), to = text.find("</normals>") + 10;
  text.replace(from, to - from, "<normals>\n<geometryfile file=\"Tank_hdp_Actual.vtk\"/>\n<distanceh value=\"2\"/>\n</normals>");
  EXPECT_EQ(build(text).normal, expected.normal);
  std::string moved = tank.text();
  moved.insert(moved.find("<setnormalinvert"), "<matrixsave/>\n<move x=\"0.1\" y=\"0\" z=\"0\"/>\n");
  moved.insert(moved.find("<shapeout"), "<matrixload/>\n");
  const InitialParticles shifted = build(moved);
  const double reach = 2 * std::sqrt(2.0) * dp;
  for (std::size_t i = 0; i < shifted.size(); ++i) {
    const Point3& x = shifted.position[i];
    if (shifted.kind[i] == ParticleKind::Fluid || x[2] < 0.2) continue;  // the side walls, above the bottom
    Tank2D moved_tank{dp};
    moved_tank.x0 += 0.1;
    moved_tank.x1 += 0.1;
    expect_near(shifted.normal[i], moved_tank.expected(x, reach), 1e-9, x);
  }
}

TEST(CaseNormals, GeometryFileIsTheLastShapeoutOfItsName) {
  // shapeout forgets the shapes it wrote (reset, by default): a second
  // shapeout right after it writes no surface. geometryfile picks the file
  // whose name ends it, the longest: x_hdp, not hdp.
  const Tank2D tank{0.1};
  std::string text = tank.text();
  text.replace(text.find("<shapeout file=\"hdp\"/>"), 22, "<shapeout file=\"x_hdp\"/>\n<shapeout file=\"hdp\"/>");
  expect_error(text, "<shapeout file=\"hdp\"", "no shape with a surface");
  text.replace(text.find("[CaseName]_hdp_Actual.vtk"), 25, "[CaseName]_x_hdp_Actual.vtk");
  EXPECT_EQ(build(text).normal, build(tank.text()).normal);
}

TEST(CaseNormals, AnalyticShapesFollowDualSphysicsInitialize) {
  const double dp = 0.1, h = std::sqrt(2.0) * dp;
  const std::string mainlist = "<setmkbound mk=\"0\"/>\n" + box("solid", 0, 0, 0, 1, 0, 0.2) + "<setmkbound mk=\"1\"/>\n" +
                               box("solid", 0, 0, 0.5, 0.2, 0, 0.7) + "<setmkbound mk=\"2\"/>\n" +
                               box("solid", 0.6, 0, 0.6, 0.8, 0, 0.8);
  const std::string normals =
      "<normals>\n<norplane mkbound=\"0\"><point auto=\"true\"/><normal x=\"0\" y=\"0\" z=\"1\"/>"
      "<maxdisth v=\"2\"/></norplane>\n<norset mkbound=\"1\"><normal x=\"0.5\" y=\"0\" z=\"0\"/></norset>\n"
      "<norsphere mkbound=\"2\"><center x=\"0.7\" y=\"0\" z=\"0.7\"/><radius v=\"0.15\"/><inside v=\"true\"/></norsphere>\n"
      "</normals>\n";
  const InitialParticles p = build(case_xml(dp, {0, 0, 0}, {1, 0, 1}, "", mainlist, normals));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    Point3 want{0, 0, 0};
    if (p.mk[i] == 11) {
      // The plane 0.5 dp above the mk's highest particles (z = 0.25), within 2h.
      const double to = 0.25 - x[2];
      if (to < 2 * h) want = {0, 0, 2 * to};
    } else if (p.mk[i] == 12) {
      want = {1, 0, 0};
    } else {
      const double rx = x[0] - 0.7, rz = x[2] - 0.7, rho = std::hypot(rx, rz);
      if (rho > 0 && 0.15 - rho <= 2 * h) want = {2 * rx * (0.15 - rho) / rho, 0, 2 * rz * (0.15 - rho) / rho};
    }
    expect_near(p.normal[i], want, 1e-9, x);
  }
}

TEST(CaseNormals, PrismFacesFaceOutWhicheverWayItsPointsRun) {
  // A prism over the right triangle (0.2, 0.2), (0.8, 0.2), (0.2, 0.8) in x-y,
  // from z = 0 to 1 (its ends far from the particles): the particles inside
  // it near the slanted face x + y = 1 point across that face.
  const double dp = 0.05;
  const auto prism = [&](bool reversed) {
    std::vector<Point3> base = {{0.2, 0.2, -0.5}, {0.8, 0.2, -0.5}, {0.2, 0.8, -0.5}};
    if (reversed) std::swap(base[1], base[2]);
    std::string text = "<drawprism>";
    for (const Point3& q : base) text += xyz("point", q[0], q[1], q[2]);
    for (const Point3& q : base) text += xyz("point", q[0], q[1], 1.5);
    return text + "</drawprism>\n";
  };
  // Just under the slanted face, farther than reach (0.17) from the two others.
  const std::string solid = box("solid", 0.4, 0.4, 0.4, 0.55, 0.55, 0.6);
  for (const bool reversed : {false, true}) {
    const InitialParticles p = build(case_xml(dp, {0, 0, 0}, {1, 1, 1},
                                              geometry_list("<setmkbound mk=\"0\"/>\n" + prism(reversed)),
                                              "<runlist name=\"GeometryForNormals\"/>\n<setmkbound mk=\"0\"/>\n" + solid,
                                              norgeometry()));
    const double reach = 2 * std::sqrt(3.0) * dp, s2 = std::sqrt(0.5);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point3& x = p.position[i];
      const double depth = (1 - x[0] - x[1]) * s2;  // distance below the face x + y = 1
      Point3 want{0, 0, 0};
      if (depth > 0 && depth <= reach) want = {2 * depth * s2, 2 * depth * s2, 0};
      expect_near(p.normal[i], want, 1e-9, x);
    }
  }
}

TEST(CaseNormals, SurfaceFacesFollowTheRightHandRule) {
  // A floor drawn as a drawquadri whose points run counterclockwise seen from
  // above faces up: the wall particles under it point up to it. Drawn the
  // other way round it faces down and they are in front of it: no normal.
  const double dp = 0.1;
  const auto floor = [&](bool up) {
    const std::vector<Point3> q = up ? std::vector<Point3>{{0, 0, 0.05}, {1, 0, 0.05}, {1, 1, 0.05}, {0, 1, 0.05}}
                                     : std::vector<Point3>{{0, 0, 0.05}, {0, 1, 0.05}, {1, 1, 0.05}, {1, 0, 0.05}};
    std::string text = "<drawquadri>";
    for (const Point3& c : q) text += xyz("point", c[0], c[1], c[2]);
    return text + "</drawquadri>\n";
  };
  for (const bool up : {true, false}) {
    const InitialParticles p = build(case_xml(dp, {0, 0, -0.3}, {1, 1, 1}, geometry_list("<setmkbound mk=\"0\"/>\n" + floor(up)),
                                              "<runlist name=\"GeometryForNormals\"/>\n<setmkbound mk=\"0\"/>\n" +
                                                  box("solid", 0.2, 0.2, -0.2, 0.8, 0.8, 0),
                                              norgeometry()));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double to = 0.05 - p.position[i][2];
      expect_near(p.normal[i], {0, 0, up ? 2 * to : 0}, 1e-9, p.position[i]);
    }
  }
}

TEST(CaseNormals, NorcylinderAndInitializeFollowDualSphysics) {
  // norcylinder, particles inside (its ends are walls): the nearer of the
  // side and the end; then an <initialize> boundnormal_set, which DualSPHysics
  // applies after GenCase's normals, replaces those of mkbound 0.
  const double dp = 0.1, h = std::sqrt(2.0) * dp;
  const std::string mainlist = "<setmkbound mk=\"0\"/>\n" + box("solid", 0.1, 0, 0.1, 0.3, 0, 0.3) +
                               "<setmkbound mk=\"1\"/>\n" + box("solid", 0.4, 0, 0.1, 0.8, 0, 0.3);
  const std::string normals =
      "<normals>\n<norcylinder mkbound=\"0-1\"><center1 x=\"0.35\" y=\"0\" z=\"0.2\"/><center2 x=\"0.85\" y=\"0\" "
      "z=\"0.2\"/><radius v=\"0.15\"/><inside v=\"true\"/></norcylinder>\n</normals>\n";
  std::string text = case_xml(dp, {0, 0, 0}, {1, 0, 1}, "", mainlist, normals);
  text.replace(text.find("</casedef>"), 10,
               "</casedef><execution><special><initialize><boundnormal_set mkbound=\"0\"><normal x=\"0\" y=\"0\" "
               "z=\"-0.25\"/></boundnormal_set></initialize></special></execution>");
  const InitialParticles p = build(text);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& x = p.position[i];
    Point3 want{0, 0, 2 * -0.25};
    if (p.mk[i] == 12) {
      const double side = 0.15 - std::fabs(x[2] - 0.2);  // to the side (radially, in z here)
      const double end = std::min(x[0] - 0.35, 0.85 - x[0]);
      const double towards = x[0] - 0.35 <= 0.85 - x[0] ? -1 : 1;
      if (std::fabs(side - end) <= 0.01 * h) {
        want = {2 * towards * end, 0, x[2] == 0.2 ? 0 : 2 * std::copysign(side, x[2] - 0.2)};
      } else if (side < end) {
        want = {0, 0, x[2] == 0.2 ? 0 : 2 * std::copysign(side, x[2] - 0.2)};
      } else {
        want = {2 * towards * end, 0, 0};
      }
    }
    expect_near(p.normal[i], want, 1e-9, x);
  }
}

TEST(CaseNormals, NoNormalsElementLeavesTheVectorEmpty) {
  const std::string mainlist = "<setmkfluid mk=\"0\"/>\n" + box("solid", 0, 0, 0, 0.5, 0, 0.5) +
                               "<setmkbound mk=\"0\"/>\n" + box("bottom", 0, 0, 0, 1, 0, 1);
  const InitialParticles none = build(case_xml(0.1, {0, 0, 0}, {1, 0, 1}, "", mainlist, ""));
  EXPECT_GT(none.size(), 0u);
  EXPECT_TRUE(none.normal.empty());
  const InitialParticles off = build(case_xml(0.1, {0, 0, 0}, {1, 0, 1}, "", mainlist,
                                              "<normals active=\"false\"><norfoo/></normals>\n"));
  EXPECT_TRUE(off.normal.empty());
}

TEST(CaseNormals, RefusedFormsNameTheirLine) {
  const Tank2D tank{0.1};
  const std::string text = tank.text();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  expect_error(replaced("[CaseName]_hdp_Actual.vtk", "walls.vtk"), "<geometryfile", "reads no VTK file");
  expect_error(replaced("<maxsizeh v=\"0\"/>", "<maxsizeh v=\"1\"/>"), "<maxsizeh", "maxsizeh");
  expect_error(replaced("<maxsizeh v=\"0\"/>", "<norfoo/>"), "<norfoo", "not supported");
  expect_error(replaced("</norgeometry>", "</norgeometry>\n<norparts mkbound=\"0\"/>"), "<norparts", "norparts");
  expect_error(replaced("</norgeometry>", "</norgeometry>\n<norwall mkbound=\"0\"/>"), "<norwall", "not supported");
  expect_error(replaced("actual | bound", "actual | walls"), "<setshapemode", "unknown setshapemode word");
  expect_error(replaced("actual | bound", "actual"), "<setshapemode", "which shapes to record");
  expect_error(replaced("<setshapemode>actual | bound</setshapemode>", ""), "<shapeout", "no <setshapemode>");
  expect_error(replaced("<setactive drawpoints=\"0\"", "<setactive drawpoint=\"0\""), "<setactive", "drawpoint");
  expect_error(replaced("<norgeometry>\n<geometryfile file=\"[CaseName]_hdp_Actual.vtk\"/>\n<distanceh v=\"2\"/>\n"
                        "<maxsizeh v=\"0\"/>\n</norgeometry>", ""),
               "<normals", "defines no normals");
  expect_error(replaced("<setmkbound mk=\"0\"/>\n<drawbox>", "<setmkbound mk=\"0\"/>\n<fillbox x=\"0.5\" y=\"0\" "
                                                            "z=\"0.5\"><modefill>void</modefill>"
                                                            "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1\" y=\"0\" z=\"1\"/>"
                                                            "</fillbox>\n<drawbox>"),
               "<fillbox", "fill");
  expect_error(replaced("<distanceh v=\"2\"/>", "<distanceh v=\"0\"/>"), "<distanceh", "must be > 0");
}

}  // namespace
}  // namespace damsph
