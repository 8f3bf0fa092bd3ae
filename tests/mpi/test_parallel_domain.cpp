// src/parallel under mpirun (ctest runs it with 1, 2, 3 and 4 ranks): the
// case's particles distributed from rank 0, halos that hold exactly the
// other ranks' particles of the cells next to a box (brute force, field by
// field), migration and rebalancing that lose and duplicate nothing, the
// gather for output, and bed friction's column sums. Every rank builds the
// same global set from one seed, so each can check its share against the
// whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "parallel/bed_column_reduction.hpp"
#include "parallel/domain.hpp"
#include "parallel/halo.hpp"

namespace damsph {
namespace {

MpiContext* world = nullptr;

constexpr double kSupport = 0.1;

// A 3D dam break's particles, ids 0 .. n-1: a dense reservoir, a sheet on
// the plain, a floor of boundary particles.
ParticleArrays<3> global_particles(std::size_t n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  ParticleArrays<3> p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double kind = u(rng);
    Vec<3> x;
    if (kind < 0.6)
      x = Vec<3>{{0.4 * u(rng), u(rng), 0.4 * u(rng)}};
    else if (kind < 0.8)
      x = Vec<3>{{0.4 + 1.6 * u(rng), u(rng), 0.03 * u(rng)}};
    else
      x = Vec<3>{{2.0 * u(rng), u(rng), 0.0}};
    p.position[i] = x;
    p.velocity[i] = Vec<3>{{u(rng), u(rng) - 0.5, 0}};
    p.density[i] = 1000 + u(rng);
    p.velocity_old[i] = p.velocity[i];
    p.density_old[i] = p.density[i];
    p.id[i] = static_cast<std::uint32_t>(i);
    p.mk[i] = kind < 0.8 ? 1 : 0;
    p.kind[i] = kind < 0.8 ? ParticleKind::Fluid : ParticleKind::FixedBound;
  }
  return p;
}

CellGridShape<3> grid(int reach) {
  return make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{2.0, 1.0, 0.5}}, kSupport, reach);
}

// This rank's part of the case: all of it on rank 0, nothing elsewhere.
ParticleArrays<3> case_on_rank0(const ParticleArrays<3>& all) {
  if (world->rank() == 0) return all;
  ParticleArrays<3> none;
  none.resize(0);
  return none;
}

bool same_state(const ParticleArrays<3>& a, std::size_t i, const ParticleArrays<3>& b, std::size_t j) {
  return std::memcmp(&a.position[i], &b.position[j], sizeof(Vec<3>)) == 0 &&
         std::memcmp(&a.velocity[i], &b.velocity[j], sizeof(Vec<3>)) == 0 && a.density[i] == b.density[j] &&
         a.density_old[i] == b.density_old[j] && a.id[i] == b.id[j] && a.mk[i] == b.mk[j] && a.kind[i] == b.kind[j];
}

TEST(MpiParallelDomain, DistributesTheCaseFromRankZeroOnce) {
  for (std::size_t round : {std::size_t{1} << 22, std::size_t{3000}}) {  // one round; seven
    SCOPED_TRACE(round);
    const ParticleArrays<3> all = global_particles(20000);
    ParticleArrays<3> p = case_on_rank0(all);
    ParallelDomain<3> domain(*world, grid(2));
    domain.distribute(p, round);
    EXPECT_EQ(domain.own(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(domain.decomposition().owner_of(p.position[i]), world->rank());
      EXPECT_TRUE(same_state(p, i, all, p.id[i]));
    }
    EXPECT_EQ(world->sum(static_cast<std::int64_t>(p.size())), 20000);
    std::int64_t id_sum = 0;
    for (std::uint32_t id : p.id) id_sum += id;
    EXPECT_EQ(world->sum(id_sum), std::int64_t{20000} * 19999 / 2);  // each id once
    // Balanced as the decomposition's own test bounds it (about 10 % here).
    EXPECT_LT(domain.load().imbalance, 0.15) << domain.load().describe();
  }
}

TEST(MpiParallelDomain, SendsRankZerosTablesKeptByIdToEveryRank) {
  // Every rank holds the moving references and the wall normals whole
  // (they are by id); only rank 0 has read the case.
  const ParticleArrays<3> all = global_particles(3000);
  ParticleArrays<3> p = case_on_rank0(all);
  std::vector<std::pair<std::uint32_t, Point3>> moving;
  std::vector<Vec<3>> normals;
  for (std::uint32_t id = 0; id < 3000; id += 7) moving.emplace_back(id, Point3{0.5 * id, -1.0 * id, 3.0});
  for (std::uint32_t id = 0; id < 900; ++id) normals.push_back(Vec<3>{{0.001 * id, 0, -0.002}});
  if (world->rank() == 0) {
    p.moving = MovingReferences::from(moving);
    p.walls.reference_normal_by_id = normals;
    p.walls.normal_by_id = normals;
    p.walls.normal_by_id[5] = Vec<3>{{1, 2, 3}};  // a moving wall's, turned
  }
  ParallelDomain<3> domain(*world, grid(2));
  domain.distribute(p);
  const MovingReferences expected = MovingReferences::from(moving);
  EXPECT_EQ(p.moving.id, expected.id);
  ASSERT_EQ(p.moving.position.size(), expected.position.size());
  EXPECT_EQ(std::memcmp(p.moving.position.data(), expected.position.data(), expected.position.size() * sizeof(Point3)), 0);
  ASSERT_EQ(p.walls.reference_normal_by_id.size(), normals.size());
  ASSERT_EQ(p.walls.normal_by_id.size(), normals.size());
  EXPECT_EQ(std::memcmp(p.walls.reference_normal_by_id.data(), normals.data(), normals.size() * sizeof(Vec<3>)), 0);
  EXPECT_EQ(p.walls.normal_by_id[5][1], 2.0);
  EXPECT_EQ(p.walls.normal_by_id[6][0], normals[6][0]);
}

TEST(MpiParallelDomain, HalosAreTheOtherRanksParticlesNextToTheBox) {
  for (int reach : {1, 2}) {
    const ParticleArrays<3> all = global_particles(12000);
    ParticleArrays<3> p = case_on_rank0(all);
    ParallelDomain<3> domain(*world, grid(reach));
    domain.distribute(p);
    const std::size_t own = p.size();
    const ExchangeReport sent = domain.attach_halos(p);
    EXPECT_EQ(domain.own(), own);
    // What this rank must have received: every particle of another rank in
    // the cells within `reach` of its box.
    const Decomposition<3>& d = domain.decomposition();
    const CellBox<3>& box = d.boxes[static_cast<std::size_t>(world->rank())];
    std::set<std::uint32_t> expected;
    for (std::size_t i = 0; i < all.size(); ++i) {
      int c[3];
      for (int a = 0; a < 3; ++a) c[a] = d.shape.coordinate(all.position[i][a], a);
      if (d.owner(c) != world->rank() && box.cells() > 0 && box.near(c, reach)) expected.insert(all.id[i]);
    }
    EXPECT_EQ(p.size() - own, expected.size()) << "reach " << reach;
    for (std::size_t k = own; k < p.size(); ++k) {
      EXPECT_TRUE(expected.count(p.id[k])) << "unexpected halo particle " << p.id[k];
      EXPECT_TRUE(same_state(p, k, all, p.id[k])) << "halo copy of " << p.id[k] << " differs";
    }
    // And every neighbour within the support of an own particle is here
    // (own or halo): the gather loop of this rank sees all of them.
    std::set<std::uint32_t> here(p.id.begin(), p.id.end());
    for (std::size_t i = 0; i < own; ++i)
      for (std::size_t j = 0; j < all.size(); j += 7) {  // a sample of the pairs
        double r2 = 0;
        for (int a = 0; a < 3; ++a) r2 += (p.position[i][a] - all.position[j][a]) * (p.position[i][a] - all.position[j][a]);
        if (r2 < kSupport * kSupport) {
          EXPECT_TRUE(here.count(all.id[j])) << "missing neighbour " << all.id[j];
        }
      }
    EXPECT_EQ(world->size() == 1, world->sum(sent.particles) == 0);
    domain.detach_halos(p);
    EXPECT_EQ(p.size(), own);
  }
}

TEST(MpiParallelDomain, MigrationAndRebalanceKeepEveryParticleOnce) {
  const ParticleArrays<3> all = global_particles(16000);
  ParticleArrays<3> p = case_on_rank0(all);
  ParallelDomain<3> domain(*world, grid(2), 0.10);
  domain.distribute(p);
  // The dam break: the reservoir's water moves onto the plain, in steps
  // smaller than a cell (as a step moves a particle less than 0.9 x 2h).
  for (int step = 0; step < 12; ++step) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Fluid && p.position[i][0] < 1.9) p.position[i][0] += 0.08;
    domain.migrate(p);
    std::size_t strays = 0;  // EXPECT, not ASSERT: a rank that left early would hang the others
    for (std::size_t i = 0; i < p.size(); ++i) strays += domain.decomposition().owner_of(p.position[i]) != world->rank();
    EXPECT_EQ(strays, 0u) << "step " << step;
    const std::string log = domain.rebalance_if_needed(p, 0.1 * step, step);
    const LoadBalance now = domain.load();
    if (world->size() > 1 && step == 11) {
      EXPECT_LE(now.imbalance, 0.15) << now.describe();
    }
    if (!log.empty() && world->rank() == 0) std::printf("%s\n", log.c_str());
  }
  EXPECT_EQ(world->sum(static_cast<std::int64_t>(p.size())), 16000);
  std::int64_t id_sum = 0;
  for (std::uint32_t id : p.id) id_sum += id;
  EXPECT_EQ(world->sum(id_sum), std::int64_t{16000} * 15999 / 2);
  // The gather for output: rank 0 has every particle, by id, with its state.
  const ParticleArrays<3> out = domain.gather(p);
  if (world->rank() == 0) {
    EXPECT_EQ(out.size(), 16000u);
    for (std::size_t i = 0; i < std::min<std::size_t>(out.size(), all.size()); ++i) {
      EXPECT_EQ(out.id[i], i);
      EXPECT_EQ(out.density[i], all.density[i]);
    }
  } else {
    EXPECT_EQ(out.size(), 0u);
  }
}

// The load by work: each rank reports the work of its own particles, here
// a known cost per particle (1 for a wall, 4 for the water, 10 for the
// water of the reservoir's back half, as water costs several walls in the
// force loop and crowded water more), and the decomposition weighs each
// particle with its rank's mean. Divided by count, the ranks' work is 40-80 %
// over the mean here; by work it must come within the threshold plus the
// miss of a cut, and every particle stays once.
TEST(MpiParallelDomain, RebalanceByWorkEvensTheRanksWork) {
  const ParticleArrays<3> all = global_particles(16000);
  ParticleArrays<3> p = case_on_rank0(all);
  // Cells of 0.02 m (a support of 0.04 m): a cut's miss, half the work of
  // the layer of cells it falls in, stays a few per cent of a rank's work.
  const CellGridShape<3> fine = make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{2.0, 1.0, 0.5}}, 0.04, 2);
  ParallelDomain<3> domain(*world, fine, 0.10);
  domain.distribute(p);  // by count
  const auto work = [&] {
    double w = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      w += p.kind[i] != ParticleKind::Fluid ? 1e-6 : p.position[i][0] < 0.2 ? 10e-6 : 4e-6;
    return w;
  };
  const auto imbalance = [&] {
    const double w = work();
    const std::vector<std::int64_t> each = world->all_gather(std::llround(w * 1e6));
    return load_balance(each).imbalance;
  };
  const double by_count = imbalance();
  int rebalances = 0;
  for (int round = 0; round < 8; ++round) {
    const std::string log = domain.rebalance_if_needed(p, 0.1 * round, round, work());
    rebalances += !log.empty();
    if (!log.empty() && world->rank() == 0) std::printf("%s\n", log.c_str());
    std::size_t strays = 0;
    for (std::size_t i = 0; i < p.size(); ++i) strays += domain.decomposition().owner_of(p.position[i]) != world->rank();
    EXPECT_EQ(strays, 0u) << "round " << round;
  }
  // The bisection cuts between layers of cells: balance to the threshold
  // plus the miss of a cut (decomposition's own test bounds it; a few per
  // cent with these cells).
  const double by_work = imbalance();  // collective
  if (world->rank() == 0) std::printf("work imbalance by count %.3f, by work %.3f\n", by_count, by_work);
  EXPECT_LE(by_work, 0.15) << "by count it was " << by_count;
  if (world->size() > 1) {
    EXPECT_GT(by_count, 0.25);  // the test's premise: a count does not divide this work
    EXPECT_GE(rebalances, 1);
  }
  EXPECT_EQ(world->sum(static_cast<std::int64_t>(p.size())), 16000);
  std::int64_t id_sum = 0;
  for (std::uint32_t id : p.id) id_sum += id;
  EXPECT_EQ(world->sum(id_sum), std::int64_t{16000} * 15999 / 2);
}

// Bed friction's water columns (parallel/bed_column_reduction.hpp): each
// rank sums its own particles; after the reduction every column its own
// particles read (theirs and the next ones) holds the whole run's sums,
// as a brute force over every particle gives them. With the bisection's
// boxes and with boxes stacked along z (every rank under every column).
void check_bed_columns(const Decomposition<3>& d, const ParticleArrays<3>& all) {
  const BedColumnGrid<3> grid = BedColumnGrid<3>::of(d.shape, 0.02);
  BedColumns<3> whole(grid), mine(grid);
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::size_t c = grid.column(all.position[i]);
    const bool is_mine = d.owner_of(all.position[i]) == world->rank();
    if (is_mine) own.push_back(i);
    for (BedColumns<3>* sums : {&whole, &mine}) {
      if (sums == &mine && !is_mine) continue;
      if (all.kind[i] == ParticleKind::Fluid) {
        sums->volume[c] += std::int64_t{1} << 40 | all.id[i];  // every particle's its own bits
        sums->low_water[c] = std::min(sums->low_water[c], all.position[i][2]);
      } else {
        sums->top_wall[c] = std::max(sums->top_wall[c], all.position[i][2]);
      }
    }
  }
  const std::int64_t sent = reduce_bed_columns<3>(*world, d, mine);
  EXPECT_EQ(world->size() == 1, world->sum(sent) == 0);
  std::size_t checked = 0, wrong = 0;
  for (std::size_t i : own) {
    const int ci = static_cast<int>(grid.column(all.position[i]) % static_cast<std::size_t>(grid.nx));
    const int cj = static_cast<int>(grid.column(all.position[i]) / static_cast<std::size_t>(grid.nx));
    for (int j = std::max(0, cj - 1); j <= std::min(grid.ny - 1, cj + 1); ++j)
      for (int k = std::max(0, ci - 1); k <= std::min(grid.nx - 1, ci + 1); ++k) {
        const std::size_t c =
            static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(k);
        ++checked;
        wrong += mine.volume[c] != whole.volume[c] || mine.low_water[c] != whole.low_water[c] ||
                 mine.top_wall[c] != whole.top_wall[c];
      }
  }
  EXPECT_EQ(wrong, 0u) << "of " << checked << " columns read by rank " << world->rank();
  EXPECT_GT(world->sum(static_cast<std::int64_t>(checked)), 10000);
}

TEST(MpiParallelDomain, BedColumnsAddUpToTheWholeRunsWhereTheyAreRead) {
  const ParticleArrays<3> all = global_particles(16000);
  ParticleArrays<3> p = case_on_rank0(all);
  ParallelDomain<3> domain(*world, grid(2));
  domain.distribute(p);
  check_bed_columns(domain.decomposition(), all);
  // Slabs along z: each column's particles on every rank.
  Decomposition<3> slabs{grid(2), {}};
  const int nz = slabs.shape.dims[2];
  for (int r = 0; r < world->size(); ++r) {
    const int lo = nz * r / world->size(), hi = nz * (r + 1) / world->size();
    slabs.boxes.push_back(CellBox<3>{{0, 0, lo}, {slabs.shape.dims[0], slabs.shape.dims[1], hi}});
  }
  check_bed_columns(slabs, all);
}

}  // namespace
}  // namespace damsph

int main(int argc, char** argv) {
  damsph::MpiContext mpi(&argc, &argv);
  damsph::world = &mpi;
  damsph::set_mpi_world(&mpi);  // for tests/mpi/test_collective_output.cpp
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints the report; every rank's failures count in the exit code.
  if (mpi.rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  const std::int64_t failures = mpi.sum(static_cast<std::int64_t>(failed != 0));
  if (mpi.rank() == 0 && failures > 0) std::printf("%lld rank(s) failed\n", static_cast<long long>(failures));
  return failures > 0 ? 1 : 0;
}
