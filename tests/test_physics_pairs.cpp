// Oracles for the WCSPH pair terms (src/physics/interaction.hpp,
// viscosity.hpp, density_diffusion.hpp): a hand-computed pair, momentum
// conservation pair by pair and over a random cloud (brute-force all-pairs
// sums), the symmetry of the continuity term, the switching and dissipation
// of artificial and laminar viscosity, ViscoBoundFactor, and the density
// diffusion terms of Molteni & Colagrossi (2009) and Fourtakas et al. (2019).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fp_guard.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/eos.hpp"
#include "physics/interaction.hpp"
#include "physics/kernels.hpp"
#include "physics/parameters.hpp"
#include "physics/vec.hpp"
#include "physics/viscosity.hpp"

namespace {

using damsph::add_boundary_pair;
using damsph::add_fluid_pair;
using damsph::CubicSpline;
using damsph::DensityDiffusion;
using damsph::KernelType;
using damsph::PairSide;
using damsph::PhysicsParams;
using damsph::Rates;
using damsph::TaitEos;
using damsph::Vec;
using damsph::ViscosityModel;
using damsph::WendlandC2;
using damsph::zero_rates;
using damsph::test::FpTrapGuard;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRho0 = 1000.0;
constexpr double kGamma = 7.0;
constexpr double kG = 9.81;
constexpr double kDp = 0.01;
// c0 = coefsound sqrt(g hswl), coefsound 10, a 0.3 m column.
const double kC0 = 10 * std::sqrt(kG * 0.3);

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// DualSPHysics-like constants: h = 1.2 sqrt(D) dp, eta^2 = 0.01 h^2,
/// m = rho0 dp^D, gravity along the last axis (z; 2D vectors are (x, z)).
template <int D>
PhysicsParams<D> make_params(ViscosityModel model, DensityDiffusion diffusion) {
  PhysicsParams<D> p{};
  p.dp = kDp;
  p.h = 1.2 * std::sqrt(double(D)) * kDp;
  p.eta2 = 0.01 * p.h * p.h;
  p.mass_fluid = kRho0 * std::pow(kDp, D);
  p.mass_bound = p.mass_fluid;
  p.gravity = Vec<D>::zero();
  p.gravity[D - 1] = -kG;
  p.eos = TaitEos::make(kRho0, kGamma, kC0);
  p.kernel = KernelType::WendlandC2;
  p.viscosity = model;
  p.visco = model == ViscosityModel::Artificial ? 0.1 : 1e-6;
  p.visco_bound_factor = 1;
  p.diffusion = diffusion;
  p.diffusion_delta = 0.1;
  p.cfl = 0.2;
  return p;
}

template <int D>
double gradient_factor(const PhysicsParams<D>& p, double r) {
  return WendlandC2<D>::make(p.h).gradient_factor(r);
}

/// What b adds to the rates of a (a fresh accumulator).
template <int D>
Rates<D> pair_rates(const PhysicsParams<D>& p, const Vec<D>& xa, const Vec<D>& xb,
                    const PairSide<D>& a, const PairSide<D>& b, double mass_b, bool b_is_fluid) {
  const Vec<D> rab = xa - xb;
  const double r2 = damsph::norm2(rab);
  Rates<D> out = zero_rates<D>();
  add_fluid_pair(p, gradient_factor(p, std::sqrt(r2)), rab, r2, a, b, mass_b, b_is_fluid, out);
  return out;
}

template <int D>
PairSide<D> random_side(std::mt19937_64& rng, const TaitEos& eos, bool with_pressure) {
  PairSide<D> s;
  for (int c = 0; c < D; ++c) s.velocity[c] = uniform(rng, -1, 1);
  s.density = uniform(rng, 950, 1050);
  const double pressure = with_pressure ? eos.pressure(s.density) : 0.0;
  s.sound_speed = eos.sound_speed(s.density);
  s.pressure_term = pressure / (s.density * s.density);
  return s;
}

template <int D>
PairSide<D> resting_side(double density, const TaitEos& eos) {
  return damsph::pair_side<D>(Vec<D>::zero(), density, eos.pressure(density), eos.sound_speed(density));
}

/// A neighbour offset with 0.05 h <= |offset| <= 1.95 h, uniform in direction.
template <int D>
Vec<D> random_offset(std::mt19937_64& rng, double h) {
  for (;;) {
    Vec<D> d;
    for (int c = 0; c < D; ++c) d[c] = uniform(rng, -2 * h, 2 * h);
    const double r = damsph::norm(d);
    if (r >= 0.05 * h && r <= 1.95 * h) return d;
  }
}

template <int D>
Vec<D> random_point(std::mt19937_64& rng) {
  Vec<D> x;
  for (int c = 0; c < D; ++c) x[c] = uniform(rng, 0, 1);
  return x;
}

/// Magnitude of the momentum exchanged by a pair, m_a m_b (|F| r (|P_a|/rho_a^2
/// + |P_b|/rho_b^2 + |Pi|) + |laminar factor| |v_ab|): the scale of the
/// round-off in m_a acc_a + m_b acc_b.
template <int D>
double pair_momentum_scale(const PhysicsParams<D>& p, const Vec<D>& rab, const PairSide<D>& a,
                           const PairSide<D>& b, double ma, double mb) {
  const double r2 = damsph::norm2(rab), r = std::sqrt(r2);
  const double f = std::fabs(gradient_factor(p, r));
  const Vec<D> vab = a.velocity - b.velocity;
  const double mu = std::fabs(p.h * damsph::dot(vab, rab) / (r2 + p.eta2));
  const double pi =
      p.visco * 0.5 * (a.sound_speed + b.sound_speed) * mu / (0.5 * (a.density + b.density));
  const double press = std::fabs(a.pressure_term) + std::fabs(b.pressure_term);
  const double lam =
      4 * p.visco * f * r2 / ((a.density + b.density) * (r2 + p.eta2)) * damsph::norm(vab);
  return ma * mb * (f * r * (press + pi) + lam);
}

/// sum_k |a_k b_k|: the scale of the round-off in dot(a, b), which may cancel.
template <int D>
double abs_dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0;
  for (int c = 0; c < D; ++c) s += std::fabs(a[c] * b[c]);
  return s;
}

/// h sum_k |v_k r_k| / (r^2 + eta^2): the scale of the round-off in mu_ab.
template <int D>
double mu_scale(const PhysicsParams<D>& p, const Vec<D>& rab, const Vec<D>& vab) {
  return p.h * abs_dot(vab, rab) / (damsph::norm2(rab) + p.eta2);
}

// ---------------------------------------------------------------- hand values

TEST(PhysicsPairs, HandComputedArtificialViscosityPair) {
  FpTrapGuard guard;
  // 2D pair, every input chosen by hand; the expected numbers are the exact
  // rational evaluation (Python fractions, rounded to 17 digits) of the terms
  // as interaction.hpp documents them: pressure P_a/rho_a^2 + P_b/rho_b^2,
  // artificial viscosity of Monaghan (1992) eqs. 4.1-4.2, continuity
  // m_b v_ab.grad_a W:
  //   r_ab = (0.006, 0.008), r^2 = 1e-4, F = -2e5, v_ab = (-1.5, 0.75),
  //   v.r = -0.003, mu = h v.r/(r^2 + eta^2) = -0.57692307692..., Pi = 1.1538e-3.
  // The decimal inputs are rounded to doubles (relative 1e-16) and the pair
  // term takes ~20 roundings: 1e-13 relative is a margin of ~100.
  PhysicsParams<2> p = make_params<2>(ViscosityModel::Artificial, DensityDiffusion::None);
  p.h = 0.02;
  p.eta2 = 4e-6;
  p.visco = 0.1;
  const Vec<2> rab{{0.006, 0.008}};
  const double r2 = 1e-4, f = -2e5, mb = 0.1;
  const PairSide<2> a = damsph::pair_side<2>(Vec<2>{{-1.0, 0.5}}, 1002, 300, 20.1);
  const PairSide<2> b = damsph::pair_side<2>(Vec<2>{{0.5, -0.25}}, 998, -50, 19.9);
  Rates<2> out = zero_rates<2>();
  add_fluid_pair(p, f, rab, r2, a, b, mb, true, out);
  EXPECT_NEAR(out.acceleration[0], 0.16829389711993042, 1e-13 * 0.17);
  EXPECT_NEAR(out.acceleration[1], 0.22439186282657389, 1e-13 * 0.22);
  EXPECT_NEAR(out.density_rate, 60.0, 1e-13 * 60);
  EXPECT_NEAR(out.max_mu, 0.57692307692307687, 1e-13);

  // Same pair with laminar viscosity nu0 = 1e-6 (Lo & Shao 2002 eq. 20):
  // f_lam = m_b 4 nu0 F r^2 / ((rho_a + rho_b)(r^2 + eta^2)) = -3.846e-5.
  p.viscosity = ViscosityModel::Laminar;
  p.visco = 1e-6;
  out = zero_rates<2>();
  add_fluid_pair(p, f, rab, r2, a, b, mb, true, out);
  EXPECT_NEAR(out.acceleration[0], 0.029890050966084256, 1e-13 * 0.03);
  EXPECT_NEAR(out.acceleration[1], 0.039747632057343114, 1e-13 * 0.04);

  // Molteni-Colagrossi diffusion, delta = 0.1, c0 = 20:
  // 2 delta h c0 (rho_a - rho_b) F r^2/(r^2 + eta^2) m_b/rho_b = -6.1661785...
  p.viscosity = ViscosityModel::Artificial;
  p.visco = 0.1;
  p.diffusion = DensityDiffusion::MolteniColagrossi;
  p.diffusion_delta = 0.1;
  p.eos = TaitEos::make(1000, 7, 20);
  out = zero_rates<2>();
  add_fluid_pair(p, f, rab, r2, a, b, mb, true, out);
  EXPECT_NEAR(out.density_rate, 60.0 - 6.1661785108678897, 1e-13 * 60);
}

// ------------------------------------------------------- momentum, continuity

template <int D>
void expect_pair_momentum_conserved(ViscosityModel model, bool with_pressure, std::uint64_t seed) {
  FpTrapGuard guard;
  const PhysicsParams<D> p = make_params<D>(model, DensityDiffusion::None);
  std::mt19937_64 rng(seed);
  for (int n = 0; n < 500; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa + random_offset<D>(rng, p.h);
    const PairSide<D> a = random_side<D>(rng, p.eos, with_pressure);
    const PairSide<D> b = random_side<D>(rng, p.eos, with_pressure);
    // Unequal masses: a term that used m_a where m_b belongs would conserve
    // momentum only for equal masses.
    const double ma = p.mass_fluid * uniform(rng, 0.8, 1.2);
    const double mb = p.mass_fluid * uniform(rng, 0.8, 1.2);
    const Rates<D> ra = pair_rates(p, xa, xb, a, b, mb, true);
    const Rates<D> rb = pair_rates(p, xb, xa, b, a, ma, true);
    // In exact arithmetic m_a acc_a(b) = -m_b acc_b(a). The two sides use
    // the same symmetric coefficient (bitwise: IEEE + and * commute, and
    // v_ba.r_ba = v_ab.r_ab exactly) but multiply the masses in a different
    // order: a handful (< 8) of roundings on each side, so 16 eps of the
    // magnitude of the exchanged momentum.
    const double tol = 16 * kEps * pair_momentum_scale(p, xa - xb, a, b, ma, mb);
    for (int c = 0; c < D; ++c)
      EXPECT_NEAR(ma * ra.acceleration[c] + mb * rb.acceleration[c], 0.0, tol) << "pair " << n;
    // mu depends only on v_ab.r_ab and r^2, the same for both orders (bitwise
    // without FMA contraction; -march=native may contract the dot product
    // differently in two inlined copies): 4 eps of h sum|v_k r_k|/(r^2 + eta^2).
    EXPECT_NEAR(ra.max_mu, rb.max_mu, 4 * kEps * mu_scale(p, xa - xb, a.velocity - b.velocity));
    // Continuity: drho_a = m_b v_ab.grad_a W_ab and drho_b = m_a v_ab.grad_a W_ab
    // (v_ba.grad_b W_ba is the same product). Bitwise equal to the test's own
    // evaluation without FMA; with contraction the dot product may round
    // differently: 4 eps of m |F| sum_k |v_k r_k| (v.r may cancel).
    const Vec<D> rab = xa - xb, vab = a.velocity - b.velocity;
    const double f = gradient_factor(p, damsph::norm(rab));
    const double x = damsph::dot(vab, f * rab);
    const double x_scale = std::fabs(f) * abs_dot(vab, rab);
    EXPECT_NEAR(ra.density_rate, mb * x, 4 * kEps * mb * x_scale);
    EXPECT_NEAR(rb.density_rate, ma * x, 4 * kEps * ma * x_scale);
  }
}

TEST(PhysicsPairs, MomentumConservedPairwise2D) {
  expect_pair_momentum_conserved<2>(ViscosityModel::Artificial, true, 1);
  expect_pair_momentum_conserved<2>(ViscosityModel::Artificial, false, 2);
  expect_pair_momentum_conserved<2>(ViscosityModel::Laminar, true, 3);
  expect_pair_momentum_conserved<2>(ViscosityModel::Laminar, false, 4);
}

TEST(PhysicsPairs, MomentumConservedPairwise3D) {
  expect_pair_momentum_conserved<3>(ViscosityModel::Artificial, true, 5);
  expect_pair_momentum_conserved<3>(ViscosityModel::Artificial, false, 6);
  expect_pair_momentum_conserved<3>(ViscosityModel::Laminar, true, 7);
  expect_pair_momentum_conserved<3>(ViscosityModel::Laminar, false, 8);
}

template <int D>
void expect_continuity_sign_and_boundary_pair() {
  FpTrapGuard guard;
  const PhysicsParams<D> p = make_params<D>(ViscosityModel::Artificial, DensityDiffusion::None);
  std::mt19937_64 rng(99);
  for (int n = 0; n < 200; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    const Vec<D> rab = xa - xb;  // the separation exactly as the pair term sees it
    const PairSide<D> a = random_side<D>(rng, p.eos, true);
    const PairSide<D> b = random_side<D>(rng, p.eos, true);
    const Rates<D> ra = pair_rates(p, xa, xb, a, b, p.mass_fluid, true);
    // Approaching particles (v_ab.r_ab < 0) compress: F < 0, so
    // m_b v_ab.(F r_ab) > 0; separating ones expand.
    const double vr = damsph::dot(a.velocity - b.velocity, rab);
    if (vr < 0) {
      EXPECT_GT(ra.density_rate, 0.0);
    }
    if (vr > 0) {
      EXPECT_LT(ra.density_rate, 0.0);
    }

    // DBC boundary particle a with fluid neighbour b: the same continuity
    // term, m_b F (v_ab.r_ab) instead of m_b v_ab.(F r_ab): the association
    // differs, so 4 eps of m_b |F| sum_k |v_k r_k| (v.r itself may cancel).
    const Vec<D>& r = rab;
    const double r2 = damsph::norm2(r), f = gradient_factor(p, std::sqrt(r2));
    const Vec<D> vab = a.velocity - b.velocity;
    const double abs_vr = abs_dot(vab, r);
    Rates<D> bound = zero_rates<D>();
    add_boundary_pair(p, f, r, r2, a.velocity, b.velocity, p.mass_fluid, bound);
    EXPECT_NEAR(bound.density_rate, ra.density_rate,
                4 * kEps * p.mass_fluid * std::fabs(f) * abs_vr);
    EXPECT_NEAR(bound.max_mu, ra.max_mu, 4 * kEps * mu_scale(p, rab, vab));
    for (int c = 0; c < D; ++c) EXPECT_EQ(bound.acceleration[c], 0.0);
  }
}

TEST(PhysicsPairs, ContinuitySignAndBoundaryPair) {
  expect_continuity_sign_and_boundary_pair<2>();
  expect_continuity_sign_and_boundary_pair<3>();
}

// ------------------------------------------------------------------ viscosity

template <int D>
void expect_artificial_viscosity_switch_and_dissipation() {
  FpTrapGuard guard;
  const PhysicsParams<D> p = make_params<D>(ViscosityModel::Artificial, DensityDiffusion::None);
  std::mt19937_64 rng(7);
  for (int n = 0; n < 300; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    const Vec<D> rab = xa - xb;  // the separation exactly as the pair term sees it
    // Zero pressures isolate the viscous term.
    PairSide<D> a = random_side<D>(rng, p.eos, false);
    PairSide<D> b = random_side<D>(rng, p.eos, false);
    const double ma = p.mass_fluid, mb = p.mass_fluid * 1.1;
    const double vr = damsph::dot(a.velocity - b.velocity, rab);
    const Rates<D> ra = pair_rates(p, xa, xb, a, b, mb, true);
    const Rates<D> rb = pair_rates(p, xb, xa, b, a, ma, true);
    if (vr >= 0) {
      // Separating (or sliding) particles: Pi_ab = 0 and nothing else acts.
      for (int c = 0; c < D; ++c) EXPECT_EQ(ra.acceleration[c], 0.0) << "vr = " << vr;
      continue;
    }
    // Approaching: Pi_ab = -alpha cbar mu / rhobar > 0 and
    // acc_a = -m_b Pi_ab F r_ab, ~10 roundings: 16 eps.
    const double r2 = damsph::norm2(rab), f = gradient_factor(p, std::sqrt(r2));
    const double mu = p.h * vr / (r2 + p.eta2);
    const double pi =
        -p.visco * 0.5 * (a.sound_speed + b.sound_speed) * mu / (0.5 * (a.density + b.density));
    ASSERT_GT(pi, 0.0);
    for (int c = 0; c < D; ++c)
      EXPECT_NEAR(ra.acceleration[c], -mb * pi * f * rab[c],
                  16 * kEps * std::fabs(mb * pi * f) * damsph::norm(rab));
    // Repulsive along r_ab, and it removes kinetic energy:
    // dE/dt = m_a v_a.acc_a + m_b v_b.acc_b = -m_a m_b Pi F v_ab.r_ab < 0.
    EXPECT_GT(damsph::dot(ra.acceleration, rab), 0.0);
    // Round-off of the two dot products: ~4 eps of sum |m v_k acc_k|.
    const double de = ma * damsph::dot(a.velocity, ra.acceleration) +
                      mb * damsph::dot(b.velocity, rb.acceleration);
    const double de_tol = 8 * kEps *
                          (ma * damsph::norm(a.velocity) * damsph::norm(ra.acceleration) +
                           mb * damsph::norm(b.velocity) * damsph::norm(rb.acceleration));
    const double de_exact = -ma * mb * pi * f * vr;
    ASSERT_LT(de_exact, 0.0);
    EXPECT_NEAR(de, de_exact, de_tol + 16 * kEps * std::fabs(de_exact));
    if (de_exact < -de_tol) {
      EXPECT_LT(de, 0.0);
    }
  }
}

TEST(PhysicsPairs, ArtificialViscosityOnlyForApproachingPairsAndDissipative) {
  expect_artificial_viscosity_switch_and_dissipation<2>();
  expect_artificial_viscosity_switch_and_dissipation<3>();
}

template <int D>
void expect_laminar_viscosity_formula_and_dissipation() {
  FpTrapGuard guard;
  PhysicsParams<D> p = make_params<D>(ViscosityModel::Laminar, DensityDiffusion::None);
  p.visco = 1e-3;  // large enough that v_a.acc_a is far above round-off
  std::mt19937_64 rng(8);
  for (int n = 0; n < 300; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    const Vec<D> rab = xa - xb;  // the separation exactly as the pair term sees it
    const PairSide<D> a = random_side<D>(rng, p.eos, false);
    const PairSide<D> b = random_side<D>(rng, p.eos, false);
    const double ma = p.mass_fluid, mb = p.mass_fluid * 0.9;
    const Rates<D> ra = pair_rates(p, xa, xb, a, b, mb, true);
    const Rates<D> rb = pair_rates(p, xb, xa, b, a, ma, true);
    // Lo & Shao (2002) eq. 20: acc_a = m_b 4 nu0 (r_ab.grad_a W) / ((rho_a +
    // rho_b)(r^2 + eta^2)) v_ab, for approaching and separating pairs alike.
    const double r2 = damsph::norm2(rab), f = gradient_factor(p, std::sqrt(r2));
    const double lam = mb * 4 * p.visco * f * r2 / ((a.density + b.density) * (r2 + p.eta2));
    const Vec<D> vab = a.velocity - b.velocity;
    for (int c = 0; c < D; ++c)
      EXPECT_NEAR(ra.acceleration[c], lam * vab[c], 16 * kEps * std::fabs(lam) * damsph::norm(vab));
    // The factor is negative, so acc_a opposes v_ab:
    // dE/dt = m_a v_a.acc_a + m_b v_b.acc_b = m_a lam |v_ab|^2 < 0 (m_a lam is
    // symmetric). Round-off as for the artificial viscosity.
    EXPECT_LT(lam, 0.0);
    const double de = ma * damsph::dot(a.velocity, ra.acceleration) +
                      mb * damsph::dot(b.velocity, rb.acceleration);
    const double de_tol = 8 * kEps *
                          (ma * damsph::norm(a.velocity) * damsph::norm(ra.acceleration) +
                           mb * damsph::norm(b.velocity) * damsph::norm(rb.acceleration));
    const double de_exact = ma * lam * damsph::norm2(vab);
    EXPECT_NEAR(de, de_exact, de_tol + 16 * kEps * std::fabs(de_exact));
    if (de_exact < -de_tol) {
      EXPECT_LT(de, 0.0);
    }
  }
}

TEST(PhysicsPairs, LaminarViscosityFormulaAndDissipation) {
  expect_laminar_viscosity_formula_and_dissipation<2>();
  expect_laminar_viscosity_formula_and_dissipation<3>();
}

template <int D>
void expect_visco_bound_factor(ViscosityModel model) {
  FpTrapGuard guard;
  PhysicsParams<D> p = make_params<D>(model, DensityDiffusion::None);
  p.visco_bound_factor = 2.5;
  std::mt19937_64 rng(11);
  for (int n = 0; n < 200; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    const Vec<D> rab = xa - xb;
    PairSide<D> a = random_side<D>(rng, p.eos, false);
    PairSide<D> b = random_side<D>(rng, p.eos, false);
    // Make every pair approach so that the artificial viscosity is active.
    if (damsph::dot(a.velocity - b.velocity, rab) > 0) std::swap(a.velocity, b.velocity);
    const Rates<D> fluid = pair_rates(p, xa, xb, a, b, p.mass_fluid, true);
    const Rates<D> bound = pair_rates(p, xa, xb, a, b, p.mass_bound, false);
    // Zero pressures: the whole acceleration is viscous and scales with
    // alpha (or nu0) times ViscoBoundFactor; one extra rounding (visco *
    // factor) and then ~6 operations rounded independently on each side:
    // 8 eps.
    for (int c = 0; c < D; ++c)
      EXPECT_NEAR(bound.acceleration[c], 2.5 * fluid.acceleration[c],
                  8 * kEps * 2.5 * damsph::norm(fluid.acceleration));
    // The pressure term is not scaled: with pressures and a separating pair
    // (no artificial viscosity) fluid and boundary neighbours act alike.
    if (model == ViscosityModel::Artificial) {
      std::swap(a.velocity, b.velocity);
      a = damsph::pair_side<D>(a.velocity, a.density, p.eos.pressure(a.density), a.sound_speed);
      b = damsph::pair_side<D>(b.velocity, b.density, p.eos.pressure(b.density), b.sound_speed);
      const Rates<D> f2 = pair_rates(p, xa, xb, a, b, p.mass_fluid, true);
      const Rates<D> b2 = pair_rates(p, xa, xb, a, b, p.mass_bound, false);
      for (int c = 0; c < D; ++c) EXPECT_EQ(b2.acceleration[c], f2.acceleration[c]);
    }
  }
}

TEST(PhysicsPairs, ViscoBoundFactorScalesViscosityWithBoundaryNeighbours) {
  expect_visco_bound_factor<2>(ViscosityModel::Artificial);
  expect_visco_bound_factor<3>(ViscosityModel::Artificial);
  expect_visco_bound_factor<2>(ViscosityModel::Laminar);
  expect_visco_bound_factor<3>(ViscosityModel::Laminar);
}

// ---------------------------------------------------------- density diffusion

/// 2 delta h c0 F r^2 / (r^2 + eta^2) m_b / rho_b: the factor of psi in the
/// diffusion term (its sign is that of F, negative).
template <int D>
double diffusion_factor(const PhysicsParams<D>& p, const Vec<D>& rab, double mass_b, double rho_b) {
  const double r2 = damsph::norm2(rab);
  return 2 * p.diffusion_delta * p.h * p.eos.c0 * gradient_factor(p, std::sqrt(r2)) * r2 /
         (r2 + p.eta2) * mass_b / rho_b;
}

template <int D>
void expect_molteni_diffuses_from_dense_to_light() {
  FpTrapGuard guard;
  const PhysicsParams<D> p =
      make_params<D>(ViscosityModel::Artificial, DensityDiffusion::MolteniColagrossi);
  std::mt19937_64 rng(21);
  for (int n = 0; n < 300; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    const Vec<D> rab = xa - xb;  // the separation exactly as the pair term sees it
    // At rest the continuity term vanishes and density_rate is the diffusion.
    const double rho_a = uniform(rng, 950, 1050), rho_b = uniform(rng, 950, 1050);
    const PairSide<D> a = resting_side<D>(rho_a, p.eos), b = resting_side<D>(rho_b, p.eos);
    const double ma = p.mass_fluid, mb = p.mass_fluid * 1.05;
    const double da = pair_rates(p, xa, xb, a, b, mb, true).density_rate;
    const double db = pair_rates(p, xb, xa, b, a, ma, true).density_rate;
    // The denser particle loses density, the lighter gains.
    EXPECT_LT(da * (rho_a - rho_b), 0.0);
    EXPECT_LT(db * (rho_b - rho_a), 0.0);
    // Formula (Molteni & Colagrossi 2009 eq. 5 with the factor 2 of Antuono
    // et al. 2010): ~10 roundings.
    const double expected = diffusion_factor(p, rab, mb, rho_b) * (rho_a - rho_b);
    EXPECT_NEAR(da, expected, 16 * kEps * std::fabs(expected));
    // Volume-weighted, the exchange is antisymmetric: V_a D_a + V_b D_b = 0,
    // i.e. the diffusion moves "density x volume" between the two.
    EXPECT_NEAR(ma / rho_a * da + mb / rho_b * db, 0.0, 32 * kEps * std::fabs(ma / rho_a * da));
  }
  // Equal densities: exactly nothing (psi = 0).
  const Vec<D> xa = random_point<D>(rng), xb = xa - random_offset<D>(rng, p.h);
  const PairSide<D> s = resting_side<D>(1003.0, p.eos);
  EXPECT_EQ(pair_rates(p, xa, xb, s, s, p.mass_fluid, true).density_rate, 0.0);
}

TEST(PhysicsPairs, MolteniDiffusionMovesDensityFromDenserToLighter) {
  expect_molteni_diffuses_from_dense_to_light<2>();
  expect_molteni_diffuses_from_dense_to_light<3>();
}

TEST(PhysicsPairs, HydrostaticDensityDifferenceMatchesClosedFormToRoundOff) {
  // rho^H_ab = rho0 [(1 + x)^(1/gamma) - 1], x = rho0 g.r_ab / B (Fourtakas
  // et al. 2019), against rho0 expm1(log1p(x)/gamma), which is accurate to a
  // few ulp of the result. rho^H is subtracted from rho_a - rho_b, densities
  // near rho0 whose own ulp is eps rho0 / 2, so the requirement is an
  // absolute error of a few eps rho0: 4 eps rho0 (rounding 1 + x alone
  // costs eps/2 in a pow()-based evaluation). Covers |x| up to 0.05 (a 0.3 m
  // column has x <= 0.07 over its whole depth; a pair, |x| <= 2 gamma g h/c0^2).
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  const Vec<2> gravity{{0.0, -kG}};
  double worst = 0, worst_x = 0;  // error in units of eps rho0
  for (int i = -500; i <= 500; ++i) {
    const double dz = 0.1 * i / 500.0;  // z_b - z_a in [-0.1, 0.1] m
    const Vec<2> rab{{0.003, -dz}};
    const double x = eos.rho0 * damsph::dot(gravity, rab) / eos.b;  // as the header forms it
    const double exact = eos.rho0 * std::expm1(std::log1p(x) / eos.gamma);
    const double got =
        damsph::hydrostatic_density_difference(gravity, rab, eos);
    const double err = std::fabs(got - exact) / (kEps * kRho0);
    if (err > worst) {
      worst = err;
      worst_x = x;
    }
  }
  EXPECT_LE(worst, 4.0) << "largest error " << worst << " eps rho0 = " << worst * kEps * kRho0
                        << " kg/m3, at x = " << worst_x;
}

TEST(PhysicsPairs, FloatHydrostaticSeriesMatchesClosedFormToFloatRoundOff) {
  // The float pair loops' series (5 terms, TaitIncrement<float>::kTerms)
  // against rho0 expm1(log1p(x)/gamma) in double, over its whole range
  // |x| < 0.02 and for gamma 1, 1.4 and 7: the truncation is below 3.4e-9
  // of the result (eos.hpp), so what remains is float round-off: x = p / B
  // (B rounded to float, the division: 2 u), the leading coefficient's
  // rounding (u), the even/odd Horner steps (about u: their higher terms
  // are weighted by x) and the three final operations (3 u): at most about
  // 7 u of the result, u = 2^-24; bound 8 u.
  // Negative p, the series of -x that the pair seen from b evaluates, are
  // covered like positive ones.
  FpTrapGuard guard;
  const double u = std::ldexp(1.0, -24);
  for (const double gamma : {1.0, 1.4, 7.0}) {
    const TaitEos eos = TaitEos::make(kRho0, gamma, kC0);
    const damsph::TaitIncrement<float> tait = damsph::TaitIncrement<float>::from(eos);
    double worst = 0, worst_x = 0;
    for (int i = -1000; i <= 1000; ++i) {
      const float p = static_cast<float>(0.0199 * eos.b * i / 1000.0);
      const double x = double(p) / eos.b;
      const double exact = eos.rho0 * std::expm1(std::log1p(x) / eos.gamma);
      if (exact == 0) continue;
      const double err = std::fabs(double(tait.by_series(p)) - exact) / (u * std::fabs(exact));
      if (err > worst) {
        worst = err;
        worst_x = x;
      }
    }
    EXPECT_LE(worst, 8.0) << "gamma " << gamma << ": largest error " << worst
                          << " u of the result, at x = " << worst_x;
  }
}

/// Hydrostatic Tait density at depth d below the free surface
/// (P = rho0 g d): rho0 (1 + rho0 g d / B)^(1/gamma).
double hydrostatic_density(const TaitEos& eos, double depth) {
  return eos.rho0 * std::pow(1 + eos.rho0 * kG * depth / eos.b, 1 / eos.gamma);
}

/// A point of a water column whose free surface is at z = 0.3 m.
template <int D>
Vec<D> column_point(double horizontal, double depth) {
  Vec<D> x = Vec<D>::zero();
  x[0] = horizontal;
  x[D - 1] = 0.3 - depth;
  return x;
}

template <int D>
void expect_fourtakas_exact_below_a_surface_neighbour() {
  FpTrapGuard guard;
  const PhysicsParams<D> fourtakas =
      make_params<D>(ViscosityModel::Artificial, DensityDiffusion::Fourtakas);
  const PhysicsParams<D> molteni =
      make_params<D>(ViscosityModel::Artificial, DensityDiffusion::MolteniColagrossi);
  const TaitEos& eos = fourtakas.eos;
  const double h = fourtakas.h;
  // Neighbour b on the free surface, a below it: the hydrostatic density
  // difference rho0 [(1 + rho0 g (z_b - z_a)/B)^(1/gamma) - 1] is then
  // exactly rho_a - rho0, so psi = 0 up to the round-off of three O(rho0)
  // numbers (each within a few ulp of 1000): 16 eps rho0.
  for (double dz : {0.3 * h, 0.9 * h, 1.5 * h, 1.9 * h}) {
    const Vec<D> xa = column_point<D>(0.1 * h, dz), xb = column_point<D>(0, 0);
    const PairSide<D> a = resting_side<D>(hydrostatic_density(eos, dz), eos);
    const PairSide<D> b = resting_side<D>(hydrostatic_density(eos, 0), eos);
    const double k =
        std::fabs(diffusion_factor(fourtakas, xa - xb, fourtakas.mass_fluid, b.density));
    const double df = pair_rates(fourtakas, xa, xb, a, b, fourtakas.mass_fluid, true).density_rate;
    const double dm = pair_rates(molteni, xa, xb, a, b, molteni.mass_fluid, true).density_rate;
    EXPECT_NEAR(df, 0.0, k * 16 * kEps * kRho0)
        << D << "D, dz/h = " << dz / h << ": psi = " << df / k
        << " kg/m3 = " << df / (k * kEps * kRho0) << " eps rho0";
    // Molteni-Colagrossi, for contrast, diffuses the hydrostatic gradient.
    EXPECT_GT(std::fabs(dm), 1e6 * k * 16 * kEps * kRho0);
  }
}

TEST(PhysicsPairs, FourtakasDiffusionVanishesBelowAFreeSurfaceNeighbour) {
  expect_fourtakas_exact_below_a_surface_neighbour<2>();
  expect_fourtakas_exact_below_a_surface_neighbour<3>();
}

template <int D>
void expect_fourtakas_second_order_in_the_column() {
  FpTrapGuard guard;
  const PhysicsParams<D> fourtakas =
      make_params<D>(ViscosityModel::Artificial, DensityDiffusion::Fourtakas);
  const PhysicsParams<D> molteni =
      make_params<D>(ViscosityModel::Artificial, DensityDiffusion::MolteniColagrossi);
  const TaitEos& eos = fourtakas.eos;
  const double h = fourtakas.h;
  // Both particles inside the column. The pairwise hydrostatic correction of
  // Fourtakas et al. (2019) is exact only to second order: with
  // x = rho0 g depth / B and G(x) = (1 + x)^(1/gamma),
  //   psi / rho0 = G(x_a) - G(x_b) - G(x_a - x_b) + G(0)
  //              = int_0^{x_a - x_b} int_0^{x_b} G''(s + t) ds dt,
  // so |psi| <= rho0 |x_a - x_b| x_b max|G''|, with
  // |G''(x)| = (1/gamma)(1 - 1/gamma)(1 + x)^(1/gamma - 2) largest at the
  // smallest argument, min(0, x_a - x_b); plus the round-off of the
  // surface case. The raw density difference is first order,
  // rho0 |x_a - x_b| / gamma, so the residual is a fraction
  // ~(gamma - 1) x_b / gamma of it, < 7 % down to the bottom of a 0.3 m
  // column (x_b <= 0.07): the 10 % bound below.
  std::mt19937_64 rng(31);
  int checked = 0;
  for (int n = 0; n < 300; ++n) {
    const double depth_b = uniform(rng, 0, 0.3 - 2 * h);
    const Vec<D> offset = random_offset<D>(rng, h);
    const double depth_a = depth_b - offset[D - 1];
    if (depth_a < 0 || depth_a > 0.3) continue;
    const Vec<D> xb = column_point<D>(0.5, depth_b);
    const Vec<D> xa = xb + offset;
    const PairSide<D> a = resting_side<D>(hydrostatic_density(eos, depth_a), eos);
    const PairSide<D> b = resting_side<D>(hydrostatic_density(eos, depth_b), eos);
    const double x_a = eos.rho0 * kG * depth_a / eos.b, x_b = eos.rho0 * kG * depth_b / eos.b;
    const double y = x_a - x_b;
    const double g2max =
        (1 / kGamma) * (1 - 1 / kGamma) * std::pow(1 + std::fmin(0.0, y), 1 / kGamma - 2);
    const double bound = kRho0 * std::fabs(y) * x_b * g2max + 16 * kEps * kRho0;
    const double k =
        std::fabs(diffusion_factor(fourtakas, xa - xb, fourtakas.mass_fluid, b.density));
    const double df = pair_rates(fourtakas, xa, xb, a, b, fourtakas.mass_fluid, true).density_rate;
    const double dm = pair_rates(molteni, xa, xb, a, b, molteni.mass_fluid, true).density_rate;
    EXPECT_LE(std::fabs(df), k * bound) << "depths " << depth_a << " " << depth_b;
    EXPECT_LE(std::fabs(df), 0.1 * std::fabs(dm) + k * 16 * kEps * kRho0);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(PhysicsPairs, FourtakasDiffusionResidualIsSecondOrderInAHydrostaticColumn) {
  expect_fourtakas_second_order_in_the_column<2>();
  expect_fourtakas_second_order_in_the_column<3>();
}

template <int D>
void expect_no_diffusion_across_boundary_pairs(DensityDiffusion diffusion) {
  FpTrapGuard guard;
  const PhysicsParams<D> p = make_params<D>(ViscosityModel::Artificial, diffusion);
  std::mt19937_64 rng(41);
  int fluid_diffuses = 0, boundary_diffuses = 0;
  double example = 0;
  for (int n = 0; n < 50; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);
    // At rest with different densities: the fluid neighbour diffuses, the
    // boundary neighbour must not (DualSPHysics JSphCpu::InteractionForcesFluid:
    // DDT 1 and 2 are never summed over DBC neighbours, and DDT 3 "Full" is
    // evaluated only `if (tdensity==DDT_DDT2Full && !boundp2)`). Continuity
    // is exactly 0 at rest, so any non-zero rate is diffusion.
    const PairSide<D> a = resting_side<D>(uniform(rng, 1005, 1050), p.eos);
    const PairSide<D> b = resting_side<D>(uniform(rng, 950, 995), p.eos);
    const double with_fluid = pair_rates(p, xa, xb, a, b, p.mass_fluid, true).density_rate;
    const double with_bound = pair_rates(p, xa, xb, a, b, p.mass_bound, false).density_rate;
    if (with_fluid < 0) ++fluid_diffuses;
    if (with_bound != 0) {
      ++boundary_diffuses;
      example = with_bound;
    }
  }
  EXPECT_EQ(fluid_diffuses, 50);
  EXPECT_EQ(boundary_diffuses, 0) << D << "D, diffusion code " << static_cast<int>(diffusion)
                                  << ": e.g. drho/dt = " << example << " from a boundary neighbour";
}

TEST(PhysicsPairs, NoDensityDiffusionWithBoundaryNeighbours) {
  expect_no_diffusion_across_boundary_pairs<2>(DensityDiffusion::MolteniColagrossi);
  expect_no_diffusion_across_boundary_pairs<3>(DensityDiffusion::MolteniColagrossi);
  expect_no_diffusion_across_boundary_pairs<2>(DensityDiffusion::Fourtakas);
  expect_no_diffusion_across_boundary_pairs<3>(DensityDiffusion::Fourtakas);
}

TEST(PhysicsPairs, FourtakasFullAddsNoDiffusionWithBoundaryNeighbours) {
  // DualSPHysics' DDT type 3 ("Fourtakas full") differs from type 2 only in
  // applying the term to every fluid particle, including those next to walls;
  // it is still summed over fluid neighbours only (JSphCpu.cpp,
  // InteractionForcesFluid: `tdensity==DDT_DDT2Full && !boundp2`).
  expect_no_diffusion_across_boundary_pairs<2>(DensityDiffusion::FourtakasFull);
  expect_no_diffusion_across_boundary_pairs<3>(DensityDiffusion::FourtakasFull);
}

/// DualSPHysics' rule for fluid particles next to a DBC wall: DensityDT 1 and 2
/// drop the diffusion of such a particle entirely (JSphCpu.cpp: a boundary
/// neighbour sets deltap1 = FLT_MAX, which discards the particle's sum), while
/// DensityDT 3 keeps its fluid-fluid diffusion. interaction.hpp records the
/// diffusion part and the presence of a wall in Rates, and fluid_density_rate
/// applies the rule.
template <int D>
void expect_diffusion_rule_near_walls(DensityDiffusion diffusion, bool kept_near_walls) {
  FpTrapGuard guard;
  const PhysicsParams<D> p = make_params<D>(ViscosityModel::Artificial, diffusion);
  const PhysicsParams<D> none = make_params<D>(ViscosityModel::Artificial, DensityDiffusion::None);
  std::mt19937_64 rng(51);
  for (int n = 0; n < 100; ++n) {
    const Vec<D> xa = random_point<D>(rng);
    const Vec<D> xb = xa - random_offset<D>(rng, p.h);  // fluid neighbour
    const Vec<D> xc = xa - random_offset<D>(rng, p.h);  // wall neighbour
    const PairSide<D> a = random_side<D>(rng, p.eos, true);
    const PairSide<D> b = random_side<D>(rng, p.eos, true);
    const PairSide<D> c = random_side<D>(rng, p.eos, true);
    auto sum = [&](const PhysicsParams<D>& q, bool with_wall) {
      Rates<D> out = zero_rates<D>();
      const Vec<D> rab = xa - xb, rac = xa - xc;
      add_fluid_pair(q, gradient_factor(q, damsph::norm(rab)), rab, damsph::norm2(rab), a, b,
                     q.mass_fluid, true, out);
      if (with_wall)
        add_fluid_pair(q, gradient_factor(q, damsph::norm(rac)), rac, damsph::norm2(rac), a, c,
                       q.mass_bound, false, out);
      return out;
    };
    const Rates<D> away = sum(p, false), near = sum(p, true);
    const Rates<D> continuity_near = sum(none, true);
    EXPECT_FALSE(away.near_boundary);
    EXPECT_TRUE(near.near_boundary);
    // The wall neighbour adds no diffusion, and the recorded part is the
    // fluid pair's term (the same single addition in both sums).
    EXPECT_NE(away.diffusion, 0.0);
    EXPECT_EQ(near.diffusion, away.diffusion);
    // Away from walls the whole rate counts.
    EXPECT_EQ(damsph::fluid_density_rate(p, away), away.density_rate);
    // Near a wall: all of it (type 3) or the continuity alone (types 1, 2).
    // (cont_b + diff) + cont_c - diff against cont_b + cont_c: 4 roundings of
    // terms no larger than the sum of their magnitudes.
    const double scale = std::fabs(continuity_near.density_rate) + 2 * std::fabs(near.diffusion) +
                         std::fabs(sum(none, false).density_rate);
    const double expected = kept_near_walls ? near.density_rate : continuity_near.density_rate;
    EXPECT_NEAR(damsph::fluid_density_rate(p, near), expected, 4 * kEps * scale)
        << "diffusion code " << static_cast<int>(diffusion);
  }
}

TEST(PhysicsPairs, DensityDiffusionNearWallsFollowsDualSphysics) {
  expect_diffusion_rule_near_walls<2>(DensityDiffusion::MolteniColagrossi, false);
  expect_diffusion_rule_near_walls<3>(DensityDiffusion::MolteniColagrossi, false);
  expect_diffusion_rule_near_walls<2>(DensityDiffusion::Fourtakas, false);
  expect_diffusion_rule_near_walls<3>(DensityDiffusion::Fourtakas, false);
  expect_diffusion_rule_near_walls<2>(DensityDiffusion::FourtakasFull, true);
  expect_diffusion_rule_near_walls<3>(DensityDiffusion::FourtakasFull, true);
}

// ---------------------------------------------------------- brute-force cloud

/// Gather-form all-pairs sums over a random 3D cloud (what a backend does,
/// without cells): each particle accumulates its neighbours into one Rates.
struct Cloud {
  std::vector<Vec<3>> x;
  std::vector<PairSide<3>> side;
  std::vector<double> mass;
};

Cloud random_cloud(std::mt19937_64& rng, const PhysicsParams<3>& p, int n, bool with_pressure) {
  Cloud c;
  // 200 particles in (10 dp)^3: mean spacing 1.7 dp, ~35 neighbours within
  // 2h = 4.2 dp (fewer near the faces).
  const double box = 10 * kDp;
  for (int i = 0; i < n; ++i) {
    Vec<3> x;
    for (int k = 0; k < 3; ++k) x[k] = uniform(rng, 0, box);
    c.x.push_back(x);
    c.side.push_back(random_side<3>(rng, p.eos, with_pressure));
    c.mass.push_back(p.mass_fluid * uniform(rng, 0.9, 1.1));
  }
  return c;
}

template <class Kernel>
void expect_cloud_conservation(ViscosityModel model, bool with_pressure, std::uint64_t seed) {
  FpTrapGuard guard;
  PhysicsParams<3> p = make_params<3>(model, DensityDiffusion::None);
  if (model == ViscosityModel::Laminar) p.visco = 1e-3;
  const Kernel kernel = Kernel::make(p.h);
  std::mt19937_64 rng(seed);
  const int n = 200;
  const Cloud c = random_cloud(rng, p, n, with_pressure);
  const Vec<3> centre{{5 * kDp, 5 * kDp, 5 * kDp}};

  double momentum[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
  double angular[3] = {0, 0, 0}, angular_scale = 0;
  double power = 0;  // sum_a m_a v_a . acc_a
  int max_neighbours = 0, pairs = 0;
  for (int i = 0; i < n; ++i) {
    Rates<3> rates = zero_rates<3>();
    int neighbours = 0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec<3> rij = c.x[i] - c.x[j];
      const double r2 = damsph::norm2(rij);
      if (r2 >= 4 * p.h * p.h || r2 == 0) continue;
      const double f = kernel.gradient_factor(std::sqrt(r2));
      add_fluid_pair(p, f, rij, r2, c.side[i], c.side[j], c.mass[j], true, rates);
      // The same contribution alone, for the round-off scale.
      Rates<3> one = zero_rates<3>();
      add_fluid_pair(p, f, rij, r2, c.side[i], c.side[j], c.mass[j], true, one);
      for (int k = 0; k < 3; ++k) scale[k] += std::fabs(c.mass[i] * one.acceleration[k]);
      angular_scale += damsph::norm(c.x[i] - centre) * c.mass[i] * damsph::norm(one.acceleration);
      ++neighbours;
    }
    pairs += neighbours;
    max_neighbours = std::max(max_neighbours, neighbours);
    const Vec<3> d = c.x[i] - centre;
    const Vec<3>& a = rates.acceleration;
    for (int k = 0; k < 3; ++k) momentum[k] += c.mass[i] * a[k];
    angular[0] += c.mass[i] * (d[1] * a[2] - d[2] * a[1]);
    angular[1] += c.mass[i] * (d[2] * a[0] - d[0] * a[2]);
    angular[2] += c.mass[i] * (d[0] * a[1] - d[1] * a[0]);
    power += c.mass[i] * damsph::dot(c.side[i].velocity, a);
  }
  ASSERT_GT(pairs, 20 * n);  // a real neighbourhood, not a dilute gas
  // Recursive summation of k terms errs by at most (k - 1) eps sum|terms|
  // (Higham, Accuracy and Stability, §4.2): k <= max_neighbours per particle,
  // then n particles, plus the < 16 eps of each pair term's own rounding.
  const double factor = (max_neighbours + n + 16) * kEps;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(momentum[k], 0.0, factor * scale[k]) << "component " << k;
  if (model == ViscosityModel::Artificial) {
    // Pressure and artificial viscosity act along r_ab (central forces), so
    // angular momentum is conserved too. (Lo & Shao's laminar term is along
    // v_ab and does not conserve it.) One more rounding in the cross product.
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(angular[k], 0.0, (factor + 4 * kEps) * angular_scale) << k;
  }
  if (!with_pressure) {
    // Only viscosity acts: the cloud loses kinetic energy.
    EXPECT_LT(power, 0.0);
  }
}

TEST(PhysicsPairs, RandomCloudConservesMomentumWendland) {
  expect_cloud_conservation<WendlandC2<3>>(ViscosityModel::Artificial, true, 101);
  expect_cloud_conservation<WendlandC2<3>>(ViscosityModel::Artificial, false, 102);
  expect_cloud_conservation<WendlandC2<3>>(ViscosityModel::Laminar, true, 103);
  expect_cloud_conservation<WendlandC2<3>>(ViscosityModel::Laminar, false, 104);
}

TEST(PhysicsPairs, RandomCloudConservesMomentumCubic) {
  expect_cloud_conservation<CubicSpline<3>>(ViscosityModel::Artificial, true, 201);
  expect_cloud_conservation<CubicSpline<3>>(ViscosityModel::Laminar, false, 202);
}

}  // namespace
