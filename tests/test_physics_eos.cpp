// Oracles for the Tait equation of state (src/physics/eos.hpp):
//   P = B ((rho/rho0)^gamma - 1),  B = c0^2 rho0 / gamma,  c^2 = dP/drho.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "fp_guard.hpp"
#include "physics/eos.hpp"

namespace {

using damsph::TaitEos;
using damsph::test::FpTrapGuard;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRho0 = 1000.0;
constexpr double kGamma = 7.0;
// c0 = coefsound sqrt(g hswl) with coefsound 10 and a 0.3 m water column.
const double kC0 = 10 * std::sqrt(9.81 * 0.3);

TEST(PhysicsEos, StiffnessIsC0SquaredRho0OverGamma) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  EXPECT_DOUBLE_EQ(eos.b, kC0 * kC0 * kRho0 / kGamma);
  // Hand value: c0^2 = 100 * 9.81 * 0.3 = 294.3 m2/s2, B = 294.3e3 / 7 Pa.
  EXPECT_NEAR(eos.b, 294.3e3 / 7, 1e-9 * 294.3e3 / 7);
  EXPECT_EQ(eos.rho0, kRho0);
  EXPECT_EQ(eos.gamma, kGamma);
  EXPECT_EQ(eos.c0, kC0);
}

TEST(PhysicsEos, PressureVanishesAtReferenceDensity) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  // pow(1, gamma) is exactly 1, so P(rho0) is exactly 0.
  EXPECT_EQ(eos.pressure(kRho0), 0.0);
  // And the sound speed at rho0 is c0 exactly (pow(1, 3) = 1).
  EXPECT_EQ(eos.sound_speed(kRho0), kC0);
}

TEST(PhysicsEos, PressureHandValues) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  // 1.01^7 = 1.07213535210701 and 0.99^7 = 0.93206534790699 exactly (14
  // decimals, binomial expansion): a 1 % compression gives
  // P = 0.07213535210701 B. The computed (rho/rho0)^7 - 1 has an absolute
  // error of a few eps (rho/rho0 = 1010/1000 is itself rounded), so 1e-14.
  EXPECT_NEAR(eos.pressure(1010) / eos.b, 0.07213535210701, 1e-14);
  EXPECT_NEAR(eos.pressure(990) / eos.b, 0.93206534790699 - 1, 1e-14);
  // c(rho) = c0 (rho/rho0)^3 for gamma = 7: 1.01^3 = 1.030301 exactly in
  // decimal; the double result is within a few ulp.
  EXPECT_NEAR(eos.sound_speed(1010), kC0 * 1.030301, 8 * kEps * kC0);
}

TEST(PhysicsEos, DensityInvertsPressureToRoundOff) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  // P(rho) carries a relative error of a few eps of B (rho/rho0)^gamma; p/B + 1
  // restores (rho/rho0)^gamma with relative error ~4 eps; the 1/gamma root
  // divides that by gamma and adds its own rounding. So the round trip is
  // within ~2 eps relative; 8 eps allows pow's <= 1 ulp error on each call.
  double worst = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double rho = 900 + 200 * i / 20000.0;
    const double back = eos.density(eos.pressure(rho));
    worst = std::fmax(worst, std::fabs(back - rho) / rho);
    EXPECT_NEAR(back, rho, 8 * kEps * rho) << "rho = " << rho;
  }
  RecordProperty("worst_relative_round_trip_error", std::to_string(worst));
  // And the other way round, for pressures of the same range.
  for (int i = 0; i <= 2000; ++i) {
    const double p = eos.pressure(900) + (eos.pressure(1100) - eos.pressure(900)) * i / 2000.0;
    // |p| can be ~0, so compare against the scale B: density(p) is within
    // ~2 eps relative, raising to gamma = 7 amplifies that to 14 eps of
    // (rho/rho0)^7 <= 1.1^7 < 2, plus pow's own roundings: <= ~40 eps B; 64.
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 64 * kEps * eos.b) << "p = " << p;
  }
}

TEST(PhysicsEos, SoundSpeedSquaredIsDerivativeOfPressure) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, kGamma, kC0);
  // Central difference of P with step d. Truncation: d^2 max|P'''| / 6 with
  // P''' = c0^2 (gamma-1)(gamma-2)/rho0^2 (rho/rho0)^(gamma-3), largest at the
  // top of the range (rho + d <= 1100.01). Round-off: P has relative error
  // <= 4 eps of B (rho/rho0)^gamma, so <= 4 eps Pmax' / (2 d) with
  // Pmax' = B 1.1^7. d = 0.01 kg/m3 makes both ~1e-9 c0^2, i.e. c^2 is checked
  // to ~1e-9 relative.
  const double d = 0.01;
  const double p3max = kC0 * kC0 * (kGamma - 1) * (kGamma - 2) / (kRho0 * kRho0) *
                       std::pow(1100.01 / kRho0, kGamma - 3);
  const double pscale = eos.b * std::pow(1100.01 / kRho0, kGamma);
  const double tol = d * d * p3max / 6 + 4 * kEps * pscale * 2 / (2 * d);
  for (int i = 0; i <= 200; ++i) {
    const double rho = 900 + i;
    const double dpdrho = (eos.pressure(rho + d) - eos.pressure(rho - d)) / (2 * d);
    const double c = eos.sound_speed(rho);
    EXPECT_NEAR(c * c, dpdrho, tol) << "rho = " << rho;
  }
}

// The pressure and sound speed for a whole gamma (products, no pow()) to a
// few rounding errors of their own size, against long double references
// (64-bit significands: expm1l(gamma log1pl(e)) keeps P's relative error at
// ~1e-19 even where q^gamma - 1 cancels). Bounds: P = B e S, e = (rho -
// rho0) / rho0 with the difference exact (Sterbenz) and one rounding in
// the division, S by Horner's rule over gamma - 1 steps of positive terms
// (<= 2 (gamma - 1) roundings relative to S, Higham 2002 sec. 5.1), and two
// products: 2 gamma + 2 eps for gamma = 7 is 16 eps; c: (gamma - 1) / 2
// products, a sqrt and c0's product, 5 eps for gamma 7 and 8.
TEST(PhysicsEos, WholeGammaWithoutPowIsAccurateToItsOwnSize) {
  FpTrapGuard guard;
  for (const double gamma : {7.0, 8.0, 1.0}) {
    const TaitEos eos = TaitEos::make(kRho0, gamma, kC0);
    ASSERT_EQ(eos.whole_gamma, static_cast<int>(gamma));
    for (int i = -300; i <= 300; ++i) {
      // Compressions from 1e-9 (near-cancellation) to 30 %.
      const double x = (i < 0 ? -1.0 : 1.0) * std::pow(10.0, -9.0 + 8.5 * std::abs(i) / 300.0);
      const double rho = kRho0 * (1 + x);
      const long double e = (static_cast<long double>(rho) - kRho0) / kRho0;
      const long double p_ref = static_cast<long double>(eos.b) * std::expm1l(gamma * std::log1pl(e));
      const double p = eos.pressure(rho);
      EXPECT_LE(std::abs(p - p_ref), (2 * gamma + 2) * kEps * std::abs(p_ref))
          << "gamma " << gamma << ", rho = " << rho;
      const long double c_ref = kC0 * std::pow(1 + e, static_cast<long double>((gamma - 1) / 2));
      EXPECT_LE(std::abs(eos.sound_speed(rho) - c_ref), 5 * kEps * c_ref) << "gamma " << gamma << ", rho = " << rho;
    }
  }
}

// A gamma that is not a whole number keeps pow().
TEST(PhysicsEos, FractionalGammaUsesPow) {
  FpTrapGuard guard;
  const TaitEos eos = TaitEos::make(kRho0, 7.5, kC0);
  EXPECT_EQ(eos.whole_gamma, 0);
  EXPECT_EQ(eos.pressure(1010), eos.b * (std::pow(1010 / kRho0, 7.5) - 1));
  EXPECT_EQ(eos.sound_speed(1010), kC0 * std::pow(1010 / kRho0, 6.5 / 2));
}

}  // namespace
