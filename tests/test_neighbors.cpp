// Oracle: the cell-list neighbour search finds exactly the pairs an O(N^2)
// search finds, in 2D and 3D, for random particles (clustered and spread)
// and for points outside the grid or just below one of its faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "neighbors/pair_count.hpp"

namespace damsph {
namespace {

template <int D>
void check_against_brute_force(std::size_t n, Real support, unsigned seed, int reach) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1);
  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = -0.3;
    hi[a] = 0.7 + 0.2 * a;
  }
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int a = 0; a < D; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * u(rng) * u(rng);  // denser near lo
  // Particles exactly on cell faces and on the domain bounds are the edge cases.
  x[0] = lo;
  x[1] = hi;
  for (int a = 0; a < D; ++a) x[2][a] = lo[a] + support;
  for (int a = 0; a < D; ++a) x[3][a] = lo[a] + support / reach;

  const CellGridShape<D> shape = make_grid_shape<D>(lo, hi, support, reach);
  CellGrid<D> grid;
  std::vector<std::uint32_t> order, scratch;
  sort_into_cells(x.data(), n, shape, grid, order, scratch);
  std::vector<Vec<D>> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = x[order[k]];

  // The sort is a permutation and groups particles by cell.
  std::vector<std::uint32_t> check = order;
  std::sort(check.begin(), check.end());
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(check[k], k);
  // Stable: within a cell the particles keep their order (the GPU's radix
  // sort is stable too, and the parity test needs the same neighbour order).
  for (std::size_t k = 1; k < n; ++k) {
    ASSERT_LE(shape.cell_of(sorted[k - 1]), shape.cell_of(sorted[k]));
    if (shape.cell_of(sorted[k - 1]) == shape.cell_of(sorted[k])) {
      ASSERT_LT(order[k - 1], order[k]);
    }
  }
  for (std::int64_t c = 0; c < shape.cell_count(); ++c) {
    ASSERT_LE(grid.begin[c], grid.begin[c + 1]);
    for (std::uint32_t k = grid.begin[c]; k < grid.begin[c + 1]; ++k) ASSERT_EQ(shape.cell_of(sorted[k]), c);
  }
  ASSERT_EQ(grid.begin[shape.cell_count()], n);

  const Real s2 = support * support;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> fast, brute;
    for_each_candidate<D>(shape, grid.begin.data(), sorted[i], [&](std::uint32_t j) {
      if (j != i && norm2(sorted[i] - sorted[j]) < s2) fast.push_back(j);
    });
    for (std::uint32_t j = 0; j < n; ++j)
      if (j != i && norm2(sorted[i] - sorted[j]) < s2) brute.push_back(j);
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, brute) << "particle " << i;
    pairs += brute.size();
  }
  EXPECT_GT(pairs, n);  // the test is not vacuous: particles do have neighbours

  // Points that are not particles: anywhere within the support of the grid,
  // also outside it (clamped into its edge cells), and every fourth just
  // below the face y = lo (x = lo in 2D), where the symmetry plane's mirror
  // pass looks.
  std::size_t point_pairs = 0;
  for (std::size_t q = 0; q < 1000; ++q) {
    Vec<D> point;
    for (int a = 0; a < D; ++a) point[a] = lo[a] - support + (hi[a] - lo[a] + 2 * support) * u(rng);
    const int face = D == 3 ? 1 : 0;
    if (q % 4 == 0) point[face] = lo[face] - support * u(rng);
    std::vector<std::uint32_t> found, brute;
    for_each_candidate<D>(shape, grid.begin.data(), point, [&](std::uint32_t j) {
      if (norm2(point - sorted[j]) < s2) found.push_back(j);
    });
    for (std::uint32_t j = 0; j < n; ++j)
      if (norm2(point - sorted[j]) < s2) brute.push_back(j);
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, brute) << "point " << q;
    point_pairs += brute.size();
  }
  EXPECT_GT(point_pairs, 1000u);  // not vacuous: the points do have neighbours
}

// Cells of the support (3^D searched) and of half of it (5^D searched, the
// solver's choice unless the domain is sparse).
TEST(CellGrid, MatchesBruteForce2D) { check_against_brute_force<2>(3000, 0.04, 1, 1); }
TEST(CellGrid, MatchesBruteForce3D) { check_against_brute_force<3>(4000, 0.09, 2, 1); }
TEST(CellGrid, MatchesBruteForce2DCellsOfHalfTheSupport) { check_against_brute_force<2>(3000, 0.04, 4, 2); }
TEST(CellGrid, MatchesBruteForce3DCellsOfHalfTheSupport) { check_against_brute_force<3>(4000, 0.09, 5, 2); }
TEST(CellGrid, SortIsStableAndDeterministic) {
  std::vector<Vec<3>> x(500);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(0, 1);
  for (auto& p : x) p = Vec<3>{{u(rng), u(rng), u(rng)}};
  const auto shape = make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{1, 1, 1}}, 0.2);
  CellGrid<3> g1, g2;
  std::vector<std::uint32_t> o1, o2, s;
  sort_into_cells(x.data(), x.size(), shape, g1, o1, s);
  sort_into_cells(x.data(), x.size(), shape, g2, o2, s);
  EXPECT_EQ(o1, o2);
  // Stable: within a cell the original order is kept.
  for (std::size_t k = 1; k < o1.size(); ++k)
    if (shape.cell_of(x[o1[k]]) == shape.cell_of(x[o1[k - 1]])) {
      EXPECT_LT(o1[k - 1], o1[k]);
    }
}

/// The grid cut to its occupied cells (what CpuBackend::sort uses) against
/// the whole domain's grid: the same sorted order; for every particle and
/// its mirror image in y = 0 (the points the force loops query) the same
/// candidates in the same order; for points beyond the cut (clamped into
/// its last cells, so with more candidates) the same neighbours within the
/// support, in the same order. So every loop over neighbours gives the same
/// result. The particles fill the lower part of a domain twice as tall
/// (DualSPHysics' CaseDambreak), some of them below its origin (clamped into
/// the edge cells).
template <int D>
void check_cut_grid(int reach) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<Real> u(0, 1);
  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = 0;
    hi[a] = a == D - 1 ? 2.0 : 1.0;
  }
  std::vector<Vec<D>> x(3000);
  for (auto& p : x)
    for (int a = 0; a < D; ++a) p[a] = (a == D - 1 ? 0.9 : 0.7) * u(rng);
  x[0][D - 1] = -0.05;  // below the origin: clamped to the first cells
  x[1][0] = -0.2;
  const auto shape = make_grid_shape<D>(lo, hi, 0.06, reach);
  int hi_cell[D];
  for (int a = 0; a < D; ++a) hi_cell[a] = 0;
  for (const auto& p : x)
    for (int a = 0; a < D; ++a) hi_cell[a] = std::max(hi_cell[a], shape.coordinate(p[a], a));
  const auto cut = cut_to_occupied(shape, hi_cell);
  EXPECT_LT(cut.cell_count(), shape.cell_count() / 2);  // not vacuous: most cells are cut
  CellGrid<D> whole, part;
  std::vector<std::uint32_t> order_whole, order_part, scratch;
  sort_into_cells(x.data(), x.size(), shape, whole, order_whole, scratch);
  sort_into_cells(x.data(), x.size(), cut, part, order_part, scratch);
  ASSERT_EQ(order_whole, order_part);
  std::vector<Vec<D>> sorted;
  for (const auto& k : order_whole) sorted.push_back(x[k]);
  const auto candidates_of = [&](const CellGrid<D>& g, const Vec<D>& q) {
    std::vector<std::uint32_t> c;
    for_each_candidate<D>(g.shape, g.begin.data(), q, [&](std::uint32_t j) { c.push_back(j); });
    return c;
  };
  std::size_t candidates = 0;
  for (Vec<D> q : sorted) {
    const auto a = candidates_of(whole, q);
    ASSERT_EQ(a, candidates_of(part, q));
    candidates += a.size();
    if constexpr (D == 3) {
      q[1] = -q[1];  // the mirror image of the symmetry plane's pass
      ASSERT_EQ(candidates_of(whole, q), candidates_of(part, q));
    }
  }
  EXPECT_GT(candidates, 10 * sorted.size());  // not vacuous
  std::size_t neighbours = 0;
  for (int k = 0; k < 400; ++k) {  // around the particles, above them and outside the domain
    Vec<D> q;
    for (int a = 0; a < D; ++a) q[a] = -0.2 + (a == D - 1 ? 2.4 : 1.2) * u(rng);
    const auto within = [&](const std::vector<std::uint32_t>& c) {
      std::vector<std::uint32_t> w;
      for (std::uint32_t j : c)
        if (norm2(q - sorted[j]) < 0.06 * 0.06) w.push_back(j);
      return w;
    };
    const auto a = within(candidates_of(whole, q));
    ASSERT_EQ(a, within(candidates_of(part, q)));
    neighbours += a.size();
  }
  EXPECT_GT(neighbours, 100u);  // not vacuous
}

// The pair-once loop's rows (later_only): for every cell of a grid (its
// faces and corners included, reach 1 and 2), exactly the rows of the full
// set that hold a cell at or after the first cell of the cell's own row, in
// the same order; so every row left out holds only cells (hence sorted
// particles) before that cell's.
template <int D>
void check_later_rows(int reach) {
  CellGridShape<D> shape;
  shape.reach = reach;
  for (int a = 0; a < D; ++a) shape.dims[a] = 3 + 2 * reach + a;  // some cells away from the faces
  using Row = std::pair<std::int64_t, std::int64_t>;
  std::size_t left_out = 0, interior = 0;
  for (std::int64_t cell = 0; cell < shape.cell_count(); ++cell) {
    int c[D];
    std::int64_t rest = cell;
    bool inside = true;
    for (int a = 0; a < D; ++a) {
      c[a] = static_cast<int>(rest % shape.dims[a]);
      rest /= shape.dims[a];
      inside = inside && c[a] >= reach && c[a] < shape.dims[a] - reach;
    }
    interior += inside ? 1 : 0;
    std::vector<Row> all, later;
    for_each_candidate_cell_row_of_cell<D>(
        shape, c, [&](std::int64_t f, std::int64_t l) { all.emplace_back(f, l); });
    for_each_candidate_cell_row_of_cell<D>(
        shape, c, [&](std::int64_t f, std::int64_t l) { later.emplace_back(f, l); }, true);
    int own_first[D];
    for (int a = 0; a < D; ++a) own_first[a] = c[a];
    own_first[0] = std::max(c[0] - reach, 0);
    const std::int64_t own = shape.linear(own_first);
    std::vector<Row> expected;
    for (const Row& r : all) {
      if (r.second > own)
        expected.push_back(r);
      else
        ++left_out;
    }
    ASSERT_EQ(later, expected) << "cell " << cell;
    ASSERT_FALSE(later.empty());
    ASSERT_EQ(later.front().first, own);  // the own row comes first
  }
  // Not vacuous: an interior cell leaves out the reach rows below it (2D),
  // or the reach planes of 2 reach + 1 rows below it and the reach rows
  // before it in its own plane (3D): 12 of 25 with reach 2.
  const std::size_t per_interior = D == 2 ? reach : reach * (2 * reach + 1) + reach;
  EXPECT_GE(left_out, interior * per_interior);
  EXPECT_GT(interior, 0u);
}

TEST(CellGrid, LaterRowsAreTheRowsFromTheOwnOn2D) {
  check_later_rows<2>(1);
  check_later_rows<2>(2);
}
TEST(CellGrid, LaterRowsAreTheRowsFromTheOwnOn3D) {
  check_later_rows<3>(1);
  check_later_rows<3>(2);
}

TEST(CellGrid, CutToOccupiedCellsKeepsOrderAndCandidates2D) { check_cut_grid<2>(1); }
TEST(CellGrid, CutToOccupiedCellsKeepsOrderAndCandidates3D) { check_cut_grid<3>(2); }

}  // namespace
}  // namespace damsph

namespace damsph {
namespace {

// count_pairs against an O(N^2) count of the same rule (fluid a with any b,
// boundary a with fluid b, 0 < r < support; with the symmetry plane, the
// images (x, -y, z) of every particle as neighbours too), on random points
// of both kinds, some on the plane y = 0, one pair exactly coincident (not
// a pair: r = 0) and one at exactly the support (not a pair: r < support).
PairCount brute_force_pairs(const std::vector<Point3>& p, const std::vector<ParticleKind>& kind,
                            double support, bool mirror) {
  PairCount c;
  c.particles = static_cast<std::int64_t>(p.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    const bool a_fluid = kind[a] == ParticleKind::Fluid;
    c.fluid += a_fluid;
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (!a_fluid && kind[b] != ParticleKind::Fluid) continue;
      for (int image = 0; image < (mirror ? 2 : 1); ++image) {
        const double sign = image ? -1 : 1;
        const double d0 = p[a][0] - p[b][0], d1 = p[a][1] - sign * p[b][1], d2 = p[a][2] - p[b][2];
        const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
        if (r2 < support * support && r2 != 0) ++(a_fluid ? c.fluid_pairs : c.boundary_pairs);
      }
    }
  }
  return c;
}

void check_pair_count(bool mirror, bool plane) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t n = 2500;
  const double support = 0.08;
  std::vector<Point3> p(n);
  std::vector<ParticleKind> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = {u(rng) * 0.5, plane ? 0.25 : u(rng) * u(rng) * 0.4, u(rng) * 0.3};
    if (i % 7 == 0 && !plane) p[i][1] = 0;  // on the symmetry plane: its own image is at r = 0
    kind[i] = i % 3 == 0 ? ParticleKind::FixedBound : ParticleKind::Fluid;
  }
  p[1] = p[0];                                    // coincident: no pair
  p[3] = {p[2][0] + support, p[2][1], p[2][2]};   // at exactly the support: no pair
  const PairCount expected = brute_force_pairs(p, kind, support, mirror);
  const PairCount got = count_pairs(p, kind, support, mirror);
  EXPECT_EQ(got.particles, expected.particles);
  EXPECT_EQ(got.fluid, expected.fluid);
  EXPECT_EQ(got.fluid_pairs, expected.fluid_pairs);
  EXPECT_EQ(got.boundary_pairs, expected.boundary_pairs);
  EXPECT_GT(expected.boundary_pairs, 0);
  EXPECT_GT(expected.fluid_pairs, 10 * static_cast<std::int64_t>(n));
}

TEST(PairCount, MatchesBruteForce) { check_pair_count(false, false); }
TEST(PairCount, MatchesBruteForceWithSymmetryPlane) { check_pair_count(true, false); }
TEST(PairCount, MatchesBruteForceInAPlane) { check_pair_count(false, true); }

// Two small clusters 1 km apart: a grid of their box would hold about 1e15
// cells of the support. The count is declined (counted false), not allocated.
TEST(PairCount, DeclinesPointsTooSparseForAGrid) {
  std::vector<Point3> p;
  std::vector<ParticleKind> kind;
  for (int k = 0; k < 10; ++k) {
    p.push_back({0.001 * k, 0, 0});
    p.push_back({1000 + 0.001 * k, 1000, 1000});
    kind.push_back(ParticleKind::Fluid);
    kind.push_back(ParticleKind::FixedBound);
  }
  const PairCount c = count_pairs(p, kind, 0.01, false);
  EXPECT_FALSE(c.counted);
  EXPECT_EQ(c.particles, 20);
  EXPECT_EQ(c.fluid, 10);
  EXPECT_EQ(c.total(), 0);
  // The walls' cluster 0.5 m from the fluid's: counted, and right. The
  // fluid's 10 points, 1 mm apart, are all within 0.01 of each other (10 x 9
  // ordered pairs); no wall point has a fluid one within 0.01.
  std::vector<Point3> q = p;
  for (std::size_t k = 1; k < q.size(); k += 2) q[k] = {0.5 + 0.001 * double(k / 2), 0, 0};
  const PairCount d = count_pairs(q, kind, 0.01, false);
  EXPECT_TRUE(d.counted);
  EXPECT_EQ(d.fluid_pairs, 10 * 9);
  EXPECT_EQ(d.boundary_pairs, 0);
}

}  // namespace
}  // namespace damsph
