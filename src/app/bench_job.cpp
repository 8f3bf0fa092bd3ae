// `damsph bench`: the standard 3D dam break at several resolutions (or a
// given case), timed over a fixed window of simulated time or a fixed number
// of steps, the median of --repeat runs; prints ms per step, ns per
// particle-step and particle-steps per second, per phase and in total, the
// peak RSS, and for the CUDA backend the GPU memory per particle
// (cudaMemGetInfo).
#include <omp.h>
#include <sys/resource.h>

#include <cstdio>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "app/jobs.hpp"
#include "app/standard_cases.hpp"
#include "backends/cpu/cpu_backend.hpp"
#include "backends/cpu/rates_fast.hpp"
#include "backends/cpu/thread_pinning.hpp"
#include "backends/cuda/cuda_backend.hpp"
#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "neighbors/pair_count.hpp"
#include "parallel/mpi_context.hpp"
#include "parallel/settings_packing.hpp"
#include "solver/physics_setup.hpp"
#include "solver/simulation.hpp"

namespace damsph {

namespace {

/// GPU memory the process holds now (bytes), from cudaMemGetInfo.
double gpu_bytes_used() {
  const DeviceMemoryInfo m = cuda_memory_info();
  return static_cast<double>(m.total - m.free);
}

/// One timed run: wall time of the steps after the warm-up, and its phases.
struct BenchRun {
  double wall = 0, particle_steps = 0;
  std::int64_t steps = 0;
  int cell_reach = 0;
  PhaseTimes phases;
  double gpu_bytes = 0;  // device memory the backend took (after its first step)
  // Parallel runs (mpirun): all ranks' halo particles and bytes sent per
  // evaluation of the forces (and bed friction's column sums), and the
  // slowest rank's seconds in exchanges.
  int ranks = 1;
  double halo_particles = 0, halo_bytes = 0, column_bytes = 0, exchange_seconds = 0;
};

/// The case's particles are freed once the solver has its own, as `damsph
/// run` does, so that the peak RSS is the solver's.
template <int D>
BenchRun run_once(const BenchOptions& o, const SolverSettings& settings, InitialParticles initial) {
  const bool gpu = o.backend == "cuda";
  const double used_before = gpu ? gpu_bytes_used() : 0;
  // The case's particles are freed field by field as the solver's are made.
  ParticleArrays<D> particles = make_particle_arrays<D>(std::move(initial), settings);
  const MpiContext& mpi = mpi_world();
  Simulation<D> sim(settings, std::move(particles), SolverCounters{}, o.backend, ParallelRun{&mpi});
  sim.step();  // warm-up: first touch of memory, thread start, cub's temporary storage
  BenchRun r;
  const auto exchanged = sim.exchange_stats();
  r.gpu_bytes = gpu ? gpu_bytes_used() - used_before : 0;
  const PhaseTimes before = sim.phase_times();
  const std::int64_t step0 = sim.counters().step;
  const double t_end = sim.counters().time + o.tmax;
  const auto start = std::chrono::steady_clock::now();
  while (o.steps > 0 ? sim.counters().step - step0 < o.steps : sim.counters().time < t_end) {
    sim.step();
    r.particle_steps += static_cast<double>(sim.total_size());
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.steps = sim.counters().step - step0;
  r.phases.neighbours = sim.phase_times().neighbours - before.neighbours;
  r.phases.forces = sim.phase_times().forces - before.forces;
  r.phases.integration = sim.phase_times().integration - before.integration;
  r.cell_reach = sim.cell_reach();
  if (mpi.active()) {
    const auto& now = sim.exchange_stats();
    const double evaluations = static_cast<double>(std::max<std::int64_t>(now.evaluations - exchanged.evaluations, 1));
    r.ranks = mpi.size();
    r.halo_particles = static_cast<double>(
        mpi.sum(static_cast<std::int64_t>(now.halo_particles - exchanged.halo_particles))) / evaluations;
    r.halo_bytes =
        static_cast<double>(mpi.sum(static_cast<std::int64_t>(now.halo_bytes - exchanged.halo_bytes))) / evaluations;
    r.column_bytes = static_cast<double>(
        mpi.sum(static_cast<std::int64_t>(now.column_bytes - exchanged.column_bytes))) / evaluations;
    r.exchange_seconds = -mpi.min(-(now.seconds - exchanged.seconds));
  }
  return r;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int bench_job(const BenchOptions& o) {
  // Under mpirun every rank runs the benchmark in step with the others;
  // rank 0 prints it.
  if (mpi_world().rank() != 0 && !std::freopen("/dev/null", "w", stdout))
    std::cerr << "damsph bench: rank " << mpi_world().rank() << " cannot silence its output\n";
  try {
    if (o.backend == "cuda") {
      const std::string why = cuda_unavailable_reason();
      if (!why.empty()) throw BackendUnavailable("backend 'cuda': " + why);
      fmt::print("damsph bench on the CUDA backend: {}\n", cuda_device_description());
    }
    const std::string window = o.steps > 0 ? fmt::format("{} steps", o.steps) : fmt::format("t = 0 .. {} s", o.tmax);
    if (o.case_file.empty())
      fmt::print("damsph bench: 3D dam break with a building (tank 1.6 x 0.67 x 0.4 m{}), {}, scheme {}\n",
                 o.copies_x * o.copies_y > 1 ? fmt::format(", {} x {} copies", o.copies_x, o.copies_y) : "",
                 window, o.scheme);
    else
      fmt::print("damsph bench: {}, {}\n", o.case_file, window);
    if (o.cpu_loop != "default")
      set_default_cpu_force_loop(o.cpu_loop == "fast"        ? CpuForceLoop::Fast
                                 : o.cpu_loop == "pair-once" ? CpuForceLoop::PairOnce
                                                             : CpuForceLoop::Reference);
    fmt::print("{}; CPU pair loop for {}, row filters {}, {} loop; median of {} run(s)\n",
               configure_threads(o.threads), fluid_pairs_instruction_set(),
               fast_rates_detail::row_simd_name(fast_rates_detail::row_simd()),
               cpu_force_loop_name(default_cpu_force_loop()), o.repeat);
    fmt::print("{:>9} {:>10} {:>7} {:>10} {:>10} {:>12} {:>16} {:>9} {:>12}\n", "dp (m)", "particles",
               "steps", "wall (s)", "ms/step", "ns/p-step", "particle-steps/s", "RSS (MB)", "GPU B/part.");
    for (double dp : o.dp) {
      // Under mpirun rank 0 alone builds the case; the others get its
      // settings and, in the Simulation's construction, their particles.
      const bool root = mpi_world().rank() == 0;
      CaseSpec spec;
      InitialParticles initial;
      SolverSettings settings;
      PairCount pairs;
      if (root) {
        spec = o.case_file.empty() ? read_case_text(benchmark_case_xml(o.scheme, o.copies_x, o.copies_y, dp),
                                                    "bench-dambreak3d.xml", dp)
                                   : read_case(o.case_file, dp);
        initial = build_particles(spec);
        settings = resolve_settings(spec, initial);
        // The pair loop's work at t = 0 (the window moves little water).
        pairs = count_pairs(initial.position, initial.kind, 2 * settings.h,
                            settings.symmetry && settings.dimension == 3);
      }
      settings = broadcast_settings(mpi_world(), settings);
      const std::size_t particle_count = initial.size();
      settings.cell_reach = o.cells == "h" ? 2 : (o.cells == "2h" ? 1 : 0);
      settings.pair_precision = o.precision == "double" ? 1 : 2;
      std::vector<BenchRun> runs;
      for (int k = 0; k < o.repeat; ++k) {
        // The first run takes the particles built above, each later one its own.
        InitialParticles particles = k == 0 || !root ? std::move(initial) : build_particles(spec);
        runs.push_back(settings.dimension == 2 ? run_once<2>(o, settings, std::move(particles))
                                               : run_once<3>(o, settings, std::move(particles)));
      }
      std::sort(runs.begin(), runs.end(),
                [](const BenchRun& a, const BenchRun& b) { return a.wall < b.wall; });
      const BenchRun& r = runs[runs.size() / 2];
      const double ns = 1e9 / r.particle_steps;  // ns per particle-step per second of wall
      const double per_step = 1e3 / static_cast<double>(std::max<std::int64_t>(r.steps, 1));
      const std::string gpu_memory =
          o.backend == "cuda" ? fmt::format("{:.1f}", r.gpu_bytes / static_cast<double>(particle_count)) : "-";
      fmt::print("{:>9.4f} {:>10} {:>7} {:>10.2f} {:>10.3f} {:>12.1f} {:>16.4g} {:>9.1f} {:>12}\n",
                 settings.dp, particle_count, r.steps, r.wall, per_step * r.wall, ns * r.wall,
                 r.particle_steps / r.wall, peak_rss_mb(), gpu_memory);
      const double other = r.wall - r.phases.neighbours - r.phases.forces - r.phases.integration;
      fmt::print("          per phase, ms/step (ns/particle-step): neighbour build {:.3f} ({:.0f}), "
                 "forces {:.3f} ({:.0f}), integration {:.3f} ({:.0f}), output none in bench, "
                 "other {:.3f} ({:.0f}); cells of {}, {} pair terms\n",
                 per_step * r.phases.neighbours, ns * r.phases.neighbours,
                 per_step * r.phases.forces, ns * r.phases.forces,
                 per_step * r.phases.integration, ns * r.phases.integration, per_step * other,
                 ns * other, r.cell_reach == 2 ? "h" : "2h", o.precision);
      // A symplectic step evaluates the forces twice (predictor, corrector).
      const int evaluations = settings.step_algorithm == StepAlgorithm::Symplectic ? 2 : 1;
      const double pair_evaluations = static_cast<double>(pairs.total()) * evaluations *
                                      static_cast<double>(std::max<std::int64_t>(r.steps, 1));
      if (!pairs.counted) {
        fmt::print("          work at t = 0: {} fluid particles; pairs not counted (the particles are "
                   "too sparse in their bounding box for a counting grid)\n", pairs.fluid);
      } else {
        const double fluid = static_cast<double>(pairs.fluid);
        const double walls = static_cast<double>(pairs.particles - pairs.fluid);
        fmt::print("          work at t = 0: {} fluid particles ({:.1f} %), {:.1f} pairs per particle "
                   "({:.1f} per fluid particle, {:.1f} per boundary particle); forces {:.2f} ns per pair "
                   "({} evaluation(s) of the forces per step)\n",
                   pairs.fluid, 100.0 * fluid / static_cast<double>(particle_count),
                   static_cast<double>(pairs.total()) / static_cast<double>(particle_count),
                   static_cast<double>(pairs.fluid_pairs) / std::max(fluid, 1.0),
                   static_cast<double>(pairs.boundary_pairs) / std::max(walls, 1.0),
                   1e9 * r.phases.forces / pair_evaluations, evaluations);
      }
      if (r.ranks > 1)
        fmt::print("          parallel: {} ranks x {} threads; per evaluation of the forces {:.0f} halo "
                   "particles ({:.2f} MB) sent over all ranks; exchanges (migration, balance, halos) "
                   "{:.3f} ms/step on the slowest rank, {:.1f} % of the wall\n",
                   r.ranks, omp_get_max_threads(), r.halo_particles, r.halo_bytes / 1e6,
                   1e3 * r.exchange_seconds / static_cast<double>(std::max<std::int64_t>(r.steps, 1)),
                   100 * r.exchange_seconds / std::max(r.wall, 1e-12));
      if (r.column_bytes > 0)
        fmt::print("          bed friction: {:.3f} MB of water-column sums per evaluation of the forces sent over "
                   "all ranks\n", r.column_bytes / 1e6);
      if (runs.size() > 1)
        fmt::print("          runs: wall min {:.2f} s, median {:.2f} s, max {:.2f} s\n",
                   runs.front().wall, r.wall, runs.back().wall);
      std::fflush(stdout);
    }
    return 0;
  } catch (const CaseError& e) {
    std::cerr << e.what() << "\n";
    if (mpi_world().size() > 1) mpi_world().abort(1);  // the other ranks wait for rank 0's settings
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "damsph bench: error: " << e.what() << "\n";
    if (mpi_world().size() > 1) mpi_world().abort(1);  // the other ranks would wait for this one
    return 1;
  }
}

}  // namespace damsph
