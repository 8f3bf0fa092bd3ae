// The symmetry plane y = 0: a half case with mirrored neighbours equals the
// matching half of the full, symmetric case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "solver/simulation.hpp"

namespace damsph {
namespace {

/// A 3D dam break symmetric about y = 0: a water column 0.2 x 0.28 x 0.16 m
/// against the wall x = 0 of a tank 0.6 m long and 0.3 m wide. Lattice
/// y = +-(k + 1/2) dp, so no particle lies on the plane. With half = true only
/// y > 0 is built (and no wall at y = 0): the case a symmetric run uses.
InitialParticles symmetric_dam_break(double dp, bool half) {
  InitialParticles p;
  const int nx = 30, ny = 7, nz = 12;  // tank nodes: x 0..0.6, |y| up to 0.15, z 0..0.24
  for (int i = 0; i <= nx; ++i)
    for (int j = -ny - 1; j <= ny; ++j)
      for (int k = 0; k <= nz; ++k) {
        const double x = i * dp, y = (j + 0.5) * dp, z = k * dp;
        if (half && y < 0) continue;
        const bool wall = k == 0 || i == 0 || i == nx || j == -ny - 1 || j == ny;
        const bool water = !wall && x <= 0.2 + 1e-9 && z <= 0.16 + 1e-9;
        if (!wall && !water) continue;
        p.position.push_back({x, y, z});
        p.mk.push_back(wall ? 11 : 1);
        p.kind.push_back(wall ? ParticleKind::FixedBound : ParticleKind::Fluid);
      }
  return p;
}

SolverSettings settings_for(double dp, bool symmetry) {
  SolverSettings s;
  s.dimension = 3;
  s.dp = dp;
  s.h = std::sqrt(3.0) * dp;
  s.hswl = 0.16;
  s.speed_of_sound = 20 * std::sqrt(9.81 * s.hswl);
  s.kernel = 2;
  s.density_diffusion = 2;
  s.step_algorithm = StepAlgorithm::Symplectic;
  s.domain_min = {-0.05, symmetry ? 0.0 : -0.2, -0.05};
  s.domain_max = {0.65, 0.2, 0.5};
  s.time_out = 1;
  s.dt_ini = s.h / s.speed_of_sound;
  s.dt_min = 0.05 * s.h / s.speed_of_sound;
  s.symmetry = symmetry;
  // Double pair terms: these tests check the mirror to round-off, and with
  // float pair terms a difference of 1e-16 m between the runs can flip the
  // float rounding of a pair's r_ab (a step of 1e-7 relative) and so grow
  // to ~1e-11 m in a few hundred steps. The mixed-precision loop's mirrored
  // pairs are checked against the reference loop bit for bit
  // (FastLoop.EqualsReference3DWendlandFourtakasFullMirror).
  s.pair_precision = static_cast<int>(PairPrecision::Double);
  return s;
}

TEST(Symmetry, HalfRunEqualsTheMatchingHalfOfTheFullRun) {
  const double dp = 0.02;
  const InitialParticles full = symmetric_dam_break(dp, false);
  const InitialParticles half = symmetric_dam_break(dp, true);
  // Map each particle of the half case to the full case's particle at the
  // same place (ids are the positions in these lists).
  std::map<std::tuple<long, long, long>, std::uint32_t> full_id;
  auto key = [&](const Point3& x) {
    return std::make_tuple(std::lround(x[0] / dp * 2), std::lround(x[1] / dp * 2), std::lround(x[2] / dp * 2));
  };
  for (std::size_t i = 0; i < full.size(); ++i) full_id[key(full.position[i])] = static_cast<std::uint32_t>(i);

  Simulation<3> a(settings_for(dp, false), full, "cpu");
  Simulation<3> b(settings_for(dp, true), half, "cpu");
  double worst = 0;
  while (b.counters().time < 0.15) {
    a.step();
    b.step();
  }
  ASSERT_EQ(a.counters().step, b.counters().step);
  // The same dt sequence: the time step is a minimum over mirror-symmetric values.
  EXPECT_NEAR(a.counters().time, b.counters().time, 1e-12);
  const ParticleArrays<3>& pa = a.particles();
  const ParticleArrays<3>& pb = b.particles();
  std::map<std::uint32_t, std::size_t> index_a;
  for (std::size_t i = 0; i < pa.size(); ++i) index_a[pa.id[i]] = i;
  double moved = 0;
  for (std::size_t i = 0; i < pb.size(); ++i) {
    if (pb.kind[i] != ParticleKind::Fluid) continue;
    const std::size_t k = index_a.at(full_id.at(key(half.position[pb.id[i]])));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(pb.position[i][c] - pa.position[k][c]));
    moved = std::max(moved, norm(pb.position[i] - Vec<3>{{half.position[pb.id[i]][0],
                                                           half.position[pb.id[i]][1],
                                                           half.position[pb.id[i]][2]}}));
  }
  std::printf("measured: after %lld steps, largest position difference %.3g m (largest displacement %.3g m)\n",
              static_cast<long long>(b.counters().step), worst, moved);
  EXPECT_GT(moved, 0.05);  // the column has collapsed: the test is not of a resting state
  // The two runs sum the same pair terms in another order (the mirrored
  // neighbours come after the real ones), so they differ by round-off that
  // the flow amplifies: measured 1.4e-15 m after 568 steps; 1e-12 m leaves
  // room for other compilers' rounding and is 1e-10 dp.
  EXPECT_LT(worst, 1e-12);
}


// Water thrown at the plane from both sides (v_y = -0.6 m/s towards it): in
// the full run particles pass their twins, crossing y = 0; in the half run
// such a particle must go on as its mirror image (reflect_below_symmetry_plane)
// instead of leaving the half domain. Particles are interchangeable, so the
// check is on the set of places: every fluid particle of the half run sits
// where a particle of the full run folded onto y >= 0 sits.
TEST(Symmetry, AParticleCrossingThePlaneGoesOnAsItsMirrorImage) {
  const double dp = 0.02;
  InitialParticles full = symmetric_dam_break(dp, false);
  InitialParticles half = symmetric_dam_break(dp, true);
  for (InitialParticles* p : {&full, &half}) {
    p->velocity.assign(p->size(), Point3{0, 0, 0});
    for (std::size_t i = 0; i < p->size(); ++i)
      if (p->kind[i] == ParticleKind::Fluid) p->velocity[i][1] = p->position[i][1] > 0 ? -0.6 : 0.6;
  }
  Simulation<3> a(settings_for(dp, false), full, "cpu");
  Simulation<3> b(settings_for(dp, true), half, "cpu");
  while (b.counters().time < 0.1) {
    a.step();
    b.step();
  }
  ASSERT_EQ(a.counters().step, b.counters().step);
  const ParticleArrays<3>& pa = a.particles();
  const ParticleArrays<3>& pb = b.particles();
  int crossed = 0;
  std::vector<Vec<3>> folded;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] != ParticleKind::Fluid) continue;
    Vec<3> x = pa.position[i];
    if ((x[1] > 0) != (full.position[pa.id[i]][1] > 0)) ++crossed;
    x[1] = std::abs(x[1]);
    folded.push_back(x);
  }
  std::printf("measured: %d particles of the full run crossed y = 0\n", crossed);
  ASSERT_GT(crossed, 0);  // otherwise this test exercises nothing
  EXPECT_EQ(pb.size(), half.size());  // nothing left the half domain
  double worst = 0;
  for (std::size_t i = 0; i < pb.size(); ++i) {
    if (pb.kind[i] != ParticleKind::Fluid) continue;
    EXPECT_GE(pb.position[i][1], 0.0);
    double nearest = 1e30;
    for (const Vec<3>& x : folded) nearest = std::min(nearest, norm(pb.position[i] - x));
    worst = std::max(worst, nearest);
  }
  std::printf("measured: largest distance to the folded full run %.3g m\n", worst);
  // As in the test above: the same pair terms summed in another order, the
  // round-off amplified by the flow; 1e-10 dp.
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace damsph
