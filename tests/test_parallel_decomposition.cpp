// The domain decomposition of a parallel run (src/parallel/decomposition,
// halo): boxes that cover the grid once, balanced by particle count as well
// as whole cells allow, and halos that hold every neighbour a rank's
// particles have (brute force over all pairs).
#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "parallel/decomposition.hpp"
#include "parallel/halo.hpp"
#include "parallel/halo_reach.hpp"
#include "parallel/particle_packing.hpp"

namespace damsph {
namespace {

// A dam break's particles: a dense reservoir on the left, a thin sheet on
// the plain, air above (the grid spans it).
template <int D>
std::vector<Vec<D>> dam_break_cloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<D>> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool reservoir = u(rng) < 0.8;
    p[i][0] = reservoir ? 0.4 * u(rng) : 0.4 + 1.6 * u(rng);
    p[i][1] = D == 2 ? (reservoir ? 0.4 * u(rng) : 0.03 * u(rng)) : u(rng);
    if constexpr (D == 3) p[i][2] = reservoir ? 0.4 * u(rng) : 0.03 * u(rng);
  }
  return p;
}

template <int D>
CellGridShape<D> grid_for(double support, int reach) {
  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = 0;
    hi[a] = a == 0 ? 2.0 : 1.0;
  }
  return make_grid_shape<D>(lo, hi, support, reach);
}

template <int D>
std::vector<std::int64_t> owned_counts(const Decomposition<D>& d, const std::vector<Vec<D>>& p) {
  std::vector<std::int64_t> n(static_cast<std::size_t>(d.ranks()), 0);
  for (const Vec<D>& x : p) ++n[static_cast<std::size_t>(d.owner_of(x))];
  return n;
}

template <int D>
void check_cover_and_balance(int ranks) {
  const CellGridShape<D> shape = grid_for<D>(0.1, 1);
  const std::vector<Vec<D>> p = dam_break_cloud<D>(D == 2 ? 20000 : 40000, 3);
  const Decomposition<D> d = bisect<D>(shape, ranks, local_axis_counts<D>(shape, p));
  ASSERT_EQ(d.ranks(), ranks);
  // Every cell in exactly one box.
  std::int64_t cells = 0;
  for (const CellBox<D>& b : d.boxes) cells += b.cells();
  EXPECT_EQ(cells, shape.cell_count());
  int c[D] = {};
  for (std::int64_t k = 0; k < shape.cell_count(); ++k) {
    std::int64_t rest = k;
    for (int a = 0; a < D; ++a) {
      c[a] = static_cast<int>(rest % shape.dims[a]);
      rest /= shape.dims[a];
    }
    int holders = 0;
    for (const CellBox<D>& b : d.boxes) holders += b.contains(c);
    ASSERT_EQ(holders, 1) << "cell " << k << " with " << ranks << " ranks";
  }
  // Balance. A cut misses its target by at most half the particles of one
  // layer of cells across the box it cuts, and a rank's box comes from
  // ceil(log2 ranks) cuts: the bound below is that sum with the densest
  // layer of the whole grid (cells of 0.1 m: 20 layers along x, 10 along y
  // and z).
  std::int64_t densest_layer = 0;
  for (int a = 0; a < D; ++a) {
    CellBox<D> all;
    for (int b = 0; b < D; ++b) all.lo[b] = 0, all.hi[b] = shape.dims[b];
    const auto h = local_axis_counts<D>(shape, p)(all, a);
    densest_layer = std::max(densest_layer, *std::max_element(h.begin(), h.end()));
  }
  const LoadBalance lb = load_balance(owned_counts(d, p));
  const double mean = static_cast<double>(p.size()) / ranks;
  const int levels = static_cast<int>(std::ceil(std::log2(ranks)));
  EXPECT_LE(lb.imbalance, levels * 0.5 * static_cast<double>(densest_layer) / mean + 1e-12)
      << lb.describe();
  // The same counts give the same boxes (every rank computes them).
  const Decomposition<D> again = bisect<D>(shape, ranks, local_axis_counts<D>(shape, p));
  for (int r = 0; r < ranks; ++r)
    for (int a = 0; a < D; ++a) {
      EXPECT_EQ(again.boxes[static_cast<std::size_t>(r)].lo[a], d.boxes[static_cast<std::size_t>(r)].lo[a]);
      EXPECT_EQ(again.boxes[static_cast<std::size_t>(r)].hi[a], d.boxes[static_cast<std::size_t>(r)].hi[a]);
    }
}

TEST(ParallelDecomposition, BoxesCoverTheGridOnceAndBalanceTheParticles2D) {
  for (int ranks = 1; ranks <= 9; ++ranks) check_cover_and_balance<2>(ranks);
}

TEST(ParallelDecomposition, BoxesCoverTheGridOnceAndBalanceTheParticles3D) {
  for (int ranks : {1, 2, 3, 4, 7, 8}) check_cover_and_balance<3>(ranks);
}

TEST(ParallelDecomposition, TwoRanksSplitAUniformCloudInHalves) {
  // 10,000 particles uniform on [0, 2) x [0, 1): the cut along x (20 cells
  // of 0.1 m) at x = 1 leaves 5,000 +- the sampling noise on each side, and
  // the chosen cut is the best cell boundary (checked by trying all).
  const CellGridShape<2> shape = grid_for<2>(0.1, 1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<2>> p(10000);
  for (Vec<2>& x : p) x = Vec<2>{{2 * u(rng), u(rng)}};
  const Decomposition<2> d = bisect<2>(shape, 2, local_axis_counts<2>(shape, p));
  EXPECT_EQ(d.boxes[0].lo[1], 0);
  EXPECT_EQ(d.boxes[0].hi[1], shape.dims[1]);  // cut along x, the longer side
  const int cut = d.boxes[0].hi[0];
  auto left_of = [&](int k) {
    return std::count_if(p.begin(), p.end(), [&](const Vec<2>& x) { return shape.coordinate(x[0], 0) < k; });
  };
  for (int k = 1; k < shape.dims[0]; ++k)
    EXPECT_LE(std::abs(left_of(cut) - 5000), std::abs(left_of(k) - 5000)) << "cut " << cut << " vs " << k;
}

TEST(ParallelDecomposition, MoreRanksThanOccupiedCellsLeavesSomeEmpty) {
  // All particles in one cell: one rank owns it, the boxes still cover the grid.
  const CellGridShape<2> shape = grid_for<2>(0.5, 1);
  const std::vector<Vec<2>> p(100, Vec<2>{{0.1, 0.1}});
  const Decomposition<2> d = bisect<2>(shape, 4, local_axis_counts<2>(shape, p));
  const auto n = owned_counts(d, p);
  EXPECT_EQ(*std::max_element(n.begin(), n.end()), 100);
  std::int64_t cells = 0;
  for (const CellBox<2>& b : d.boxes) cells += b.cells();
  EXPECT_EQ(cells, shape.cell_count());
}

/// Each rank's own particles (indices into p), in increasing index.
template <int D>
std::vector<std::vector<std::uint32_t>> own_by_rank(const Decomposition<D>& d, const std::vector<Vec<D>>& p) {
  std::vector<std::vector<std::uint32_t>> own(static_cast<std::size_t>(d.ranks()));
  for (std::uint32_t i = 0; i < p.size(); ++i) own[static_cast<std::size_t>(d.owner_of(p[i]))].push_back(i);
  return own;
}

template <int D>
void check_halos(int ranks, int reach) {
  const double support = 0.1;
  const CellGridShape<D> shape = grid_for<D>(support, reach);
  const std::vector<Vec<D>> p = dam_break_cloud<D>(D == 2 ? 3000 : 4000, 9);
  const Decomposition<D> d = bisect<D>(shape, ranks, local_axis_counts<D>(shape, p));
  // Each rank's own particles, and what the others send it.
  const std::vector<std::vector<std::uint32_t>> own = own_by_rank(d, p);
  std::vector<std::set<std::uint32_t>> halo(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) {
    std::vector<Vec<D>> mine;
    for (std::uint32_t i : own[static_cast<std::size_t>(r)]) mine.push_back(p[i]);
    const auto sends = halo_sends<D>(d, r, mine.data(), mine.size());
    EXPECT_TRUE(sends[static_cast<std::size_t>(r)].empty());
    for (int s = 0; s < ranks; ++s)
      for (std::uint32_t k : sends[static_cast<std::size_t>(s)])
        halo[static_cast<std::size_t>(s)].insert(own[static_cast<std::size_t>(r)][k]);
  }
  // Brute force: every particle within the support of one of s's particles
  // is s's own or in its halo.
  std::size_t pairs = 0;
  for (int s = 0; s < ranks; ++s) {
    std::set<std::uint32_t> mine(own[static_cast<std::size_t>(s)].begin(), own[static_cast<std::size_t>(s)].end());
    for (std::uint32_t i : own[static_cast<std::size_t>(s)])
      for (std::uint32_t j = 0; j < p.size(); ++j) {
        double r2 = 0;
        for (int a = 0; a < D; ++a) r2 += (p[i][a] - p[j][a]) * (p[i][a] - p[j][a]);
        if (r2 >= support * support || mine.count(j)) continue;
        ++pairs;
        ASSERT_TRUE(halo[static_cast<std::size_t>(s)].count(j))
            << "rank " << s << " lacks neighbour " << j << " of its particle " << i;
      }
  }
  if (ranks > 1) {
    EXPECT_GT(pairs, 100u);  // the test saw neighbours across boxes
  }
}

TEST(ParallelHalo, EveryNeighbourAcrossABoxIsInTheHalo) {
  for (int reach : {1, 2})
    for (int ranks : {1, 2, 3, 5}) {
      check_halos<2>(ranks, reach);
      check_halos<3>(ranks, reach);
    }
}

// mDBC runs (halo_reach.hpp): the fluid within fluid_cells[a] of a box
// along each axis, the walls within cells[a] only; brute force over the
// cells of every particle.
template <int D>
void check_halo_by_kind(int ranks) {
  const CellGridShape<D> shape = grid_for<D>(0.1, 2);
  const std::vector<Vec<D>> p = dam_break_cloud<D>(D == 2 ? 3000 : 4000, 11);
  std::vector<ParticleKind> kind(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) kind[i] = i % 3 == 0 ? ParticleKind::FixedBound : ParticleKind::Fluid;
  HaloReach<D> reach = search_halo_reach<D>(shape);
  for (int a = 0; a < D; ++a) reach.fluid_cells[a] = reach.cells[a] + 1 + 2 * a;  // anisotropic, wider than cells
  const Decomposition<D> d = bisect<D>(shape, ranks, local_axis_counts<D>(shape, p));
  const std::vector<std::vector<std::uint32_t>> own = own_by_rank(d, p);
  std::vector<std::set<std::uint32_t>> halo(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) {
    std::vector<Vec<D>> mine;
    std::vector<ParticleKind> mine_kind;
    for (std::uint32_t i : own[static_cast<std::size_t>(r)]) mine.push_back(p[i]), mine_kind.push_back(kind[i]);
    const auto sends = halo_sends<D>(d, r, mine.data(), mine_kind.data(), mine.size(), reach);
    for (int s = 0; s < ranks; ++s)
      for (std::uint32_t k : sends[static_cast<std::size_t>(s)]) {
        ASSERT_NE(s, r);
        ASSERT_TRUE(halo[static_cast<std::size_t>(s)].insert(own[static_cast<std::size_t>(r)][k]).second);
      }
  }
  std::size_t fluid_beyond_walls = 0;
  for (int s = 0; s < ranks; ++s) {
    const CellBox<D>& box = d.boxes[static_cast<std::size_t>(s)];
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      if (d.owner_of(p[i]) == s) continue;
      int c[D];
      for (int a = 0; a < D; ++a) c[a] = shape.coordinate(p[i][a], a);
      const bool fluid = kind[i] == ParticleKind::Fluid;
      const bool expected = box.near(c, fluid ? reach.fluid_cells : reach.cells);
      fluid_beyond_walls += fluid && expected && !box.near(c, reach.cells);
      ASSERT_EQ(halo[static_cast<std::size_t>(s)].count(i) == 1, expected)
          << "rank " << s << ", particle " << i << (fluid ? " (fluid)" : " (wall)");
    }
  }
  if (ranks > 1) {
    EXPECT_GT(fluid_beyond_walls, 50u);  // the wider fluid reach was exercised
  }
}

TEST(ParallelHalo, FluidReachesFartherThanWallsWhereAsked) {
  for (int ranks : {1, 2, 3, 5}) {
    check_halo_by_kind<2>(ranks);
    check_halo_by_kind<3>(ranks);
  }
}

// The mDBC reach: per axis, the search's reach twice plus the cells a ghost
// node can lie from its wall (a point moved by w cells moves by at most
// ceil(w) cells; one more on a whole w, for the rounding of x + normal); on
// an axis no normal has a component along, the search's reach twice (the
// search around the ghost node reaches along it too); a moving wall's
// normal counts its length on every axis (its body may turn it).
TEST(ParallelHalo, MdbcReachFollowsTheNormalsAxisByAxis) {
  const CellGridShape<3> shape = grid_for<3>(0.1, 2);  // cells of 0.05
  MdbcWallFields<3> walls;
  walls.reference_normal_by_id = {Vec<3>{{0, 0, 0}}, Vec<3>{{0, 0, 0.12}}, Vec<3>{{-0.05, 0, 0}},
                                  Vec<3>{{0, 0, 0.02}}};
  MovingReferences fixed;
  const HaloReach<3> r = mdbc_halo_reach<3>(shape, walls, fixed);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(r.cells[a], 2);
  EXPECT_EQ(r.fluid_cells[0], 2 + 2 + 2);  // 0.05 m: one whole cell, and one for the rounding
  // No normal along y: the ghost nodes stay in their walls' cells, but the
  // search around them reaches 2 cells along y (a wall at the halo's edge).
  EXPECT_EQ(r.fluid_cells[1], 2 + 0 + 2);
  EXPECT_EQ(r.fluid_cells[2], 2 + 3 + 2);  // 0.12 m: 2.4 cells, at most 3
  // The floor's wall (id 1) on a body: its 0.12 m on every axis.
  const MovingReferences moving = MovingReferences::from({{1u, Point3{0, 0, 0}}});
  const HaloReach<3> m = mdbc_halo_reach<3>(shape, walls, moving);
  EXPECT_EQ(m.fluid_cells[0], 2 + 3 + 2);
  EXPECT_EQ(m.fluid_cells[1], 2 + 3 + 2);
  EXPECT_EQ(m.fluid_cells[2], 2 + 3 + 2);
}

// The mDBC reach against brute force: a rank's own particles read the
// walls within `cells` of its box, and each of those walls takes its state
// from the fluid in the cells within the search's reach of its ghost node's
// cell (backends/wall_extrapolation.hpp). Every such fluid particle must be
// the rank's own or in its fluid halo, for walls anywhere with normals of
// every direction and length up to 3 cells, floors' normals (one axis
// only) among them or alone, 2D and 3D, reach 1 and 2, 3 ranks.
template <int D>
void check_mdbc_reach_by_brute_force(int reach, unsigned seed, bool floors_only) {
  const CellGridShape<D> shape = grid_for<D>(0.1, reach);
  const std::vector<Vec<D>> x = dam_break_cloud<D>(D == 2 ? 6000 : 12000, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  MdbcWallFields<D> walls;
  walls.reference_normal_by_id.assign(x.size(), Vec<D>::zero());
  std::vector<bool> wall(x.size());
  const double cell = 1 / shape.inv_cell_size;
  for (std::size_t i = 0; i < x.size(); ++i) {
    wall[i] = u(rng) < -0.4;  // 30 %
    if (!wall[i]) continue;
    Vec<D>& n = walls.reference_normal_by_id[i];
    if (floors_only || u(rng) < 0) {
      n[D - 1] = 3 * cell * std::fabs(u(rng));  // a floor's: vertical only
    } else {
      for (int a = 0; a < D; ++a) n[a] = 3 * cell * u(rng) / std::sqrt(double(D));
    }
  }
  const HaloReach<D> r = mdbc_halo_reach<D>(shape, walls, MovingReferences{});
  const Decomposition<D> d = bisect<D>(shape, 3, local_axis_counts<D>(shape, x));
  const auto cell_of = [&](const Vec<D>& p) {
    std::array<int, D> c;
    for (int a = 0; a < D; ++a) c[static_cast<std::size_t>(a)] = shape.coordinate(p[a], a);
    return c;
  };
  std::vector<std::array<int, D>> cells(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) cells[i] = cell_of(x[i]);
  std::size_t read = 0, missing = 0;
  for (const CellBox<D>& box : d.boxes) {
    for (std::size_t w = 0; w < x.size(); ++w) {
      if (!wall[w] || box.contains(cells[w].data()) || !box.near(cells[w].data(), r.cells)) continue;
      Vec<D> ghost;
      for (int a = 0; a < D; ++a) ghost[a] = x[w][a] + walls.reference_normal_by_id[w][a];
      const std::array<int, D> g = cell_of(ghost);
      for (std::size_t f = 0; f < x.size(); ++f) {
        if (wall[f]) continue;
        bool searched = true;
        for (int a = 0; a < D; ++a) searched = searched && std::abs(cells[f][static_cast<std::size_t>(a)] - g[static_cast<std::size_t>(a)]) <= reach;
        if (!searched) continue;
        ++read;
        missing += !box.contains(cells[f].data()) && !box.near(cells[f].data(), r.fluid_cells);
      }
    }
  }
  EXPECT_GT(read, 1000u) << "too few extrapolations read across a box face to test";
  EXPECT_EQ(missing, 0u) << "of " << read << " fluid particles read by halo walls' extrapolations (D = " << D
                         << ", reach " << reach << (floors_only ? ", floors only" : "") << ")";
}

TEST(ParallelHalo, MdbcHaloHoldsAllTheFluidTheHaloWallsExtrapolateFrom) {
  // Floors only: the normals have no component along x (and y), where the
  // halo still needs the search around the ghost nodes.
  for (int reach : {1, 2})
    for (bool floors_only : {false, true}) {
      check_mdbc_reach_by_brute_force<2>(reach, 11, floors_only);
      check_mdbc_reach_by_brute_force<3>(reach, 12, floors_only);
    }
}

TEST(ParallelHalo, MigrationHandsOverExactlyTheParticlesThatLeftTheBox) {
  const CellGridShape<2> shape = grid_for<2>(0.1, 1);
  std::vector<Vec<2>> p = dam_break_cloud<2>(4000, 2);
  const Decomposition<2> d = bisect<2>(shape, 3, local_axis_counts<2>(shape, p));
  std::vector<Vec<2>> mine;
  for (const Vec<2>& x : p)
    if (d.owner_of(x) == 1) mine.push_back(x);
  std::vector<int> before(mine.size());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.09, 0.09);
  for (Vec<2>& x : mine) x[0] += u(rng), x[1] += u(rng);
  const auto moves = migration_sends<2>(d, 1, mine.data(), mine.size());
  EXPECT_TRUE(moves[1].empty());
  std::size_t moved = 0;
  for (int s = 0; s < 3; ++s)
    for (std::uint32_t k : moves[static_cast<std::size_t>(s)]) {
      EXPECT_EQ(d.owner_of(mine[k]), s);
      ++moved;
    }
  std::size_t left = 0;
  for (const Vec<2>& x : mine) left += d.owner_of(x) != 1;
  EXPECT_EQ(moved, left);
  EXPECT_GT(moved, 10u);
}

// Particle i of b carried into particle k of a: every carried field equal.
template <int D>
void expect_same_particle(const ParticleArrays<D>& a, std::size_t k, const ParticleArrays<D>& b, std::size_t i) {
  EXPECT_EQ(a.id[k], b.id[i]);
  EXPECT_EQ(a.mk[k], b.mk[i]);
  EXPECT_EQ(a.kind[k], b.kind[i]);
  EXPECT_EQ(a.density[k], b.density[i]);
  EXPECT_EQ(a.density_old[k], b.density_old[i]);
  for (int c = 0; c < D; ++c) {
    EXPECT_EQ(a.position[k][c], b.position[i][c]);
    EXPECT_EQ(a.velocity[k][c], b.velocity[i][c]);
    EXPECT_EQ(a.velocity_old[k][c], b.velocity_old[i][c]);
  }
}

TEST(ParallelPacking, ChosenParticlesRoundTripWithTheirWholeState) {
  // 3D: position, velocity, velocity_old (3 x 24 B), density, density_old
  // (2 x 8 B), id 4, mk 2, kind 1 = 95 B (docs/parallel.md).
  EXPECT_EQ(packed_particle_bytes<3>(), 95u);
  EXPECT_EQ(packed_particle_bytes<2>(), 2 * 16u + 16u + 8u + 8u + 4u + 2u + 1u);
  ParticleArrays<3> p;
  p.resize(5);
  for (std::uint32_t i = 0; i < 5; ++i) {
    p.position[i] = Vec<3>{{0.1 * i, 0.2, -0.3}};
    p.velocity[i] = Vec<3>{{1.0 / (i + 1), 0, 2}};
    p.velocity_old[i] = Vec<3>{{3, 2.0 * i, 1}};
    p.density[i] = 1000 + i;
    p.density_old[i] = 999 - i;
    p.id[i] = 100 + i;
    p.mk[i] = static_cast<std::uint16_t>(i);
    p.kind[i] = i % 2 ? ParticleKind::FixedBound : ParticleKind::Fluid;
  }
  ParticleArrays<3> q;
  q.resize(1);
  q.id[0] = 7;
  unpack_particles<3>(q, pack_particles<3>(p, {4, 1}));
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.id[0], 7u);  // what was there stays first
  for (std::size_t k = 1; k < 3; ++k) expect_same_particle(q, k, p, k == 1 ? 4 : 1);
  EXPECT_EQ(q.derived_float.rate.size(), 3u);  // derived fields follow the size
  EXPECT_THROW(unpack_particles<3>(q, std::vector<std::byte>(94)), std::invalid_argument);
}

TEST(ParallelPacking, RunsInIdOrderMergeIntoTheWholeSetInIdOrder) {
  // A gather's packings: each rank's particles in id order; ids interleaved
  // across the ranks; one rank empty. The merge equals the whole set
  // sorted by id, field by field.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t n = 5000;
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::uint32_t>(3 * i + 1);
  std::shuffle(ids.begin(), ids.end(), rng);
  ParticleArrays<2> all;
  all.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    all.position[i] = Vec<2>{{u(rng), u(rng)}};
    all.velocity[i] = Vec<2>{{u(rng), -u(rng)}};
    all.velocity_old[i] = Vec<2>{{u(rng), 2.0}};
    all.density[i] = 1000 + u(rng);
    all.density_old[i] = 1000 - u(rng);
    all.id[i] = ids[i];
    all.mk[i] = static_cast<std::uint16_t>(i % 5);
    all.kind[i] = i % 3 ? ParticleKind::Fluid : ParticleKind::FixedBound;
  }
  std::vector<std::vector<std::uint32_t>> share(4);  // rank 2 holds none
  for (std::uint32_t i = 0; i < n; ++i) share[i % 7 < 3 ? 0 : (i % 7 < 5 ? 1 : 3)].push_back(i);
  std::vector<std::vector<std::byte>> packings;
  for (auto& mine : share) {
    std::sort(mine.begin(), mine.end(), [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
    packings.push_back(pack_particles<2>(all, mine));
  }
  const ParticleArrays<2> merged = unpack_particles_merged_by_id<2>(packings, true);
  ASSERT_EQ(merged.size(), n);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(merged.id[k], all.id[order[k]]) << k;
    expect_same_particle(merged, k, all, order[k]);
  }
  EXPECT_EQ(merged.derived_float.rate.size(), n);
  EXPECT_EQ(unpack_particles_merged_by_id<2>({}, true).size(), 0u);
  EXPECT_THROW(unpack_particles_merged_by_id<2>({std::vector<std::byte>(3)}, true), std::invalid_argument);
}

TEST(ParallelLoadBalance, ImbalanceIsTheLargestLoadOverTheMean) {
  const LoadBalance b = load_balance({1200, 800});
  EXPECT_DOUBLE_EQ(b.imbalance, 0.2);
  EXPECT_TRUE(b.needs_rebalance(0.1));
  EXPECT_FALSE(b.needs_rebalance(0.25));
  EXPECT_EQ(b.describe(), "rank 0: 1200, rank 1: 800 (max / mean - 1 = 20.0 %)");
  EXPECT_FALSE(load_balance({5, 5, 5}).needs_rebalance(0.0));
}

}  // namespace
}  // namespace damsph
