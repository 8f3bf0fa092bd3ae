// Oracles for the fast CPU force loop: it visits the same pairs in the same
// order and calls the same pair functions as the reference loop, in the same
// pair precision, so its rates, and whole runs, must equal the reference's
// to the last bit (a tolerance of zero: any missed, doubled or reordered pair
// shows). And the mixed precision (float pair terms) against the double
// reference, the unoptimised path: whole runs agree within what float
// rounding explains, far below the SPH error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "app/standard_cases.hpp"
#include "backends/cpu/cpu_backend.hpp"
#include "backends/cpu/rates_fast.hpp"
#include "case/case_reader.hpp"
#include "fast_loop_support.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "solver/physics_setup.hpp"
#include "solver/simulation.hpp"

namespace damsph {
namespace {

using testing_support::FusedRowsRestorer;
using testing_support::jittered_block;
using testing_support::supported_row_simd;

template <int D>
void expect_same_rates(int kernel, int viscosity, int diffusion, bool mirror) {
  const FusedRowsRestorer restore;
  SolverSettings s;
  s.dimension = D;
  s.dp = 0.01;
  s.h = std::sqrt(double(D)) * s.dp;
  s.speed_of_sound = 20;
  s.kernel = kernel;
  s.viscosity = viscosity;
  s.visco = viscosity == 1 ? 0.1 : 1e-3;
  s.density_diffusion = diffusion;
  s.density_diffusion_value = 0.1;
  PhysicsParams<D> params = make_physics_params<D>(s);
  params.mirror_y0 = mirror;
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
  SCOPED_TRACE(precision == PairPrecision::Double ? "double pair terms" : "mixed pair terms");
  params.pair_precision = precision;
  const ParticleArrays<D> initial = jittered_block<D>(D == 2 ? 50 : 14, 3, s.dp);
  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = -0.05;
    hi[a] = 0.5;
  }
  // Cells of 2h and of h (the solver's usual choice): the rows differ, the
  // pairs and their order are the same for both loops.
  // Fast with each row filter the CPU has, with the filter-and-fill and with
  // the neighbour list and fill_block, then ordered.
  for (int reach : {1, 2})
  for (const fast_rates_detail::RowSimd simd : supported_row_simd())
  for (int variant = 0; variant < 3; ++variant) {
    const CpuForceLoop loop = variant < 2 ? CpuForceLoop::Fast : CpuForceLoop::Ordered;
    fast_rates_detail::set_fused_rows_enabled(variant == 0);
    fast_rates_detail::set_row_simd(simd);
    SCOPED_TRACE(fast_rates_detail::row_simd_name(simd));
    SCOPED_TRACE(variant == 0 ? "fast, fused rows" : (variant == 1 ? "fast, list and fill" : "ordered"));
    SCOPED_TRACE(reach == 1 ? "cells of 2h" : "cells of h");
    const auto shape = make_grid_shape<D>(lo, hi, 2 * params.h, reach);
    CpuBackend<D> fast(initial), reference(initial);
    fast.set_force_loop(loop);
    reference.set_force_loop(CpuForceLoop::Reference);
    fast.sort(shape);
    reference.sort(shape);
    const RateSummary rf = fast.compute_rates(params);
    const RateSummary rr = reference.compute_rates(params);
    EXPECT_EQ(rf.min_force_dt, rr.min_force_dt);
    EXPECT_EQ(rf.min_courant_dt, rr.min_courant_dt);
    EXPECT_EQ(rf.max_acceleration, rr.max_acceleration);
    EXPECT_EQ(rf.non_finite, rr.non_finite);
    const ParticleArrays<D>& a = fast.host_particles();
    const ParticleArrays<D>& b = reference.host_particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.id[k], b.id[k]);
      for (int c = 0; c < D; ++c) ASSERT_EQ(a.acceleration_at(k)[c], b.acceleration_at(k)[c]) << "k " << k;
      ASSERT_EQ(a.density_rate_at(k), b.density_rate_at(k)) << "k " << k;
    }
    EXPECT_GT(rr.max_acceleration, 20.0);  // not vacuous: the random state gives large forces
  }
  }
}

TEST(FastLoop, EqualsReference2DWendlandArtificialMolteni) { expect_same_rates<2>(2, 1, 1, false); }
TEST(FastLoop, EqualsReference2DCubicLaminar) { expect_same_rates<2>(1, 2, 0, false); }
TEST(FastLoop, EqualsReference3DCubicFourtakas) { expect_same_rates<3>(1, 1, 2, false); }
TEST(FastLoop, EqualsReference3DWendlandFourtakasFullMirror) { expect_same_rates<3>(2, 1, 3, true); }

/// Each vector row filter the CPU has (AVX2, AVX-512) against the scalar one
/// on random rows: the same neighbour list, element for element, for every
/// row length (tails of 0 to 7), with and without the fluid-only test and
/// the mirror. On a CPU with neither the scalar filter is the only one: skipped.
template <int D>
void expect_same_row_lists() {
  std::vector<std::pair<std::string, fast_rates_detail::RowFilter<D>>> filters;
  for (const fast_rates_detail::RowSimd simd : supported_row_simd())
    if (const auto f = fast_rates_detail::row_filter<D>(simd)) filters.emplace_back(fast_rates_detail::row_simd_name(simd), f);
#if defined(DAMSPH_TEST_EMULATED_AVX512)
  filters.emplace_back("AVX-512 emulated (SIMDe)", testing_support::emulated_avx512_row_filter<D>());
#endif
  for (const auto& [filter_name, vector_filter] : filters) {
  SCOPED_TRACE(filter_name);
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1, 1);
  const std::size_t n = 300;
  std::vector<Real> coordinate[D];
  for (auto& c : coordinate) c.resize(n);
  // Exactly n kinds (no padding): the filters must read none past the array.
  std::vector<ParticleKind> kind(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < D; ++a) coordinate[a][k] = 0.05 * u(rng);
    kind[k] = u(rng) > -0.4 ? ParticleKind::Fluid : (u(rng) > 0 ? ParticleKind::FixedBound : ParticleKind::MovingBound);
  }
  coordinate[0][17] = 0.01;  // a candidate at the particle's own place: r2 = 0, never kept
  for (int a = 1; a < D; ++a) coordinate[a][17] = 0.0;
  const Real* coords[D];
  for (int a = 0; a < D; ++a) coords[a] = coordinate[a].data();
  Vec<D> x;
  x[0] = 0.01;
  for (int a = 1; a < D; ++a) x[a] = 0.0;
  const Real support2 = 0.03 * 0.03;
  std::size_t kept = 0;
  using fast_rates_detail::KindSelect;
  for (const KindSelect kinds : {KindSelect::Any, KindSelect::Fluid})
    for (const bool mirrored : {false, true})
      for (std::uint32_t b = 0; b < 9; ++b)
        // Row ends every 13 (all tails mod 8), and the array's end (the
        // vector filters must read nothing past it).
        for (std::uint32_t e = b; e <= n; e = (e == n ? n + 1 : std::min<std::uint32_t>(e + 13, n))) {
          std::vector<std::uint32_t> a_list(n + 8, 0xffffffffu), b_list(n + 8, 0xffffffffu);
          std::vector<Real> r2(n);
          const std::uint32_t m0 = 3;  // appended after earlier rows' entries
          const auto scalar = kinds == KindSelect::Fluid ? &fast_rates_detail::filter_row<D, KindSelect::Fluid>
                                                         : &fast_rates_detail::filter_row<D, KindSelect::Any>;
          const std::uint32_t ma = scalar(x, coords, kind.data(), mirrored, support2, b, e, r2.data(), a_list.data(), m0);
          const std::uint32_t mb =
              vector_filter(x, coords, kind.data(), std::uint32_t(n), kinds, mirrored, support2, b, e,
                            b_list.data(), m0);
          ASSERT_EQ(ma, mb) << "b " << b << " e " << e;
          for (std::uint32_t k = m0; k < ma; ++k) ASSERT_EQ(a_list[k], b_list[k]) << "k " << k;
          kept += ma - m0;
        }
  EXPECT_GT(kept, 1000u);  // not vacuous: rows do hold neighbours
  }
  if (filters.empty()) GTEST_SKIP() << "neither AVX2 nor AVX-512 on this CPU, nor SIMDe: the scalar row filter runs";
}

TEST(FastLoop, VectorRowFilterEqualsScalar2D) { expect_same_row_lists<2>(); }
TEST(FastLoop, VectorRowFilterEqualsScalar3D) { expect_same_row_lists<3>(); }

/// Random candidates for the filter-and-fill tests: n particles in a box of
/// 0.1 m (a support of 0.035 m keeps about a sixth of them in 3D), random
/// fields, three in ten of them boundary particles. The arrays have exactly
/// n entries: the vector fills must read nothing past them. (src points
/// into the arrays: not copyable.)
template <int D>
struct RandomCandidates {
  RandomCandidates(const RandomCandidates&) = delete;
  RandomCandidates& operator=(const RandomCandidates&) = delete;
  explicit RandomCandidates(std::uint32_t count, unsigned seed) : n(count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (auto& c : coordinate) c.resize(n);
    position.resize(n);
    velocity.resize(n);
    density.resize(n);
    pressure_term.resize(n);
    sound.resize(n);
    kind.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) {
      for (int a = 0; a < D; ++a) {
        coordinate[a][k] = position[k][a] = 0.05 * u(rng);
        velocity[k][a] = u(rng);
      }
      density[k] = 1000 * (1 + 0.01 * u(rng));
      pressure_term[k] = static_cast<float>(0.4 * (1 + u(rng)));
      sound[k] = static_cast<float>(20 * (1 + 0.01 * u(rng)));
      kind[k] = u(rng) > -0.4 ? ParticleKind::Fluid : ParticleKind::FixedBound;
    }
    for (int a = 0; a < D; ++a) coords[a] = src.coordinate[a] = coordinate[a].data();
    src.velocity = velocity.data();
    src.density = density.data();
    src.pressure_term = pressure_term.data();
    src.sound = sound.data();
    src.kind = kind.data();
    src.size = n;
    for (int a = 0; a < D; ++a) {
      x[a] = 0.01 * (a + 1);
      side.velocity[a] = 0.3 * (a + 1);
    }
    side.density = 1003.5;
    side.sound_speed = 20.1;
    side.pressure_term = 0.45;
  }
  /// The list and fill_block of the candidates [b, e) of the kinds selected, at `at`.
  std::uint32_t list_and_fill(fast_rates_detail::KindSelect kinds, bool mirrored, std::uint32_t b,
                              std::uint32_t e, fast_rates_detail::NeighbourBlock<D, float>& blk,
                              std::uint32_t at) const {
    using fast_rates_detail::KindSelect;
    std::vector<std::uint32_t> list(n + 8);
    std::vector<Real> r2(n);
    const std::uint32_t m =
        kinds == KindSelect::Fluid
            ? fast_rates_detail::filter_row<D, KindSelect::Fluid>(x, coords, kind.data(), mirrored, support2, b,
                                                                  e, r2.data(), list.data(), 0)
            : fast_rates_detail::filter_row<D, KindSelect::Any>(x, coords, kind.data(), mirrored, support2, b, e,
                                                                r2.data(), list.data(), 0);
    fast_rates_detail::fill_block<D, float>(x, side, list.data(), m, mirrored, position.data(), velocity.data(),
                                            density.data(), pressure_term.data(), sound.data(), kind.data(),
                                            blk, at);
    return at + m;
  }

  std::uint32_t n;
  std::vector<Real> coordinate[D];
  std::vector<Vec<D>> position, velocity;
  std::vector<Real> density;
  std::vector<float> pressure_term, sound;
  std::vector<ParticleKind> kind;
  fast_rates_detail::RowSources<D> src{};
  const Real* coords[D];
  Vec<D> x;
  PairSide<D> side{};
  Real support2 = 0.035 * 0.035;
};

/// The filter-and-fill variants the CPU has: (name, function, the kinds it
/// keeps, whether it writes the index).
template <int D>
struct RowsToBlockVariant {
  const char* name;
  fast_rates_detail::RowsToBlock<D> fill;
  fast_rates_detail::KindSelect kinds;
  bool indexed;
};
template <int D>
std::vector<RowsToBlockVariant<D>> rows_to_block_variants() {
  using namespace fast_rates_detail;
  std::vector<RowsToBlockVariant<D>> v;
  for (const RowSimd simd : supported_row_simd()) {
    if (!rows_to_block<D>(simd)) continue;
    v.push_back({row_simd_name(simd), rows_to_block<D>(simd, false), KindSelect::Any, false});
    v.push_back({row_simd_name(simd), rows_to_block<D>(simd, true), KindSelect::Any, true});
    v.push_back({row_simd_name(simd), fluid_rows_to_block<D>(simd), KindSelect::Fluid, true});
  }
#if defined(DAMSPH_TEST_EMULATED_AVX512)
  // (An AVX-512 CPU runs the AVX2 fluid-only fill: no AVX-512 one to emulate.)
  v.push_back({"AVX-512 emulated (SIMDe)", testing_support::emulated_avx512_rows_to_block<D>(false), KindSelect::Any, false});
  v.push_back({"AVX-512 emulated (SIMDe)", testing_support::emulated_avx512_rows_to_block<D>(true), KindSelect::Any, true});
#endif
  return v;
}

/// Every field of blk from pair k on (and a's scalars) set to a value no
/// fill writes.
template <int D>
void poison_from(fast_rates_detail::NeighbourBlock<D, float>& blk, std::uint32_t k) {
  for (std::uint32_t q = k; q < blk.kChunk; ++q) {
    for (int c = 0; c < D; ++c) blk.rab[c][q] = blk.vab[c][q] = -7.5f;
    blk.rho_b[q] = blk.rho_diff[q] = blk.rho_sum[q] = blk.pressure_sum[q] = blk.sound_b[q] = blk.fluid[q] = -7.5f;
    blk.index[q] = 0xFFFFFFFFu;
  }
  blk.rho_a = blk.sound_a = -1.0f;  // each fill writes a's scalars
}

/// The fields of two blocks over [0, m), bit for bit.
template <int D>
void each_block_field(const fast_rates_detail::NeighbourBlock<D, float>& lhs,
                      const fast_rates_detail::NeighbourBlock<D, float>& rhs, std::uint32_t m, bool indexed,
                      const std::string& where) {
  const auto same = [&](const float* want, const float* have, const char* field) {
    for (std::uint32_t k = 0; k < m; ++k)
      ASSERT_EQ(std::memcmp(want + k, have + k, sizeof(float)), 0)
          << field << " pair " << k << " (" << where << "): " << want[k] << " vs " << have[k];
  };
  for (int c = 0; c < D; ++c) {
    same(lhs.rab[c], rhs.rab[c], "rab");
    same(lhs.vab[c], rhs.vab[c], "vab");
  }
  same(lhs.rho_b, rhs.rho_b, "rho_b");
  same(lhs.rho_diff, rhs.rho_diff, "rho_diff");
  same(lhs.rho_sum, rhs.rho_sum, "rho_sum");
  same(lhs.pressure_sum, rhs.pressure_sum, "pressure_sum");
  same(lhs.sound_b, rhs.sound_b, "sound_b");
  same(lhs.fluid, rhs.fluid, "fluid");
  if (indexed) {
    for (std::uint32_t k = 0; k < m; ++k) ASSERT_EQ(lhs.index[k], rhs.index[k]) << "index pair " << k << " (" << where << ")";
  }
  ASSERT_EQ(lhs.rho_a, rhs.rho_a);
  ASSERT_EQ(lhs.sound_a, rhs.sound_a);
}

/// Each filter-and-fill the CPU has (AVX2, AVX-512; plain, indexed and
/// fluid-only) against the scalar filter_row + fill_block on random rows:
/// the same block, field for field and bit for bit, for every row length
/// (tails of 0 to 7) and start, with and without the mirror, appended after
/// earlier pairs. The candidates' fields are random, so a lane taken from
/// the wrong candidate shows.
template <int D>
void expect_same_row_blocks() {
  using Block = fast_rates_detail::NeighbourBlock<D, float>;
  const std::uint32_t n = 200;  // a row of up to n candidates fits a block (kChunk 256)
  const RandomCandidates<D> cand(n, 17);
  const auto variants = rows_to_block_variants<D>();
  std::size_t kept = 0;
  for (const auto& variant : variants) {
    SCOPED_TRACE(std::string(variant.name) + (variant.indexed ? ", indexed" : "") +
                 (variant.kinds == fast_rates_detail::KindSelect::Fluid ? ", fluid only" : ""));
    static Block expected, got;  // static: 14 KB each, off the stack
    for (const bool mirrored : {false, true})
      for (std::uint32_t b = 0; b < 9; ++b)
        // Row ends every 13 (all tails mod 8), and the array's end (the
        // vector filters must read nothing past it).
        for (std::uint32_t e = b; e <= n; e = (e == n ? n + 1 : std::min<std::uint32_t>(e + 13, n))) {
          // 5 earlier pairs (the same in both blocks), then the row's.
          const std::uint32_t m0 = 5;
          cand.list_and_fill(variant.kinds, mirrored, 0, 40, expected, 0);
          std::memcpy(&got, &expected, sizeof got);
          poison_from(got, m0);  // what the fill must write
          const std::uint32_t me = cand.list_and_fill(variant.kinds, mirrored, b, e, expected, m0);
          fast_rates_detail::CandidateRows rows;
          rows.add(b, e);
          auto at = fast_rates_detail::RowsCursor::start(rows);
          const std::uint32_t mg = variant.fill(cand.x, cand.side, cand.src, mirrored, cand.support2, rows, at, got, m0);
          ASSERT_TRUE(at.done(rows));
          ASSERT_EQ(mg, me) << "b " << b << " e " << e;
          each_block_field<D>(expected, got, me, variant.indexed, "b " + std::to_string(b) + ", e " + std::to_string(e));
          kept += me - m0;
        }
  }
  if (variants.empty()) GTEST_SKIP() << "neither AVX2 nor AVX-512 on this CPU, nor SIMDe: filter, list and fill_block run";
  EXPECT_GT(kept, 1000u);  // not vacuous: rows do hold neighbours
}

/// The same over many rows in one call, more pairs than a block holds: the
/// fill returns where the next piece may not fit, and after the caller has
/// emptied the block goes on from there; at each return its block equals
/// the one append_rows_in_pieces builds with the list and fill_block (the
/// pair-once and fast loops' scalar path), so the blocks are summed at the
/// same points.
template <int D>
void expect_same_blocks_over_rows() {
  using Block = fast_rates_detail::NeighbourBlock<D, float>;
  const std::uint32_t n = 2000;
  RandomCandidates<D> cand(n, 29);
  cand.support2 = 0.06 * 0.06;  // most candidates kept: several blocks per call
  const auto variants = rows_to_block_variants<D>();
  std::mt19937 rng(5);
  std::size_t flushes = 0;
  for (const auto& variant : variants) {
    SCOPED_TRACE(std::string(variant.name) + (variant.indexed ? ", indexed" : "") +
                 (variant.kinds == fast_rates_detail::KindSelect::Fluid ? ", fluid only" : ""));
    static Block expected, got;
    for (int trial = 0; trial < 40; ++trial) {
      // Up to kMax rows of random starts and lengths (up to 600: pieces of
      // 248), some empty.
      fast_rates_detail::CandidateRows rows;
      const auto count = std::uniform_int_distribution<std::uint32_t>(1, fast_rates_detail::CandidateRows::kMax)(rng);
      for (std::uint32_t r = 0; r < count; ++r) {
        const std::uint32_t b = std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng);
        const std::uint32_t len = std::uniform_int_distribution<std::uint32_t>(0, trial % 2 ? 600 : 40)(rng);
        rows.add(b, std::min(n, b + len));
      }
      const bool mirrored = trial % 3 == 0;
      auto at_expected = fast_rates_detail::RowsCursor::start(rows);
      auto at_got = at_expected;
      std::uint32_t m_expected = 3, m_got = 3;  // a few pairs already in the block
      cand.list_and_fill(variant.kinds, mirrored, 0, 40, expected, 0);
      std::memcpy(&got, &expected, sizeof got);
      poison_from(got, m_got);
      while (true) {
        m_expected = fast_rates_detail::append_rows_in_pieces<Block::kChunk>(
            rows, at_expected, m_expected, [&](std::uint32_t b, std::uint32_t e, std::uint32_t at) {
              return cand.list_and_fill(variant.kinds, mirrored, b, e, expected, at);
            });
        m_got = variant.fill(cand.x, cand.side, cand.src, mirrored, cand.support2, rows, at_got, got, m_got);
        ASSERT_EQ(m_got, m_expected) << "trial " << trial;
        ASSERT_EQ(at_got.row, at_expected.row);
        ASSERT_EQ(at_got.k, at_expected.k);
        each_block_field<D>(expected, got, m_expected, variant.indexed, "trial " + std::to_string(trial));
        if (at_got.done(rows)) break;
        ASSERT_LE(m_got, Block::kChunk);
        ++flushes;
        m_expected = m_got = 0;  // the caller sums and empties the block
        poison_from(got, 0);
      }
    }
  }
  if (variants.empty()) GTEST_SKIP() << "neither AVX2 nor AVX-512 on this CPU, nor SIMDe: filter, list and fill_block run";
  EXPECT_GT(flushes, 20u);  // not vacuous: the calls do stop for full blocks
}

TEST(FastLoop, VectorRowBlockEqualsListAndFill2D) { expect_same_row_blocks<2>(); }
TEST(FastLoop, VectorRowBlockEqualsListAndFill3D) { expect_same_row_blocks<3>(); }
TEST(FastLoop, VectorBlocksOverRowsEqualListAndFill2D) { expect_same_blocks_over_rows<2>(); }
TEST(FastLoop, VectorBlocksOverRowsEqualListAndFill3D) { expect_same_blocks_over_rows<3>(); }

/// 700 fluid particles packed into one cell of h: every particle has 699
/// neighbours in one row of cells, more than a neighbour block holds, so the
/// fast loop splits rows and sums the block several times per particle. Still
/// bit for bit the reference's rates.
TEST(FastLoop, DenseClusterEqualsReference) {
  const FusedRowsRestorer restore;
  SolverSettings s;
  s.dimension = 3;
  s.dp = 0.01;
  s.h = std::sqrt(3.0) * s.dp;
  s.speed_of_sound = 20;
  s.kernel = 1;
  s.density_diffusion = 2;
  PhysicsParams<3> params = make_physics_params<3>(s);
  const ParticleArrays<3> initial = testing_support::dense_cluster(s.h);
  const auto shape = make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{0.5, 0.5, 0.5}}, 2 * params.h, 2);
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed})
    for (const fast_rates_detail::RowSimd simd : supported_row_simd())
    for (bool fused : {true, false}) {
      SCOPED_TRACE(fast_rates_detail::row_simd_name(simd));
      SCOPED_TRACE(fused ? "fused rows" : "list and fill");
      params.pair_precision = precision;
      fast_rates_detail::set_fused_rows_enabled(fused);
      fast_rates_detail::set_row_simd(simd);
      CpuBackend<3> fast(initial), reference(initial);
      fast.set_force_loop(CpuForceLoop::Fast);
      reference.set_force_loop(CpuForceLoop::Reference);
      fast.sort(shape);
      reference.sort(shape);
      fast.compute_rates(params);
      reference.compute_rates(params);
      const ParticleArrays<3>& a = fast.host_particles();
      const ParticleArrays<3>& b = reference.host_particles();
      for (std::size_t k = 0; k < a.size(); ++k) {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(a.acceleration_at(k)[c], b.acceleration_at(k)[c]) << "k " << k;
        ASSERT_EQ(a.density_rate_at(k), b.density_rate_at(k)) << "k " << k;
      }
    }
}

/// The benchmark dam break (coarse) run with each loop: positions, velocities
/// and densities after some steps, bit for bit, in each pair precision.
void expect_same_run(const char* scheme, int steps, PairPrecision precision) {
  CaseSpec spec = read_case_text(benchmark_case_xml(scheme), "bench-dambreak3d.xml", 0.03);
  const InitialParticles initial = build_particles(spec);
  SolverSettings settings = resolve_settings(spec, initial);
  settings.pair_precision = static_cast<int>(precision);
  const CpuForceLoop saved = default_cpu_force_loop();
  set_default_cpu_force_loop(CpuForceLoop::Reference);
  Simulation<3> reference(settings, initial, "cpu");
  set_default_cpu_force_loop(CpuForceLoop::Fast);
  Simulation<3> fast(settings, initial, "cpu");
  set_default_cpu_force_loop(saved);
  for (int k = 0; k < steps; ++k) {
    reference.step();
    fast.step();
  }
  EXPECT_EQ(fast.counters().time, reference.counters().time);
  const ParticleArrays<3>& a = fast.particles();
  const ParticleArrays<3>& b = reference.particles();
  ASSERT_EQ(a.size(), b.size());
  double max_speed = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.id[k], b.id[k]);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(a.position[k][c], b.position[k][c]) << "k " << k;
      ASSERT_EQ(a.velocity[k][c], b.velocity[k][c]) << "k " << k;
    }
    ASSERT_EQ(a.density[k], b.density[k]) << "k " << k;
    max_speed = std::max(max_speed, norm(a.velocity[k]));
  }
  EXPECT_GT(max_speed, 0.05);  // the column has started to fall
}

TEST(FastLoop, DamBreakRunEqualsReferenceVerletCubic) {
  expect_same_run("verlet-cubic", 60, PairPrecision::Double);
  expect_same_run("verlet-cubic", 60, PairPrecision::Mixed);
}
TEST(FastLoop, DamBreakRunEqualsReferenceSymplecticWendland) {
  expect_same_run("symplectic-wendland", 30, PairPrecision::Double);
  expect_same_run("symplectic-wendland", 30, PairPrecision::Mixed);
}

/// The regression outputs of the default path (fast loop, mixed precision)
/// against the unoptimised one (reference loop, double pair terms): the
/// benchmark dam break at dp = 0.03 m run to t = 0.2 s (the column is
/// collapsing, the front at 0.6 m, 2 m/s), every fluid particle and the front.
void expect_mixed_run_matches_double(const char* scheme, CpuForceLoop loop = CpuForceLoop::Fast) {
  CaseSpec spec = read_case_text(benchmark_case_xml(scheme), "bench-dambreak3d.xml", 0.03);
  const InitialParticles initial = build_particles(spec);
  SolverSettings settings = resolve_settings(spec, initial);
  const CpuForceLoop saved = default_cpu_force_loop();
  settings.pair_precision = static_cast<int>(PairPrecision::Double);
  set_default_cpu_force_loop(CpuForceLoop::Reference);
  Simulation<3> reference(settings, initial, "cpu");
  settings.pair_precision = static_cast<int>(PairPrecision::Mixed);
  set_default_cpu_force_loop(loop);
  Simulation<3> fast(settings, initial, "cpu");
  set_default_cpu_force_loop(saved);
  const double t_end = 0.2;
  while (reference.counters().time < t_end) reference.step();
  while (fast.counters().time < t_end) fast.step();
  const ParticleArrays<3>& a = fast.particles();
  const ParticleArrays<3>& b = reference.particles();
  ASSERT_EQ(a.size(), b.size());
  // By id (the two runs sort alike only while they agree to the bit).
  std::vector<std::size_t> at(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) at[b.id[k]] = k;
  double max_dx = 0, max_dv = 0, max_drho = 0, front_a = -1e9, front_b = -1e9, max_speed = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::size_t m = at[a.id[k]];
    if (a.kind[k] != ParticleKind::Fluid) continue;
    max_dx = std::max(max_dx, norm(a.position[k] - b.position[m]));
    max_dv = std::max(max_dv, norm(a.velocity[k] - b.velocity[m]));
    max_drho = std::max(max_drho, std::abs(a.density[k] - b.density[m]));
    front_a = std::max(front_a, a.position[k][0]);
    front_b = std::max(front_b, b.position[m][0]);
    max_speed = std::max(max_speed, norm(b.velocity[m]));
  }
  // The rates differ by float rounding (a few 1e-7 of their terms' sizes,
  // ForceLoop.EqualsBruteForce*), and a dam break amplifies a perturbation as
  // it runs, so the two runs part slowly. Measured when written (t = 0.2 s,
  // this machine): positions 4.6e-8 m (1.5e-6 dp), velocities 1.2e-6 m/s
  // (6.6e-7 of the largest speed), densities 3.0e-5 kg/m3 (at t = 0.3 s
  // 6.7e-8 m, 7.3e-6 m/s, 1.1e-4 kg/m3). The bounds leave a factor ~20-150
  // for other compilers' rounding and the growth of the perturbation:
  // positions 3e-5 dp, velocities 1e-4 of the largest speed,
  // densities 5e-3 kg/m3 (5e-6 relative), the front 3e-5 dp. They are 4-5
  // orders of magnitude below the method's own error at this dp (of order dp
  // in the front, percents in velocity), and a missed or wrong pair term
  // would exceed them within a step.
  std::printf("    mixed (%s loop) vs double at t = %.3f s: max |dx| %.3g m, max |dv| %.3g m/s (max speed %.3g), "
              "max |drho| %.3g kg/m3, front %.4f vs %.4f m\n",
              cpu_force_loop_name(loop), fast.counters().time, max_dx, max_dv, max_speed, max_drho, front_a,
              front_b);
  EXPECT_GT(max_speed, 1.0);  // not vacuous: the column is collapsing
  EXPECT_LT(max_dx, 3e-5 * settings.dp);
  EXPECT_LT(max_dv, 1e-4 * max_speed);
  EXPECT_LT(max_drho, 5e-3);
  EXPECT_LT(std::abs(front_a - front_b), 3e-5 * settings.dp);
  EXPECT_GT(max_dx, 0.0);  // the runs did differ: the mixed path ran
}

TEST(FastLoop, MixedPrecisionRunMatchesDoubleVerletCubic) {
  expect_mixed_run_matches_double("verlet-cubic");
}
TEST(FastLoop, MixedPrecisionRunMatchesDoubleSymplecticWendland) {
  expect_mixed_run_matches_double("symplectic-wendland");
}
// The same bounds for the pair-once loop (rates_pair_once.hpp), whose sums
// run in another order and sum the scattered terms in float.
TEST(FastLoop, PairOnceMixedRunMatchesDoubleVerletCubic) {
  expect_mixed_run_matches_double("verlet-cubic", CpuForceLoop::PairOnce);
}
TEST(FastLoop, PairOnceMixedRunMatchesDoubleSymplecticWendland) {
  expect_mixed_run_matches_double("symplectic-wendland", CpuForceLoop::PairOnce);
}

}  // namespace
}  // namespace damsph
