// The lattice rule, inferred from GenCase's particle counts for the
// DualSPHysics dam break (CaseDambreak_Def.xml, tests/data/case/dambreak3d.xml):
//  - nodes are pointmin + (i, j, k) dp with pointmin + i dp <= pointmax;
//  - a box [x0, x1] covers the nodes i0 = round((x0 - pointmin.x) / dp) to
//    i1 = round((x1 - pointmin.x) / dp), on each axis (ties round up);
//  - a face of a box is the plane of nodes at i0 (bottom/left/front) or i1
//    (top/right/back), spanning the box's node range on the other two axes.
// This gives exactly GenCase's totals 54,178 (dp 0.013), 171,496 (dp 0.0085)
// and 415,345 (dp 0.0062); a lattice anchored at the origin, or bounds taken
// as the nodes inside [x0, x1] (ceil/floor), miss them by hundreds to
// thousands of particles (test_case_gencase.cpp checks the three totals).
#include "case/particle_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "case/impl/boundary_normals.hpp"
#include "case/impl/lattice.hpp"
#include "case/impl/shapes.hpp"
#include "case/impl/surfaces.hpp"
#include "case/impl/wall_surfaces.hpp"

namespace damsph {

namespace {

using case_impl::DrawResult;
using case_impl::Lattice;
using case_impl::Pen;
using case_impl::WallPiece;
using Type = GeometryCommand::Type;

/// The shapes of the script (setactive, setshapemode, setnormalinvert,
/// shapeout, resetdraw): what the drawing commands record for the normals.
struct ShapeBook {
  struct Written {
    std::vector<WallPiece> pieces;
    SourceLocation where;
    bool mode_given = false;
  };
  bool draw_points = true, draw_shapes = true, invert = false;
  bool mode_given = false;  // a setshapemode since the start (or the last resetdraw)
  ShapeMode mode;
  std::vector<WallPiece> recorded;
  std::map<std::string, Written> files;  // by the name GenCase gives the file

  bool records(const Pen& pen) const {
    if (!draw_shapes || !mode_given || !mode.actual) return false;
    return (pen.ink == Pen::Ink::Bound && mode.bound) || (pen.ink == Pen::Ink::Fluid && mode.fluid) ||
           (pen.ink == Pen::Ink::Void && mode.empty);
  }
};

/// The node limit reached while drawing this command (memory_check.hpp, step 2).
struct DrawnTooMany {
  std::size_t nodes;
  SourceLocation where;
  std::string name;
};

DrawResult run_draw(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  if (command.type == Type::DrawBox) return case_impl::draw_box(lattice, pen, command);
  if (command.type == Type::FillBox || command.type == Type::FillPoint) {
    return case_impl::fill_box(lattice, pen, command);
  }
  if (command.type == Type::DrawSurface) return case_impl::draw_surface(lattice, pen, command);
  if (command.type == Type::DrawPrism) return case_impl::draw_prism(lattice, pen, command);
  if (command.type == Type::DrawFileStl) return case_impl::draw_file_stl(lattice, pen, command);
  if (command.type == Type::DrawPoints) return case_impl::draw_points(lattice, pen, command);
  if (command.type == Type::DrawLine) return case_impl::draw_line(lattice, pen, command);
  if (command.type == Type::DrawSphere) return case_impl::draw_sphere(lattice, pen, command);
  return case_impl::draw_cylinder(lattice, pen, command);
}

void run_script(const CaseSpec& spec, Lattice& lattice, ShapeBook& book, std::vector<CaseWarning>* warnings);

/// A command of a list run many times gives the same warning at the same
/// line each time: keep the first, with how many times it occurred.
void merge_repeated(std::vector<CaseWarning>& warnings, std::size_t first) {
  std::vector<CaseWarning> merged;
  std::vector<std::size_t> times;
  for (std::size_t i = first; i < warnings.size(); ++i) {
    std::size_t j = 0;
    while (j < merged.size() && !(merged[j].where.line == warnings[i].where.line &&
                                  merged[j].where.file == warnings[i].where.file &&
                                  merged[j].message == warnings[i].message)) {
      ++j;
    }
    if (j == merged.size()) {
      merged.push_back(warnings[i]);
      times.push_back(0);
    }
    ++times[j];
  }
  for (std::size_t j = 0; j < merged.size(); ++j) {
    if (times[j] > 1) merged[j].message += " (" + std::to_string(times[j]) + " times: the element is run repeatedly by runlist)";
  }
  warnings.resize(first);
  warnings.insert(warnings.end(), merged.begin(), merged.end());
}

void run_commands(const CaseSpec& spec, Lattice& lattice, ShapeBook& book, std::vector<CaseWarning>* warnings) {
  const std::size_t first_warning = warnings ? warnings->size() : 0;
  run_script(spec, lattice, book, warnings);
  if (warnings) merge_repeated(*warnings, first_warning);
}

/// A drawing command: its particles (unless setactive drawpoints="0") and its shape.
void run_drawing(Lattice& lattice, const Pen& pen, ShapeBook& book, const GeometryCommand& command,
                 std::vector<CaseWarning>* warnings) {
  if (pen.ink == Pen::Ink::None) {
    throw CaseError(command.where, "<" + command.name + "> draws before any setmkfluid, setmkbound "
                                   "or setmkvoid (or after resetdraw); add one before it to say what it draws");
  }
  if (book.records(pen)) {
    const std::vector<WallPiece> pieces =
        case_impl::actual_surface(command, book.invert, lattice.two_d(), lattice.pointmin()[1]);
    book.recorded.insert(book.recorded.end(), pieces.begin(), pieces.end());
  }
  if (!book.draw_points) return;
  DrawResult result;
  try {
    result = run_draw(lattice, pen, command);
  } catch (const case_impl::NodeLimitReached& reached) {
    throw DrawnTooMany{reached.nodes, command.where, command.name};
  }
  if (!warnings) return;
  if (result.nodes == 0 && pen.ink != Pen::Ink::Void) {
    warnings->push_back({command.where, "<" + command.name + "> covers no lattice node "
                                        "inside the definition and drew nothing"});
  } else if (result.clipped) {
    const bool fluid = pen.ink == Pen::Ink::Fluid;
    const std::string what = fluid ? "fluid particles" : pen.ink == Pen::Ink::Void ? "nodes" : "boundary particles";
    const std::string lost = result.outside > 0
                                 ? std::to_string(result.outside) + " of its " + what + " lie outside it and were "
                                 : std::string("its ") + what + " outside it were ";
    warnings->push_back({command.where, "<" + command.name + "> extends beyond the "
                                        "<definition> pointmin/pointmax: " + lost +
                                        (pen.ink == Pen::Ink::Void ? "left alone" : "not created") +
                                        (fluid ? " (the case holds less water than the shape; widen "
                                                 "pointmin/pointmax to keep them)" : "")});
  }
}

/// setactive, setshapemode, setnormalinvert, shapeout, resetdraw. resetdraw
/// restores what the script starts with (damsph's reading; GenCase's list
/// is not public): no pen, GenCase's default draw mode, particles and shapes drawn, no
/// shape mode, normals not inverted. The transform is kept.
void run_shape_command(const GeometryCommand& command, Pen& pen, ShapeBook& book) {
  switch (command.type) {
    case Type::SetActive:
      if (command.draw_points >= 0) book.draw_points = command.draw_points == 1;
      if (command.draw_shapes >= 0) book.draw_shapes = command.draw_shapes == 1;
      break;
    case Type::SetShapeMode:
      book.mode = command.shape_mode;
      book.mode_given = true;
      break;
    case Type::SetNormalInvert: book.invert = command.invert; break;
    case Type::ShapeOut:
      book.files[command.shape_file] = {book.recorded, command.where, book.mode_given};
      if (command.reset) book.recorded.clear();
      break;
    default:  // ResetDraw
      pen = Pen{};
      book.draw_points = book.draw_shapes = true;
      book.invert = book.mode_given = false;
      book.mode = ShapeMode{};
      break;
  }
}

void run_script(const CaseSpec& spec, Lattice& lattice, ShapeBook& book, std::vector<CaseWarning>* warnings) {
  Pen pen;
  for (const GeometryCommand& command : spec.commands) {
    switch (command.type) {
      case Type::SetMkFluid:
        pen.ink = Pen::Ink::Fluid;
        pen.mk = static_cast<std::uint16_t>(command.mk + 1);
        break;
      case Type::SetMkBound:
        pen.ink = Pen::Ink::Bound;
        pen.mk = static_cast<std::uint16_t>(command.mk + spec.mk_bound_first);
        break;
      case Type::SetMkVoid: pen.ink = Pen::Ink::Void; break;
      case Type::SetDrawMode: pen.mode = command.draw_mode; break;
      // The reader resolved the transforms into each drawing command's transform.
      case Type::Move:
      case Type::Rotate:
      case Type::Scale:
      case Type::MatrixReset:
      case Type::MatrixSave:
      case Type::MatrixLoad: break;
      case Type::SetActive:
      case Type::SetShapeMode:
      case Type::SetNormalInvert:
      case Type::ShapeOut:
      case Type::ResetDraw: run_shape_command(command, pen, book); break;
      case Type::DrawBox:
      case Type::FillBox:
      case Type::DrawCylinder:
      case Type::DrawPoints:
      case Type::DrawLine:
      case Type::DrawSphere:
      case Type::DrawSurface:
      case Type::DrawPrism:
      case Type::DrawFileStl:
      case Type::FillPoint: run_drawing(lattice, pen, book, command, warnings); break;
    }
  }
}

struct Entry {
  std::uint64_t key;
  case_impl::NodeOwner owner;
  ParticleKind kind;
};

int group_of(ParticleKind kind) {
  return kind == ParticleKind::FixedBound ? 0 : kind == ParticleKind::MovingBound ? 1 : 2;
}

/// The shapes <geometryfile> names: those of the last <shapeout> that wrote
/// a file of that name ("[CaseName]" stands for any case name: the name
/// that ends the geometry file's name, the longest if several do).
const std::vector<WallPiece>& geometry_pieces(const NormalsSpec& normals, const ShapeBook& book) {
  const std::string placeholder = "[CaseName]";
  const std::string& file = normals.geometry_file;
  std::string known;
  const ShapeBook::Written* found = nullptr;
  std::size_t found_length = 0;
  for (const auto& [name, written] : book.files) {
    known += (known.empty() ? "" : ", ") + name;
    const std::string suffix = name.substr(placeholder.size());
    const bool ends = file.size() >= suffix.size() &&
                      file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
    const std::size_t length = file == name ? std::string::npos : ends ? suffix.size() : 0;
    if (length > found_length) {
      found = &written;
      found_length = length;
    }
  }
  if (found) {
    const ShapeBook::Written& written = *found;
    if (!written.mode_given) {
      throw CaseError(written.where, "this <shapeout> writes the geometry of the normals, but no "
                                     "<setshapemode> comes before it (GenCase's default mode is not known); "
                                     "add <setshapemode>actual | bound</setshapemode> before the shapes");
    }
    if (written.pieces.empty()) {
      throw CaseError(written.where, "this <shapeout> writes the geometry of the normals, but no shape "
                                     "with a surface was recorded before it; draw the walls' surfaces after "
                                     "<setshapemode>actual | bound</setshapemode> (and a setmkbound)");
    }
    return written.pieces;
  }
  throw CaseError(normals.geometry_where,
                  "geometryfile \"" + normals.geometry_file + "\" is not a file that a <shapeout> of this "
                  "case writes (" + (known.empty() ? std::string("there is none") : "they write " + known) +
                  "); damsph reads no VTK file: it takes the normals' geometry from the shapes a "
                  "<shapeout file=\"hdp\"/> records, named [CaseName]_hdp_Actual.vtk");
}

/// InitialParticles::normal: twice the vector to the surface (the vector to
/// the ghost node, DualSPHysics' JSph::ConfigBoundNormals), zero for fluid.
std::vector<Point3> boundary_normals(const CaseSpec& spec, const ShapeBook& book, const InitialParticles& particles) {
  const double h = smoothing_length(spec);
  std::vector<Point3> vectors(particles.size(), Point3{0, 0, 0});
  if (spec.normals.from_geometry) {
    std::vector<char> boundary(particles.size(), 0);
    for (std::size_t i = 0; i < particles.size(); ++i) boundary[i] = particles.kind[i] != ParticleKind::Fluid;
    // Equal distances and points within 1e-4 dp, as GenCase's normal data (JNormalsMarrone).
    vectors = case_impl::surface_vectors(geometry_pieces(spec.normals, book), particles.position, boundary,
                                         spec.normals.distanceh * h, 1e-4 * spec.dp);
  }
  case_impl::apply_normal_shapes(spec.normals.shapes, particles, spec.mk_bound_first, h, spec.dp, vectors);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    for (double& c : vectors[i]) c = particles.kind[i] == ParticleKind::Fluid ? 0 : 2 * c;
  }
  return vectors;
}

}  // namespace

MemoryNeed builder_memory(const CaseSpec& spec) {
  // glibc's malloc gives a request of n bytes a chunk of n + 8 rounded up to
  // 16, 32 at least.
  const auto chunk = [](std::size_t bytes) {
    return static_cast<double>(std::max<std::size_t>(32, (bytes + 8 + 15) / 16 * 16));
  };
  // A lattice node: the unordered_map's node (next pointer, key, NodeOwner)
  // and up to two bucket pointers (the table holds at least one per node,
  // about two after a rehash or a reserve_more of a block that overlaps).
  const double node = chunk(sizeof(void*) + sizeof(std::pair<const std::uint64_t, case_impl::NodeOwner>)) +
                      2.0 * sizeof(void*);
  // While a command draws, its nodes are also in its temporaries.
  double temporary = 0;
  for (const GeometryCommand& c : spec.commands) {
    if (c.type == Type::FillBox || c.type == Type::FillPoint) {
      // fill_box: the region (Index3) and the visited set (a hash node of the key, its buckets).
      temporary = std::max(temporary, sizeof(case_impl::Index3) + chunk(sizeof(void*) + sizeof(std::uint64_t)) +
                                          2.0 * sizeof(void*));
    } else if (c.type == Type::DrawPoints || c.type == Type::DrawLine || c.type == Type::DrawSurface ||
               c.type == Type::DrawPrism || c.type == Type::DrawFileStl) {
      // std::set<Index3>: a red-black node (three pointers and the colour) and the Index3.
      temporary = std::max(temporary, chunk(4 * sizeof(void*) + sizeof(case_impl::Index3)));
    }
  }
  // Sorting: the nodes and one Entry each. Then the entries and the
  // particles (position, velocity, mk, kind); with normals, the search's
  // two vectors and a flag per particle.
  const double sorting = node + sizeof(Entry);
  double particles = sizeof(Entry) + 2.0 * sizeof(Point3) + sizeof(std::uint16_t) + sizeof(ParticleKind);
  if (spec.normals.active) particles += 2.0 * sizeof(Point3) + 1;
  return {std::max({node + temporary, sorting, particles}), "building the particles"};
}

InitialParticles build_particles(const CaseSpec& spec, std::vector<CaseWarning>* warnings, const MemoryNeed* need) {
  // The memory check (memory_check.hpp): the estimate first (its lattice
  // refuses a definition too large to index), before anything is allocated.
  const ParticleEstimate estimate = estimate_particles(spec);
  const MemoryNeed builder = builder_memory(spec);
  const MemoryNeed& wanted = need && need->bytes_per_particle > builder.bytes_per_particle ? *need : builder;
  const double available = available_memory_bytes();
  check_estimate(spec, estimate, builder, wanted, available);
  Lattice lattice(spec.pointmin, spec.pointmax, spec.dp, spec.two_d, spec.definition_where);
  const double node_limit = std::floor(available / builder.bytes_per_particle);
  if (node_limit < 1e18) lattice.set_node_limit(static_cast<std::size_t>(node_limit));
  ShapeBook book;
  try {
    run_commands(spec, lattice, book, warnings);
  } catch (const DrawnTooMany& drawn) {
    fail_drawn_nodes(spec, drawn.nodes, drawn.where, drawn.name, builder, available, estimate);
  }
  check_count(spec, lattice.nodes().size(), wanted, available);

  std::vector<char> moving(65536, 0), has_bound(65536, 0);  // indexed by mk
  for (const MotionSpec& motion : spec.motions) moving[motion.mkbound + spec.mk_bound_first] = 1;
  std::vector<Entry> entries;
  entries.reserve(lattice.nodes().size());
  for (const auto& [key, owner] : lattice.nodes()) {
    ParticleKind kind = ParticleKind::Fluid;
    if (!owner.fluid) {
      kind = moving[owner.mk] ? ParticleKind::MovingBound : ParticleKind::FixedBound;
      has_bound[owner.mk] = 1;
    }
    entries.push_back({key, owner, kind});
  }
  lattice.release_nodes();  // the entries hold them now: not both at the particles' peak
  for (std::size_t m = 0; m < spec.motions.size(); ++m) {
    const int mk = spec.motions[m].mkbound + spec.mk_bound_first;
    if (!has_bound[mk]) {
      throw CaseError(spec.motion_where[m],
                      "this motion is for mkbound " + std::to_string(spec.motions[m].mkbound) +
                          " (mk " + std::to_string(mk) + "), which has no boundary particles; "
                          "draw that mkbound with setmkbound or fix objreal ref");
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const int ga = group_of(a.kind), gb = group_of(b.kind);
    if (ga != gb) return ga < gb;
    if (a.owner.mk != b.owner.mk) return a.owner.mk < b.owner.mk;
    return a.key < b.key;
  });

  InitialParticles particles;
  particles.position.reserve(entries.size());
  particles.mk.reserve(entries.size());
  particles.kind.reserve(entries.size());
  for (const Entry& entry : entries) {
    particles.position.push_back(lattice.position(lattice.index_of(entry.key)));
    particles.mk.push_back(entry.owner.mk);
    particles.kind.push_back(entry.kind);
  }
  particles.velocity.assign(entries.size(), Point3{0, 0, 0});
  if (spec.normals.active) particles.normal = boundary_normals(spec, book, particles);
  return particles;
}

}  // namespace damsph
