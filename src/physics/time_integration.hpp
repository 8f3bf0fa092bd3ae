// Per-particle updates of the time integrators. The solver chooses the scheme
// and dt; backends apply these to every particle.
#pragma once

#include "physics/host_device.hpp"
#include "physics/vec.hpp"

namespace damsph {

/// Symplectic position-Verlet scheme of Leimkuhler et al. (1996) in the form of
/// DualSPHysics (Crespo et al. 2015, eqs. 13-14; Monaghan 2005):
/// predictor to t + dt/2 with the rates at t ...
template <int D>
DAMSPH_HD inline void symplectic_predictor(Real dt, const Vec<D>& r0, const Vec<D>& v0, Real rho0,
                                           const Vec<D>& f, Real drho, Vec<D>& r, Vec<D>& v,
                                           Real& rho) {
  const Real half = Real(0.5) * dt;
  r = r0 + half * v0;
  v = v0 + half * f;
  rho = rho0 + half * drho;
}

/// ... and corrector with the rates at t + dt/2, r holding r^{n+1/2}:
///   v^{n+1} = v^n + dt f^{n+1/2},  r^{n+1} = r^{n+1/2} + dt/2 v^{n+1},
///   rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(drho/rho)^{n+1/2} dt.
/// The position is DualSPHysics' r^n + dt (v^n + v^{n+1})/2, since the
/// predictor's r^{n+1/2} = r^n + dt/2 v^n: the same step without keeping
/// r^n (24 B per particle in 3D), one rounding of the position more (about
/// 1e-16 of it, nothing next to the scheme's O(dt^3) per step).
template <int D>
DAMSPH_HD inline void symplectic_corrector(Real dt, const Vec<D>& v0, Real rho0, Real rho_half,
                                           const Vec<D>& f, Real drho, Vec<D>& r, Vec<D>& v,
                                           Real& rho) {
  const Real eps = -(drho / rho_half) * dt;
  rho = rho0 * (2 - eps) / (2 + eps);
  v = v0 + dt * f;
  r = r + (Real(0.5) * dt) * v;
}

/// |r^{n+1} - r^n|^2 of a symplectic step, from v^n and v^{n+1} (the step
/// moves a particle by dt (v^n + v^{n+1})/2): the "moved too far" exclusion.
template <int D>
DAMSPH_HD inline Real symplectic_displacement2(Real dt, const Vec<D>& v0, const Vec<D>& v) {
  return norm2((Real(0.5) * dt) * (v0 + v));
}

/// Density of a boundary particle after the corrector (same law, no motion).
DAMSPH_HD inline Real symplectic_density(Real dt, Real rho0, Real rho_half, Real drho) {
  const Real eps = -(drho / rho_half) * dt;
  return rho0 * (2 - eps) / (2 + eps);
}

/// Verlet scheme (Verlet 1967; Crespo et al. 2015 eq. 11-12):
///   v^{n+1} = v^{n-1} + 2 dt f^n,  r^{n+1} = r^n + dt v^n + dt^2/2 f^n,
///   rho^{n+1} = rho^{n-1} + 2 dt drho^n,
/// and every VerletSteps steps the Euler step (prev = current) that decouples
/// the two interleaved solutions.
template <int D>
DAMSPH_HD inline void verlet_update(Real dt, bool euler, Vec<D>& r, Vec<D>& v, Vec<D>& v_prev,
                                    Real& rho, Real& rho_prev, const Vec<D>& f, Real drho) {
  const Vec<D> v_old = euler ? v : v_prev;
  const Real rho_old = euler ? rho : rho_prev;
  const Real dt_old = euler ? dt : 2 * dt;
  r += dt * v + (Real(0.5) * dt * dt) * f;
  v_prev = v;
  rho_prev = rho;
  v = v_old + dt_old * f;
  rho = rho_old + dt_old * drho;
}

/// DBC walls (Crespo et al. 2007): a boundary particle's density follows the
/// continuity equation but never drops below rho0; below it the wall would
/// pull fluid in and let it through (DualSPHysics does the same).
DAMSPH_HD inline Real dbc_wall_density(Real rho, Real rho0) { return rho < rho0 ? rho0 : rho; }

/// Density only (boundary particles under Verlet).
DAMSPH_HD inline void verlet_density(Real dt, bool euler, Real& rho, Real& rho_prev, Real drho) {
  const Real rho_old = euler ? rho : rho_prev;
  rho_prev = rho;
  rho = rho_old + (euler ? dt : 2 * dt) * drho;
}

// One particle's step, the same on every backend: fluid particles move; DBC
// wall particles (fixed or moving: their motion is prescribed) only
// integrate their density, floored at the rest density rho_rest.

/// The symmetry plane y = 0 is a mirror: a fluid particle that a step takes
/// below it goes on as its mirror image (y and v_y change sign, and Verlet's
/// previous velocity v_prev with them), which is where its twin of the full,
/// symmetric domain goes. Without this the particle would leave the half
/// domain and be lost (seen on the Turin jet, which runs along the plane).
template <int D>
DAMSPH_HD inline void reflect_below_symmetry_plane(Vec<D>& r, Vec<D>& v, Vec<D>* v_prev) {
  if constexpr (D == 3) {
    if (r[1] < 0) {
      r[1] = -r[1];
      v[1] = -v[1];
      if (v_prev) (*v_prev)[1] = -(*v_prev)[1];
    }
  } else {
    (void)r;
    (void)v;
    (void)v_prev;
  }
}

/// The symplectic predictor of one particle (v0, rho_0: the state at t,
/// kept for the corrector; r holds r^n on entry and r^{n+1/2} on return).
template <int D>
DAMSPH_HD inline void symplectic_predictor_step(bool fluid, Real dt, Real rho_rest, const Vec<D>& v0,
                                                Real rho_0, const Vec<D>& f, Real drho, Vec<D>& r,
                                                Vec<D>& v, Real& rho) {
  if (fluid) {
    const Vec<D> r0 = r;
    symplectic_predictor(dt, r0, v0, rho_0, f, drho, r, v, rho);
  } else {
    rho = dbc_wall_density(rho_0 + Real(0.5) * dt * drho, rho_rest);
  }
}

/// The symplectic corrector of one particle; r and rho hold r^{n+1/2} and
/// rho^{n+1/2} on entry. mirror_y0: the symmetry plane y = 0
/// (reflect_below_symmetry_plane). Returns |r^{n+1} - r^n|^2 of the step
/// (before a reflection, which is not a move), 0 for a wall particle (its
/// prescribed motion is applied apart): the "moved too far" exclusion.
template <int D>
DAMSPH_HD inline Real symplectic_corrector_step(bool fluid, Real dt, Real rho_rest, bool mirror_y0,
                                                const Vec<D>& v0, Real rho_0, const Vec<D>& f,
                                                Real drho, Vec<D>& r, Vec<D>& v, Real& rho) {
  const Real rho_half = rho;
  if (fluid) {
    symplectic_corrector(dt, v0, rho_0, rho_half, f, drho, r, v, rho);
    const Real moved2 = symplectic_displacement2(dt, v0, v);
    if (mirror_y0) reflect_below_symmetry_plane<D>(r, v, nullptr);
    return moved2;
  }
  rho = dbc_wall_density(symplectic_density(dt, rho_0, rho_half, drho), rho_rest);
  return 0;
}

/// The Verlet step of one particle (mirror_y0 as in symplectic_corrector_step).
template <int D>
DAMSPH_HD inline void verlet_step_particle(bool fluid, Real dt, bool euler, Real rho_rest,
                                           bool mirror_y0, Vec<D>& r, Vec<D>& v, Vec<D>& v_prev,
                                           Real& rho, Real& rho_prev, const Vec<D>& f, Real drho) {
  if (fluid) {
    verlet_update(dt, euler, r, v, v_prev, rho, rho_prev, f, drho);
    if (mirror_y0) reflect_below_symmetry_plane<D>(r, v, &v_prev);
  } else {
    verlet_density(dt, euler, rho, rho_prev, drho);
    rho = dbc_wall_density(rho, rho_rest);
  }
}

}  // namespace damsph
