// A case as read from a DualSPHysics-style XML file: plain data, no solver
// types. The reader fills it; the particle builder and the settings resolver
// turn it into what the solver needs.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/settings.hpp"

namespace damsph {

struct SourceLocation {
  std::string file;
  int line = 0;
};

/// A bad case: the message names the file and line and what to fix.
/// what() is "<file>:<line>: error: <what>".
class CaseError : public std::runtime_error {
 public:
  CaseError(const SourceLocation& where, const std::string& what);
  SourceLocation where;
};

struct CaseWarning {
  SourceLocation where;
  std::string message;
};

/// "<file>:<line>: warning: <message>", the form a run log prints.
std::string format_warning(const CaseWarning& warning);

/// <constantsdef>; "auto" values are resolved once the particles exist.
struct Constants {
  Point3 gravity{0, 0, -9.81};
  double rhop0 = 1000;
  double hswl = 0;
  bool hswl_auto = true;
  double gamma = 7;
  double speedsystem = 0;
  bool speedsystem_auto = true;
  double coefsound = 20;
  double speedsound = 0;
  bool speedsound_auto = true;
  double coefh = 1.0;  // h = coefh sqrt(3 dp^2) (3D) or sqrt(2 dp^2) (2D)
  double hdp = 0;      // if > 0: h = hdp dp (DualSPHysics' alternative to coefh)
  double cflnumber = 0.2;
  SourceLocation where;
};

/// One <parameter key= value=> of <execution><parameters>. Keys written
/// "#Key" (disabled in DualSPHysics files) are not kept.
struct Parameter {
  std::string key;
  std::string value;
  SourceLocation where;
  bool used = false;  // set by resolve_settings when damsph applied it
};

/// One axis bound of <simulationdomain>: "default", a number, "default + X",
/// "default - X" or "default +/- X%" (X percent of the particles' extent along
/// that axis). "default" is the bounding box of all particles.
struct DomainExpression {
  enum class Kind { Default, Value, DefaultOffset, DefaultPercent };
  std::string text = "default";
  SourceLocation where;
  Kind kind = Kind::Default;
  double amount = 0;   // Value: the coordinate (m); DefaultOffset: signed m; DefaultPercent: signed %
  bool given = false;  // written in the case (not the implicit default)
};

/// <setdrawmode mode=>: full = solid + faces. Default: no setdrawmode yet
/// (GenCase's default): as full, except that a solid box is drawn as in
/// solid mode (case_impl/solid_box.hpp: measured on GenCase's output).
enum class DrawMode { Default, Full, Solid, Face, Wire };

/// The faces of a box, named as in DualSPHysics' <boxfill>.
enum class BoxFace { Bottom = 0, Top, Left, Right, Front, Back };  // zmin zmax xmin xmax ymin ymax

/// <boxfill>: "solid" or faces joined by "|".
struct BoxFill {
  bool solid = false;
  std::array<bool, 6> faces{};  // indexed by BoxFace
};

/// <modefill> of <fillbox>/<fillpoint>: which nodes the flood fill grows
/// through and overwrites (void: empty nodes, fluid, bound: nodes holding
/// such particles), and whether it also writes the border (the nodes next to
/// the filled region that it could not grow into).
struct FillMode {
  bool empty = true, fluid = false, bound = false, border = false;
};

/// An affine transform of the geometry script, as a 4x4 matrix acting on
/// column vectors (x, y, z, 1): m[row][column], last row 0 0 0 1.
struct Transform {
  std::array<std::array<double, 4>, 4> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
};

/// <setshapemode>: which shapes the drawing commands record for <shapeout>
/// (GenCase 5: "actual | bound" in the examples' GeometryForNormals list).
/// actual: the shapes as written (their true surfaces); dp: fitted to the
/// lattice (damsph records none of these); bound, fluid, void, all: the pens
/// whose shapes are recorded; null: none.
struct ShapeMode {
  bool actual = false, dp = false;
  bool bound = false, fluid = false, empty = false;  // empty: setmkvoid
};

/// One command of <commands><mainlist>, kept as the reader understood it.
/// The draw mode shapes cylinders, spheres, surfaces, prisms and STL files (face and
/// wire: their surface nodes); a box is drawn as its <boxfill> says.
/// setactive, setshapemode, setnormalinvert, shapeout and resetdraw drive
/// the shapes recorded for mDBC normals (docs/case-format.md, "Normals").
/// The transform commands (move, rotate, scale, matrixreset, matrixsave,
/// matrixload) are kept, and the reader also stores in each drawing command
/// the transform current when it was read (its `transform`). <list> and
/// <runlist> are expanded by the reader: the commands of a list appear once
/// per run, in order, each with the transform current at that run.
struct GeometryCommand {
  enum class Type {
    SetMkFluid, SetMkBound, SetMkVoid, SetDrawMode, DrawBox, FillBox, DrawCylinder,
    DrawPoints, DrawLine, DrawSphere, DrawSurface, DrawPrism, DrawFileStl, FillPoint,
    Move, Rotate, Scale, MatrixReset, MatrixSave, MatrixLoad,
    SetActive, SetShapeMode, SetNormalInvert, ShapeOut, ResetDraw
  };
  std::string name;  // element name, e.g. "drawbox"
  SourceLocation where;
  Type type = Type::SetMkVoid;
  int mk = 0;                          // SetMkFluid, SetMkBound: mkfluid / mkbound
  DrawMode draw_mode = DrawMode::Default; // SetDrawMode
  BoxFill fill;                        // DrawBox
  Point3 point{}, size{};              // DrawBox, FillBox: corner and size of the box (m); DrawSphere: centre
  Point3 seed{};                       // FillBox, FillPoint: where the flood fill starts
  FillMode fill_mode;                  // FillBox, FillPoint
  Point3 axis_begin{}, axis_end{};     // DrawCylinder: ends of the axis
  double radius = 0;                   // DrawCylinder, DrawSphere
  std::vector<Point3> points;          // DrawPoints (drawpoint, drawpoints): the points; DrawLine: the polyline
  Point3 vector{};                     // Move: offset; Scale: factors; Rotate: axis (through the origin)
  double angle = 0;                    // Rotate: degrees, clockwise seen from the axis tip (as GenCase)
  // DrawSurface (drawtriangle, drawquadri, drawpolygon, drawtrianglesstrip,
  // drawtrianglesfan), DrawPrism and DrawFileStl: planar faces (3 or more
  // points each) in the shape's own coordinates. DrawPrism: faces[0] is the
  // first polygon (face 1 of mask), faces[1] the second (face 2), then the
  // sides as two triangles each (side i: faces 2 + 2i and 3 + 2i, mask face 3 + i).
  std::vector<std::vector<Point3>> faces;
  std::vector<char> face_drawn;        // DrawPrism: per entry of faces, 0 where the mask hides it
  bool autofill = false;               // DrawFileStl: also fill the closed surface's interior
  signed char draw_points = -1, draw_shapes = -1;  // SetActive: 1 on, 0 off, -1 not given (unchanged)
  ShapeMode shape_mode;                // SetShapeMode
  bool invert = false;                 // SetNormalInvert
  std::string shape_file;              // ShapeOut: the file's name as GenCase writes it, e.g. "[CaseName]_hdp_Actual.vtk"
  bool reset = true;                   // ShapeOut: forget the recorded shapes once written
  Transform transform;                 // drawing commands: applied to the shape's coordinates
};

/// One analytic normal definition of <normals> (norset, norplane,
/// norsphere, norcylinder), applied in order after <norgeometry>, to the
/// boundary particles of its mkbound values. Their meaning follows
/// DualSPHysics' JDsInitialize (src/source/JDsInitialize.cpp, the
/// boundnormal_* operations the GenCase 5 <normals> forms mirror).
struct NormalShape {
  enum class Type { Set, Plane, Sphere, Cylinder };
  Type type = Type::Set;
  SourceLocation where;
  std::vector<int> mkbound;       // the mkbound values it applies to
  Point3 normal{};                // Set: the vector itself; Plane: the plane's normal (fluid side)
  Point3 point{};                 // Plane: a point of the plane; Sphere: centre; Cylinder: centre of end 1
  bool point_auto = false;        // Plane: the point from the mk's particles (limitdist beyond them)
  double limitdist = 0.5;         // Plane, point auto: in dp
  Point3 point2{};                // Cylinder: centre of end 2
  double radius = 0;              // Sphere, Cylinder
  bool inside = true;             // Sphere, Cylinder: the particles are inside it (fluid outside)
  bool limit1 = true, limit2 = true;  // Cylinder: its end faces are walls
  double maxdisth = 2;            // farther than maxdisth * h: no normal (0: no limit)
  bool clear = true;              // beyond maxdisth: set the normal to zero (else keep it)
};

/// <casedef><normals> (GenCase 5, for mDBC): see docs/case-format.md, "Normals".
struct NormalsSpec {
  bool active = false;            // a <normals> that is not active="false"
  SourceLocation where;
  bool from_geometry = false;     // <norgeometry> (or, GenCase 5.0, its children in <normals>)
  std::string geometry_file;      // <geometryfile file=>, as written
  SourceLocation geometry_where;
  double distanceh = 2;           // <distanceh>: faces up to distanceh * h from a particle count
  std::vector<NormalShape> shapes;
};

struct CaseSpec {
  std::string file;       // path of the XML file
  std::string xml_text;   // the file's content, kept for the run directory
  Constants constants;
  double dp = 0;
  Point3 pointmin{}, pointmax{};
  SourceLocation definition_where;
  bool two_d = false;     // pointmin.y == pointmax.y
  int mk_bound_first = 11;  // mk of mkbound 0 (DualSPHysics: fluid mks first, then bound)
  int mk_bound_count = 240; // <mkconfig boundcount>: mkbound must be below it
  int mk_fluid_count = 10;  // <mkconfig fluidcount>: mkfluid must be below it
  std::vector<Parameter> parameters;
  SourceLocation parameters_where;            // <parameters> (or <case> when absent)
  std::array<DomainExpression, 3> domain_min, domain_max;
  SourceLocation domain_where;                // <simulationdomain> (or <case> when absent)
  std::vector<MotionSpec> motions;            // mk filled from mk_bound_first
  std::vector<SourceLocation> motion_where;   // where each motion is declared (<objreal>)
  std::vector<GeometryCommand> commands;      // the mainlist, in order
  SourceLocation commands_where;              // <mainlist>
  std::vector<GaugeSpec> gauges;              // <execution><special><gauges> (impl/gauge_reader)
  std::vector<SourceLocation> gauge_where;    // where each gauge is declared
  NormalsSpec normals;                        // <casedef><normals> (impl/normals_reader)
  std::vector<CaseWarning> warnings;          // unknown elements/keys and other remarks
};

/// The smoothing length h of the case: hdp dp, or coefh sqrt(3 dp^2) in 3D
/// (coefh sqrt(2 dp^2) in 2D), as DualSPHysics computes it.
double smoothing_length(const CaseSpec& spec);

}  // namespace damsph
