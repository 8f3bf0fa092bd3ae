// What a parallel run sends rank 0 for its in-run gauges (solver/gauge_reach):
// the fluid within each gauge's reach, in the sample's order, gives every
// gauge's row to the bit, against the whole run (brute force: the same
// gauge on every particle), for each gauge type, in 2D, in 3D and in a
// symmetric half run; and it is a small part of the run.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "post/fluid_probe.hpp"
#include "post/run_gauges.hpp"
#include "solver/gauge_reach.hpp"

namespace damsph {
namespace {

// A disordered sheet of water over a plain and a deeper pool, 2 m x 1 m
// (3D) or 2 m (2D).
FluidSample random_water(int dimension, bool mirror, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  FluidSample s;
  s.dimension = dimension;
  s.dp = 0.01;
  s.h = 1.5 * s.dp;
  s.kernel = KernelType::WendlandC2;
  s.mass = 1000 * std::pow(s.dp, dimension);
  s.mirror_y0 = mirror;
  const int n = dimension == 2 ? 6000 : 40000;
  for (int k = 0; k < n; ++k) {
    const double x = 2 * u(rng);
    const double y = dimension == 2 ? 0.3 : (mirror ? 0.5 * u(rng) : u(rng));
    const double depth = x < 0.6 ? 0.3 : 0.03;
    s.position.push_back({x, y, depth * u(rng)});
    s.velocity.push_back({u(rng), u(rng) - 0.5, 0.1 * u(rng)});
    s.density.push_back(1000 + 5 * u(rng));
    s.pressure.push_back(0);
    s.id.push_back(static_cast<std::uint32_t>(k));
  }
  return s;
}

std::vector<GaugeSpec> gauges_over(int dimension, bool mirror) {
  std::vector<GaugeSpec> gauges;
  const double y = dimension == 2 ? 0.3 : (mirror ? 0.004 : 0.42);  // on or near the plane
  for (double x : {0.3, 0.61, 1.4}) {
    GaugeSpec v;
    v.type = GaugeSpec::Type::Velocity, v.point = Point3{x, y, 0.012};
    GaugeSpec swl;
    swl.type = GaugeSpec::Type::Swl, swl.point = Point3{x, y, 0.0}, swl.point2 = Point3{x + 0.05, y, 0.5};
    swl.point_dp = 0.005, swl.mass_limit = 0.5 * std::pow(0.01, dimension) * 1000;
    GaugeSpec maxz;
    maxz.type = GaugeSpec::Type::MaxZ, maxz.point = Point3{x, y, 0.0}, maxz.height = 0.4, maxz.dist_limit = 0.02;
    gauges.insert(gauges.end(), {v, swl, maxz});
  }
  return gauges;
}

void expect_same_rows(int dimension, bool mirror) {
  const FluidSample whole = random_water(dimension, mirror, 5 + dimension + mirror);
  const FluidProbe whole_probe(whole);
  for (const GaugeSpec& gauge : gauges_over(dimension, mirror)) {
    SCOPED_TRACE(static_cast<int>(gauge.type));
    const GaugeBox box = gauge_reach(gauge, whole.h);
    FluidSample part = whole;
    part.position.clear(), part.velocity.clear(), part.density.clear(), part.pressure.clear(), part.id.clear();
    for (std::size_t k = 0; k < whole.size(); ++k) {
      if (!in_gauge_reach(box, whole.position[k], dimension == 2, mirror)) continue;
      part.position.push_back(whole.position[k]);
      part.velocity.push_back(whole.velocity[k]);
      part.density.push_back(whole.density[k]);
      part.pressure.push_back(whole.pressure[k]);
      part.id.push_back(whole.id[k]);
    }
    EXPECT_LT(part.size(), whole.size() / 10) << "the reach is a small part of the run";
    const FluidProbe part_probe(part);
    const std::vector<double> a = gauge_row(gauge, whole_probe), b = gauge_row(gauge, part_probe);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t c = 0; c < a.size(); ++c)
      EXPECT_EQ(std::memcmp(&a[c], &b[c], sizeof(double)), 0) << "column " << c << ": " << a[c] << " / " << b[c];
  }
}

TEST(GaugeReach, TheFluidWithinReachGivesTheWholeRunsRows2D) { expect_same_rows(2, false); }
TEST(GaugeReach, TheFluidWithinReachGivesTheWholeRunsRows3D) { expect_same_rows(3, false); }
TEST(GaugeReach, TheFluidWithinReachGivesTheWholeRunsRowsOnASymmetryPlane) { expect_same_rows(3, true); }

TEST(GaugeReach, AGaugeWithNoWaterInReachReadsAsOverNone) {
  FluidSample none = random_water(3, false, 1);
  none.position.clear(), none.velocity.clear(), none.density.clear(), none.pressure.clear(), none.id.clear();
  const FluidProbe probe(none);
  for (const GaugeSpec& gauge : gauges_over(3, false)) {
    const std::vector<double> row = gauge_row(gauge, probe);
    for (double v : row) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace damsph
