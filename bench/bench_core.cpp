// Google Benchmark micro-benchmarks of the hot loops: the force (rates)
// loop and the neighbour build, on a 3D block of water at rest on a floor
// (h = sqrt(3) dp as in DualSPHysics' dam break). Items are particles, so
// "items_per_second" is particle-evaluations per second.
#include <benchmark/benchmark.h>

#include <cmath>

#include "backends/cpu/cpu_backend.hpp"
#include "backends/cpu/rates_fast.hpp"
#include "solver/physics_setup.hpp"

namespace damsph {
namespace {

struct Block {
  SolverSettings settings;
  ParticleArrays<3> particles;
  DomainBox<3> box;
};

Block make_block(int n) {
  Block b;
  SolverSettings& s = b.settings;
  s.dp = 0.01;
  s.h = std::sqrt(3.0) * s.dp;
  s.speed_of_sound = 20 * std::sqrt(9.81 * n * s.dp);
  s.kernel = 1;
  s.density_diffusion = 2;
  InitialParticles init;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        init.position.push_back({i * s.dp, j * s.dp, k * s.dp});
        init.mk.push_back(k == 0 ? 11 : 1);
        init.kind.push_back(k == 0 ? ParticleKind::FixedBound : ParticleKind::Fluid);
      }
  b.particles = make_particle_arrays<3>(init, s);
  b.box.lo = Vec<3>{{-0.1, -0.1, -0.1}};
  b.box.hi = Vec<3>{{n * s.dp + 0.1, n * s.dp + 0.1, n * s.dp + 0.1}};
  return b;
}

/// Arguments: particles per axis, loop (0 fast, 1 ordered, 2 reference,
/// 3 pair-once: `CpuForceLoop`),
/// cells (1: of 2h, 3^3 searched; 2: of h, 5^3 searched, the solver's usual).
void BM_ComputeRates(benchmark::State& state) {
  Block b = make_block(static_cast<int>(state.range(0)));
  CpuBackend<3> backend(b.particles);
  backend.set_force_loop(static_cast<CpuForceLoop>(state.range(1)));
  const PhysicsParams<3> params = make_physics_params<3>(b.settings);
  backend.sort(make_grid_shape<3>(b.box.lo, b.box.hi, 2 * params.h, static_cast<int>(state.range(2))));
  for (auto _ : state) benchmark::DoNotOptimize(backend.compute_rates(params));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(backend.size()));
}
BENCHMARK(BM_ComputeRates)->ArgsProduct({{24, 40}, {0, 1, 2, 3}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

/// The default loop (pair-once; cells of h) with each row filter: argument 1 is 0 scalar,
/// 1 AVX2, 2 AVX-512 (`RowSimd`); one the CPU lacks is reported skipped.
/// So an AVX-512 machine measures the AVX2 path too.
void BM_ComputeRatesRowFilters(benchmark::State& state) {
  using fast_rates_detail::RowSimd;
  const auto simd = static_cast<RowSimd>(state.range(1));
  if (!fast_rates_detail::row_simd_supported(simd)) {
    state.SkipWithError("this CPU cannot run these row filters");
    return;
  }
  Block b = make_block(static_cast<int>(state.range(0)));
  CpuBackend<3> backend(b.particles);
  const PhysicsParams<3> params = make_physics_params<3>(b.settings);
  backend.sort(make_grid_shape<3>(b.box.lo, b.box.hi, 2 * params.h, 2));
  fast_rates_detail::set_row_simd(simd);
  for (auto _ : state) benchmark::DoNotOptimize(backend.compute_rates(params));
  fast_rates_detail::set_row_simd(fast_rates_detail::best_row_simd());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(backend.size()));
  state.SetLabel(fast_rates_detail::row_simd_name(simd));
}
BENCHMARK(BM_ComputeRatesRowFilters)->ArgsProduct({{24, 40}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

/// Arguments: particles per axis, cells (1: of 2h, 2: of h).
void BM_SortIntoCells(benchmark::State& state) {
  Block b = make_block(static_cast<int>(state.range(0)));
  CpuBackend<3> backend(b.particles);
  const PhysicsParams<3> params = make_physics_params<3>(b.settings);
  const auto shape = make_grid_shape<3>(b.box.lo, b.box.hi, 2 * params.h, static_cast<int>(state.range(1)));
  for (auto _ : state) backend.sort(shape);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(backend.size()));
}
BENCHMARK(BM_SortIntoCells)->ArgsProduct({{24, 40}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace damsph

BENCHMARK_MAIN();
