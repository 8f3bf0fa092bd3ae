// The water-height metric of `damsph validate` (post/water_height.hpp) on
// synthetic series with a known RMS.
#include <gtest/gtest.h>

#include <cmath>

#include "post/water_height.hpp"

namespace damsph {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// mean + amplitude sin(omega (t - shift)) every dt from t0 to t1.
HeightSeries sine(double mean, double amplitude, double omega, double shift, double t0, double t1, double dt) {
  HeightSeries s;
  for (int k = 0; t0 + k * dt <= t1 + 1e-12; ++k) {
    const double t = t0 + k * dt;
    s.time.push_back(t);
    s.height.push_back(mean + amplitude * std::sin(omega * (t - shift)));
  }
  return s;
}

// A sine against the same sine delayed by tau: the difference is
// -2 A sin(omega tau / 2) cos(omega t - omega tau / 2), whose RMS over whole
// periods (equally spaced samples) is sqrt(2) A |sin(omega tau / 2)|.
TEST(WaterHeight, ShiftedSineGivesTheAnalyticRms) {
  const double a = 0.1, omega = kPi, tau = 0.1, depth = 0.55;  // period 2 s
  const HeightSeries data = sine(0.2, a, omega, 0, 0, 4, 0.01);  // 2 periods and the t = 4 sample
  const HeightSeries sim = sine(0.2, a, omega, tau, 0, 5, 1e-4);  // finely sampled: interpolation error ~1e-9 m
  const HeightError e = water_height_error(sim, data, 0, 3.995, depth);  // 400 samples, whole periods
  EXPECT_EQ(e.count, 400);
  const double exact = std::sqrt(2.0) * a * std::abs(std::sin(omega * tau / 2)) / depth;
  EXPECT_NEAR(e.rms(), exact, 1e-6 * exact);
  EXPECT_NEAR(e.rms(), 0.040224, 1e-6);
}

TEST(WaterHeight, OnlyTheWindowCounts) {
  HeightSeries data = sine(0.2, 0.1, kPi, 0, 0, 4, 0.01);
  HeightSeries sim = data;
  for (std::size_t k = 0; k < sim.time.size(); ++k)
    if (sim.time[k] > 2.0) sim.height[k] += 0.5;  // wrong only after the window
  EXPECT_EQ(water_height_error(sim, data, 0, 2, 0.55).rms(), 0);
  EXPECT_EQ(water_height_error(sim, data, 0, 2, 0.55).count, 201);
  // A constant offset of 0.055 m everywhere is 0.1 of the depth.
  for (double& h : sim.height) h = 0.055;
  for (double& h : data.height) h = 0;
  EXPECT_NEAR(water_height_error(sim, data, 0, 4, 0.55).rms(), 0.1, 1e-12);
}

TEST(WaterHeight, GaugesPoolTheirSamples) {
  const HeightSeries zero = sine(0, 0, 1, 0, 0, 1, 0.01);
  HeightSeries one = zero, two = zero;
  for (double& h : one.height) h = 0.055;  // error 0.1 on every sample
  for (double& h : two.height) h = 0.11;   // error 0.2
  HeightError e = water_height_error(one, zero, 0, 1, 0.55);
  e += water_height_error(two, zero, 0, 1, 0.55);
  EXPECT_EQ(e.count, 202);
  EXPECT_NEAR(e.rms(), std::sqrt((0.01 + 0.04) / 2), 1e-12);
}

TEST(WaterHeight, InterpolatesAndHoldsItsEnds) {
  HeightSeries s;
  s.time = {1, 2};
  s.height = {0.1, 0.3};
  EXPECT_DOUBLE_EQ(s.at(0.5), 0.1);
  EXPECT_DOUBLE_EQ(s.at(1.5), 0.2);
  EXPECT_DOUBLE_EQ(s.at(3), 0.3);
  EXPECT_EQ(HeightSeries{}.at(1), 0);
  EXPECT_EQ(HeightError{}.rms(), 0);
}

}  // namespace
}  // namespace damsph
