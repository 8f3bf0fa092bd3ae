// Helpers of the CPU force loops' tests (test_cpu_fast_loop.cpp,
// test_cpu_pair_once.cpp).
#pragma once

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "backends/cpu/rates_fast.hpp"
#include "backends/particle_arrays.hpp"

namespace damsph::testing_support {

/// A jittered lattice of fluid over a floor of boundary particles (and, with
/// side_wall, beside a wall of them at x = 0) with random velocities and
/// densities, some of them within 2h of y = 0. The lattice's nodes are at
/// dp (i + offset) before the jitter.
template <int D>
ParticleArrays<D> jittered_block(std::size_t per_axis, unsigned seed, Real dp, bool side_wall = false,
                                 Real offset = 0.5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-1, 1);
  ParticleArrays<D> p;
  std::size_t count = 1;
  for (int a = 0; a < D; ++a) count *= per_axis;
  p.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t rest = k;
    for (int a = 0; a < D; ++a) {
      p.position[k][a] = dp * (Real(rest % per_axis) + offset) + 0.2 * dp * u(rng);
      rest /= per_axis;
      p.velocity[k][a] = 0.5 * u(rng);
    }
    const bool wall = p.position[k][D - 1] < 1.5 * dp || (side_wall && p.position[k][0] < 1.5 * dp);
    p.kind[k] = wall ? ParticleKind::FixedBound : ParticleKind::Fluid;
    if (wall) p.velocity[k] = Vec<D>::zero();
    p.density[k] = 1000 * (1 + 0.01 * u(rng));
    p.id[k] = static_cast<std::uint32_t>(k);
  }
  return p;
}

/// Restores the fast loops' use of the fused rows and their row filters when
/// a test ends (also when an assertion leaves it early).
struct FusedRowsRestorer {
  ~FusedRowsRestorer() {
    fast_rates_detail::set_fused_rows_enabled(true);
    fast_rates_detail::set_row_simd(fast_rates_detail::best_row_simd());
  }
};

/// The row filters' instruction sets this CPU can run (scalar always), so
/// that each is checked on a machine that has it (an AVX-512 machine runs
/// the AVX2 ones too).
inline std::vector<fast_rates_detail::RowSimd> supported_row_simd() {
  using fast_rates_detail::RowSimd;
  std::vector<RowSimd> out;
  for (RowSimd s : {RowSimd::Scalar, RowSimd::Avx2, RowSimd::Avx512})
    if (fast_rates_detail::row_simd_supported(s)) out.push_back(s);
  return out;
}

#if defined(DAMSPH_TEST_EMULATED_AVX512)
/// The AVX-512 row filter and filter-and-fill (rates_avx512.inl) with the
/// intrinsics emulated in portable code (tests/avx512_emulated.cpp, SIMDe):
/// what an AVX-512 CPU runs, checkable here.
template <int D>
fast_rates_detail::RowFilter<D> emulated_avx512_row_filter();
template <int D>
fast_rates_detail::RowsToBlock<D> emulated_avx512_rows_to_block(bool indexed);
#endif

/// Calls f() with each row filter this CPU can run and with the fused rows
/// on and off, each named in the failures' trace.
template <class F>
void for_each_row_variant(F&& f) {
  for (const fast_rates_detail::RowSimd simd : supported_row_simd())
    for (bool fused : {true, false}) {
      SCOPED_TRACE(fast_rates_detail::row_simd_name(simd));
      SCOPED_TRACE(fused ? "fused rows" : "list and fill");
      fast_rates_detail::set_row_simd(simd);
      fast_rates_detail::set_fused_rows_enabled(fused);
      f();
    }
}

/// 700 fluid particles packed into the cell (11, 11, 11) of side h, with
/// random velocities and densities: every particle has 699 neighbours in one
/// row of cells, more than a neighbour block holds.
inline ParticleArrays<3> dense_cluster(Real h) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(0, 1);
  ParticleArrays<3> p;
  p.resize(700);
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      p.position[k][a] = h * (11.6 + 0.35 * u(rng));
      p.velocity[k][a] = u(rng) - 0.5;
    }
    p.kind[k] = ParticleKind::Fluid;
    p.density[k] = 1000 * (1 + 0.01 * u(rng));
    p.id[k] = static_cast<std::uint32_t>(k);
  }
  return p;
}

}  // namespace damsph::testing_support
