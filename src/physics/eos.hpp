// Tait equation of state for a weakly compressible fluid
// (Monaghan 1994, eq. 3.3; Batchelor 1974; Crespo et al. 2015 eq. 10):
//   P = B [ (rho/rho0)^gamma - 1 ],   B = c0^2 rho0 / gamma,
//   c(rho) = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2).
#pragma once

#include <cmath>

#include "physics/host_device.hpp"
#include "physics/vec.hpp"

namespace damsph {

struct TaitEos {
  static constexpr int kSeriesTerms = 8;
  static constexpr int kMaxWholeGamma = 16;
  Real rho0;   // reference density (kg/m3)
  Real gamma;  // polytropic exponent (7 for water)
  Real c0;     // speed of sound at rho0 (m/s)
  Real b;      // B = c0^2 rho0 / gamma (Pa)
  Real series[kSeriesTerms];  // C(1/gamma, k), k = 1..8, for TaitIncrement
  int whole_gamma;  // gamma when a whole number 1 ... kMaxWholeGamma, else 0

  static TaitEos make(Real rho0, Real gamma, Real c0) {
    TaitEos e{rho0, gamma, c0, c0 * c0 * rho0 / gamma, {}, 0};
    // Binomial coefficients C(a, k) = C(a, k-1) (a - k + 1) / k, a = 1/gamma.
    const Real a = 1 / gamma;
    e.series[0] = a;
    for (int k = 1; k < kSeriesTerms; ++k) e.series[k] = e.series[k - 1] * (a - k) / (k + 1);
    if (gamma >= 1 && gamma <= kMaxWholeGamma && gamma == std::floor(gamma)) e.whole_gamma = static_cast<int>(gamma);
    return e;
  }
  /// For a whole gamma (7, as every DualSPHysics case has it) without pow():
  /// q^gamma - 1 = (q - 1)(1 + q + ... + q^(gamma - 1)), q = rho / rho0,
  /// with q - 1 = (rho - rho0) / rho0 (the difference exact, Sterbenz, for
  /// rho within a factor 2 of rho0): a few rounding errors relative to the
  /// pressure itself, where pow(q, gamma) - 1 errs by an ulp of 1, i.e. by
  /// 1e-16 / |q^gamma - 1| relative (2e-14 at 0.1 % compression), and
  /// costs a call of pow().
  DAMSPH_HD Real pressure(Real rho) const {
    if (whole_gamma > 0) {
      const Real e = (rho - rho0) / rho0, q = 1 + e;
      Real sum = 1;  // 1 + q + ... + q^(gamma - 1), by Horner's rule
      for (int k = 1; k < whole_gamma; ++k) sum = sum * q + 1;
      return b * (e * sum);
    }
    return b * (std::pow(rho / rho0, gamma) - 1);
  }
  /// Inverse of pressure(): the density at which the EOS gives pressure p.
  DAMSPH_HD Real density(Real p) const {
    return rho0 * std::pow(p / b + 1, 1 / gamma);
  }
  /// For a whole gamma: q^((gamma - 1) / 2) by products, times sqrt(q)
  /// for an even gamma (within a few ulps of pow's).
  DAMSPH_HD Real sound_speed(Real rho) const {
    const Real q = rho / rho0;
    if (whole_gamma > 0) {
      Real power = 1;
      for (int k = 0; k < (whole_gamma - 1) / 2; ++k) power *= q;
      if (whole_gamma % 2 == 0) power *= std::sqrt(q);
      return c0 * power;
    }
    return c0 * std::pow(q, (gamma - 1) / 2);
  }
};

/// density(p) - rho0 = rho0 [ (1 + p/B)^(1/gamma) - 1 ] of a TaitEos, in the
/// scalar T of a pair loop (the constants rounded once to T), accurate also
/// for tiny p (no cancellation): for |p/B| < 0.02 by the binomial series
/// (no pow()), otherwise by pow(). The series' coefficients C(1/gamma, k)
/// fall in magnitude with k for gamma >= 1 (|C(a, k + 1) / C(a, k)| =
/// |a - k| / (k + 1) < 1), so the terms after the n-th add at most
/// x^n / (1 - x) of the leading one, x = |p/B| < 0.02, and the sum is at
/// least (1 - x / (1 - x)) of it: in double 8 terms (below
/// 3e-14 of the result, 6e-16 of rho0: at round-off), in float 5 (below
/// 3.4e-9 of the result, a ninth of float's half ulp, 3e-8).
template <class T>
struct TaitIncrement {
  T rho0, b, inv_gamma;
  T series[TaitEos::kSeriesTerms];

  static TaitIncrement from(const TaitEos& e) {
    TaitIncrement t;
    t.rho0 = static_cast<T>(e.rho0);
    t.b = static_cast<T>(e.b);
    t.inv_gamma = static_cast<T>(1 / e.gamma);
    for (int k = 0; k < TaitEos::kSeriesTerms; ++k) t.series[k] = static_cast<T>(e.series[k]);
    return t;
  }
  DAMSPH_HD T operator()(T p) const {
    const T x = p / b;
    if (x > T(-0.02) && x < T(0.02)) return by_series(p);
    return rho0 * (std::pow(1 + x, inv_gamma) - 1);
  }
  /// Terms of the series in T (above).
  static constexpr int kTerms = sizeof(T) < sizeof(double) ? 5 : TaitEos::kSeriesTerms;
  /// The series alone, valid for |p / B| < 0.02 (a caller that can bound |p|
  /// below 0.02 B uses it to keep a loop free of branches and calls):
  /// rho0 x (E(x^2) + x O(x^2)), the even and odd coefficients by Horner's
  /// rule in x^2. So by_series(-p) is E - x O from the same E and O, which a
  /// loop evaluating a pair from both sides (-p for b) computes once, and
  /// the chain of dependent operations is half as long as Horner's in x.
  DAMSPH_HD T by_series(T p) const {
    constexpr int top_even = (kTerms - 1) % 2 == 0 ? kTerms - 1 : kTerms - 2;
    constexpr int top_odd = (kTerms - 1) % 2 == 1 ? kTerms - 1 : kTerms - 2;
    const T x = p / b;
    const T y = x * x;
    T even = series[top_even];
    for (int k = top_even - 2; k >= 0; k -= 2) even = series[k] + y * even;
    T odd = series[top_odd];
    for (int k = top_odd - 2; k >= 1; k -= 2) odd = series[k] + y * odd;
    return rho0 * x * (even + x * odd);
  }
};

}  // namespace damsph
