// Physics validation on cheap 2D cases: a tank at rest settles to the
// hydrostatic pressure, and a dry-bed dam break follows Ritter's solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <vector>

#include "solver/physics_setup.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

using testing_support::advance_to;
using testing_support::load_case;
using testing_support::source_path;

const std::string kTankCase = "cases/hydrostatic-tank.xml";

struct PressureProfile {
  double mean_error = 0, max_error = 0;  // relative to rho0 g H
  int bins = 0;
};

/// Compares binned (dz = 3 dp) mean pressure of the bulk fluid (more than
/// 2h from the side walls, the bed and the surface, where the kernel is
/// truncated) with rho0 g (H - z). sum/count accumulate per bin.
PressureProfile compare_with_hydrostatic(const std::map<long, std::pair<double, long>>& bins,
                                         double surface, double dz, double h) {
  PressureProfile r;
  const double scale = 1000 * 9.81 * surface;
  for (const auto& [b, acc] : bins) {
    const double z = static_cast<double>(b) * dz;
    if (z < 2 * h || z > surface - 2 * h) continue;
    const double err = std::abs(acc.first / static_cast<double>(acc.second) - 1000 * 9.81 * (surface - z)) / scale;
    r.mean_error += err;
    r.max_error = std::max(r.max_error, err);
    ++r.bins;
  }
  r.mean_error /= std::max(r.bins, 1);
  return r;
}

void accumulate(Simulation<2>& sim, double h, double width, double dz,
                std::map<long, std::pair<double, long>>& bins) {
  const ParticleArrays<2>& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;
    const double x = p.position[i][0];
    if (x < 2 * h || x > width - 2 * h) continue;
    auto& bin = bins[std::lround(p.position[i][1] / dz)];
    bin.first += sim.pressure(p.density[i]);
    bin.second += 1;
  }
}

// A tank of water H = 0.3 m deep (30 particles), started at uniform density
// rho0 (zero pressure: not in equilibrium), must settle to P = rho0 g (H - z).
// The start excites the vertical acoustic mode (period 4H/c0 = 0.036 s),
// which artificial viscosity alpha = 0.1 damps only over seconds, so the
// settled state is the time average over [0.5, 1.0] s (14 periods).
TEST(Hydrostatic, TankFromRestSettlesToRhoGDepth) {
  auto c = load_case(source_path(kTankCase));
  ASSERT_EQ(c.settings.dimension, 2);
  ParticleArrays<2> arrays = make_particle_arrays<2>(c.initial, c.settings);
  for (std::size_t i = 0; i < arrays.size(); ++i) {
    arrays.density[i] = c.settings.rho0;
    arrays.density_old[i] = c.settings.rho0;
  }
  Simulation<2> sim(c.settings, std::move(arrays), SolverCounters{}, "cpu");
  const double dp = c.settings.dp, h = c.settings.h, surface = 0.3 + dp / 2;
  advance_to(sim, 0.5);
  std::map<long, std::pair<double, long>> bins;
  while (sim.counters().time < 1.0) {
    sim.step();
    if (sim.counters().step % 10 == 0) accumulate(sim, h, 0.5, 3 * dp, bins);
  }
  const PressureProfile r = compare_with_hydrostatic(bins, surface, 3 * dp, h);
  ASSERT_GE(r.bins, 6);
  std::printf("measured: time-averaged bulk pressure error %.2f %% mean, %.2f %% worst bin\n",
              100 * r.mean_error, 100 * r.max_error);
  // Measured 0.4 % mean, 0.5 % worst bin. The bound, 1 % mean and 1.5 %
  // worst bin, is what remains after averaging: the weak compressibility
  // (density varies by rho0 g H / (c0^2 rho0) = 0.26 % over the depth, which
  // the binned comparison at fixed z sees as a surface shift) plus the bias
  // of DBC walls and truncated kernel sums at 30 particles over the depth
  // (DBC pressure is known to be accurate to a few per cent only near walls,
  // English et al. 2022; the bulk is better).
  EXPECT_LT(r.mean_error, 0.01);
  EXPECT_LT(r.max_error, 0.015);
  const ParticleArrays<2>& p = sim.particles();
  double vmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Fluid) vmax = std::max(vmax, norm(p.velocity[i]));
  EXPECT_LT(vmax, 0.05 * std::sqrt(9.81 * 0.3));  // at rest: below 5 % of sqrt(g H)
}

// Started hydrostatic (fluid and walls, see initial_density), the tank stays
// so. The instantaneous profile carries the acoustic oscillation that the
// start from rest launches (free-surface particles, truncated kernel): seen
// at 4.7 % of rho0 g H at t = 0.25 s and 0.2-0.7 % at 0.5 s; the bound is 5 %
// mean and 6 % worst bin at t = 0.5 s.
TEST(Hydrostatic, HydrostaticStartStaysAtRest) {
  auto c = load_case(source_path(kTankCase));
  Simulation<2> sim(c.settings, c.initial, "cpu");
  const double dp = c.settings.dp, h = c.settings.h, surface = 0.3 + dp / 2;
  advance_to(sim, 0.5);
  std::map<long, std::pair<double, long>> bins;
  accumulate(sim, h, 0.5, 3 * dp, bins);
  const PressureProfile r = compare_with_hydrostatic(bins, surface, 3 * dp, h);
  ASSERT_GE(r.bins, 6);
  std::printf("measured: bulk pressure error at t = 0.5 s %.2f %% mean, %.2f %% worst bin\n",
              100 * r.mean_error, 100 * r.max_error);
  EXPECT_LT(r.mean_error, 0.05);
  EXPECT_LT(r.max_error, 0.06);
}

/// Ritter (1892): dam at x0 = 0, depth h0 upstream, dry frictionless bed.
double ritter_depth(double x, double t, double h0, double g) {
  const double c0 = std::sqrt(g * h0);
  if (x <= -c0 * t) return h0;
  if (x >= 2 * c0 * t) return 0;
  const double s = c0 - x / (2 * t);
  return 4 / (9 * g) * s * s;
}

struct Profile {
  std::map<long, double> top;  // bin -> highest fluid particle (m)
  double front = 0;            // farthest x connected to the main body
};

Profile measure(const ParticleArrays<2>& p, double dp) {
  Profile prof;
  const double bin = 2 * dp;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;
    const long b = std::lround(std::floor(p.position[i][0] / bin));
    auto [it, fresh] = prof.top.emplace(b, p.position[i][1]);
    if (!fresh) it->second = std::max(it->second, p.position[i][1]);
  }
  // The front: walk downstream from the dam until a gap of two empty bins
  // (isolated droplets ahead of the wave are not the front).
  long last = 0;
  for (long b = 0; prof.top.count(b) || prof.top.count(b + 1) || prof.top.count(b + 2); ++b)
    if (prof.top.count(b)) last = b;
  prof.front = static_cast<double>(last + 1) * bin;
  return prof;
}

TEST(Ritter, DryBedFrontAndDepthProfile) {
  auto c = load_case(source_path("cases/ritter-channel.xml"));
  ASSERT_EQ(c.settings.dimension, 2);
  Simulation<2> sim(c.settings, c.initial, "cpu");
  const double g = 9.81, h0 = 0.3, c0 = std::sqrt(g * h0), dp = c.settings.dp;
  // Two times after the non-hydrostatic start (t sqrt(g/h0) = 2.3 and 3.1)
  // and before the negative wave, reflected at the back wall (t = 1/c0 =
  // 0.58 s), comes back to the dam.
  std::vector<double> times, fronts;
  for (double t : {0.40, 0.55}) {
    advance_to(sim, t);
    const double time = sim.counters().time;
    const Profile prof = measure(sim.particles(), dp);
    times.push_back(time);
    fronts.push_back(prof.front);
    // Nothing connected to the body outruns the frictionless front x = 2 c0 t.
    EXPECT_LE(prof.front, 2 * c0 * time + 2 * dp) << "t = " << time;
    // Depth profile across the rarefaction, where Ritter's depth is at least
    // 3 dp (three particles): the bed is at z = dp/2 (half a spacing above
    // the boundary row), the surface half a spacing above the top particle.
    double sum_err = 0;
    int n = 0;
    for (const auto& [b, top] : prof.top) {
      const double x = (static_cast<double>(b) + 0.5) * 2 * dp;
      const double exact = ritter_depth(x, time, h0, g);
      if (x < -c0 * time || x > 2 * c0 * time || exact < 3 * dp) continue;
      const double depth = top;  // (top + dp/2) - (dp/2)
      sum_err += std::abs(depth - exact);
      ++n;
    }
    ASSERT_GT(n, 40);
    std::printf("measured: t = %.3f s, front %.3f m (Ritter %.3f m), mean |depth error| %.4f m\n",
                time, prof.front, 2 * c0 * time, sum_err / n);
    // Shallow-water theory neglects vertical acceleration, which near the dam
    // still matters at t sqrt(g/h0) ~ 3, and the surface is resolved to about
    // dp = h0/30: mean |error| below 5 % of h0.
    EXPECT_LT(sum_err / n, 0.05 * h0) << "t = " << time;
  }
  // Front speed. The front starts late (the column first has to fall: a
  // lag of order sqrt(h0/g), Martin & Moyce 1952), so its position is behind
  // x = 2 c0 t, but its speed tends to Ritter's 2 c0. A particle model only
  // shows depths above ~dp, which Ritter's profile has up to
  // x = (2 c0 - 3 sqrt(g dp)) t (solve 4/(9g)(c0 - x/2t)^2 = dp): the SPH
  // front speed lies between these two speeds, up to the bin width (2 dp)
  // over the interval.
  const double speed = (fronts[1] - fronts[0]) / (times[1] - times[0]);
  const double slack = 2 * 2 * dp / (times[1] - times[0]);
  std::printf("measured: front speed %.3f m/s (Ritter %.3f, resolved %.3f)\n", speed, 2 * c0,
              2 * c0 - 3 * std::sqrt(g * dp));
  EXPECT_LE(speed, 2 * c0 + slack);
  EXPECT_GE(speed, 2 * c0 - 3 * std::sqrt(g * dp) - slack);
}

}  // namespace
}  // namespace damsph
