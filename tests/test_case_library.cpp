// The vegetated cases of the library (cases/turin-rods-*.xml) and the
// symmetric half of the flat case (cases/turin-flat-half.xml), built at dp
// 0.03 m: the number of rods and of their particles, and the half's
// particles, worked out by hand from the cases' parameters; the reduced
// reservoir (cases/turin-flat-reduced.xml) against its design. The
// benchmark dam break's copies (`damsph bench --copies`): the same particles
// and pairs in every copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>
#include <cstddef>
#include <string>

#include "app/standard_cases.hpp"
#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "neighbors/pair_count.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

std::size_t count_mk(const InitialParticles& p, int mk) {
  std::size_t n = 0;
  for (const auto m : p.mk) n += m == mk;
  return n;
}

InitialParticles build_at(const std::string& name, double dp) {
  return build_particles(read_case(testing_support::source_path("cases/" + name + ".xml"), dp));
}

TEST(CaseLibrary, RodArrays) {
  // Area [0.1, 1.6] x [-1, 1] m. At dp 0.03 (pointmin z = -0.1) a rod from
  // z = 0 to 0.05 covers nodes 3.33 -> 3 to 5: 3 nodes; rods at least
  // 0.05 m apart (> dp on some axis) fall on distinct lines of nodes.
  //  0 deg: (floor(1.5 / Mesh) + 1) x (floor(2 / Mesh) + 1) rods:
  //         10x10: 16 x 21 = 336; 5x5: 31 x 41 = 1271.
  //  45 deg: rows every Mesh/sqrt(2), rods every Mesh sqrt(2):
  //         10x10: 29 rows, 11 rods in even and 11 in odd rows: 15 x 11 + 14 x 11 = 319;
  //         5x5: 57 rows, 22 (even) and 21 (odd): 29 x 22 + 28 x 21 = 1226.
  const struct {
    const char* name;
    std::size_t rods;
  } cases[] = {{"turin-rods-10x10-0", 336}, {"turin-rods-10x10-45", 319},
               {"turin-rods-5x5-0", 1271}, {"turin-rods-5x5-45", 1226}};
  const InitialParticles flat = build_at("turin-flat", 0.03);
  for (const auto& c : cases) {
    const InitialParticles p = build_at(c.name, 0.03);
    EXPECT_EQ(count_mk(p, 14), 3 * c.rods) << c.name;  // mkbound 3
    // The plain's nodes lie at z = -0.01 (node 3): each rod's foot replaces
    // one of them, its 2 other nodes are new; the rest is turin-flat.
    EXPECT_EQ(p.size(), flat.size() + 2 * c.rods) << c.name;
    EXPECT_EQ(count_mk(p, 1), count_mk(flat, 1)) << c.name;
  }
}

TEST(CaseLibrary, FlatHalf) {
  // dp 0.03, pointmin y = dp/2 = 0.015: y nodes at 0.015 + 0.03 j.
  // Fluid: x 49 nodes and z 14 as in the full case (51 x 51 x 15 less the
  // walls' layer: 49 x 49 x 14 = 33,614); y from node 0 to round(0.735 / 0.03)
  // = 25, less the back wall: 25 rows -> 49 x 25 x 14 = 17,150.
  const InitialParticles half = build_at("turin-flat-half", 0.03);
  EXPECT_EQ(count_mk(half, 1), 17150u);
  EXPECT_EQ(count_mk(build_at("turin-flat", 0.03), 1), 33614u);
  double lowest_y = 1;
  for (const Point3& x : half.position) lowest_y = std::min(lowest_y, x[1]);
  EXPECT_NEAR(lowest_y, 0.015, 1e-12);  // 1e-12: lattice arithmetic on numbers of order 1
  // The gate's half: y from 0 to 0.015 - dp/2 = 0: node row 0 only, z 0..0.42:
  // nodes 3 to round(0.52 / 0.03) = 17: 14 particles (as the dp-0.03 build prints).
  EXPECT_EQ(count_mk(half, 12), 14u);
}

// The reduced reservoir (cases/turin-flat-reduced.xml) at dp 0.02 against
// its design, written out here independently of the XML: the false floor
// f(x, y) = min(Zf, max(0, s (-x - PitX), s (y - PitY))), s = Zf / Run, Zf =
// 0.4 - Layer, Layer = max(0.10, 4 dp), as a shell of boundary mk 14 between
// f - Shell and f (Shell = 3 dp), hollow beneath; fluid only above it; the
// free surface over the whole reservoir.
TEST(CaseLibrary, ReducedReservoir) {
  const double dp = 0.02, pit_x = 0.40, pit_y = 0.35, run = 0.35;
  const double layer = std::max(0.10, 4 * dp), zf = 0.40 - layer, shell = 3 * dp, slope = zf / run;
  auto floor_at = [&](double x, double y) {
    return std::min(zf, std::max({0.0, slope * (-x - pit_x), slope * (y - pit_y)}));
  };
  const InitialParticles half = build_at("turin-flat-half", dp);
  const InitialParticles reduced = build_at("turin-flat-reduced", dp);
  const double tol = 0.5 * dp + 1e-9;  // a shape's bound lies on a node within dp/2
  std::size_t shell_particles = 0, top_fluid = 0, top_half = 0;
  for (std::size_t i = 0; i < reduced.size(); ++i) {
    const Point3& x = reduced.position[i];
    const bool inside = x[0] > -1.5 + tol && x[0] < -tol && x[1] < 0.75 - tol;  // away from the walls
    if (reduced.mk[i] == 1) {
      EXPECT_GT(x[2], floor_at(x[0], x[1]) - tol) << x[0] << " " << x[1] << " " << x[2];
      top_fluid += x[2] > 0.4 - dp;
    } else if (reduced.mk[i] == 14) {
      ++shell_particles;
      if (!inside) continue;
      const double f = floor_at(x[0], x[1]);
      EXPECT_LT(x[2], f + tol) << x[0] << " " << x[1] << " " << x[2];
      // Within Shell below the floor (measured vertically), plus the node
      // rounding of both the floor and the hollow's top.
      EXPECT_GT(x[2], f - shell - 2 * tol) << x[0] << " " << x[1] << " " << x[2];
    }
  }
  for (std::size_t i = 0; i < half.size(); ++i) top_half += half.mk[i] == 1 && half.position[i][2] > 0.4 - dp;
  EXPECT_EQ(top_fluid, top_half);  // the free surface keeps the whole reservoir's area
  EXPECT_LT(count_mk(reduced, 1), count_mk(half, 1) / 2);  // at dp 0.02: 25,646 of 54,760
  // A shell, not a solid: about 3 nodes per column of the 0.96 m2 under the
  // slopes and the platform (2,400 columns at dp 0.02), not the ~30,000 of
  // a solid fill.
  EXPECT_GT(shell_particles, 2 * 2400u);
  EXPECT_LT(shell_particles, 4 * 2400u);
}

/// `damsph bench --copies NXxNY`: every copy of the tank on the lattice as
/// the first (pitches in whole multiples of dp), so 3 x 2 copies hold six
/// times the particles of one, copy by copy the same positions moved by the
/// pitch (to round-off) and the same kinds, at a dp that divides the pitch
/// and at ones that do not. Their pairs agree to within the lattice pairs at
/// exactly r = 2h: at h = sqrt(3) dp the offsets (+-2, +-2, +-2) dp lie on
/// the support (8 of a bulk particle's ~174 neighbours), and whether
/// 0 < r < 2h holds for them is decided by the round-off of each copy's
/// coordinates (they weigh nothing: the kernel vanishes at 2h). Up to 4.6 %
/// of the pairs could flip; measured -0.45, -0.03 and +0.66 % at the three
/// dp, so 1 % bounds it (the particles themselves are compared exactly).
TEST(CaseLibrary, BenchmarkCopiesHoldTheSameParticlesEach) {
  for (const double dp : {0.03, 0.0137, 0.0085}) {  // 0.03: a gap of 8 dp (0.24 m)
    SCOPED_TRACE(dp);
    const auto built = [&](int nx, int ny) {
      CaseSpec spec = read_case_text(benchmark_case_xml("verlet-cubic", nx, ny, dp), "bench.xml", dp);
      InitialParticles p = build_particles(spec);
      const SolverSettings settings = resolve_settings(spec, p);
      return std::make_pair(std::move(p), settings.h);
    };
    const auto [one, h] = built(1, 1);
    const auto [many, h_many] = built(3, 2);
    ASSERT_EQ(h, h_many);
    ASSERT_GT(one.size(), 1000u);
    ASSERT_EQ(many.size(), 6 * one.size());
    // Each particle of the copies moved back into the first copy, sorted,
    // against the first copy's particles sorted: the same points and kinds.
    const double gap = std::max(0.2, 8 * dp);  // benchmark_case_xml's
    const double px = std::ceil((1.6 + gap) / dp - 1e-9) * dp, py = std::ceil((0.67 + gap) / dp - 1e-9) * dp;
    using Key = std::tuple<long long, long long, long long, int>;
    const auto key = [&](const Point3& x, ParticleKind k, double ox, double oy) {
      // 1e-7 m cells: round-off (1e-15 m) never straddles one, a lattice step does.
      return Key{std::llround((x[0] - ox) * 1e7), std::llround((x[1] - oy) * 1e7), std::llround(x[2] * 1e7),
                 static_cast<int>(k)};
    };
    std::vector<Key> first;
    for (std::size_t k = 0; k < one.size(); ++k) first.push_back(key(one.position[k], one.kind[k], 0, 0));
    std::sort(first.begin(), first.end());
    std::vector<std::vector<Key>> copies(6);
    for (std::size_t k = 0; k < many.size(); ++k) {
      const int i = static_cast<int>(std::floor((many.position[k][0] + 0.1) / px));
      const int j = static_cast<int>(std::floor((many.position[k][1] + 0.1) / py));
      ASSERT_TRUE(i >= 0 && i < 3 && j >= 0 && j < 2) << "particle " << k << " outside the copies";
      copies[std::size_t(3 * j + i)].push_back(key(many.position[k], many.kind[k], i * px, j * py));
    }
    for (auto& c : copies) {
      std::sort(c.begin(), c.end());
      ASSERT_EQ(c, first);
    }
    const PairCount pairs_one = count_pairs(one.position, one.kind, 2 * h, false);
    const PairCount pairs_many = count_pairs(many.position, many.kind, 2 * h, false);
    EXPECT_EQ(pairs_many.fluid, 6 * pairs_one.fluid);
    EXPECT_NEAR(double(pairs_many.total()) / (6.0 * double(pairs_one.total())), 1.0, 0.01);
  }
  EXPECT_THROW(benchmark_case_xml("verlet-cubic", 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace damsph
