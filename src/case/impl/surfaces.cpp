// The rules are in surfaces.hpp. Tolerances: 1e-6 dp for "on a face" (as
// for rotated boxes and cylinders), and the lines of the inside test run
// 1e-7 dp off the nodes in x and y, in a direction no face edge of a case
// drawn on round numbers follows, so that a line through an edge or vertex
// shared by two triangles is counted once.
#include "case/impl/surfaces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "case/impl/transform.hpp"

namespace damsph::case_impl {

namespace {

using Face = std::vector<Point3>;

constexpr double on_face_tolerance = 1e-6;  // in dp

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Newell's normal: for a planar polygon, its normal times twice its area.
Point3 newell_normal(const Face& face) {
  Point3 n{0, 0, 0};
  for (std::size_t i = 0; i < face.size(); ++i) {
    const Point3& p = face[i];
    const Point3& q = face[(i + 1) % face.size()];
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  return n;
}

/// Distance from (x, y) to the segment a-b in the plane.
double segment_distance(double x, double y, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay, wx = x - ax, wy = y - ay;
  const double length2 = ux * ux + uy * uy;
  double t = length2 > 0 ? (wx * ux + wy * uy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = wx - t * ux, dy = wy - t * uy;
  return std::sqrt(dx * dx + dy * dy);
}

/// Even-odd rule, or within tolerance of an edge.
bool inside_polygon_2d(const std::vector<std::array<double, 2>>& polygon, double x, double y,
                       double tolerance) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if (segment_distance(x, y, a[0], a[1], b[0], b[1]) <= tolerance) return true;
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) {
      inside = !inside;
    }
  }
  return inside;
}

/// Calls visit(node, axial) for each node of the face's naive digital plane
/// (see surfaces.hpp); axial is node minus crossing along the face's main
/// axis (m). A face of zero area has no nodes.
template <class Visit>
void rasterize_face(const Lattice& lattice, const Face& face, Visit visit) {
  const Point3 n = newell_normal(face);
  const double area2 = std::sqrt(dot(n, n));
  if (!(area2 > 0) || !std::isfinite(area2)) return;  // no area, or coordinates too large to square
  int a = 0;
  for (int d = 1; d < 3; ++d)
    if (std::fabs(n[d]) > std::fabs(n[a])) a = d;
  // A face whose area is tiny against its size (collinear points) has no plane.
  double extent = 0;
  for (const Point3& p : face)
    for (int d = 0; d < 3; ++d) extent = std::max(extent, std::fabs(p[d] - face[0][d]));
  if (std::fabs(n[a]) <= 1e-12 * extent * extent) return;
  const int u = (a + 1) % 3, v = (a + 2) % 3;
  const double dp = lattice.dp();
  const Point3& origin = lattice.pointmin();
  const double tolerance = on_face_tolerance * dp;
  std::vector<std::array<double, 2>> polygon;
  Point3 centre{0, 0, 0};
  double low_u = face[0][u], high_u = low_u, low_v = face[0][v], high_v = low_v;
  for (const Point3& p : face) {
    polygon.push_back({p[u], p[v]});
    for (int d = 0; d < 3; ++d) centre[d] += p[d] / static_cast<double>(face.size());
    low_u = std::min(low_u, p[u]);
    high_u = std::max(high_u, p[u]);
    low_v = std::min(low_v, p[v]);
    high_v = std::max(high_v, p[v]);
  }
  const Index3& count = lattice.count();
  const auto range = [&](int axis, double low, double high, std::int64_t& first, std::int64_t& last) {
    first = static_cast<std::int64_t>(std::max(0.0, std::ceil((low - origin[axis]) / dp - on_face_tolerance)));
    last = static_cast<std::int64_t>(std::min(static_cast<double>(count[axis] - 1),
                                              std::floor((high - origin[axis]) / dp + on_face_tolerance)));
  };
  std::int64_t first_u, last_u, first_v, last_v;
  range(u, low_u, high_u, first_u, last_u);
  range(v, low_v, high_v, first_v, last_v);
  const double plane = dot(n, centre);
  for (std::int64_t iu = first_u; iu <= last_u; ++iu) {
    for (std::int64_t iv = first_v; iv <= last_v; ++iv) {
      const double qu = origin[u] + static_cast<double>(iu) * dp;
      const double qv = origin[v] + static_cast<double>(iv) * dp;
      if (!inside_polygon_2d(polygon, qu, qv, tolerance)) continue;
      const double crossing = (plane - n[u] * qu - n[v] * qv) / n[a];
      if (!std::isfinite(crossing)) continue;
      const std::int64_t ia = lattice.true_index(a, crossing);
      if (ia < 0 || ia >= count[a]) continue;
      Index3 node;
      node[a] = ia;
      node[u] = iu;
      node[v] = iv;
      visit(node, origin[a] + static_cast<double>(ia) * dp - crossing);
    }
  }
}

using Triangle = std::array<Point3, 3>;

/// The faces as triangles (a fan from each face's first point), keeping the
/// faces' orientation.
std::vector<Triangle> fan_triangles(const std::vector<Face>& faces) {
  std::vector<Triangle> triangles;
  for (const Face& face : faces)
    for (std::size_t i = 1; i + 1 < face.size(); ++i) triangles.push_back({face[0], face[i], face[i + 1]});
  return triangles;
}

/// The nodes inside the closed surface (see surfaces.hpp): parity of the
/// crossings of each node's line along z below it, or their winding number.
void inside_nodes(const Lattice& lattice, const std::vector<Face>& faces, bool parity,
                  std::set<Index3>& nodes) {
  const double dp = lattice.dp();
  const Point3& origin = lattice.pointmin();
  const Index3& count = lattice.count();
  // Off-node shift of the lines (see the top of this file).
  const double shift_x = 0.7548776662 * 1e-7 * dp, shift_y = 0.5698402910 * 1e-7 * dp;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::pair<double, int>>> crossings;
  for (const Triangle& t : fan_triangles(faces)) {
    const double area = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
    if (area == 0 || !std::isfinite(area)) continue;  // parallel to z: no line crosses it
    double low_x = t[0][0], high_x = low_x, low_y = t[0][1], high_y = low_y;
    for (const Point3& p : t) {
      low_x = std::min(low_x, p[0]);
      high_x = std::max(high_x, p[0]);
      low_y = std::min(low_y, p[1]);
      high_y = std::max(high_y, p[1]);
    }
    const auto first = [&](int axis, double low) {
      return static_cast<std::int64_t>(std::max(0.0, std::ceil((low - origin[axis]) / dp - 1e-6)));
    };
    const auto last = [&](int axis, double high) {
      return static_cast<std::int64_t>(
          std::min(static_cast<double>(count[axis] - 1), std::floor((high - origin[axis]) / dp + 1e-6)));
    };
    for (std::int64_t ix = first(0, low_x); ix <= last(0, high_x); ++ix) {
      for (std::int64_t iy = first(1, low_y); iy <= last(1, high_y); ++iy) {
        const double x = origin[0] + static_cast<double>(ix) * dp + shift_x;
        const double y = origin[1] + static_cast<double>(iy) * dp + shift_y;
        // Barycentric weights of (x, y) in the triangle's projection.
        const double w1 = ((t[1][0] - x) * (t[2][1] - y) - (t[2][0] - x) * (t[1][1] - y)) / area;
        const double w2 = ((t[2][0] - x) * (t[0][1] - y) - (t[0][0] - x) * (t[2][1] - y)) / area;
        const double w3 = 1 - w1 - w2;
        if (!(w1 >= 0 && w2 >= 0 && w3 >= 0)) continue;  // outside (or not a number)
        const double z = w1 * t[0][2] + w2 * t[1][2] + w3 * t[2][2];
        if (std::isfinite(z)) crossings[{ix, iy}].push_back({z, area > 0 ? 1 : -1});
      }
    }
  }
  for (auto& [line, list] : crossings) {
    std::sort(list.begin(), list.end());
    int winding = 0, crossed = 0;
    std::size_t next = 0;
    const std::int64_t first_z = std::max<std::int64_t>(0, lattice.true_index(2, list.front().first));
    const std::int64_t last_z = std::min<std::int64_t>(count[2] - 1, lattice.true_index(2, list.back().first));
    for (std::int64_t iz = first_z; iz <= last_z; ++iz) {
      const double z = origin[2] + static_cast<double>(iz) * dp;
      while (next < list.size() && list[next].first < z) {
        winding += list[next].second;
        ++crossed;
        ++next;
      }
      if (parity ? (crossed % 2 == 1) : (winding != 0)) nodes.insert({line.first, line.second, iz});
    }
  }
}

/// The faces in world coordinates (the command's transform applied); in 2D
/// with flatten, each point is moved along y onto the plane.
std::vector<Face> world_faces(const Lattice& lattice, const GeometryCommand& command, bool flatten) {
  std::vector<Face> faces;
  faces.reserve(command.faces.size());
  for (const Face& face : command.faces) {
    Face world;
    world.reserve(face.size());
    for (const Point3& p : face) {
      Point3 q = transform_point(command.transform, p);
      if (flatten && lattice.two_d()) q[1] = lattice.pointmin()[1];
      world.push_back(q);
    }
    faces.push_back(std::move(world));
  }
  return faces;
}

void face_nodes(const Lattice& lattice, const Face& face, std::set<Index3>& nodes) {
  rasterize_face(lattice, face, [&](const Index3& node, double) { nodes.insert(node); });
}

void edge_nodes(const Lattice& lattice, const Face& face, const SourceLocation& where,
                std::set<Index3>& nodes) {
  for (std::size_t i = 0; i < face.size(); ++i) {
    segment_nodes(lattice, face[i], face[(i + 1) % face.size()], where, nodes);
  }
}

/// Whether the shape's bounding box reaches beyond the definition.
bool clipped(const Lattice& lattice, const std::vector<Face>& faces) {
  Point3 low = faces.front().front(), high = low;
  for (const Face& face : faces)
    for (const Point3& p : face)
      for (int d = 0; d < 3; ++d) {
        low[d] = std::min(low[d], p[d]);
        high[d] = std::max(high[d], p[d]);
      }
  const IndexBox box = lattice.nearest_box(low, high);
  const IndexBox inside = lattice.clipped(box);
  return box.low != inside.low || box.high != inside.high;
}

DrawResult paint(Lattice& lattice, const Pen& pen, const std::set<Index3>& nodes, bool was_clipped) {
  DrawResult result = paint_nodes(lattice, pen, nodes);
  result.clipped = result.clipped || was_clipped;
  return result;
}

}  // namespace

DrawResult draw_surface(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  const std::vector<Face> faces = world_faces(lattice, command, true);
  std::set<Index3> nodes;
  for (const Face& face : faces) {
    if (pen.mode == DrawMode::Wire) {
      edge_nodes(lattice, face, command.where, nodes);
    } else {
      face_nodes(lattice, face, nodes);
    }
  }
  return paint(lattice, pen, nodes, clipped(lattice, faces));
}

DrawResult draw_prism(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  const std::vector<Face> faces = world_faces(lattice, command, false);
  std::set<Index3> nodes;
  if (pen.mode == DrawMode::Default || pen.mode == DrawMode::Full || pen.mode == DrawMode::Solid) {
    inside_nodes(lattice, faces, false, nodes);
    for (const Face& face : faces) {
      rasterize_face(lattice, face, [&](const Index3& node, double axial) {
        if (std::fabs(axial) <= on_face_tolerance * lattice.dp()) nodes.insert(node);
      });
    }
  }
  if (pen.mode != DrawMode::Solid) {
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (!command.face_drawn[f]) continue;
      if (pen.mode == DrawMode::Wire) {
        // The diagonal of a side's two triangles is not an edge of the prism.
        const Face& face = faces[f];
        if (f < 2) {
          edge_nodes(lattice, face, command.where, nodes);
        } else if (f % 2 == 0) {  // side triangle (b_i, b_i+1, t_i+1): edges b_i-b_i+1, b_i+1-t_i+1
          segment_nodes(lattice, face[0], face[1], command.where, nodes);
          segment_nodes(lattice, face[1], face[2], command.where, nodes);
        } else {                  // (b_i, t_i+1, t_i): edges t_i+1-t_i, t_i-b_i
          segment_nodes(lattice, face[1], face[2], command.where, nodes);
          segment_nodes(lattice, face[2], face[0], command.where, nodes);
        }
      } else {
        face_nodes(lattice, faces[f], nodes);
      }
    }
  }
  return paint(lattice, pen, nodes, clipped(lattice, faces));
}

DrawResult draw_file_stl(Lattice& lattice, const Pen& pen, const GeometryCommand& command) {
  const std::vector<Face> faces = world_faces(lattice, command, false);
  std::set<Index3> nodes;
  for (const Face& face : faces) {
    if (pen.mode == DrawMode::Wire) {
      edge_nodes(lattice, face, command.where, nodes);
    } else {
      face_nodes(lattice, face, nodes);
    }
  }
  if (command.autofill) inside_nodes(lattice, faces, true, nodes);
  return paint(lattice, pen, nodes, clipped(lattice, faces));
}

}  // namespace damsph::case_impl
