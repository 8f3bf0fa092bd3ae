// Oracles for the CPU force loop: it equals an O(N^2) loop over all pairs
// calling the same pair functions, and it conserves linear momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "backends/cpu/cpu_backend.hpp"
#include "fast_loop_support.hpp"
#include "physics/interaction.hpp"
#include "physics/kernels.hpp"
#include "solver/physics_setup.hpp"
#include "solver/simulation.hpp"

namespace damsph {
namespace {

template <int D>
PhysicsParams<D> test_params(int kernel, int viscosity, int diffusion) {
  SolverSettings s;
  s.dimension = D;
  s.dp = 0.01;
  s.h = 1.2 * std::sqrt(double(D)) * s.dp;
  s.speed_of_sound = 20;
  s.kernel = kernel;
  s.viscosity = viscosity;
  s.visco = viscosity == 1 ? 0.1 : 1e-3;
  s.visco_bound_factor = 0.7;
  s.density_diffusion = diffusion;
  s.density_diffusion_value = 0.1;
  return make_physics_params<D>(s);
}

/// A jittered lattice of fluid over a layer of boundary particles, with
/// random velocities and densities: every branch of the pair terms is used
/// (nodes at dp i, no half-cell offset: the bounds below were measured on it).
template <int D>
ParticleArrays<D> random_block(std::size_t per_axis, unsigned seed) {
  return testing_support::jittered_block<D>(per_axis, seed, 0.01, false, 0.0);
}

/// The rates by an O(N^2) loop over all pairs in double, and for each
/// particle the sums of the magnitudes of its pair terms (acc_abs per
/// component, drho_abs), the scale of the round-off of a sum in float: the
/// diffusion term's magnitude is taken with |rho_a - rho_b| + |rho^H_ab|,
/// the two parts that cancel in psi.
template <int D, class Kernel>
void brute_force(const ParticleArrays<D>& p, const PhysicsParams<D>& params, const Kernel& k,
                 std::vector<Vec<D>>& acc, std::vector<Real>& drho, std::vector<Vec<D>>& acc_abs,
                 std::vector<Real>& drho_abs) {
  const std::size_t n = p.size();
  acc.assign(n, Vec<D>::zero());
  drho.assign(n, 0);
  acc_abs.assign(n, Vec<D>::zero());
  drho_abs.assign(n, 0);
  const PairConstants<D, Real> c = pair_constants<Real>(params);
  for (std::size_t i = 0; i < n; ++i) {
    Rates<D> r = zero_rates<D>();
    const auto side = [&](std::size_t j) {
      return pair_side<D>(p.velocity[j], p.density[j], params.eos.pressure(p.density[j]),
                         params.eos.sound_speed(p.density[j]));
    };
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec<D> rab = p.position[i] - p.position[j];
      const Real r2 = norm2(rab);
      if (r2 >= 4 * params.h * params.h) continue;
      const bool jf = p.kind[j] == ParticleKind::Fluid;
      const Real f = k.gradient_factor(std::sqrt(r2));
      if (p.kind[i] == ParticleKind::Fluid) {
        const Real mass_b = jf ? params.mass_fluid : params.mass_bound;
        add_fluid_pair(params, f, rab, r2, side(i), side(j), mass_b, jf, r);
        const PairInput<D, Real> in = pair_input<Real>(rab, side(i), side(j));
        const FluidPairTerms<D> t = fluid_pair_terms<D>(c, f, in, mass_b, jf);
        for (int a = 0; a < D; ++a)
          acc_abs[i][a] += std::abs(t.pressure_viscous[a]) + std::abs(t.laminar[a]);
        drho_abs[i] += std::abs(t.continuity);
        if (params.diffusion != DensityDiffusion::None && jf) {
          const Real hydro = params.diffusion == DensityDiffusion::MolteniColagrossi
                                 ? 0
                                 : hydrostatic_density_difference<D>(params.gravity, rab, params.eos);
          drho_abs[i] += std::abs(density_diffusion_term(
              c.delta_h_c0, std::abs(in.rho_diff) + std::abs(hydro), f * r2, r2, c.eta2, mass_b,
              in.rho_b));
        }
      } else if (jf) {
        add_boundary_pair(params, f, rab, r2, p.velocity[i], p.velocity[j], params.mass_fluid, r);
        drho_abs[i] += std::abs(params.mass_fluid * f * dot(p.velocity[i] - p.velocity[j], rab));
      }
    }
    const bool fluid = p.kind[i] == ParticleKind::Fluid;
    acc[i] = fluid ? r.acceleration + params.gravity : Vec<D>::zero();
    drho[i] = fluid ? fluid_density_rate(params, r) : r.density_rate;
  }
}

template <int D>
void compare_with_brute_force(int kernel, int viscosity, int diffusion) {
  const PhysicsParams<D> base = test_params<D>(kernel, viscosity, diffusion);
  ParticleArrays<D> initial = random_block<D>(D == 2 ? 40 : 12, 7);
  std::vector<Vec<D>> acc, acc_abs;
  std::vector<Real> drho, drho_abs;
  if (kernel == 1)
    brute_force(initial, base, CubicSpline<D>::make(base.h), acc, drho, acc_abs, drho_abs);
  else
    brute_force(initial, base, WendlandC2<D>::make(base.h), acc, drho, acc_abs, drho_abs);

  Vec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = -0.05;
    hi[a] = 0.5;
  }
  for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Mixed}) {
  SCOPED_TRACE(precision == PairPrecision::Double ? "double pair terms" : "mixed pair terms");
  PhysicsParams<D> params = base;
  params.pair_precision = precision;
  for (int reach : {1, 2}) {  // cells of 2h and of h
  SCOPED_TRACE(reach == 1 ? "cells of 2h" : "cells of h");
  CpuBackend<D> backend(initial);
  backend.sort(make_grid_shape<D>(lo, hi, 2 * params.h, reach));
  backend.compute_rates(params);
  const ParticleArrays<D>& p = backend.host_particles();
  // Double: the sums run over the same pairs in another order, so they agree
  // to round-off: accelerations here are ~1e2-1e3 m/s2 and density rates
  // ~1e4-1e5 kg/m3/s (1 % density noise, 0.5 m/s velocity noise at h ~ 0.02 m);
  // double sums of ~100 terms err by ~1e-14 relative, so 1e-9 m/s2 and
  // 1e-7 kg/m3/s (1e-12 relative) catch any missed or doubled pair.
  // Mixed: each pair's inputs are rounded to float (relative error u =
  // 2^-24 each; the stored sound speeds and P/rho^2 are floats, one more u,
  // and so is the stored rate, half a u of the sum) and its terms take at most ~40 float operations (the
  // Fourtakas term the longest: distance, kernel, the 8-term series of
  // rho^H, psi, the quotient), each adding at most u of the magnitudes
  // involved; the double sum adds nothing at this scale. So a rate errs by
  // at most ~40 u times the sum of its terms' magnitudes; 64 u is the
  // bound, far below any pair's own size (a missed pair is ~1e-2 of the sum).
  constexpr Real u = 5.9604644775390625e-08;  // 2^-24
  Real worst = 0;  // the largest error in units of u times the magnitudes
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t id = p.id[k];
    for (int a = 0; a < D; ++a) {
      const Real tol = precision == PairPrecision::Double ? 1e-9 : 64 * u * acc_abs[id][a];
      ASSERT_NEAR(p.acceleration_at(k)[a], acc[id][a], tol) << "id " << id;
      worst = std::max(worst, std::abs(p.acceleration_at(k)[a] - acc[id][a]) / (u * acc_abs[id][a]));
    }
    const Real tol = precision == PairPrecision::Double ? 1e-7 : 64 * u * drho_abs[id];
    ASSERT_NEAR(p.density_rate_at(k), drho[id], tol) << "id " << id;
    worst = std::max(worst, std::abs(p.density_rate_at(k) - drho[id]) / (u * drho_abs[id]));
  }
  // Mixed: the float path did run (its error is visible) and stays within
  // the bound (measured: a few u).
  if (precision == PairPrecision::Mixed) {
    EXPECT_GT(worst, 0.01);
  }
  std::printf("    worst error %.3g u of the terms' magnitudes\n", worst);
  double max_acc = 0;
  for (std::size_t k = 0; k < p.size(); ++k) max_acc = std::max(max_acc, norm(acc[p.id[k]]));
  EXPECT_GT(max_acc, 20.0);  // not vacuous: the random state does produce large forces
  }
  }
}

TEST(ForceLoop, EqualsBruteForce2DWendlandArtificial) { compare_with_brute_force<2>(2, 1, 0); }
TEST(ForceLoop, EqualsBruteForce2DCubicLaminarMolteni) { compare_with_brute_force<2>(1, 2, 1); }
TEST(ForceLoop, EqualsBruteForce3DWendlandFourtakas) { compare_with_brute_force<3>(2, 1, 2); }
TEST(ForceLoop, EqualsBruteForce3DCubicFourtakasFull) { compare_with_brute_force<3>(1, 1, 3); }

/// A closed fluid-only system (no boundaries, no gravity): pair forces are
/// antisymmetric, so total momentum stays at its initial value up to the
/// round-off of summing N terms, over many steps. In each pair precision:
/// the float pair terms are antisymmetric too (each side forms its inputs
/// by the same operations, negated exactly), but in mixed precision the
/// rates are stored in float, which rounds each particle's summed
/// acceleration by up to 2^-24 of it: the bound adds that, accumulated over
/// the steps, so only a real asymmetry can exceed it.
template <int D>
void check_momentum_conservation(StepAlgorithm algorithm, PairPrecision precision) {
  InitialParticles initial;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dp = 0.01;
  const int m = D == 2 ? 30 : 10;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < (D == 3 ? m : 1); ++j)
      for (int k = 0; k < m; ++k) {
        initial.position.push_back({i * dp, D == 3 ? j * dp : 0.0, k * dp});
        initial.velocity.push_back({0.3 * u(rng), D == 3 ? 0.3 * u(rng) : 0.0, 0.3 * u(rng)});
        initial.mk.push_back(1);
        initial.kind.push_back(ParticleKind::Fluid);
      }
  SolverSettings s;
  s.dimension = D;
  s.dp = dp;
  s.h = std::sqrt(double(D)) * dp;
  s.gravity = {0, 0, 0};
  s.speed_of_sound = 10;
  s.kernel = 2;
  s.density_diffusion = 1;
  s.step_algorithm = algorithm;
  s.domain_min = {-1, -1, -1};
  s.domain_max = {1.3, 1.3, 1.3};
  s.time_out = 1;
  s.dt_min = 1e-7;
  s.pair_precision = static_cast<int>(precision);
  Simulation<D> sim(s, initial, "cpu");
  auto momentum = [&](double& magnitude) {
    const ParticleArrays<D>& p = sim.particles();
    Vec<D> total = Vec<D>::zero();
    magnitude = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      total += p.velocity[i];
      magnitude += norm(p.velocity[i]);
    }
    return total;
  };
  double scale0;
  const Vec<D> p0 = momentum(scale0);
  // The float storage's share: a step changes v by at most 2 dt a (Verlet's
  // v^{n-1} + 2 dt a^n; the symplectic corrector's dt a^{n+1/2}), from the
  // rates left by the step's last evaluation, each stored within 2^-24 |a|.
  Vec<D> storage = Vec<D>::zero();
  for (int step = 0; step < 200; ++step) {
    const Real dt = sim.step().dt;
    if (precision == PairPrecision::Double) continue;
    const ParticleArrays<D>& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int a = 0; a < D; ++a) storage[a] += 2 * dt * 0x1p-24 * std::fabs(p.acceleration_at(i)[a]);
  }
  double scale;
  const Vec<D> p1 = momentum(scale);
  EXPECT_EQ(sim.counters().excluded_fluid, 0);
  // Round-off: each step adds N pair sums of relative error ~1e-16; 200 steps
  // of ~1000 particles stay below 1e-12 of sum |v|.
  for (int a = 0; a < D; ++a) EXPECT_NEAR(p1[a], p0[a], 1e-12 * scale0 + storage[a]) << "axis " << a;
  if (precision == PairPrecision::Mixed) {  // the float storage's bound is not vacuous
    for (int a = 0; a < D; ++a) EXPECT_LT(storage[a], 1e-5 * scale0) << "axis " << a;
  }
  EXPECT_GT(std::abs(scale - scale0), 1e-6 * scale0);  // the particles did interact
}

TEST(Momentum, ConservedClosedSystem2DSymplectic) {
  check_momentum_conservation<2>(StepAlgorithm::Symplectic, PairPrecision::Double);
  check_momentum_conservation<2>(StepAlgorithm::Symplectic, PairPrecision::Mixed);
}
TEST(Momentum, ConservedClosedSystem3DVerlet) {
  check_momentum_conservation<3>(StepAlgorithm::Verlet, PairPrecision::Double);
  check_momentum_conservation<3>(StepAlgorithm::Verlet, PairPrecision::Mixed);
}

}  // namespace
}  // namespace damsph
