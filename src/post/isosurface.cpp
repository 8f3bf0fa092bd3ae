#include "post/isosurface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "neighbors/cell_grid.hpp"
#include "physics/kernels.hpp"
#include "post/mirror_images.hpp"

namespace damsph {

NodeField3 colour_function(const SnapshotData& snapshot, const RunConstants& run, double spacing,
                           double h) {
  if (run.dimension != 3) throw std::invalid_argument("an isosurface needs a 3D run");
  if (!(spacing > 0)) throw std::invalid_argument("the isosurface grid spacing must be positive");
  if (!(h > 0)) h = run.h;
  const WendlandC2<3> kernel = WendlandC2<3>::make(h);
  const double support = 2 * h, support2 = support * support;

  // A symmetric half run is meshed as the full run: its mirror image
  // across y = 0 counts too, so the surface closes across the plane.
  const SnapshotData full = run.mirror_y0 ? with_mirror_images(snapshot) : SnapshotData{};
  const SnapshotData& particles = run.mirror_y0 ? full : snapshot;
  std::vector<Vec<3>> x;
  std::vector<double> rho;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    x.push_back(Vec<3>{{particles.position[i][0], particles.position[i][1], particles.position[i][2]}});
    rho.push_back(particles.density[i]);
  }
  NodeField3 f;
  f.spacing = spacing;
  if (x.empty()) return f;
  Vec<3> lo = x[0], hi = x[0];
  for (const Vec<3>& p : x)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  // The field vanishes a support away from every particle: one node beyond
  // that keeps the level set inside the grid.
  for (int a = 0; a < 3; ++a) f.origin[a] = lo[a] - support - spacing;
  int* dims[3] = {&f.nx, &f.ny, &f.nz};
  for (int a = 0; a < 3; ++a)
    *dims[a] = static_cast<int>(std::ceil((hi[a] + support + spacing - f.origin[a]) / spacing)) + 1;
  const std::size_t nodes = static_cast<std::size_t>(f.nx) * f.ny * f.nz;
  if (nodes > 400'000'000)
    throw std::invalid_argument(fmt::format(
        "an isosurface grid of {} x {} x {} nodes is too large: give a coarser spacing", f.nx, f.ny,
        f.nz));
  f.values.assign(nodes, 0.0);

  const CellGridShape<3> shape = make_grid_shape<3>(lo, hi, support);
  CellGrid<3> cells;
  std::vector<std::uint32_t> order, scratch;
  sort_into_cells(x.data(), x.size(), shape, cells, order, scratch);
  std::vector<Vec<3>> xs(x.size());
  std::vector<double> volume(x.size());
  const double mass = run.particle_mass();
  for (std::size_t k = 0; k < order.size(); ++k) {
    xs[k] = x[order[k]];
    volume[k] = mass / rho[order[k]];
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < f.nz; ++k)
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const Point3 p = f.node(i, j, k);
        const Vec<3> q{{p[0], p[1], p[2]}};
        // Nodes far from the water see only clamped edge cells; the distance
        // test drops those particles.
        double c = 0;
        for_each_candidate<3>(shape, cells.begin.data(), q, [&](std::uint32_t n) {
          const double dx = q[0] - xs[n][0], dy = q[1] - xs[n][1], dz = q[2] - xs[n][2];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < support2) c += volume[n] * kernel.value(std::sqrt(r2));
        });
        f.values[f.index(i, j, k)] = c;
      }
  return f;
}

namespace {

// Kuhn's six tetrahedra of the unit cube: for each order (a, b, c) of the
// axes, the path 0 -> e_a -> e_a + e_b -> (1, 1, 1). Corners are numbered by
// bits: bit 0 = x, bit 1 = y, bit 2 = z.
constexpr int kAxisOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

class MeshBuilder {
 public:
  MeshBuilder(const NodeField3& f, double level) : f_(f), level_(level) {}

  void cube(int i, int j, int k) {
    std::size_t node[8];
    double value[8];
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      node[c] = f_.index(i + di, j + dj, k + dk);
      value[c] = f_.values[node[c]];
    }
    bool any_in = false, any_out = false;
    for (double v : value) (v >= level_ ? any_in : any_out) = true;
    if (!any_in || !any_out) return;
    for (const auto& axes : kAxisOrders) {
      const int c1 = 1 << axes[0], c2 = c1 | (1 << axes[1]);
      const int corners[4] = {0, c1, c2, 7};
      tetrahedron(corners, node, value);
    }
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  void tetrahedron(const int* corners, const std::size_t* node, const double* value) {
    int in[4], out[4], n_in = 0, n_out = 0;
    for (int t = 0; t < 4; ++t) {
      const int c = corners[t];
      (value[c] >= level_ ? in[n_in++] : out[n_out++]) = c;
    }
    if (n_in == 0 || n_out == 0) return;
    auto v = [&](int a, int b) { return vertex(node[a], node[b], value[a], value[b]); };
    if (n_in == 1) {
      emit({v(in[0], out[0]), v(in[0], out[1]), v(in[0], out[2])}, node, in, n_in, out, n_out);
    } else if (n_in == 3) {
      emit({v(out[0], in[0]), v(out[0], in[1]), v(out[0], in[2])}, node, in, n_in, out, n_out);
    } else {
      // The section is the quadrilateral of the four crossing edges, in cycle.
      const std::uint32_t q[4] = {v(in[0], out[0]), v(in[0], out[1]), v(in[1], out[1]),
                                  v(in[1], out[0])};
      emit({q[0], q[1], q[2]}, node, in, n_in, out, n_out);
      emit({q[0], q[2], q[3]}, node, in, n_in, out, n_out);
    }
  }

  // The vertex on the grid edge between nodes a and b, shared by every
  // tetrahedron that has that edge.
  std::uint32_t vertex(std::size_t a, std::size_t b, double fa, double fb) {
    if (a > b) {
      std::swap(a, b);
      std::swap(fa, fb);
    }
    double t = (level_ - fa) / (fb - fa);  // fa != fb: one is in, one out
    // A node exactly at the level is the vertex of every edge through it: one
    // vertex (keyed by the node alone), so the mesh stays closed; triangles
    // that collapse on it are dropped in emit().
    std::uint64_t key = static_cast<std::uint64_t>(a) * f_.values.size() + b;
    if (fa == level_) key = static_cast<std::uint64_t>(a) * f_.values.size() + a, t = 0;
    if (fb == level_) key = static_cast<std::uint64_t>(b) * f_.values.size() + b, t = 1;
    const auto found = edge_vertex_.find(key);
    if (found != edge_vertex_.end()) return found->second;
    const Point3 pa = node_position(a), pb = node_position(b);
    Point3 p;
    for (int d = 0; d < 3; ++d) p[d] = pa[d] + t * (pb[d] - pa[d]);
    const auto id = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.push_back(p);
    edge_vertex_.emplace(key, id);
    return id;
  }

  Point3 node_position(std::size_t n) const {
    const std::size_t i = n % f_.nx, j = (n / f_.nx) % f_.ny, k = n / (static_cast<std::size_t>(f_.nx) * f_.ny);
    return f_.node(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  }

  // Adds the triangle, turned so that its normal points from the inside
  // corners of the tetrahedron to the outside ones.
  void emit(std::array<std::uint32_t, 3> t, const std::size_t* node, const int* in, int n_in,
            const int* out, int n_out) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return;  // collapsed on a node
    const Point3& a = mesh_.vertices[t[0]];
    const Point3& b = mesh_.vertices[t[1]];
    const Point3& c = mesh_.vertices[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    Point3 cin{}, cout{};
    for (int s = 0; s < n_in; ++s) {
      const Point3 p = node_position(node[in[s]]);
      for (int d = 0; d < 3; ++d) cin[d] += p[d] / n_in;
    }
    for (int s = 0; s < n_out; ++s) {
      const Point3 p = node_position(node[out[s]]);
      for (int d = 0; d < 3; ++d) cout[d] += p[d] / n_out;
    }
    const double along = n[0] * (cout[0] - cin[0]) + n[1] * (cout[1] - cin[1]) + n[2] * (cout[2] - cin[2]);
    if (along < 0) std::swap(t[1], t[2]);
    mesh_.triangles.push_back(t);
  }

  const NodeField3& f_;
  double level_;
  TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex_;
};

}  // namespace

TriangleMesh marching_tetrahedra(const NodeField3& field, double level) {
  MeshBuilder builder(field, level);
  for (int k = 0; k + 1 < field.nz; ++k)
    for (int j = 0; j + 1 < field.ny; ++j)
      for (int i = 0; i + 1 < field.nx; ++i) builder.cube(i, j, k);
  return builder.take();
}

post::PolyData to_polydata(const TriangleMesh& mesh) {
  post::PolyData poly;
  poly.points = mesh.vertices;
  poly.polys.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) poly.polys.push_back({t[0], t[1], t[2]});
  return poly;
}

}  // namespace damsph
