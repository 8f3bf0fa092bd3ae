#include "post/column_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "post/mirror_images.hpp"

namespace damsph {

double ColumnValue::speed() const { return std::hypot(velocity_x, velocity_y); }

ColumnSampler::ColumnSampler(const SnapshotData& snapshot, const RunConstants& run,
                             const ColumnOptions& options) {
  if (run.dimension != 3)
    throw std::invalid_argument("depth maps need a 3D run (this snapshot is 2D)");
  const double h2 = options.h2 > 0 ? options.h2 : run.h;
  kernel_ = WendlandC2<2>::make(h2);
  const double support = 2 * h2;
  support2_ = support * support;

  // A symmetric half run counts its mirror image too: maps near and across
  // the plane y = 0 are the full run's.
  const SnapshotData full = run.mirror_y0 ? with_mirror_images(snapshot) : SnapshotData{};
  const SnapshotData& particles = run.mirror_y0 ? full : snapshot;
  // The fluid particles that count, projected on the plane.
  std::vector<Vec<2>> xy;
  std::vector<std::size_t> source;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    const double z = particles.position[i][2];
    if (z < options.z_min || z > options.z_max) continue;
    const double x = particles.position[i][0], y = particles.position[i][1];
    if (x < options.x_min || x > options.x_max || y < options.y_min || y > options.y_max) continue;
    xy.push_back(Vec<2>{{x, y}});
    source.push_back(i);
  }
  if (xy.empty()) return;

  Vec<2> lo = xy[0], hi = xy[0];
  for (const Vec<2>& p : xy)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  shape_ = make_grid_shape<2>(lo, hi, support);
  std::vector<std::uint32_t> order, scratch;
  sort_into_cells(xy.data(), xy.size(), shape_, cells_, order, scratch);
  xy_.resize(xy.size());
  volume_.resize(xy.size());
  ux_.resize(xy.size());
  uy_.resize(xy.size());
  const double mass = run.particle_mass();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = source[order[k]];
    xy_[k] = xy[order[k]];
    volume_[k] = mass / particles.density[i];
    ux_[k] = particles.velocity[i][0];
    uy_[k] = particles.velocity[i][1];
  }
}

ColumnValue ColumnSampler::at(double x, double y) const {
  ColumnValue v;
  if (xy_.empty()) return v;
  const Vec<2> p{{x, y}};
  // Cells of the search grid clamp to its edge: a point far outside the
  // water still visits the nearest cells, and the distance test drops them.
  double d = 0, qx = 0, qy = 0;
  for_each_candidate<2>(shape_, cells_.begin.data(), p, [&](std::uint32_t j) {
    const double dx = x - xy_[j][0], dy = y - xy_[j][1];
    const double r2 = dx * dx + dy * dy;
    if (r2 >= support2_) return;
    const double w = volume_[j] * kernel_.value(std::sqrt(r2));
    d += w;
    qx += w * ux_[j];
    qy += w * uy_[j];
  });
  v.depth = d;
  if (d > 0) {
    v.velocity_x = qx / d;
    v.velocity_y = qy / d;
  }
  return v;
}

ColumnFields column_fields(const SnapshotData& snapshot, const RunConstants& run,
                           const GridSpec& grid, const ColumnOptions& options) {
  return column_fields(ColumnSampler(snapshot, run, options), grid);
}

ColumnFields column_fields(const ColumnSampler& sampler, const GridSpec& grid) {
  ColumnFields f{Raster(grid), Raster(grid), Raster(grid), Raster(grid), Raster(grid)};
  if (sampler.empty()) return f;
#pragma omp parallel for schedule(dynamic, 4)
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const ColumnValue v = sampler.at(grid.centre_x(ix), grid.centre_y(iy));
      f.depth.at(ix, iy) = v.depth;
      f.velocity_x.at(ix, iy) = v.velocity_x;
      f.velocity_y.at(ix, iy) = v.velocity_y;
      f.speed.at(ix, iy) = v.speed();
      f.unit_discharge.at(ix, iy) = v.speed() * v.depth;
    }
  }
  return f;
}

}  // namespace damsph
