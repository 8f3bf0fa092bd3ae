// The 3D validation case of `damsph validate` (validation/cases/spheric-test2.xml,
// SPHERIC Test 2): its particles, walls, normals and water-height gauges at
// the suite's dp, without running it (the run is `damsph validate --all`).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "post/fluid_probe.hpp"
#include "post/water_level.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

using testing_support::load_case;
using testing_support::source_path;

TEST(ValidationSpheric, CaseHasThreeLayerWallsNormalsAndGauges) {
  const auto c = load_case(source_path("validation/cases/spheric-test2.xml"));
  const double dp = c.settings.dp;
  ASSERT_NEAR(dp, 0.04, 1e-12);
  std::map<int, int> count;
  double x_min = 1e9, x_max = -1e9, z_max = -1e9;
  int zero_normals = 0;
  for (std::size_t i = 0; i < c.initial.size(); ++i) {
    ++count[c.initial.mk[i]];
    const Point3& p = c.initial.position[i];
    if (c.initial.kind[i] == ParticleKind::Fluid) {
      x_min = std::min(x_min, p[0]);
      x_max = std::max(x_max, p[0]);
      z_max = std::max(z_max, p[2]);
    } else {
      const Point3& n = c.initial.normal[i];
      zero_normals += n[0] == 0 && n[1] == 0 && n[2] == 0;
    }
  }
  // Fluid 31 x 25 x 14 nodes (x 2.00 .. 3.24 m, 0.56 m deep); the tank's
  // walls 3 layers round 81 x 25 x 25 nodes; the box 4 x 10 x 4.
  EXPECT_EQ(count[1], 31 * 25 * 14);
  EXPECT_EQ(count[11], 87 * 31 * 31 - 81 * 25 * 25);
  EXPECT_EQ(count[12], 4 * 10 * 4);
  EXPECT_NEAR(x_min, 2.0 + dp / 2, 1e-9);
  EXPECT_NEAR(x_max, 3.24 - dp / 2, 1e-9);
  EXPECT_NEAR(z_max, 0.56 - dp / 2, 1e-9);
  EXPECT_EQ(zero_normals, 0);  // the third layer, 2.5 dp from the surface, is within 2h = 3.46 dp

  // The four swl gauges, read on the initial particles: the reservoir's
  // gauge (H4) sees the depth, the others are dry (height 0).
  ASSERT_EQ(c.settings.gauges.size(), 4u);
  FluidSample sample;
  sample.dimension = 3;
  sample.dp = dp;
  sample.h = c.settings.h;
  sample.kernel = KernelType::WendlandC2;
  sample.mass = c.settings.rho0 * dp * dp * dp;
  for (std::size_t i = 0; i < c.initial.size(); ++i) {
    if (c.initial.kind[i] != ParticleKind::Fluid) continue;
    sample.position.push_back(c.initial.position[i]);
    sample.velocity.push_back({0, 0, 0});
    sample.density.push_back(c.settings.rho0);
    sample.pressure.push_back(0);
    sample.id.push_back(static_cast<std::uint32_t>(i));
  }
  const FluidProbe probe(sample);
  std::map<std::string, double> height;
  for (const GaugeSpec& g : c.settings.gauges) {
    ASSERT_EQ(g.type, GaugeSpec::Type::Swl) << g.name;
    height[g.name] = water_surface(probe, {g.point, g.point2, g.point_dp, g.mass_limit})[2] - g.point[2];
  }
  EXPECT_EQ(height["H1"], 0);
  EXPECT_EQ(height["H2"], 0);
  EXPECT_EQ(height["H3"], 0);
  EXPECT_NEAR(height["H4"], 0.56, 0.5 * dp);
}

}  // namespace
}  // namespace damsph
