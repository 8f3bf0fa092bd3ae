// Shared by the tests of src/post/: synthetic snapshots with known answers.
#pragma once

#include <cmath>
#include <string>

#include "io/run_directory.hpp"
#include "io/snapshot.hpp"
#include "post/column_fields.hpp"
#include "post/snapshot_series.hpp"

namespace damsph::testing {

/// A layer of `layers` fluid particles per column on a square lattice of
/// spacing dp over [x0, x0 + nx dp) x [y0, y0 + ny dp), the lowest at
/// z = bed + dp/2, all with density rho and velocity u. Header: 3D, dp, h.
inline SnapshotData uniform_layer(double dp, double h, double x0, double y0, int nx, int ny,
                                  int layers, double bed, double rho, const Point3& u) {
  SnapshotData s;
  s.header.dp = dp;
  s.header.h = h;
  s.header.dimension = 3;
  s.header.case_name = "uniform-layer";
  std::uint32_t id = 0;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        s.position.push_back({x0 + (i + 0.5) * dp, y0 + (j + 0.5) * dp, bed + (k + 0.5) * dp});
        s.velocity.push_back(u);
        s.density.push_back(rho);
        s.pressure.push_back(0);
        s.id.push_back(id++);
        s.mk.push_back(1);
        s.kind.push_back(ParticleKind::Fluid);
      }
  return s;
}

/// The constants of a 3D run of spacing dp and smoothing length h (rho0 1000).
inline RunConstants column_constants(double dp, double h) {
  RunConstants c;
  c.dimension = 3;
  c.dp = dp;
  c.h = h;
  c.rho0 = 1000;
  return c;
}

/// Column fields on g of the given depths and speeds (the velocity along x).
inline ColumnFields fields_of(const GridSpec& g, const std::vector<double>& depth,
                              const std::vector<double>& speed) {
  ColumnFields f{Raster(g), Raster(g), Raster(g), Raster(g), Raster(g)};
  f.depth.values = depth;
  f.speed.values = speed;
  f.velocity_x.values = speed;
  for (std::size_t k = 0; k < depth.size(); ++k) f.unit_discharge.values[k] = depth[k] * speed[k];
  return f;
}

/// Appends a fixed boundary particle at p.
inline void add_boundary(SnapshotData& s, const Point3& p) {
  s.position.push_back(p);
  s.velocity.push_back({0, 0, 0});
  s.density.push_back(1000);
  s.pressure.push_back(0);
  s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
  s.mk.push_back(0);
  s.kind.push_back(ParticleKind::FixedBound);
}

/// A GenCase-like wall one particle thick in the plane x = xw: nodes dp
/// apart in y on [y0, y1] and in z, `layers` layers from z = -dp/2 up,
/// leaving out the opening |y| < gap/2 (a breach) if gap > 0. And the floor
/// under everything: one layer at z = -dp/2 on [x0, x1] x [y0, y1].
inline void add_wall_and_floor(SnapshotData& s, double dp, double xw, double y0, double y1, int layers,
                               double gap, double x0, double x1) {
  const int ny = static_cast<int>(std::lround((y1 - y0) / dp));
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j <= ny; ++j) {
      const double y = y0 + j * dp;
      if (gap > 0 && std::abs(y) < gap / 2) continue;
      add_boundary(s, {xw, y, (k - 0.5) * dp});
    }
  const int nx = static_cast<int>(std::lround((x1 - x0) / dp));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) add_boundary(s, {x0 + i * dp, y0 + j * dp, -0.5 * dp});
}

/// Writes `snapshot` as snapshot `index` of the run folder `dir` at `time`,
/// with the parameters post-processing reads (rho0, Kernel).
inline void write_run_snapshot(const RunDirectory& dir, int index, double time,
                               SnapshotData snapshot, double rho0 = 1000) {
  snapshot.header.time = time;
  snapshot.header.step = index * 10;
  write_snapshot(dir.snapshot(index), snapshot,
                 {{"rho0", std::to_string(rho0)}, {"Kernel", "2 (Wendland C2)"}}, {});
}

}  // namespace damsph::testing
