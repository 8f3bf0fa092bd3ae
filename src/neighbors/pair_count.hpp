// The pairs a force evaluation sums, counted from the particles' positions
// and kinds: the work of the pair loop, so that its time can be quoted per
// pair as well as per particle (a case's share of fluid particles, and of
// particles near a wall or the free surface, changes with the resolution,
// and with it the pairs per particle).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "physics/particle_kind.hpp"

namespace damsph {

struct PairCount {
  std::int64_t particles = 0;
  std::int64_t fluid = 0;           // fluid particles
  std::int64_t fluid_pairs = 0;     // (fluid a, any b) with 0 < r_ab < support: a fluid particle's sum
  std::int64_t boundary_pairs = 0;  // (boundary a, fluid b) with 0 < r_ab < support: a wall's sum
  bool counted = false;             // false: the points were too sparse for a grid (see count_pairs)
  std::int64_t total() const { return fluid_pairs + boundary_pairs; }
};

/// The pairs of the force loops over the points (3D coordinates; a 2D case's
/// share one y) with kinds: every ordered pair (a, b), a != b, closer than
/// support, that the loops evaluate: a fluid a with any b, a boundary a with
/// a fluid b (DBC: a wall particle sums its fluid neighbours only). With
/// mirror_y0 (a symmetry plane at y = 0) the mirror images (x, -y, z) of the
/// particles count as neighbours too, as the loops' mirror pass sums them.
/// A cell grid of side support / 2, or support where that would hold more
/// cells than points; where even that would hold more than 8 cells per
/// point (points strewn over a large box), nothing is counted (counted
/// false) rather than a grid allocated that would outweigh the particles.
/// OpenMP over the particles.
inline PairCount count_pairs(const std::vector<Point3>& point, const std::vector<ParticleKind>& kind,
                             double support, bool mirror_y0) {
  PairCount count;
  const std::size_t n = point.size();
  count.particles = static_cast<std::int64_t>(n);
  count.fluid = std::count(kind.begin(), kind.end(), ParticleKind::Fluid);
  if (n == 0) return count;
  Vec<3> lo, hi;
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = point[0][a];
  for (const Point3& p : point)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  // The images' side of the plane inside the grid too.
  if (mirror_y0) lo[1] = std::min(lo[1], -hi[1]);
  const auto vec = [](const Point3& p) { return Vec<3>{{p[0], p[1], p[2]}}; };
  // Cells of half the support: 5^3 cells of (support/2)^3 hold fewer
  // candidates than 3^3 of support^3, at 8 times the cells.
  CellGridShape<3> shape = make_grid_shape<3>(lo, hi, support, 2);
  const auto points = static_cast<double>(n);
  if (static_cast<double>(shape.cell_count()) > points) shape = make_grid_shape<3>(lo, hi, support, 1);
  if (static_cast<double>(shape.cell_count()) > 8 * points) return count;
  count.counted = true;
  std::vector<Vec<3>> position(n);
  for (std::size_t i = 0; i < n; ++i) position[i] = vec(point[i]);
  CellGrid<3> grid;
  std::vector<std::uint32_t> order, cell;
  sort_into_cells<3>(position.data(), n, shape, grid, order, cell);
  std::vector<std::uint8_t> fluid(n);
  std::vector<Vec<3>> sorted(n);
  for (std::size_t k = 0; k < n; ++k) {
    sorted[k] = position[order[k]];
    fluid[k] = kind[order[k]] == ParticleKind::Fluid;
  }
  position = {};
  const double support2 = support * support;
  const std::int64_t count_n = static_cast<std::int64_t>(n);
  std::int64_t fluid_pairs = 0, boundary_pairs = 0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : fluid_pairs, boundary_pairs)
  for (std::int64_t i = 0; i < count_n; ++i) {
    const Vec<3> x = sorted[i];
    const bool a_fluid = fluid[i] != 0;
    std::int64_t pairs = 0;
    const auto around = [&](const Vec<3>& centre, double sign) {
      for_each_candidate<3>(shape, grid.begin.data(), centre, [&](std::uint32_t j) {
        if (!a_fluid && !fluid[j]) return;
        const double d0 = x[0] - sorted[j][0], d1 = x[1] - sign * sorted[j][1],
                     d2 = x[2] - sorted[j][2];
        const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
        if (r2 < support2 && r2 != 0) ++pairs;
      });
    };
    around(x, 1);
    // The images of the particles within the support of the plane.
    if (mirror_y0 && x[1] < support) around(Vec<3>{{x[0], -x[1], x[2]}}, -1);
    (a_fluid ? fluid_pairs : boundary_pairs) += pairs;
  }
  count.fluid_pairs = fluid_pairs;
  count.boundary_pairs = boundary_pairs;
  return count;
}

}  // namespace damsph
