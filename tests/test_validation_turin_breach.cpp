// The Turin breach drawn for mDBC (validation/cases/turin-breach.xml, the
// convergence study of scripts/turin-breach-convergence.sh): at the study's
// coarsest dp, without running it, the particles give the physical 3 cm
// slot with its 45-degree bevel, every wall particle the water can reach has
// a ghost node on the water's side, and the case asks for the flood walls.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "validation_support.hpp"

namespace damsph {
namespace {

using testing_support::load_case;
using testing_support::source_path;

constexpr double kDp = 0.015;  // the study's coarsest: the half-breach is one dp

TEST(ValidationTurinBreach, SlotBevelWaterAndFloodWalls) {
  const auto c = load_case(source_path("validation/cases/turin-breach.xml"), kDp);
  const InitialParticles& p = c.initial;
  const double dp = c.settings.dp, h = c.settings.h;
  ASSERT_NEAR(dp, kDp, 1e-15);
  const double b = 0.015, t = 4 * dp;  // half-breach, breach plate (x = 0 .. t)
  const double tol = 1e-9;  // lattice nodes are sums of dp multiples: exact to rounding, far below dp

  // Per column of the plate (x = (i + 1/2) dp), the slot's widest water and
  // the plate's lowest particle in y, at one height.
  std::map<int, double> water_top, plate_bottom;
  double water_z_max = -1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point3& x = p.position[k];
    if (p.kind[k] == ParticleKind::Fluid) water_z_max = std::max(water_z_max, x[2]);
    if (std::fabs(x[2] - 10.5 * dp) > tol || x[0] < 0 || x[0] > t) continue;
    const int column = static_cast<int>(std::floor(x[0] / dp));
    if (p.kind[k] == ParticleKind::Fluid) {
      water_top[column] = std::max(water_top.count(column) ? water_top[column] : -1.0, x[1]);
    } else if (p.mk[k] == 11) {
      plate_bottom[column] = std::min(plate_bottom.count(column) ? plate_bottom[column] : 1e9, x[1]);
    }
  }
  // The upstream column: the opening is the physical half-width b (the
  // surface dp/2 beyond the water's and the plate's particles), 3 cm with
  // the mirror image; downstream it widens by dp per dp (45 degrees).
  ASSERT_EQ(plate_bottom.size(), 4u);
  EXPECT_NEAR(water_top[0] + dp / 2, b, tol);
  EXPECT_NEAR(plate_bottom[0] - dp / 2, b, tol);
  for (int i = 1; i < 4; ++i) {
    const double x = (i + 0.5) * dp;
    EXPECT_NEAR(plate_bottom[i], b + x, tol) << "column " << i;  // y - x = b: dp/(2 sqrt 2) from the bevel
    EXPECT_NEAR(water_top[i], b + x - dp, tol) << "column " << i;
  }
  // The water's depth: round(0.40 / dp) dp = 0.405 m at this dp.
  EXPECT_NEAR(water_z_max + dp / 2, std::round(0.40 / dp) * dp, tol);

  // Every wall particle within the kernel support 2h of the water has a
  // normal, and the wall's first layer (a water particle dp away) has its
  // ghost node (particle + normal) in the water: a water particle within dp
  // of it (the ghost lies dp/2 or more beyond the surface). Deeper layers'
  // ghosts may fall in another wall (the floor under the gate, in the gate;
  // the side wall where the false floor meets it), and the false floor's
  // deep shell may have none. A grid of cells of 2h.
  const double cell = 2 * h;
  using Key = std::array<long, 3>;
  const auto key = [&](const Point3& x) {
    return Key{static_cast<long>(std::floor(x[0] / cell)), static_cast<long>(std::floor(x[1] / cell)),
               static_cast<long>(std::floor(x[2] / cell))};
  };
  std::map<Key, std::vector<std::size_t>> fluid;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.kind[k] == ParticleKind::Fluid) fluid[key(p.position[k])].push_back(k);
  const auto nearest = [&](const std::map<Key, std::vector<std::size_t>>& grid, const Point3& x) {
    double best = 1e9;
    const Key k0 = key(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(Key{k0[0] + dx, k0[1] + dy, k0[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second) {
            const Point3& y = p.position[j];
            best = std::min(best, std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                            (x[2] - y[2]) * (x[2] - y[2])));
          }
        }
    return best;
  };
  int wetted = 0, wetted_without_normal = 0, first_layer = 0, dry_ghosts = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] == ParticleKind::Fluid) continue;
    const Point3& x = p.position[k];
    const double to_water = nearest(fluid, x);
    if (to_water >= 2 * h) continue;
    ++wetted;
    const Point3& n = p.normal[k];
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
      ++wetted_without_normal;
      continue;
    }
    if (to_water > dp * (1 + 1e-6)) continue;
    ++first_layer;
    // (a ghost beyond the symmetry plane y = 0 is in the mirror image's
    // water: its image is looked up)
    const Point3 ghost{x[0] + n[0], std::fabs(x[1] + n[1]), x[2] + n[2]};
    if (nearest(fluid, ghost) > dp * (1 + 1e-6)) ++dry_ghosts;
  }
  EXPECT_GT(first_layer, 5000);
  EXPECT_EQ(wetted_without_normal, 0) << "of " << wetted;
  EXPECT_EQ(dry_ghosts, 0) << "of " << first_layer;

  // The gate (moving, mk 12) lifts 0.42 m in 0.095 s; the flood walls.
  ASSERT_EQ(c.settings.motions.size(), 1u);
  EXPECT_TRUE(c.settings.symmetry);
  EXPECT_EQ(c.settings.boundary, 2);
  EXPECT_EQ(c.settings.slip_mode, 1);
  EXPECT_EQ(c.settings.visco_bound_factor, 0);
  EXPECT_NEAR(c.settings.bed_manning, 0.0093, 1e-15);
}

}  // namespace
}  // namespace damsph
