// The estimate follows the node rule of lattice.cpp only through
// Lattice::nearest_box (the nodes nearest to a shape's bounds), and widens
// every range by one node on each side, so that it stays an upper bound if
// the rounding of the bounds changes by a node.
#include "case/memory_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "case/impl/lattice.hpp"
#include "case/impl/number_text.hpp"
#include "case/impl/transform.hpp"

namespace damsph {

namespace {

using case_impl::IndexBox;
using case_impl::Lattice;
using case_impl::number_text;
using Type = GeometryCommand::Type;

/// The nodes of the lattice in the range of [low, high] (world coordinates),
/// one node wider on each side, clipped to the definition.
double range_nodes(const Lattice& lattice, const Point3& low, const Point3& high, int flat_axis = -1) {
  IndexBox box = lattice.nearest_box(low, high);
  for (int d = 0; d < 3; ++d) {
    box.low[d] -= 1;
    box.high[d] += 1;
  }
  box = lattice.clipped(box);
  if (box.empty()) return 0;
  double n = 1;
  for (int d = 0; d < 3; ++d) n *= d == flat_axis ? 1.0 : static_cast<double>(box.high[d] - box.low[d] + 1);
  return n;
}

struct Bounds {
  Point3 low{}, high{};
  bool any = false;
  void add(const Point3& p) {
    for (int d = 0; d < 3; ++d) {
      low[d] = any ? std::min(low[d], p[d]) : p[d];
      high[d] = any ? std::max(high[d], p[d]) : p[d];
    }
    any = true;
  }
};

/// The world bounds of the box of a drawbox / fillbox (its 8 corners transformed).
Bounds box_bounds(const GeometryCommand& c) {
  Bounds b;
  for (int corner = 0; corner < 8; ++corner) {
    Point3 p;
    for (int d = 0; d < 3; ++d) p[d] = c.point[d] + ((corner >> d) & 1 ? c.size[d] : 0.0);
    b.add(case_impl::transform_point(c.transform, p));
  }
  return b;
}

double nodes_of(const Lattice& lattice, const Bounds& b) { return b.any ? range_nodes(lattice, b.low, b.high) : 0; }

/// The samples drawline takes on a segment (segment_nodes, shapes.hpp): at most that many nodes.
double segment_samples(const Lattice& lattice, const Point3& a, const Point3& b) {
  const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                  (b[2] - a[2]) * (b[2] - a[2]));
  return std::max(1.0, std::ceil(length / (lattice.dp() / 4))) + 1;
}

/// A planar face (world coordinates): the lattice lines along its main axis
/// (that of its normal's largest component) that its range crosses: one
/// node per line (surfaces.hpp); in wire mode the samples of its edges.
double face_nodes(const Lattice& lattice, const std::vector<Point3>& face, bool wire) {
  if (face.empty()) return 0;
  if (wire) {
    double n = 0;
    for (std::size_t i = 0; i < face.size(); ++i) n += segment_samples(lattice, face[i], face[(i + 1) % face.size()]);
    return n;
  }
  Bounds b;
  for (const Point3& p : face) b.add(p);
  Point3 normal{0, 0, 0};  // Newell's
  for (std::size_t i = 0; i < face.size(); ++i) {
    const Point3& p = face[i];
    const Point3& q = face[(i + 1) % face.size()];
    normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
    normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
    normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (std::fabs(normal[d]) > std::fabs(normal[axis])) axis = d;
  if (!(std::fabs(normal[axis]) > 0)) return 0;  // no area: no node (rasterize_face)
  return range_nodes(lattice, b.low, b.high, axis);
}

struct Count {
  double tight = 0, loose = 0;
};

/// A drawing command's share of the estimate.
Count command_nodes(const Lattice& lattice, const GeometryCommand& c, DrawMode mode) {
  const bool aligned = case_impl::is_axis_aligned(c.transform);
  Count n;
  switch (c.type) {
    case Type::DrawBox: {
      const Bounds b = box_bounds(c);
      if (!aligned) {
        n.loose = nodes_of(lattice, b);
      } else if (c.fill.solid) {
        n.tight = nodes_of(lattice, b);
      } else {
        // A face is one plane of nodes (shapes.hpp): the range with its axis flattened.
        static const int face_axis[6] = {2, 2, 0, 0, 1, 1};
        for (int f = 0; f < 6; ++f) {
          if (!c.fill.faces[f] || (lattice.two_d() && face_axis[f] == 1)) continue;
          n.tight += range_nodes(lattice, b.low, b.high, face_axis[f]);
        }
      }
      break;
    }
    case Type::FillBox:
      (aligned ? n.tight : n.loose) = nodes_of(lattice, box_bounds(c));
      break;
    case Type::FillPoint:
      n.loose = static_cast<double>(lattice.count()[0]) * static_cast<double>(lattice.count()[1]) *
                static_cast<double>(lattice.count()[2]);
      break;
    case Type::DrawCylinder: {
      Bounds b;
      const Point3 a = case_impl::transform_point(c.transform, c.axis_begin);
      const Point3 e = case_impl::transform_point(c.transform, c.axis_end);
      for (const Point3& p : {a, e}) {
        b.add({p[0] - c.radius, p[1] - c.radius, p[2] - c.radius});
        b.add({p[0] + c.radius, p[1] + c.radius, p[2] + c.radius});
      }
      n.loose = nodes_of(lattice, b);
      break;
    }
    case Type::DrawSphere: {
      const Point3 p = case_impl::transform_point(c.transform, c.point);
      Bounds b;
      b.add({p[0] - c.radius, p[1] - c.radius, p[2] - c.radius});
      b.add({p[0] + c.radius, p[1] + c.radius, p[2] + c.radius});
      n.loose = nodes_of(lattice, b);
      break;
    }
    case Type::DrawPoints:
      n.tight = static_cast<double>(c.points.size());
      break;
    case Type::DrawLine:
      for (std::size_t s = 0; s + 1 < c.points.size(); ++s) {
        n.tight += segment_samples(lattice, case_impl::transform_point(c.transform, c.points[s]),
                                   case_impl::transform_point(c.transform, c.points[s + 1]));
      }
      break;
    case Type::DrawSurface:
    case Type::DrawPrism:
    case Type::DrawFileStl: {
      Bounds all;
      double faces = 0;
      const bool prism = c.type == Type::DrawPrism;
      const bool inside = (prism && (mode == DrawMode::Full || mode == DrawMode::Solid)) ||
                          (c.type == Type::DrawFileStl && c.autofill);
      const bool faces_drawn = !(prism && mode == DrawMode::Solid);
      for (std::size_t f = 0; f < c.faces.size(); ++f) {
        std::vector<Point3> world;
        for (const Point3& p : c.faces[f]) {
          world.push_back(case_impl::transform_point(c.transform, p));
          // A 2D surface lies in the plane (its points' y ignored: surfaces.hpp).
          if (lattice.two_d() && c.type == Type::DrawSurface) world.back()[1] = lattice.pointmin()[1];
          all.add(world.back());
        }
        if (faces_drawn && (!prism || c.face_drawn.empty() || c.face_drawn[f])) {
          faces += face_nodes(lattice, world, mode == DrawMode::Wire);
        }
      }
      // The faces' lines of nodes never number more than the shape's range.
      n.tight = std::min(faces, nodes_of(lattice, all));
      if (inside) n.loose = nodes_of(lattice, all);
      break;
    }
    default:
      break;
  }
  return n;
}

/// 3 significant digits, "1.2e9" for large counts.
std::string count_text(double n) {
  if (n < 1e6) return std::to_string(static_cast<long long>(std::llround(n)));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", n);
  std::string s = text;
  const std::size_t e = s.find("e+");
  if (e != std::string::npos) s = s.substr(0, e) + "e" + std::to_string(std::stoi(s.substr(e + 2)));
  return s;
}

/// A dp at which bytes would fall to what is available (the particles
/// scale as 1/dp^D), rounded up to 3 digits; a little above for margin.
std::string fitting_dp(const CaseSpec& spec, double bytes, double available) {
  const double dimension = spec.two_d ? 2 : 3;
  const double dp = spec.dp * std::pow(bytes / (0.9 * std::max(available, 1.0)), 1 / dimension);
  const double scale = std::pow(10.0, std::floor(std::log10(dp)) - 2);
  return number_text(std::ceil(dp / scale) * scale);
}

std::string advice(const CaseSpec& spec, double bytes, double available) {
  const char* power = spec.two_d ? "1/dp^2 in 2D" : "1/dp^3 in 3D";
  return std::string("; raise dp (the particles fall as ") + power + ": dp=\"" + fitting_dp(spec, bytes, available) +
         "\" or more would fit) or shrink pointmin..pointmax and the shapes";
}

const char* estimate_words =
    " (an estimate, not a count: the node ranges of its drawing commands, clipped to "
    "pointmin..pointmax, added up)";

/// The figure of a file like /proc/meminfo ("MemAvailable:  123 kB"), in bytes, or -1.
double meminfo_bytes(const char* key) {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  double value = 0;
  while (in >> name >> value) {
    std::getline(in, unit);
    if (name == key) return value * (unit.find("kB") != std::string::npos ? 1024.0 : 1.0);
  }
  return -1;
}

double file_number(const char* path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text)) return -1;
  const auto value = case_impl::parse_number(text);  // "max" (no limit) is not a number
  return value ? *value : -1;
}

}  // namespace

ParticleEstimate estimate_particles(const CaseSpec& spec) {
  const Lattice lattice(spec.pointmin, spec.pointmax, spec.dp, spec.two_d, spec.definition_where);
  ParticleEstimate estimate;
  estimate.lattice_nodes = static_cast<double>(lattice.count()[0]) * static_cast<double>(lattice.count()[1]) *
                           static_cast<double>(lattice.count()[2]);
  // The pen as run_script keeps it (particle_builder.cpp): what a draw writes.
  enum class Ink { None, Draws, Erases } ink = Ink::None;
  DrawMode mode = DrawMode::Full;
  bool points = true;
  for (const GeometryCommand& c : spec.commands) {
    switch (c.type) {
      case Type::SetMkFluid:
      case Type::SetMkBound: ink = Ink::Draws; break;
      case Type::SetMkVoid: ink = Ink::Erases; break;
      case Type::SetDrawMode: mode = c.draw_mode; break;
      case Type::SetActive:
        if (c.draw_points >= 0) points = c.draw_points == 1;
        break;
      case Type::ResetDraw:
        ink = Ink::None;
        mode = DrawMode::Full;
        points = true;
        break;
      default: {
        if (!points || ink == Ink::None) break;
        const Count n = command_nodes(lattice, c, mode);
        if (ink == Ink::Erases) {
          estimate.erases = estimate.erases || n.tight + n.loose > 0;
          break;
        }
        estimate.tight += n.tight;
        estimate.loose += n.loose;
        break;
      }
    }
  }
  return estimate;
}

double available_memory_bytes() {
  // TEST ONLY (see memory_check.hpp): a figure for the tests of the refusals.
  if (const char* test = std::getenv("DAMSPH_TEST_AVAILABLE_MEMORY_BYTES")) {
    if (const auto value = case_impl::parse_number(test)) return *value;
  }
  double available = meminfo_bytes("MemAvailable:");
  if (available < 0) {
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) available = static_cast<double>(pages) * static_cast<double>(page);
  }
  const double limit = file_number("/sys/fs/cgroup/memory.max");
  const double used = file_number("/sys/fs/cgroup/memory.current");
  if (limit > 0 && used >= 0 && (available < 0 || limit - used < available)) available = std::max(0.0, limit - used);
  // Nothing known (no /proc, no sysconf figure): no check rather than a false refusal.
  return available < 0 ? HUGE_VAL : available;
}

std::string bytes_text(double bytes) {
  char text[40];
  if (bytes >= 1024.0 * 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  } else if (bytes >= 1024.0 * 1024) {
    std::snprintf(text, sizeof text, "%.3g MiB", bytes / (1024.0 * 1024));
  } else if (bytes >= 1024.0) {
    std::snprintf(text, sizeof text, "%.3g KiB", bytes / 1024.0);
  } else {
    std::snprintf(text, sizeof text, "%.0f bytes", bytes);
  }
  return text;
}

void check_estimate(const CaseSpec& spec, const ParticleEstimate& estimate, const MemoryNeed& builder,
                    const MemoryNeed& need, double available) {
  const double particles = estimate.tight_total();
  if (particles > max_particles && !estimate.erases) {
    throw CaseError(spec.definition_where,
                    "the case could make up to about " + count_text(particles) + " particles" + estimate_words +
                        ", more than the " + count_text(max_particles) +
                        " that damsph can number (its particle ids are 32-bit)" +
                        advice(spec, particles / max_particles * available, available));
  }
  const MemoryNeed& per = estimate.erases ? builder : need;
  const double bytes = particles * per.bytes_per_particle;
  if (bytes > available) {
    throw CaseError(spec.definition_where,
                    "the case could make up to about " + count_text(particles) +
                        (estimate.erases ? " lattice nodes before setmkvoid erases any" : " particles") +
                        estimate_words + ", and " + per.what + " needs about " +
                        count_text(per.bytes_per_particle) + " bytes per " +
                        (estimate.erases ? "node" : "particle") + ": " + bytes_text(bytes) +
                        " in all, but this machine has " + bytes_text(available) + " of memory available" +
                        advice(spec, bytes, available));
  }
}

void fail_drawn_nodes(const CaseSpec& spec, std::size_t nodes, const SourceLocation& command,
                      const std::string& name, const MemoryNeed& builder, double available,
                      const ParticleEstimate& estimate) {
  const double bytes = static_cast<double>(nodes) * builder.bytes_per_particle;
  throw CaseError(spec.definition_where,
                  "drawing stopped at <" + name + "> (line " + std::to_string(command.line) +
                      "): the lattice holds " + count_text(static_cast<double>(nodes)) + " particles already, and " +
                      builder.what + " at about " + count_text(builder.bytes_per_particle) +
                      " bytes per node has used up the " + bytes_text(available) +
                      " of memory available (the case's commands could make up to about " +
                      count_text(estimate.total()) + " particles, an estimate)" +
                      advice(spec, std::max(bytes, estimate.total() * builder.bytes_per_particle), available));
}

void check_count(const CaseSpec& spec, std::size_t count, const MemoryNeed& need, double available) {
  const double particles = static_cast<double>(count);
  if (particles > max_particles) {
    throw CaseError(spec.definition_where,
                    "the case makes " + count_text(particles) + " particles, more than the " +
                        count_text(max_particles) + " that damsph can number (its particle ids are 32-bit)" +
                        advice(spec, particles / max_particles * available, available));
  }
  const double bytes = particles * need.bytes_per_particle;
  if (bytes > available) {
    throw CaseError(spec.definition_where,
                    "the case makes " + count_text(particles) + " particles (counted once drawn), and " + need.what +
                        " needs about " + count_text(need.bytes_per_particle) + " bytes per particle: " +
                        bytes_text(bytes) + " in all, but this machine has " + bytes_text(available) +
                        " of memory available" + advice(spec, bytes, available));
  }
}

}  // namespace damsph
