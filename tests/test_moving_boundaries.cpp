// Boundaries with prescribed motion inside a running simulation: the lab gate
// lifts (mvrect), the Fraccarollo-Toro gate rotates (mvrot); particle positions
// and velocities follow the analytic laws at every step, with no drift.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include "app/run_state.hpp"
#include "cli_support.hpp"
#include "io/checkpoint.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

// A 2D tank with a gate (mkbound 1) as a vertical line at x = 0.2, closing
// the water in; the gate either lifts or rotates about its bottom end.
std::string gate_case(const std::string& motion) {
  return R"(<?xml version="1.0"?>
<case><casedef>
  <constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/>
    <gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/>
    <speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
  <geometry><definition dp="0.01"><pointmin x="-0.05" y="0" z="-0.05"/><pointmax x="1" y="0" z="0.6"/></definition>
    <commands><mainlist>
      <setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.19" y="0" z="0.15"/></drawbox>
      <setmkbound mk="0"/><drawbox><boxfill>bottom | left</boxfill><point x="0" y="0" z="0"/><size x="0.9" y="0" z="0.3"/></drawbox>
      <setmkbound mk="1"/><drawbox><boxfill>solid</boxfill><point x="0.2" y="0" z="0.01"/><size x="0" y="0" z="0.2"/></drawbox>
    </mainlist></commands></geometry>
  <motion><objreal ref="1">)" + motion + R"(</objreal></motion>
</casedef>
<execution><parameters><parameter key="TimeMax" value="0.2"/><parameter key="TimeOut" value="0.05"/></parameters>
  <simulationdomain><posmin x="default" y="default" z="default"/><posmax x="default" y="default" z="default + 200%"/></simulationdomain>
</execution></case>)";
}

/// Reference (t = 0) positions of the gate particles by id.
std::map<std::uint32_t, Vec<2>> gate_positions(Simulation<2>& sim, std::uint16_t mk) {
  std::map<std::uint32_t, Vec<2>> out;
  const ParticleArrays<2>& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mk[i] == mk) out[p.id[i]] = p.position[i];
  return out;
}

TEST(MovingBoundaries, GateLiftsAtTheLawsSpeedThenStops) {
  // Waits 0.02 s, lifts at 2 m/s for 0.05 s, then stops (no next segment).
  auto c = testing_support::load_case_text(gate_case(R"(<begin mov="1" start="0"/>
      <wait id="1" duration="0.02" next="2"/>
      <mvrect id="2" duration="0.05"><vel x="0" y="0" z="2"/></mvrect>)"));
  ASSERT_EQ(c.settings.motions.size(), 1u);
  Simulation<2> sim(c.settings, c.initial, "cpu");
  const std::uint16_t mk = c.settings.motions[0].mk;
  const auto start = gate_positions(sim, mk);
  ASSERT_EQ(start.size(), 21u);  // nodes z = 0.01 .. 0.21
  int checked = 0;
  while (sim.counters().time < 0.12) {
    sim.step();
    const double t = sim.counters().time;
    const double lift = 2.0 * std::clamp(t - 0.02, 0.0, 0.05);
    const double speed = (t > 0.02 && t < 0.07) ? 2.0 : 0.0;
    const ParticleArrays<2>& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.mk[i] != mk) continue;
      const Vec<2>& x0 = start.at(p.id[i]);
      // Exact law evaluated in doubles: round-off only.
      ASSERT_NEAR(p.position[i][0], x0[0], 1e-15);
      ASSERT_NEAR(p.position[i][1], x0[1] + lift, 1e-12) << "t = " << t;
      ASSERT_NEAR(p.velocity[i][1], speed, 1e-12) << "t = " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(MovingBoundaries, GateRotatesAboutItsAxis) {
  // 90 degrees in 0.1 s about the y axis through the gate's foot (0.2, 0, 0):
  // the right-hand rule about +y turns +z towards +x, i.e. downstream.
  auto c = testing_support::load_case_text(gate_case(R"(<begin mov="1" start="0"/>
      <mvrot id="1" duration="0.1" anglesunits="degrees"><vel ang="900"/>
        <axisp1 x="0.2" y="0" z="0"/><axisp2 x="0.2" y="1" z="0"/></mvrot>)"));
  Simulation<2> sim(c.settings, c.initial, "cpu");
  const std::uint16_t mk = c.settings.motions[0].mk;
  const auto start = gate_positions(sim, mk);
  const double w = 900 * M_PI / 180;
  while (sim.counters().time < 0.15) {
    sim.step();
    const double t = sim.counters().time;
    const double angle = w * std::min(t, 0.1);
    const ParticleArrays<2>& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.mk[i] != mk) continue;
      const Vec<2>& x0 = start.at(p.id[i]);
      const double r = x0[1];  // height above the axis
      ASSERT_NEAR(p.position[i][0], 0.2 + r * std::sin(angle), 1e-12) << "t = " << t;
      ASSERT_NEAR(p.position[i][1], r * std::cos(angle), 1e-12) << "t = " << t;
      const double speed = t < 0.1 ? w * r : 0.0;
      ASSERT_NEAR(norm(p.velocity[i]), speed, 1e-9) << "t = " << t;
    }
  }
  // After the motion the gate lies flat, downstream of its foot.
  const ParticleArrays<2>& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mk[i] == mk) {
      EXPECT_NEAR(p.position[i][1], 0.0, 1e-12);
      EXPECT_GT(p.position[i][0], 0.2);
    }
}


// The reference positions of the moving particles are kept by id (not per
// particle): sorts leave them alone, and a checkpoint stores them per
// particle and restores them by id. A rotating gate (whose positions come
// from the references at every step) stopped at step 150, saved and
// restored, then run on, equals the uninterrupted run bit for bit.
TEST(MovingBoundaries, GateResumedFromACheckpointFollowsTheSameMotion) {
  auto c = testing_support::load_case_text(gate_case(R"(<begin mov="1" start="0"/>
      <mvrot id="1" duration="0.1" anglesunits="degrees"><vel ang="900"/>
        <axisp1 x="0.2" y="0" z="0"/><axisp2 x="0.2" y="1" z="0"/></mvrot>)"));
  Simulation<2> straight(c.settings, c.initial, "cpu");
  Simulation<2> first(c.settings, c.initial, "cpu");
  for (int k = 0; k < 150; ++k) first.step();
  const std::string path = testing_support::fresh_directory("gate-restart") + "/checkpoint.h5";
  write_checkpoint(path, make_checkpoint(first, {}));
  ParticleArrays<2> restored;
  SolverCounters counters;
  restore_checkpoint<2>(read_checkpoint(path), restored, counters);
  ASSERT_EQ(restored.moving.size(), first.particles().moving.size());
  EXPECT_EQ(restored.moving.id, first.particles().moving.id);
  EXPECT_TRUE(restored.moving.position == first.particles().moving.position);
  Simulation<2> second(c.settings, std::move(restored), counters, "cpu");
  for (int k = 0; k < 300; ++k) straight.step();
  for (int k = 0; k < 150; ++k) second.step();
  ASSERT_EQ(straight.counters().time, second.counters().time);
  const ParticleArrays<2>& a = straight.particles();
  const ParticleArrays<2>& b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  std::map<std::uint32_t, std::size_t> where;
  for (std::size_t i = 0; i < b.size(); ++i) where[b.id[i]] = i;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = where.at(a.id[i]);
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(a.position[i][k], b.position[j][k]) << "id " << a.id[i];
      ASSERT_EQ(a.velocity[i][k], b.velocity[j][k]) << "id " << a.id[i];
    }
    ASSERT_EQ(a.density[i], b.density[j]) << "id " << a.id[i];
  }
}

TEST(MovingReferences, LooksUpByIdWhateverTheOrderGiven) {
  const MovingReferences m = MovingReferences::from({{7, {7, 0, 0}}, {2, {2, 0, 0}}, {40, {40, 1, 2}}});
  EXPECT_EQ(m.id, (std::vector<std::uint32_t>{2, 7, 40}));
  EXPECT_EQ(m.of(40), (Point3{40, 1, 2}));
  EXPECT_EQ(m.of(2), (Point3{2, 0, 0}));
  EXPECT_EQ(m.slot(7), 1u);
  EXPECT_THROW(m.slot(3), std::logic_error);
  EXPECT_THROW(m.slot(41), std::logic_error);
}

}  // namespace
}  // namespace damsph
