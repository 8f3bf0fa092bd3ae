// Each primitive computes its nodes from the rule of lattice.cpp (bounds on
// the nearest node) and paints them with the current pen, so later draws win.
#include "case/impl/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "case/impl/solid_box.hpp"
#include "case/impl/transform.hpp"

namespace damsph::case_impl {

namespace {

/// Corner-ordered bounds of the box point + size (a negative size extends
/// towards -x etc.), in the shape's own coordinates.
void box_bounds(const GeometryCommand& command, Point3& low, Point3& high) {
  for (int d = 0; d < 3; ++d) {
    low[d] = std::min(command.point[d], command.point[d] + command.size[d]);
    high[d] = std::max(command.point[d], command.point[d] + command.size[d]);
  }
}

/// The box's bounds on the lattice when its transform keeps it aligned with
/// the axes (no transform, move, scale): the transformed corners, reordered.
void aligned_box_bounds(const GeometryCommand& command, Point3& low, Point3& high) {
  box_bounds(command, low, high);
  if (is_identity(command.transform)) return;
  const Point3 a = transform_point(command.transform, low), b = transform_point(command.transform, high);
  for (int d = 0; d < 3; ++d) {
    low[d] = std::min(a[d], b[d]);
    high[d] = std::max(a[d], b[d]);
  }
}

/// A box under a transform that rotates it: node p is inside when the
/// inverse transform takes it into the box (within 1e-6 dp, in the box's own
/// coordinates). In 2D the y bounds are ignored, as for an aligned box.
struct TurnedBox {
  Transform to_box;  // world -> the box's own coordinates
  Point3 low, high;
  double tolerance;
  bool two_d;

  bool contains(const Point3& p) const {
    const Point3 q = transform_point(to_box, p);
    for (int d = 0; d < 3; ++d) {
      if (two_d && d == 1) continue;
      if (q[d] < low[d] - tolerance || q[d] > high[d] + tolerance) return false;
    }
    return true;
  }
};

TurnedBox turned_box(const Lattice& lattice, const GeometryCommand& command) {
  TurnedBox box{inverse(command.transform), {}, {}, 1e-6 * lattice.dp(), lattice.two_d()};
  box_bounds(command, box.low, box.high);
  return box;
}

/// The node range around the transformed corners of [low, high], one node
/// more each way (not clipped).
IndexBox transformed_bounds(const Lattice& lattice, const Transform& transform, const Point3& low,
                            const Point3& high) {
  Point3 world_low, world_high;
  for (int corner = 0; corner < 8; ++corner) {
    const Point3 p = transform_point(transform, {(corner & 1) ? high[0] : low[0], (corner & 2) ? high[1] : low[1],
                                       (corner & 4) ? high[2] : low[2]});
    for (int d = 0; d < 3; ++d) {
      world_low[d] = corner == 0 ? p[d] : std::min(world_low[d], p[d]);
      world_high[d] = corner == 0 ? p[d] : std::max(world_high[d], p[d]);
    }
  }
  IndexBox box = lattice.nearest_box(world_low, world_high);
  for (int d = 0; d < 3; ++d) {
    box.low[d] -= 1;
    box.high[d] += 1;
  }
  return box;
}

/// The 6 neighbours of a node (4 in 2D: x and z).
template <class Visit>
void for_each_neighbour(const Lattice& lattice, const Index3& n, Visit visit) {
  const int axes[3] = {0, 2, 1};
  for (int a = 0; a < (lattice.two_d() ? 2 : 3); ++a) {
    for (const int step : {-1, 1}) {
      Index3 m = n;
      m[axes[a]] += step;
      visit(m);
    }
  }
}

std::size_t volume(const IndexBox& box) {
  if (box.empty()) return 0;
  std::size_t n = 1;
  for (int d = 0; d < 3; ++d) n *= static_cast<std::size_t>(box.high[d] - box.low[d] + 1);
  return n;
}

std::size_t paint_block(Lattice& lattice, const Pen& pen, const IndexBox& box) {
  if (box.empty()) return 0;
  if (pen.ink != Pen::Ink::Void) lattice.reserve_more(volume(box));
  Index3 n;
  for (n[2] = box.low[2]; n[2] <= box.high[2]; ++n[2])
    for (n[1] = box.low[1]; n[1] <= box.high[1]; ++n[1])
      for (n[0] = box.low[0]; n[0] <= box.high[0]; ++n[0]) lattice.paint(n, pen);
  return volume(box);
}

bool differs(const IndexBox& a, const IndexBox& b) { return a.low != b.low || a.high != b.high; }

/// A solid box in GenCase's default (or solid) draw mode, `corners` being
/// the nearest nodes of its corners (solid_box.hpp).
DrawResult draw_solid_box(Lattice& lattice, const Pen& pen, const IndexBox& corners) {
  const SolidBoxNodes shape = solid_box_nodes(corners, lattice.dp());
  DrawResult result;
  std::size_t total = volume(shape.inner);
  result.nodes = paint_block(lattice, pen, lattice.clipped(shape.inner));
  const std::int64_t k0 = shape.inner.low[2], k1 = shape.inner.high[2];
  if (k1 >= k0) {
    const Index3& count = lattice.count();
    const std::int64_t c0 = std::max<std::int64_t>(k0, 0), c1 = std::min(k1, count[2] - 1);
    for (const auto& column : shape.face_columns) {
      total += static_cast<std::size_t>(k1 - k0 + 1);
      if (column[0] < 0 || column[0] >= count[0] || column[1] < 0 || column[1] >= count[1]) continue;
      for (std::int64_t k = c0; k <= c1; ++k) {
        lattice.paint({column[0], column[1], k}, pen);
        ++result.nodes;
      }
    }
  }
  result.outside = total - result.nodes;
  result.clipped = result.outside > 0;
  return result;
}

}  // namespace

namespace {

// Face f lies on axis f / 2 (bottom/top: z, left/right: x, front/back: y),
// at the low end for even f and the high end for odd f.
const int face_axis[6] = {2, 2, 0, 0, 1, 1};

/// A rotated box: the nodes inside it (solid), or for faces, the nodes inside
/// with a neighbour outside it beyond that face's plane (damsph's rule).
DrawResult draw_turned_box(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  const TurnedBox box = turned_box(lattice, command);
  const IndexBox bounds = transformed_bounds(lattice, command.transform, box.low, box.high);
  const IndexBox inside = lattice.clipped(bounds);
  DrawResult result;
  // As for a cylinder: clipped when the box's bounding range leaves the definition.
  IndexBox core = bounds;
  for (int d = 0; d < 3; ++d) {
    core.low[d] += 1;
    core.high[d] -= 1;
  }
  if (lattice.two_d()) core.low[1] = core.high[1] = 0;
  result.clipped = differs(core, lattice.clipped(core));
  Index3 n;
  for (n[2] = inside.low[2]; n[2] <= inside.high[2]; ++n[2])
    for (n[1] = inside.low[1]; n[1] <= inside.high[1]; ++n[1])
      for (n[0] = inside.low[0]; n[0] <= inside.high[0]; ++n[0]) {
        if (!box.contains(lattice.position(n))) continue;
        bool keep = command.fill.solid;
        if (!keep) {
          for_each_neighbour(lattice, n, [&](const Index3& m) {
            const Point3 p = lattice.position(m);
            if (keep || box.contains(p)) return;
            const Point3 q = transform_point(box.to_box, p);
            for (int f = 0; f < 6; ++f) {
              const int axis = face_axis[f];
              if (!command.fill.faces[f] || (lattice.two_d() && axis == 1)) continue;
              if (f % 2 == 0 ? q[axis] < box.low[axis] - box.tolerance
                             : q[axis] > box.high[axis] + box.tolerance) {
                keep = true;
              }
            }
          });
        }
        if (!keep) continue;
        lattice.paint(n, pen);
        ++result.nodes;
      }
  return result;
}

}  // namespace

DrawResult draw_box(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  if (!is_axis_aligned(command.transform)) return draw_turned_box(lattice, pen, command);
  Point3 low, high;
  aligned_box_bounds(command, low, high);
  // A negative scale mirrors the box: its bottom face (say) becomes the top one.
  BoxFill fill = command.fill;
  for (int f = 0; f < 6; f += 2) {
    if (command.transform.m[face_axis[f]][face_axis[f]] < 0) {
      std::swap(fill.faces[f], fill.faces[f + 1]);
    }
  }
  const IndexBox box = lattice.nearest_box(low, high);
  const IndexBox inside = lattice.clipped(box);
  DrawResult result;
  result.clipped = differs(box, inside);
  if (fill.solid) {
    if (!lattice.two_d() && (pen.mode == DrawMode::Default || pen.mode == DrawMode::Solid)) {
      return draw_solid_box(lattice, pen, box);
    }
    result.nodes = paint_block(lattice, pen, inside);
    result.outside = volume(box) - volume(inside);
    return result;
  }
  for (int f = 0; f < 6; ++f) {
    if (!fill.faces[f]) continue;
    const int axis = face_axis[f];
    if (lattice.two_d() && axis == 1) continue;
    const std::int64_t plane = (f % 2 == 0) ? box.low[axis] : box.high[axis];
    if (plane < 0 || plane >= lattice.count()[axis]) continue;  // outside the definition
    IndexBox face = inside;
    face.low[axis] = face.high[axis] = plane;
    result.nodes += paint_block(lattice, pen, face);
  }
  return result;
}

namespace {

/// Whether the fill may grow through node n (what it holds matches the modefill).
bool fillable(const Lattice& lattice, const FillMode& mode, const Index3& n) {
  const NodeOwner* owner = lattice.owner(n);
  if (!owner) return mode.empty;
  return owner->fluid ? mode.fluid : mode.bound;
}

std::string fill_mode_text(const FillMode& mode) {
  std::string text;
  for (const auto& [on, word] : {std::pair<bool, const char*>{mode.empty, "void"}, {mode.fluid, "fluid"},
                                 {mode.bound, "bound"}}) {
    if (on) text += (text.empty() ? "" : " | ") + std::string(word);
  }
  return text;
}

}  // namespace

DrawResult fill_box(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  // The region: the whole definition (fillpoint), the aligned box's node
  // range, or for a rotated box, the nodes inside it (as drawbox draws them).
  const bool point_fill = command.type == GeometryCommand::Type::FillPoint;
  const bool turned = !point_fill && !is_axis_aligned(command.transform);
  IndexBox box = lattice.all();
  TurnedBox turned_region{};
  if (turned) {
    turned_region = turned_box(lattice, command);
    box = transformed_bounds(lattice, command.transform, turned_region.low, turned_region.high);
  } else if (!point_fill) {
    Point3 low, high;
    aligned_box_bounds(command, low, high);
    box = lattice.nearest_box(low, high);
  }
  const IndexBox inside = lattice.clipped(box);
  DrawResult result;
  result.clipped = !turned && differs(box, inside);
  const auto in_region = [&](const Index3& n) {
    return inside.contains(n) && (!turned || turned_region.contains(lattice.position(n)));
  };
  const std::string what = point_fill ? "fillpoint" : "fillbox";
  const Index3 seed = lattice.nearest_node(transform_point(command.transform, command.seed));
  if (!in_region(seed)) {
    throw CaseError(command.where, "the " + what + " seed (x, y, z of <" + what + ">) lies outside " +
                                       (point_fill ? std::string("the definition") :
                                                     "its box (or outside the definition)") +
                                       "; move it inside" + (point_fill ? "" : " <point>/<size>"));
  }
  if (!fillable(lattice, command.fill_mode, seed)) {
    throw CaseError(command.where, "the " + what + " seed lies on a node that modefill \"" +
                                       fill_mode_text(command.fill_mode) + "\" does not fill (" +
                                       (lattice.occupied(seed) ? "a particle drawn before" : "an empty node") +
                                       "), so nothing would be filled; move the seed into the region "
                                       "to fill or change <modefill>");
  }
  // The connected region first (6-connected, 4 in 2D), then the paint, so
  // that painting cannot change where the fill grows.
  std::vector<Index3> region{seed}, border;
  std::unordered_set<std::uint64_t> seen{lattice.key(seed)};
  const int axes_used = lattice.two_d() ? 2 : 3;
  static const int axes[3] = {0, 2, 1};
  for (std::size_t next = 0; next < region.size(); ++next) {
    const Index3 n = region[next];
    for (int a = 0; a < axes_used; ++a) {
      for (const int step : {-1, 1}) {
        Index3 m = n;
        m[axes[a]] += step;
        if (!in_region(m) || !seen.insert(lattice.key(m)).second) continue;
        if (fillable(lattice, command.fill_mode, m)) {
          region.push_back(m);
        } else if (command.fill_mode.border) {
          border.push_back(m);
        }
      }
    }
  }
  for (const Index3& n : region) lattice.paint(n, pen);
  for (const Index3& n : border) lattice.paint(n, pen);
  result.nodes = region.size() + border.size();
  return result;
}

namespace {

/// Is point p within radius of the segment a-b (a 2D case's points are all
/// in the plane already)?
struct Cylinder {
  Point3 a, axis;  // axis = b - a
  double length2, radius, tolerance;
  // Both ends on the same node (an axis shorter than about dp): the disc
  // through a perpendicular to the axis as written (unit vector `flat`).
  bool is_flat = false;
  Point3 flat{};

  bool contains(const Point3& p) const {
    Point3 d{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    if (is_flat) {
      const double along = d[0] * flat[0] + d[1] * flat[1] + d[2] * flat[2];
      if (std::fabs(along) > tolerance) return false;
      for (int i = 0; i < 3; ++i) d[i] -= along * flat[i];
      return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= radius + tolerance;
    }
    double t = 0;
    if (length2 > 0) t = (d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2]) / length2;
    const double length = std::sqrt(length2);
    if (t * length < -tolerance || (t - 1) * length > tolerance) return false;
    t = std::clamp(t, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) d[i] -= t * axis[i];
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= radius + tolerance;
  }
};

/// Paints the nodes inside a solid: those of the bounding box [low, high]
/// (searched one node wider, as nearest rounding may cut a node inside) for
/// which contains(position) holds; with a face or wire pen only those with a
/// neighbour outside (the solid's surface layer).
template <class Contains>
DrawResult paint_solid(Lattice& lattice, const Pen& pen, const Point3& low, const Point3& high,
                       Contains contains) {
  const IndexBox bounds = lattice.nearest_box(low, high);
  DrawResult result;
  result.clipped = differs(bounds, lattice.clipped(bounds));
  IndexBox search = bounds;
  for (int d = 0; d < 3; ++d) {
    search.low[d] -= 1;
    search.high[d] += 1;
  }
  const IndexBox inside = lattice.clipped(search);
  const bool surface_only = pen.mode == DrawMode::Face || pen.mode == DrawMode::Wire;
  Index3 n;
  for (n[2] = inside.low[2]; n[2] <= inside.high[2]; ++n[2])
    for (n[1] = inside.low[1]; n[1] <= inside.high[1]; ++n[1])
      for (n[0] = inside.low[0]; n[0] <= inside.high[0]; ++n[0]) {
        if (!contains(lattice.position(n))) continue;
        if (surface_only) {
          bool surface = false;
          for_each_neighbour(lattice, n, [&](const Index3& m) {
            if (!contains(lattice.position(m))) surface = true;
          });
          if (!surface) continue;
        }
        lattice.paint(n, pen);
        ++result.nodes;
      }
  // The nodes the shape has beyond the definition, when counting them costs
  // no more than a few times the draw itself.
  if (result.clipped && !surface_only && volume(search) <= 4 * volume(inside) + 1000000) {
    for (n[2] = search.low[2]; n[2] <= search.high[2]; ++n[2])
      for (n[1] = search.low[1]; n[1] <= search.high[1]; ++n[1])
        for (n[0] = search.low[0]; n[0] <= search.high[0]; ++n[0]) {
          if (!inside.contains(n) && (!lattice.two_d() || n[1] == 0) && contains(lattice.position(n))) {
            ++result.outside;
          }
        }
  }
  return result;
}

}  // namespace

DrawResult draw_cylinder(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  // The transform moves the axis ends; the radius is kept (see shapes.hpp).
  Point3 a = transform_point(command.transform, command.axis_begin);
  Point3 b = transform_point(command.transform, command.axis_end);
  if (lattice.two_d()) a[1] = b[1] = lattice.position({0, 0, 0})[1];
  const Point3 written{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double written_length =
      std::sqrt(written[0] * written[0] + written[1] * written[1] + written[2] * written[2]);
  if (written_length == 0 && !lattice.two_d()) {
    throw CaseError(command.where, "the two <point> of <drawcylinder> are the same, so it has no "
                                   "axis; give the two ends of the axis");
  }
  a = lattice.position(lattice.nearest_node(a));  // GenCase's axis ends are nodes (shapes.hpp)
  b = lattice.position(lattice.nearest_node(b));
  Cylinder cylinder{a, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, 0, command.radius,
                    1e-6 * lattice.dp()};
  cylinder.length2 = cylinder.axis[0] * cylinder.axis[0] + cylinder.axis[1] * cylinder.axis[1] +
                     cylinder.axis[2] * cylinder.axis[2];
  if (cylinder.length2 == 0 && !lattice.two_d()) {
    cylinder.is_flat = true;
    for (int d = 0; d < 3; ++d) cylinder.flat[d] = written[d] / written_length;
  }
  Point3 low, high;
  for (int d = 0; d < 3; ++d) {
    low[d] = std::min(a[d], b[d]) - command.radius;
    high[d] = std::max(a[d], b[d]) + command.radius;
  }
  return paint_solid(lattice, pen, low, high,
                     [&](const Point3& p) { return cylinder.contains(p); });
}

/// Paints the distinct nodes, those on the lattice; the others make the draw clipped.
DrawResult paint_nodes(Lattice& lattice, const Pen& pen, const std::set<Index3>& nodes) {
  DrawResult result;
  const IndexBox all = lattice.all();
  for (const Index3& n : nodes) {
    if (!all.contains(n)) {
      result.clipped = true;
      ++result.outside;
      continue;
    }
    lattice.paint(n, pen);
    ++result.nodes;
  }
  return result;
}

DrawResult draw_points(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  std::set<Index3> nodes;
  for (const Point3& p : command.points) nodes.insert(lattice.nearest_node(transform_point(command.transform, p)));
  return paint_nodes(lattice, pen, nodes);
}

void segment_nodes(const Lattice& lattice, const Point3& a, const Point3& b,
                   const SourceLocation& where, std::set<Index3>& nodes) {
  constexpr double max_samples = 1e8;
  const double step = lattice.dp() / 4;
  const Point3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double length = std::sqrt(ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
  const double count = std::max(1.0, std::ceil(length / step));
  if (!(count <= max_samples)) {
    throw CaseError(where, "a segment of this shape is longer than 2.5e7 dp; shorten it or raise dp");
  }
  const auto samples = static_cast<std::int64_t>(count);
  for (std::int64_t k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / count;
    const Point3 p = k == samples ? b : Point3{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
    nodes.insert(lattice.nearest_node(p));
  }
}

DrawResult draw_line(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  std::set<Index3> nodes;
  for (std::size_t s = 0; s + 1 < command.points.size(); ++s) {
    segment_nodes(lattice, transform_point(command.transform, command.points[s]),
                  transform_point(command.transform, command.points[s + 1]), command.where, nodes);
  }
  return paint_nodes(lattice, pen, nodes);
}

DrawResult draw_sphere(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  // The transform moves the centre; the radius is kept (see shapes.hpp).
  Point3 centre = transform_point(command.transform, command.point);
  if (lattice.two_d()) centre[1] = lattice.position({0, 0, 0})[1];
  const double r = command.radius, limit = r + 1e-9 * lattice.dp();
  const auto contains = [&](const Point3& p) {
    const double dx = p[0] - centre[0], dy = p[1] - centre[1], dz = p[2] - centre[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz) <= limit;
  };
  return paint_solid(lattice, pen, {centre[0] - r, centre[1] - r, centre[2] - r},
                     {centre[0] + r, centre[1] + r, centre[2] + r}, contains);
}

}  // namespace damsph::case_impl
