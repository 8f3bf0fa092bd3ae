// Oracles for the per-particle integrator updates (src/physics/
// time_integration.hpp): exactness for constant acceleration, symplecticity
// on a harmonic oscillator (exactly conserved modified energy), the density
// update against exp, and the Verlet scheme with its periodic Euler step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fp_guard.hpp"
#include "physics/time_integration.hpp"
#include "physics/vec.hpp"

namespace {

using damsph::Vec;
using damsph::Vec2;
using damsph::Vec3;
using damsph::test::FpTrapGuard;

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// One symplectic step with a force law f(r): predictor with f(r^n), the rates
/// re-evaluated at the half step, corrector with f(r^{n+1/2}). Outputs go to
/// fresh variables: the corrector reads v0 after writing v, so its v and v0
/// must not alias.
template <int D, class Force>
void symplectic_step(double dt, Vec<D>& r, Vec<D>& v, double& rho, Force force,
                     double drho_per_rho) {
  Vec<D> r_half, v_half;
  double rho_half;
  damsph::symplectic_predictor(dt, r, v, rho, force(r), -drho_per_rho * rho, r_half, v_half,
                               rho_half);
  Vec<D> r_new = r_half, v_new;  // the corrector moves r from r^{n+1/2}
  double rho_new;
  damsph::symplectic_corrector(dt, v, rho, rho_half, force(r_half), -drho_per_rho * rho_half,
                               r_new, v_new, rho_new);
  r = r_new;
  v = v_new;
  rho = rho_new;
}

TEST(PhysicsTimeIntegration, SymplecticIsExactForConstantAcceleration) {
  FpTrapGuard guard;
  const Vec3 r0{{0.1, -0.2, 0.3}}, v0{{1.0, -0.5, 0.25}}, a{{0.3, 0.0, -9.81}};
  const double dt = 0.01;  // not a binary fraction: every step rounds
  const int steps = 50;
  Vec3 r = r0, v = v0;
  double rho = 1000;
  for (int n = 0; n < steps; ++n)
    symplectic_step<3>(
        dt, r, v, rho, [&](const Vec3&) { return a; }, 0.0);
  // r^{n+1} = r^n + dt (v^n + v^n + dt a)/2 = r^n + dt v^n + dt^2 a/2 and
  // v^{n+1} = v^n + dt a: the closed form at every step. Each step adds ~4
  // roundings of quantities bounded by R = |r0| + |v0| t + |a| t^2/2 (V for
  // the velocity): 4 N eps R.
  const double t = steps * dt;
  const double big_r = damsph::norm(r0) + damsph::norm(v0) * t + damsph::norm(a) * t * t / 2;
  const double big_v = damsph::norm(v0) + damsph::norm(a) * t;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r[c], r0[c] + v0[c] * t + 0.5 * a[c] * t * t, 4 * steps * kEps * big_r) << c;
    EXPECT_NEAR(v[c], v0[c] + a[c] * t, 4 * steps * kEps * big_v) << c;
  }
  // drho = 0: the density is untouched (eps = 0, (2 - 0)/(2 + 0) = 1 exactly).
  EXPECT_EQ(rho, 1000.0);
}

/// Runs the harmonic oscillator f = -k r (unit mass) for `steps` steps and
/// returns the largest relative energy error; `modified_drift` gets the
/// largest relative change of the exactly conserved modified energy.
double oscillator_energy_error(double dt, int steps, double& modified_drift) {
  const double k = 4.0, w2 = k;  // omega = 2 rad/s
  Vec2 r{{1.0, 0.5}}, v{{0.0, 1.0}};
  double rho = 1000;
  auto force = [k](const Vec2& x) { return -k * x; };
  auto energy = [&] { return 0.5 * damsph::norm2(v) + 0.5 * k * damsph::norm2(r); };
  // The scheme is position Verlet (drift dt/2, kick dt, drift dt/2). For a
  // linear force it conserves exactly Q = |v|^2 (1 - c) + omega^2 |r|^2 with
  // c = (omega dt)^2 / 4 (substitute the step: Q^{n+1} = Q^n identically).
  const double c = w2 * dt * dt / 4;
  auto modified = [&] { return damsph::norm2(v) * (1 - c) + w2 * damsph::norm2(r); };
  const double e0 = energy(), q0 = modified();
  double worst = 0;
  modified_drift = 0;
  for (int n = 0; n < steps; ++n) {
    symplectic_step<2>(dt, r, v, rho, force, 0.0);
    worst = std::max(worst, std::fabs(energy() - e0) / e0);
    modified_drift = std::max(modified_drift, std::fabs(modified() - q0) / q0);
  }
  return worst;
}

TEST(PhysicsTimeIntegration, SymplecticConservesOscillatorEnergyWithoutDrift) {
  FpTrapGuard guard;
  const double dt = 0.025, w2 = 4.0;
  const int steps = 1000;  // 25 s = 8 periods
  double drift = 0;
  const double err = oscillator_energy_error(dt, steps, drift);
  // Q is conserved exactly, so only round-off accumulates: ~1e-15 observed;
  // a random walk of 1000 steps of a few eps each stays far below 1e-12,
  // while a non-symplectic second-order scheme (e.g. RK2) drifts by O(dt^2)
  // per period, ~1e-3 here.
  EXPECT_LT(drift, 1e-12);
  // Since 2E = |v|^2 + omega^2 |r|^2 lies between Q and Q/(1 - c), the energy
  // error is bounded for all time: |E - E0| / E0 <= c / (1 - c), c =
  // (omega dt)^2/4 = 6.25e-4 (observed 6.1e-4). Bounded, not growing.
  const double c = w2 * dt * dt / 4;
  EXPECT_LE(err, c / (1 - c) + 1e-12);
  // Second order: halving dt divides the bound, and the observed maximum, by
  // 4 (the bound is attained to within the sampling of the oscillation; the
  // ratio is 4 (1 + O(c)), so +-10 %).
  double drift2 = 0;
  const double err2 = oscillator_energy_error(dt / 2, 2 * steps, drift2);
  EXPECT_NEAR(err / err2, 4.0, 0.4);
  EXPECT_LT(drift2, 1e-12);
}

/// Integrates d rho/dt = -rho div with the symplectic density update over
/// [0, t_end] in `steps` steps and returns ln(rho_N / rho_exact).
double density_log_error(double div, double t_end, int steps) {
  const double dt = t_end / steps;
  Vec3 r = Vec3::zero(), v = Vec3::zero();
  double rho = 1000;
  for (int n = 0; n < steps; ++n)
    symplectic_step<3>(
        dt, r, v, rho, [](const Vec3&) { return Vec3::zero(); }, div);
  return std::log(rho / (1000 * std::exp(-div * t_end)));
}

TEST(PhysicsTimeIntegration, SymplecticDensityUpdateIsSecondOrder) {
  FpTrapGuard guard;
  // eps = -(drho/rho)^{n+1/2} dt = div dt = x, and rho^{n+1} = rho^n (2 - x)/(2 + x).
  // ln((2 - x)/(2 + x)) = -2 atanh(x/2) = -x - x^3/12 - x^5/80 - ..., so after
  // N steps ln(rho_N/rho_exact) = -N (x^3/12 + x^5/80 + ...): the error is
  // known to third order. Remainder bound N x^5/80 * 1.01, round-off of N
  // steps of 4 roundings: 4 N eps.
  for (double div : {0.5, -0.5, 2.0}) {
    const int steps = 50;
    const double x = div * (1.0 / steps);
    const double err = density_log_error(div, 1.0, steps);
    const double predicted = -steps * x * x * x / 12;
    EXPECT_NEAR(err, predicted, steps * std::pow(std::fabs(x), 5) / 80 * 1.01 + 4 * steps * kEps)
        << div;
    // Second order in dt: the global error ratio is 4 (1 + O(x^2)).
    const double err2 = density_log_error(div, 1.0, 2 * steps);
    EXPECT_NEAR(err / err2, 4.0, 4.0 * 2 * x * x + 1e-6) << div;
  }
}

TEST(PhysicsTimeIntegration, BoundaryDensityUpdateMatchesTheCorrector) {
  FpTrapGuard guard;
  // Same law for boundary particles: identical arithmetic, identical result.
  const Vec2 r0{{0.1, 0.2}}, v0{{0.0, 0.0}};
  for (double drho : {-35.0, 0.0, 12.5}) {
    Vec2 r = r0, v;
    double rho = 0;
    damsph::symplectic_corrector(1e-4, v0, 1001.0, 1000.5, Vec2::zero(), drho, r, v, rho);
    EXPECT_EQ(damsph::symplectic_density(1e-4, 1001.0, 1000.5, drho), rho) << drho;
  }
}

TEST(PhysicsTimeIntegration, VerletHandComputedStep) {
  FpTrapGuard guard;
  // Binary fractions throughout: every operation is exact, so EXPECT_EQ.
  // dt = 0.5, r = 1, v = 1.5, v_prev = 1, rho = 1000, rho_prev = 999.5,
  // f = 2, drho = -4 (Crespo et al. 2015 eqs. 11-12):
  //   r^{n+1} = r + dt v + dt^2/2 f = 1 + 0.75 + 0.25 = 2;
  //   leapfrog: v^{n+1} = v_prev + 2 dt f = 3, rho^{n+1} = 999.5 - 4 = 995.5;
  //   Euler:    v^{n+1} = v + dt f = 2.5,    rho^{n+1} = 1000 - 2 = 998;
  // and in both cases the previous values become the current ones.
  for (bool euler : {false, true}) {
    Vec2 r{{1.0, -1.0}}, v{{1.5, -1.5}}, v_prev{{1.0, -1.0}};
    double rho = 1000, rho_prev = 999.5;
    damsph::verlet_update(0.5, euler, r, v, v_prev, rho, rho_prev, Vec2{{2.0, -2.0}}, -4.0);
    EXPECT_EQ(r[0], 2.0);
    EXPECT_EQ(r[1], -2.0);
    EXPECT_EQ(v[0], euler ? 2.5 : 3.0);
    EXPECT_EQ(v[1], euler ? -2.5 : -3.0);
    EXPECT_EQ(v_prev[0], 1.5);
    EXPECT_EQ(v_prev[1], -1.5);
    EXPECT_EQ(rho, euler ? 998.0 : 995.5);
    EXPECT_EQ(rho_prev, 1000.0);

    double rho_b = 1000, rho_b_prev = 999.5;
    damsph::verlet_density(0.5, euler, rho_b, rho_b_prev, -4.0);
    EXPECT_EQ(rho_b, euler ? 998.0 : 995.5);
    EXPECT_EQ(rho_b_prev, 1000.0);
  }
}

TEST(PhysicsTimeIntegration, VerletIsExactForConstantAcceleration) {
  FpTrapGuard guard;
  const Vec3 r0{{0.1, -0.2, 0.3}}, v0{{1.0, -0.5, 0.25}}, a{{0.3, 0.0, -9.81}};
  const double dt = 0.01, drho = 7.5;
  const int steps = 60, verlet_steps = 40;  // DualSPHysics' default VerletSteps
  Vec3 r = r0, v = v0, v_prev = v0;
  double rho = 1000, rho_prev = 1000;
  for (int n = 0; n < steps; ++n) {
    // The first step is an Euler step (there is no v^{-1}), then every
    // verlet_steps-th.
    damsph::verlet_update(dt, n % verlet_steps == 0, r, v, v_prev, rho, rho_prev, a, drho);
  }
  // With v^n and v^{n-1} exact, v^{n+1} = v^{n-1} + 2 dt a and
  // r^{n+1} = r^n + dt v^n + dt^2/2 a are exact for constant a (and rho is
  // linear in t): the closed form, up to 4 roundings per step as above.
  const double t = steps * dt;
  const double big_r = damsph::norm(r0) + damsph::norm(v0) * t + damsph::norm(a) * t * t / 2;
  const double big_v = damsph::norm(v0) + damsph::norm(a) * t;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r[c], r0[c] + v0[c] * t + 0.5 * a[c] * t * t, 4 * steps * kEps * big_r) << c;
    EXPECT_NEAR(v[c], v0[c] + a[c] * t, 4 * steps * kEps * big_v) << c;
  }
  EXPECT_NEAR(rho, 1000 + drho * t, 4 * steps * kEps * 1010);
}

TEST(PhysicsTimeIntegration, VerletEulerStepRecouplesTheTwoLeapfrogSequences) {
  FpTrapGuard guard;
  // Leapfrog v^{n+1} = v^{n-1} + 2 dt f advances the even and odd steps as
  // two independent sequences. Give the odd one an error e (a wrong v^{-1}):
  // with constant f the increments v^{n+1} - v^n - dt f then alternate
  // between +e and -e forever. One Euler step (v^{n+1} = v^n + dt f, and
  // v_prev = v^n) makes both sequences descend from the same value, so every
  // later increment is exactly dt f: the oscillation is gone.
  const double dt = 0.01, f = -9.81, e = 0.02;
  Vec<2> r{{0.0, 0.0}}, v{{0.0, 1.0}}, v_prev{{0.0, 1.0 - dt * f + e}};
  Vec<2> force{{0.0, f}};
  double rho = 1000, rho_prev = 1000;
  // Round-off of one increment: values ~1 m/s, so a few eps.
  const double tol = 8 * kEps;
  for (int n = 0; n < 8; ++n) {
    const double before = v[1];
    damsph::verlet_update(dt, false, r, v, v_prev, rho, rho_prev, force, 0.0);
    const double jump = v[1] - before - dt * f;
    EXPECT_NEAR(std::fabs(jump), e, tol) << "step " << n;  // +-e
  }
  damsph::verlet_update(dt, true, r, v, v_prev, rho, rho_prev, force, 0.0);
  for (int n = 0; n < 8; ++n) {
    const double before = v[1];
    damsph::verlet_update(dt, false, r, v, v_prev, rho, rho_prev, force, 0.0);
    EXPECT_NEAR(v[1] - before, dt * f, tol) << "step " << n << " after the Euler step";
  }
}


// The symmetry plane y = 0 (reflect_below_symmetry_plane): a Verlet step that
// takes a fluid particle to y < 0 leaves it at its mirror image, with v_y and
// the previous v_y mirrored, so the next leapfrog step continues the image's
// trajectory: the step after equals the unreflected one mirrored, exactly.
TEST(PhysicsTimeIntegration, VerletStepBelowTheSymmetryPlaneContinuesAsTheMirrorImage) {
  FpTrapGuard guard;
  const double dt = 0.01, rho0 = 1000;
  const Vec3 f{{0.5, -2.0, -9.81}};
  Vec3 r{{0.1, 0.004, 0.2}}, v{{0.3, -0.7, 0.0}}, v_prev{{0.3, -0.68, 0.05}};
  double rho = 1000.5, rho_prev = 1000.4;
  Vec3 r_free = r, v_free = v, v_prev_free = v_prev;
  double rho_free = rho, rho_prev_free = rho_prev;
  for (int n = 0; n < 2; ++n) {
    damsph::verlet_step_particle(true, dt, false, rho0, true, r, v, v_prev, rho, rho_prev,
                                 n == 0 ? f : Vec3{{f[0], -f[1], f[2]}}, 0.0);
    damsph::verlet_step_particle(true, dt, false, rho0, false, r_free, v_free, v_prev_free,
                                 rho_free, rho_prev_free, f, 0.0);
    ASSERT_LT(r_free[1], 0.0);  // the free particle is below the plane after each step
    EXPECT_EQ(r[0], r_free[0]);
    EXPECT_EQ(r[1], -r_free[1]);
    EXPECT_EQ(r[2], r_free[2]);
    EXPECT_EQ(v[1], -v_free[1]);
    EXPECT_EQ(v_prev[1], -v_prev_free[1]);
    EXPECT_EQ(v[0], v_free[0]);
    EXPECT_EQ(rho, rho_free);
  }
  // Boundary particles do not move, so nothing is reflected.
  Vec3 wall{{0.0, -0.001, 0.0}}, wall_v{{0, 0, 0}}, wall_vp{{0, 0, 0}};
  double wr = 1000, wrp = 1000;
  damsph::verlet_step_particle(false, dt, false, rho0, true, wall, wall_v, wall_vp, wr, wrp, f, 0.0);
  EXPECT_EQ(wall[1], -0.001);
}

/// The symplectic corrector without r^n: the position it reaches from
/// r^{n+1/2} is DualSPHysics' r^n + dt (v^n + v^{n+1})/2 (within a rounding
/// of the position), and the displacement it returns for the exclusions is
/// the step's, also when the step crosses the symmetry plane (a reflection
/// is not a move: |r after - r before| would give 6.3 mm here, not 11.2 mm).
TEST(PhysicsTimeIntegration, SymplecticCorrectorReturnsTheStepsDisplacement) {
  FpTrapGuard guard;
  const double dt = 0.01, rho0 = 1000;
  const Vec3 r0{{0.2, 0.003, 0.1}}, v0{{0.4, -1.0, 0.3}}, f0{{1.0, -3.0, -9.81}}, f_half{{0.8, -2.0, -9.0}};
  Vec3 r = r0, v = v0;
  double rho = 1000.2;
  damsph::symplectic_predictor_step(true, dt, rho0, v0, 1000.2, f0, 0.0, r, v, rho);
  const Vec3 r_half = r;
  const double moved2 =
      damsph::symplectic_corrector_step(true, dt, rho0, true, v0, 1000.2, f_half, 0.0, r, v, rho);
  // v^{n+1} = v^n + dt f^{n+1/2}; the y component reflected (the step ends below y = 0).
  const Vec3 v_new{{v0[0] + dt * f_half[0], v0[1] + dt * f_half[1], v0[2] + dt * f_half[2]}};
  ASSERT_LT(r_half[1] + 0.5 * dt * v_new[1], 0.0);  // not vacuous: the step crosses the plane
  EXPECT_EQ(v[1], -v_new[1]);
  double expected2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double dual = r0[a] + dt * (v0[a] + v_new[a]) / 2;  // DualSPHysics' form, from r^n
    // one rounding of the position more than DualSPHysics' (~1e-16 m here)
    EXPECT_NEAR(a == 1 ? -r[a] : r[a], dual, 4 * kEps * std::abs(r0[a]) + 1e-17) << a;
    expected2 += (dt * (v0[a] + v_new[a]) / 2) * (dt * (v0[a] + v_new[a]) / 2);
  }
  // The same products and sums as expected2 but for the order of the
  // halving: a few roundings of 1.1e-16 each.
  EXPECT_NEAR(moved2, expected2, 1e-15 * expected2);
  EXPECT_GT(moved2, 2 * damsph::norm2(r - r0));  // the reflected positions would understate it
  // A wall particle does not move in the corrector.
  Vec3 wall = r0, wall_v = Vec3::zero();
  double wall_rho = 1000;
  EXPECT_EQ(damsph::symplectic_corrector_step(false, dt, rho0, true, wall_v, 1000.0, f_half, 0.0, wall,
                                              wall_v, wall_rho),
            0.0);
}

}  // namespace
