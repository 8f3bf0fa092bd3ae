// Exclusions on the CPU backend: after an integration, the fluid particles
// that moved more than the limit in the step (TooFast), left the domain or
// whose density left its range are flagged, in ascending index with their
// reason; boundary particles never are. Verlet keeps no r^n (the step's
// displacement is measured in the step itself), symplectic keeps one.
// Isolated particles (no neighbours within 2h) move by exactly
// v dt + a dt^2 / 2 with a = g, so which of them pass the limit is known.
#include <gtest/gtest.h>

#include <vector>

#include "backends/cpu/cpu_backend.hpp"
#include "solver/physics_setup.hpp"

namespace damsph {
namespace {

struct Expected {
  std::vector<std::uint32_t> index;
  std::vector<ExclusionReason> reason;
};

ParticleArrays<2> isolated_particles() {
  // x (m), speed along x (m/s), density, kind: 1 m apart, far beyond 2h.
  struct Row { Real x, u, rho; ParticleKind kind; };
  const std::vector<Row> rows = {
      {0.5, 0.0, 1000, ParticleKind::Fluid},      // moves g dt^2/2: kept
      {1.5, 0.39, 1000, ParticleKind::Fluid},     // 0.0039 m: kept
      {2.5, 0.41, 1000, ParticleKind::Fluid},     // 0.0041 m: too fast
      {3.5, 0.0, 1300, ParticleKind::Fluid},      // density above the range
      {4.5, 2.0, 1000, ParticleKind::FixedBound}, // boundaries are not excluded
      {5.5, -9.0, 1000, ParticleKind::Fluid},     // too fast, backwards
      {6.5, 60.0, 1000, ParticleKind::Fluid},     // 0.6 m: leaves the domain (x > 7)
  };
  ParticleArrays<2> p;
  p.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    p.position[k] = Vec<2>{{rows[k].x, 0.5}};
    p.velocity[k] = Vec<2>{{rows[k].u, 0.0}};
    p.velocity_old[k] = p.velocity[k];
    p.density[k] = p.density_old[k] = rows[k].rho;
    p.kind[k] = rows[k].kind;
    p.id[k] = static_cast<std::uint32_t>(k);
  }
  return p;
}

void check(StepAlgorithm algorithm) {
  SolverSettings s;
  s.dimension = 2;
  s.dp = 0.005;
  s.h = 0.01;
  s.speed_of_sound = 20;
  const PhysicsParams<2> params = make_physics_params<2>(s);
  const Real dt = 0.01;
  ExclusionLimits<2> limits;
  limits.domain.lo = Vec<2>{{0, 0}};
  limits.domain.hi = Vec<2>{{7, 1}};
  limits.density_min = 700;
  limits.density_max = 1200;
  limits.max_displacement = 0.004;
  CpuBackend<2> backend(isolated_particles());
  const auto shape = make_grid_shape<2>(limits.domain.lo, limits.domain.hi, 2 * params.h, 1);
  backend.sort(shape);
  backend.compute_rates(params);
  if (algorithm == StepAlgorithm::Verlet) {
    backend.verlet_step(dt, true, 1000, false);
  } else {
    backend.symplectic_predictor(dt, 1000);
    backend.sort(shape);
    backend.compute_rates(params);
    backend.symplectic_corrector(dt, 1000, false);
  }
  std::vector<std::uint32_t> index;
  std::vector<ExclusionReason> reason;
  backend.flag_exclusions(limits, index, reason);
  // The sort keeps this order (x-fastest cells, one particle per cell).
  const ParticleArrays<2>& p = backend.host_particles();
  for (std::size_t k = 0; k < p.size(); ++k) ASSERT_EQ(p.id[k], k);
  EXPECT_EQ(index, (std::vector<std::uint32_t>{2, 3, 5, 6}));
  EXPECT_EQ(reason, (std::vector<ExclusionReason>{ExclusionReason::TooFast,
                                                  ExclusionReason::DensityOutOfRange,
                                                  ExclusionReason::TooFast,
                                                  ExclusionReason::OutOfDomain}));
}

TEST(Exclusions, VerletFlagsTheStepsDisplacementWithoutKeepingRn) { check(StepAlgorithm::Verlet); }
TEST(Exclusions, SymplecticFlagsTheStepsDisplacement) { check(StepAlgorithm::Symplectic); }

}  // namespace
}  // namespace damsph
