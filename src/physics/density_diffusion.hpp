// Density diffusion terms added to the continuity equation (delta-SPH).
#pragma once

#include <cmath>

#include "physics/eos.hpp"
#include "physics/host_device.hpp"
#include "physics/vec.hpp"

namespace damsph {

/// DualSPHysics' codes for the DensityDT parameter.
enum class DensityDiffusion { None = 0, MolteniColagrossi = 1, Fourtakas = 2, FourtakasFull = 3 };

/// Hydrostatic density difference rho^H_a - rho^H_b used by Fourtakas et al.
/// (2019), eq. 12-13: rho^H_ab = rho0 [ (1 + rho0 g.r_ab / B)^(1/gamma) - 1 ],
/// the Tait density of the hydrostatic pressure difference rho0 g.r_ab.
/// With g pointing down, g.r_ab = |g| (z_b - z_a): the deeper particle has
/// the larger hydrostatic density. The argument is small (|r_ab| < 2h, so
/// |rho0 g.r_ab / B| < 2 gamma |g| h / c0^2, below 0.01 for a dam break) and
/// TaitIncrement evaluates it without pow() there.
/// SeriesOnly: the caller knows |rho0 g.r_ab / B| < 0.02 for every pair
/// (hydrostatic_series_valid below) and skips the range test.
template <int D, bool SeriesOnly = false, class T>
DAMSPH_HD inline T hydrostatic_density_difference(const Vec<D, T>& gravity, const Vec<D, T>& rab,
                                                  const TaitIncrement<T>& tait) {
  if constexpr (SeriesOnly) return tait.by_series(tait.rho0 * dot(gravity, rab));
  return tait(tait.rho0 * dot(gravity, rab));
}

/// The same in double from the equation of state (tests, one-off callers).
template <int D>
inline Real hydrostatic_density_difference(const Vec<D>& gravity, const Vec<D>& rab,
                                           const TaitEos& eos) {
  return hydrostatic_density_difference<D>(gravity, rab, TaitIncrement<Real>::from(eos));
}

/// True when |rho0 g.r_ab / B| < 0.02 for every |r_ab| < support: the bound
/// rho0 |g| support / B, with a 5 % margin for round-off.
template <int D>
inline bool hydrostatic_series_valid(const Vec<D>& gravity, Real support, const TaitEos& eos) {
  return eos.rho0 * std::sqrt(dot(gravity, gravity)) * support / eos.b < Real(0.019);
}

/// One pair's density diffusion contribution to d rho_a / dt
/// (Molteni & Colagrossi 2009, eq. 5; Antuono et al. 2010 eq. 2):
///   D_a += 2 delta h c0 (psi_ab) (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) m_b / rho_b
/// with psi_ab = rho_a - rho_b (Molteni-Colagrossi), or rho_a - rho_b minus the
/// hydrostatic part rho^H_ab (Fourtakas et al. 2019). This is the SPH Laplacian
/// of density (or of its dynamic part) scaled by delta h c0; r.gradW < 0 makes
/// it diffusive.
template <class T>
DAMSPH_HD inline T density_diffusion_term(T delta_h_c0, T psi, T r_dot_gradw, T r2, T eta2, T mass_b,
                                          T rho_b) {
  return 2 * delta_h_c0 * psi * r_dot_gradw / (r2 + eta2) * mass_b / rho_b;
}

}  // namespace damsph
