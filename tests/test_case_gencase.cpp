// The GenCase oracle: the DualSPHysics dam break (tests/data/case/dambreak3d.xml)
// must give GenCase's particle totals at three resolutions, and its constants
// and parameters must resolve as DualSPHysics resolves them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"

namespace damsph {
namespace {

const std::string dambreak = std::string(DAMSPH_SOURCE_DIR) + "/tests/data/case/dambreak3d.xml";

std::size_t count_at(double dp) { return build_particles(read_case(dambreak, dp)).size(); }

TEST(CaseGenCase, DamBreakTotalsMatchGenCase) {
  EXPECT_EQ(count_at(0.013), 54178u);
  EXPECT_EQ(count_at(0.0085), 171496u);
  EXPECT_EQ(count_at(0.0062), 415345u);
}

// SPHERIC Test 2 (cases/spheric-dambreak-3d.xml, no setdrawmode) at dp 0.03
// with pointmin -0.1: GenCase v5.0 fills the water column with 23,760
// particles (issue 26), a rule measured on other boxes (solid_box.hpp): the
// column's nearest-node box is x 70..111, y 3..37, z 3..22; its inner nodes
// 71..110 x 4..36 x 4..21 are 23,760, the walls taking the face columns.
TEST(CaseGenCase, SphericWaterColumnMatchesGenCase) {
  std::ifstream in(std::string(DAMSPH_SOURCE_DIR) + "/cases/spheric-dambreak-3d.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string from = "<pointmin x=\"-0.05\" y=\"-0.05\" z=\"-0.05\" />";
  const std::size_t at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), "<pointmin x=\"-0.1\" y=\"-0.1\" z=\"-0.1\" />");
  const InitialParticles particles = build_particles(read_case_text(xml, "spheric-dambreak-3d.xml", 0.03));
  EXPECT_EQ(std::count(particles.kind.begin(), particles.kind.end(), ParticleKind::Fluid), 23760);
}

TEST(CaseGenCase, DamBreakMksAndOrder) {
  const CaseSpec spec = read_case(dambreak);
  const InitialParticles particles = build_particles(spec);
  ASSERT_EQ(particles.size(), 171496u);
  // Fluid mk 0 -> 1; mkbound 0, 1, 10 -> 11, 12, 21 (fluidcount 10).
  std::size_t fluid = 0, tank = 0, building = 0, left_wall = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    switch (particles.mk[i]) {
      case 1: ++fluid; EXPECT_EQ(particles.kind[i], ParticleKind::Fluid); break;
      case 11: ++tank; EXPECT_EQ(particles.kind[i], ParticleKind::FixedBound); break;
      case 12: ++building; break;
      case 21: ++left_wall; break;
      default: ADD_FAILURE() << "unexpected mk " << particles.mk[i];
    }
  }
  EXPECT_EQ(fluid + tank + building + left_wall, particles.size());
  // The building's left face (mk 21) overwrote mk 12 there: x = 0.9 lies on
  // node round(0.95 / 0.0085) = 112 -> x = -0.05 + 112 * 0.0085 = 0.902.
  EXPECT_GT(left_wall, 0u);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.mk[i] == 21) {
      EXPECT_NEAR(particles.position[i][0], 0.902, 1e-12);
    }
  }
  // Boundaries first, then fluid.
  const auto first_fluid = std::find(particles.mk.begin(), particles.mk.end(), 1) - particles.mk.begin();
  EXPECT_EQ(static_cast<std::size_t>(first_fluid), particles.size() - fluid);
}

TEST(CaseGenCase, DamBreakConstantsAndParameters) {
  CaseSpec spec = read_case(dambreak);
  const InitialParticles particles = build_particles(spec);
  const SolverSettings s = resolve_settings(spec, particles);
  EXPECT_EQ(s.dimension, 3);
  // Fluid drawn on z nodes round(0.05/0.0085) = 6 to round(0.35/0.0085) = 41;
  // the tank's bottom then took node 6, so the fluid spans nodes 7..41: hswl = 34 dp.
  const double dp = 0.0085, hswl = 34 * dp;
  EXPECT_NEAR(s.hswl, hswl, 1e-12);
  EXPECT_NEAR(s.h, std::sqrt(3 * dp * dp), 1e-15);                 // coefh 1
  EXPECT_NEAR(s.speed_of_sound, 20 * std::sqrt(9.81 * hswl), 1e-12);  // coefsound 20
  EXPECT_NEAR(s.dt_ini, s.h / s.speed_of_sound, 1e-15);
  EXPECT_NEAR(s.dt_min, 0.05 * s.h / s.speed_of_sound, 1e-15);
  EXPECT_EQ(s.step_algorithm, StepAlgorithm::Verlet);
  EXPECT_EQ(s.verlet_steps, 40);
  EXPECT_EQ(s.kernel, 1);
  EXPECT_EQ(s.viscosity, 1);
  EXPECT_DOUBLE_EQ(s.visco, 0.1);
  EXPECT_EQ(s.density_diffusion, 0);  // DeltaSPH 0
  EXPECT_DOUBLE_EQ(s.time_max, 1.5);
  EXPECT_DOUBLE_EQ(s.time_out, 0.01);
  EXPECT_DOUBLE_EQ(s.rho_out_min, 700);
  EXPECT_DOUBLE_EQ(s.rho_out_max, 1300);
  EXPECT_DOUBLE_EQ(s.cfl, 0.2);
  // Domain: the particles' box, with z+ grown by IncZ = 1 (100 %) of its height.
  EXPECT_NEAR(s.domain_min[0], -0.05 + 6 * dp, 1e-12);
  EXPECT_NEAR(s.domain_min[2], -0.05 + 6 * dp, 1e-12);
  const double top = -0.05 + 59 * dp;  // building top: round(0.5 / 0.0085) = 59
  EXPECT_NEAR(s.domain_max[2], top + (top - s.domain_min[2]), 1e-12);
  // Not used: PosDouble, RigidAlgorithm, FtPause, DtAllParticles (#Shifting, #DtIni are disabled).
  std::vector<std::string> unused;
  for (const Parameter& p : unused_parameters(spec)) unused.push_back(p.key);
  EXPECT_EQ(unused, (std::vector<std::string>{"PosDouble", "RigidAlgorithm", "FtPause", "DtAllParticles"}));
  int not_used_warnings = 0;
  for (const CaseWarning& w : spec.warnings) {
    if (w.message.find("is not used by damsph") != std::string::npos) ++not_used_warnings;
  }
  EXPECT_EQ(not_used_warnings, 4);
}

}  // namespace
}  // namespace damsph
