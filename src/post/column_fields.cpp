#include "post/column_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "post/mirror_images.hpp"

namespace damsph {

namespace {
// A particle that would keep less than this fraction of its disc is left
// unhidden rather than have its volume multiplied by more than 100.
constexpr double kMinVisible = 0.01;
}  // namespace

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
  std::vector<Point3> boundary;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) {
      if (options.walls_hide) boundary.push_back(particles.position[i]);
      continue;
    }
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

  // Walls: who may hide what from each particle. How much of its disc they
  // hide is measured where it is needed: on a grid's points for a map
  // (grid_weights), on the polar rule for points (point_weights).
  walls_ = WallOcclusion(boundary, run.dp, support);
  if (walls_.empty()) return;
  const std::size_t n = xy_.size();
  std::vector<std::vector<Vec<2>>> near(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k)
    walls_.blockers(particles.position[source[order[k]]], near[k]);
  blocker_begin_.assign(n + 1, 0);
  hides_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    blocker_begin_[k + 1] = blocker_begin_[k] + static_cast<std::uint32_t>(near[k].size());
    hides_[k] = !near[k].empty();
  }
  blockers_.reserve(blocker_begin_[n]);
  for (std::size_t k = 0; k < n; ++k) blockers_.insert(blockers_.end(), near[k].begin(), near[k].end());
}

void ColumnSampler::point_weights() const {
  std::call_once(point_once_, [this] {
    point_weight_ = volume_;
    point_hides_ = hides_;
    if (hides_.empty()) return;
    const double support = std::sqrt(support2_);
    std::size_t hidden = 0, unhidden = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : hidden, unhidden)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(xy_.size()); ++k) {
      if (!hides_[k]) continue;
      const std::uint32_t b = blocker_begin_[k], e = blocker_begin_[k + 1];
      const double f = walls_.visible_fraction(xy_[k], kernel_, support, blockers_.data() + b, e - b);
      if (f < kMinVisible) {  // inside a wall: hiding it would lose its water
        point_hides_[k] = 0;
        ++unhidden;
        continue;
      }
      point_weight_[k] = volume_[k] / f;
      hidden += f < 1;
    }
    partly_hidden_ = hidden;
    left_unhidden_ = unhidden;
  });
}

std::size_t ColumnSampler::partly_hidden() const {
  point_weights();
  return partly_hidden_;
}

std::size_t ColumnSampler::left_unhidden() const {
  point_weights();
  return left_unhidden_;
}

ColumnValue ColumnSampler::at(double x, double y) const {
  point_weights();
  return sample(x, y, point_weight_.data(), point_hides_.empty() ? nullptr : point_hides_.data());
}

ColumnValue ColumnSampler::sample(double x, double y, const double* weight, const char* hides) const {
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
    if (hides && hides[j]) {
      const std::uint32_t b = blocker_begin_[j], e = blocker_begin_[j + 1];
      if (walls_.blocked(xy_[j], p, blockers_.data() + b, e - b)) return;
    }
    const double w = weight[j] * kernel_.value(std::sqrt(r2));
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

void ColumnSampler::grid_weights(const GridSpec& grid, std::vector<double>& weight,
                                 std::vector<char>& hides) const {
  weight = volume_;
  hides = hides_;
  if (hides_.empty()) return;
  const double support = std::sqrt(support2_);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(xy_.size()); ++k) {
    if (!hides_[k]) continue;
    const std::uint32_t b = blocker_begin_[k], e = blocker_begin_[k + 1];
    const double f = walls_.grid_visible_fraction(xy_[k], kernel_, support, blockers_.data() + b, e - b, grid);
    if (f < kMinVisible) {  // the grid's points it reaches are (nearly) all hidden
      hides[k] = 0;
      continue;
    }
    weight[k] = volume_[k] / f;
  }
}

ColumnFields column_fields(const SnapshotData& snapshot, const RunConstants& run,
                           const GridSpec& grid, const ColumnOptions& options) {
  return column_fields(ColumnSampler(snapshot, run, options), grid);
}

ColumnFields column_fields(const ColumnSampler& sampler, const GridSpec& grid) {
  ColumnFields f{Raster(grid), Raster(grid), Raster(grid), Raster(grid), Raster(grid)};
  if (sampler.empty()) return f;
  // The hidden parts of the particles' discs are taken on the grid's own
  // points, so the grid's sum keeps each particle's volume as without walls.
  std::vector<double> weight;
  std::vector<char> hides;
  sampler.grid_weights(grid, weight, hides);
  const char* hide = hides.empty() ? nullptr : hides.data();
#pragma omp parallel for schedule(dynamic, 4)
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const ColumnValue v = sampler.sample(grid.centre_x(ix), grid.centre_y(iy), weight.data(), hide);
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
