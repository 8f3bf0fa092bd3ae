// Oracles for the pair-once CPU force loop (rates_pair_once.hpp): the
// reference gather loop's rates within what the other order of the sums and
// the accumulation of the scattered terms in the pair scalar explain, the
// reference's time step to the last bit, the same rates for any number of
// threads, and whole runs close to the reference's.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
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
PhysicsParams<D> params_for(int kernel, int diffusion, bool mirror, Real dp) {
  SolverSettings s;
  s.dimension = D;
  s.dp = dp;
  s.h = std::sqrt(double(D)) * s.dp;
  s.speed_of_sound = 20;
  s.kernel = kernel;
  s.viscosity = 1;
  s.visco = 0.1;
  s.density_diffusion = diffusion;
  s.density_diffusion_value = 0.1;
  PhysicsParams<D> params = make_physics_params<D>(s);
  params.mirror_y0 = mirror;
  return params;
}

/// The largest |x| over the fluid particles of a field (the scale of the
/// rates' differences below).
template <int D, class F>
Real fluid_max(const ParticleArrays<D>& p, F field) {
  Real m = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.kind[k] == ParticleKind::Fluid) m = std::max(m, std::abs(field(k)));
  return m;
}

/// The bound on the rates' error with float pair terms, relative to the
/// largest rate of the case: the scattered terms of a particle (about 80
/// here, up to 350 in the dense cluster) are summed in float, and recursive
/// summation of n terms errs by about sqrt(n) u times the partial sums' size
/// for rounding errors of random sign (Higham 2002, Accuracy and Stability of
/// Numerical Algorithms, sec. 4.2), u = 6e-8: 0.5e-6 to 1.1e-6 for partial
/// sums of the largest rate's size. The worst-case bound n u is 20 times
/// larger, and met by no SPH sum.
constexpr Real kScatteredFloatSum = 2e-6;

/// Rates of one evaluation with the given loop (and pair precision) after a sort.
template <int D>
struct Evaluated {
  ParticleArrays<D> particles;
  RateSummary summary;
};
template <int D>
Evaluated<D> evaluate(const ParticleArrays<D>& initial, const CellGridShape<D>& shape,
                      const PhysicsParams<D>& params, CpuForceLoop loop) {
  CpuBackend<D> backend(initial);
  backend.set_force_loop(loop);
  backend.sort(shape);
  const RateSummary s = backend.compute_rates(params);
  return Evaluated<D>{backend.host_particles(), s};
}

/// The largest |acceleration| and |density rate| of the fluid particles.
template <int D>
std::pair<Real, Real> rate_scales(const ParticleArrays<D>& e) {
  return {fluid_max(e, [&](std::size_t k) { return norm(e.acceleration_at(k)); }),
          fluid_max(e, [&](std::size_t k) { return e.density_rate_at(k); })};
}

/// max over particles of |a - b| for the acceleration and the density rate
/// (fluid particles; a boundary particle's density rate is checked apart).
template <int D>
std::pair<Real, Real> max_differences(const ParticleArrays<D>& a, const ParticleArrays<D>& b) {
  Real da = 0, dr = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.kind[k] != ParticleKind::Fluid) continue;
    da = std::max(da, norm(a.acceleration_at(k) - b.acceleration_at(k)));
    dr = std::max(dr, std::abs(a.density_rate_at(k) - b.density_rate_at(k)));
  }
  return {da, dr};
}

template <int D>
void expect_rates_match_reference(int kernel, int diffusion, bool mirror) {
  const FusedRowsRestorer restore;
  const Real dp = 0.01;
  PhysicsParams<D> params = params_for<D>(kernel, diffusion, mirror, dp);
  const ParticleArrays<D> initial = jittered_block<D>(D == 2 ? 50 : 14, 3, dp, true);
  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = -0.05;
    hi[a] = 0.5;
  }
  for (int reach : {1, 2}) {
    SCOPED_TRACE(reach == 1 ? "cells of 2h" : "cells of h");
    const auto shape = make_grid_shape<D>(lo, hi, 2 * params.h, reach);
    params.pair_precision = PairPrecision::Double;
    const Evaluated<D> exact = evaluate(initial, shape, params, CpuForceLoop::Reference);
    params.pair_precision = PairPrecision::Mixed;
    const Evaluated<D> mixed = evaluate(initial, shape, params, CpuForceLoop::Reference);
    const ParticleArrays<D>& e = exact.particles;
    const std::pair<Real, Real> scales = rate_scales(e);
    const Real acc_scale = scales.first, rate_scale = scales.second;
    // What the float pair terms alone cost (the gather loop in mixed precision).
    const std::pair<Real, Real> gather_error = max_differences(mixed.particles, e);
    const Real mixed_da = gather_error.first, mixed_dr = gather_error.second;
    EXPECT_LT(mixed_da, kScatteredFloatSum * acc_scale);
    for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
      SCOPED_TRACE(precision == PairPrecision::Double ? "double pair terms" : "mixed pair terms");
      params.pair_precision = precision;
      const Evaluated<D>& reference = precision == PairPrecision::Double ? exact : mixed;
      bool first = true;
      Evaluated<D> first_result;
      testing_support::for_each_row_variant([&] {
          const Evaluated<D> once = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
          const ParticleArrays<D>& a = once.particles;
          const ParticleArrays<D>& b = reference.particles;
          ASSERT_EQ(a.size(), b.size());
          for (std::size_t k = 0; k < a.size(); ++k) {
            ASSERT_EQ(a.id[k], b.id[k]);
            // A boundary particle's sum is the gather loops' own.
            if (a.kind[k] != ParticleKind::Fluid) {
              ASSERT_EQ(a.density_rate_at(k), b.density_rate_at(k)) << "k " << k;
            }
          }
          // The time step: h / max (c + |mu|), the gather loops' to the bit.
          EXPECT_EQ(once.summary.min_courant_dt, reference.summary.min_courant_dt);
          EXPECT_EQ(once.summary.non_finite, reference.summary.non_finite);
          EXPECT_NEAR(once.summary.max_acceleration, reference.summary.max_acceleration,
                      1e-6 * reference.summary.max_acceleration);
          const auto [da, dr] = max_differences(a, b);
          if (precision == PairPrecision::Double) {
            // Sums of about 10^2 double terms in another order: a few 1e-16
            // of the terms' sizes, which are at most a few times the largest
            // rate; 1e-12 of it leaves a margin of about 100.
            EXPECT_LT(da, 1e-12 * acc_scale);
            EXPECT_LT(dr, 1e-12 * rate_scale);
          } else {
            // Float terms, and the scattered ones (about half) summed in
            // float: against the exact (double) rates within
            // kScatteredFloatSum of the largest rate (measured when written:
            // 3e-7 to 4e-7 here, 1.0 to 2.7 times what the float terms alone
            // cost the gather loop; the SPH error is percents).
            const auto [ea, er] = max_differences(a, e);
            EXPECT_LT(ea, kScatteredFloatSum * acc_scale);
            EXPECT_LT(er, kScatteredFloatSum * rate_scale);
            std::printf("    mixed: |da| %.3g (gather loop %.3g), |drho/dt| %.3g (%.3g), of %.3g and %.3g\n",
                        ea, mixed_da, er, mixed_dr, acc_scale, rate_scale);
          }
          EXPECT_GT(reference.summary.max_acceleration, 20.0);  // not vacuous: large forces
          // The same rates with every row filter and fill: the loop's
          // result does not depend on the CPU's instruction set.
          if (first) {
            first_result = once;
            first = false;
            return;
          }
          for (std::size_t k = 0; k < a.size(); ++k) {
            for (int c = 0; c < D; ++c)
              ASSERT_EQ(a.acceleration_at(k)[c], first_result.particles.acceleration_at(k)[c]) << "k " << k;
            ASSERT_EQ(a.density_rate_at(k), first_result.particles.density_rate_at(k)) << "k " << k;
          }
      });
    }
  }
}

TEST(PairOnceLoop, RatesMatchReference3DCubicFourtakas) { expect_rates_match_reference<3>(1, 2, false); }
TEST(PairOnceLoop, RatesMatchReference3DWendlandFourtakasFullMirror) {
  expect_rates_match_reference<3>(2, 3, true);
}
TEST(PairOnceLoop, RatesMatchReference2DWendlandMolteni) { expect_rates_match_reference<2>(2, 1, false); }
TEST(PairOnceLoop, RatesMatchReference3DCubicNoDiffusionMirror) {
  expect_rates_match_reference<3>(1, 0, true);
}

/// 700 fluid particles packed into one cell of h (699 neighbours each, more
/// than a neighbour block holds: the blocks are summed and scattered several
/// times per particle), against the reference with the bounds above.
TEST(PairOnceLoop, DenseClusterMatchesReference) {
  const FusedRowsRestorer restore;
  PhysicsParams<3> params = params_for<3>(1, 2, false, 0.01);
  const ParticleArrays<3> initial = testing_support::dense_cluster(params.h);
  const auto shape = make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{0.5, 0.5, 0.5}}, 2 * params.h, 2);
  params.pair_precision = PairPrecision::Double;
  const Evaluated<3> exact = evaluate(initial, shape, params, CpuForceLoop::Reference);
  const Evaluated<3> once_double = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
  params.pair_precision = PairPrecision::Mixed;
  const Evaluated<3> mixed = evaluate(initial, shape, params, CpuForceLoop::Reference);
  testing_support::for_each_row_variant([&] {
      const Evaluated<3> once_mixed = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
      const ParticleArrays<3>& e = exact.particles;
      const auto [acc_scale, rate_scale] = rate_scales(e);
      const auto [dd_a, dd_r] = max_differences(once_double.particles, e);
      EXPECT_LT(dd_a, 1e-12 * acc_scale);  // as above (700 terms: still a margin of ~30)
      EXPECT_LT(dd_r, 1e-12 * rate_scale);
      const auto [gather_a, gather_r] = max_differences(mixed.particles, e);
      const auto [once_a, once_r] = max_differences(once_mixed.particles, e);
      std::printf("    dense: |da| %.3g (gather %.3g) of %.3g, |drho/dt| %.3g (gather %.3g) of %.3g\n", once_a,
                  gather_a, acc_scale, once_r, gather_r, rate_scale);
      // 4.7e-7 and 3.0e-7 of the largest rates when written (the gather
      // loop's float terms: 7e-8 and 6e-8): more terms are scattered.
      EXPECT_LT(once_a, kScatteredFloatSum * acc_scale);
      EXPECT_LT(once_r, kScatteredFloatSum * rate_scale);
      EXPECT_EQ(once_mixed.summary.min_courant_dt, mixed.summary.min_courant_dt);
      EXPECT_GT(acc_scale, 20.0);
  });
}

/// The dense cluster with every 10th particle a wall particle: each of those
/// 70 has 630 fluid neighbours, so its pairs fill the neighbour block
/// (kChunk 256) three times over, and its density rate, summed across the
/// blocks, must still be the gather loop's to the bit; the fluid rates as
/// in the dense cluster, the time step to the bit.
TEST(PairOnceLoop, DenseClusterWithWallParticlesMatchesReference) {
  const FusedRowsRestorer restore;
  PhysicsParams<3> params = params_for<3>(1, 2, false, 0.01);
  ParticleArrays<3> initial = testing_support::dense_cluster(params.h);
  for (std::size_t k = 0; k < initial.size(); k += 10) initial.kind[k] = ParticleKind::FixedBound;
  const auto shape = make_grid_shape<3>(Vec<3>{{0, 0, 0}}, Vec<3>{{0.5, 0.5, 0.5}}, 2 * params.h, 2);
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
    SCOPED_TRACE(precision == PairPrecision::Double ? "double pair terms" : "mixed pair terms");
    params.pair_precision = precision;
    const Evaluated<3> reference = evaluate(initial, shape, params, CpuForceLoop::Reference);
    testing_support::for_each_row_variant([&] {
      const Evaluated<3> once = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
      const ParticleArrays<3>& a = once.particles;
      const ParticleArrays<3>& b = reference.particles;
      int walls = 0;
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a.id[k], b.id[k]);
        if (a.kind[k] == ParticleKind::Fluid) continue;
        ++walls;
        ASSERT_EQ(a.density_rate_at(k), b.density_rate_at(k)) << "k " << k;
        ASSERT_NE(a.density_rate_at(k), 0.0) << "k " << k;  // the sums are not empty
      }
      EXPECT_EQ(walls, 70);
      const auto [acc_scale, rate_scale] = rate_scales(b);
      const auto [da, dr] = max_differences(a, b);
      // As in the dense cluster: float terms scattered (mixed), or double
      // sums in another order (1e-12, a margin of ~30 for 700 terms).
      const Real bound = precision == PairPrecision::Double ? 1e-12 : kScatteredFloatSum;
      EXPECT_LT(da, bound * acc_scale);
      EXPECT_LT(dr, bound * rate_scale);
      EXPECT_EQ(once.summary.min_courant_dt, reference.summary.min_courant_dt);
    });
  }
}

/// A NaN density (a blow-up) reaches the rates of its particle and of its
/// neighbours; the summary names the same particle as the gather loop's (the
/// last one in sorted order with a non-finite rate), from threads' partial
/// reductions across the loop's phases.
TEST(PairOnceLoop, NonFiniteRatesAreReported) {
  PhysicsParams<3> params = params_for<3>(1, 2, false, 0.01);
  ParticleArrays<3> initial = jittered_block<3>(16, 7, 0.01, true);  // 4096 particles: a parallel loop
  std::size_t victim = initial.size() / 2;
  while (initial.kind[victim] != ParticleKind::Fluid) ++victim;
  initial.density[victim] = std::numeric_limits<Real>::quiet_NaN();
  const auto shape = make_grid_shape<3>(Vec<3>{{-0.05, -0.05, -0.05}}, Vec<3>{{0.5, 0.5, 0.5}}, 2 * params.h, 2);
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
    params.pair_precision = precision;
    const Evaluated<3> once = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
    const Evaluated<3> reference = evaluate(initial, shape, params, CpuForceLoop::Reference);
    EXPECT_GE(reference.summary.non_finite, 0);
    EXPECT_EQ(once.summary.non_finite, reference.summary.non_finite);
  }
}

/// Every particle's sums receive their terms in an order fixed by the tiles,
/// not by the threads: the rates of 1 and 2 threads are the same to the bit.
TEST(PairOnceLoop, SameRatesForAnyThreadCount) {
  const Real dp = 0.01;
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
    PhysicsParams<3> params = params_for<3>(1, 2, true, dp);
    params.pair_precision = precision;
    const ParticleArrays<3> initial = jittered_block<3>(16, 7, dp, true);  // 4096 particles: a parallel loop
    const auto shape = make_grid_shape<3>(Vec<3>{{-0.05, -0.05, -0.05}}, Vec<3>{{0.5, 0.5, 0.5}}, 2 * params.h, 2);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    const Evaluated<3> one = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
    omp_set_num_threads(std::max(2, saved));
    const Evaluated<3> many = evaluate(initial, shape, params, CpuForceLoop::PairOnce);
    omp_set_num_threads(saved);
    for (std::size_t k = 0; k < initial.size(); ++k) {
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(one.particles.acceleration_at(k)[c], many.particles.acceleration_at(k)[c]) << "k " << k;
      ASSERT_EQ(one.particles.density_rate_at(k), many.particles.density_rate_at(k)) << "k " << k;
    }
    EXPECT_EQ(one.summary.min_courant_dt, many.summary.min_courant_dt);
    EXPECT_EQ(one.summary.min_force_dt, many.summary.min_force_dt);
  }
}

}  // namespace
}  // namespace damsph
