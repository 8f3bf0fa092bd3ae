// Viscous pair terms of the momentum equation.
#pragma once

#include "physics/host_device.hpp"
#include "physics/vec.hpp"

namespace damsph {

/// mu_ab = h v_ab.r_ab / (r_ab^2 + eta^2): the term shared by the artificial
/// viscosity and the viscous time-step limit (Monaghan 1992, eq. 4.2).
template <class T>
DAMSPH_HD inline T viscous_mu(T h, T vr, T r2, T eta2) {
  return h * vr / (r2 + eta2);
}

/// Artificial viscosity of Monaghan (1992), eq. 4.1 (Crespo et al. 2015 eq. 6):
///   Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab   if v_ab.r_ab < 0, else 0.
/// alpha already includes ViscoBoundFactor for a boundary neighbour.
template <class T>
DAMSPH_HD inline T artificial_viscosity(T alpha, T cbar, T rhobar, T vr, T mu) {
  // Computed for either sign and then selected, so that a loop over pairs
  // has no branch (rhobar > 0: the division cannot trap).
  const T pi = -alpha * cbar * mu / rhobar;
  return vr < 0 ? pi : T(0);
}

/// Laminar viscosity of Lo & Shao (2002), eq. 20 (Crespo et al. 2015 eq. 7):
///   (nu0 lap v)_a = sum_b m_b 4 nu0 (r_ab . grad_a W_ab)
///                        / ((rho_a + rho_b)(r_ab^2 + eta^2)) v_ab.
/// Returns the scalar that multiplies v_ab (mass included); rho_sum = rho_a + rho_b.
template <class T>
DAMSPH_HD inline T laminar_viscosity_factor(T nu0, T mass_b, T rho_sum, T r_dot_gradw, T r2,
                                            T eta2) {
  return mass_b * 4 * nu0 * r_dot_gradw / (rho_sum * (r2 + eta2));
}

}  // namespace damsph
