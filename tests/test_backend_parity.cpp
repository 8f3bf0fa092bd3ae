// Backend parity (DESIGN.md §5): the same cases on the CPU backend (the
// oracle, one thread) and on each backend, stamped once per backend by
// INSTANTIATE_TEST_SUITE_P, compared particle by particle (by id) after a
// few hundred steps.
//
// - cpu (two threads): must be identical bit for bit (the CPU backend is
//   deterministic for any thread count: gather form, fixed neighbour order,
//   min/max reductions only).
// - cuda: the same arithmetic in the same order (the same pair precision on
//   both, the cases' default mixed one, and double for the 2D case once:
//   double state and differences, float (or double) pair terms,
//   whose +, *, / and sqrt are IEEE-rounded on both; nvcc --fmad=false so no
//   a*b+c is contracted; neighbours in the CPU's cell order, sums in double
//   in list order), except the libm: CUDA's pow() is within 2 ulp (CUDA C
//   Programming Guide, "Mathematical functions", double precision) where
//   glibc's is correctly rounded in nearly all cases, so the EOS (pressure,
//   sound speed) differs by a few ulp at every evaluation. The tolerance is
//   measured, not guessed: the CPU is run again (a) with c0 raised by 2 ulp,
//   which perturbs B = c0^2 rho0 / gamma and c by 2-4 ulp at every
//   evaluation, the same kind and size of perturbation, but of one sign, and
//   (b) with every initial density moved by a pseudo-random -2 .. +2 ulp, a
//   perturbation of random sign from particle to particle, as the GPU's
//   (the perturbed runs have float pair terms too, so their spread includes
//   float roundings flipped by the perturbation, as the GPU's will). The
//   GPU may differ from the CPU by at most 10 times the larger of what (a)
//   and (b) did to each field (the 10 covers the GPU's being up to ~3 ulp at
//   every evaluation, of random sign), plus a floor of 64 ulp of the field's
//   scale for fields the perturbations left nearly bit-identical.
//   A real defect (a neighbour missed, a term dropped, a wrong sort) moves
//   particles by orders of magnitude more within a few steps.
//   Without a GPU (or without CUDA compiled in) the cuda stamp is SKIPPED.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "backends/cpu/cpu_backend.hpp"
#include "backends/cuda/cuda_backend.hpp"
#include "cli_support.hpp"
#include "solver/physics_setup.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

using testing_support::LoadedCase;

/// One particle's state, in the solver's coordinates.
template <int D>
struct ParticleState {
  Vec<D> position, velocity;
  Real density;
};

template <int D>
struct RunResult {
  double time = 0;
  std::map<std::uint32_t, ParticleState<D>> by_id;
};

/// `steps` steps of the case on `backend` with `threads` OpenMP threads;
/// with `jitter`, every initial density is moved by -2 .. +2 ulp (a fixed
/// pseudo-random pattern).
template <int D>
RunResult<D> run_case(const LoadedCase& c, const SolverSettings& settings, const std::string& backend,
                      int steps, int threads, bool jitter = false) {
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  // The CPU runs its gather loop (CpuForceLoop::Fast): the CUDA backend's
  // order of the pairs and of the sums (the default pair-once loop sums in
  // another order, rates_pair_once.hpp).
  const CpuForceLoop previous_loop = default_cpu_force_loop();
  set_default_cpu_force_loop(CpuForceLoop::Fast);
  ParticleArrays<D> arrays = make_particle_arrays<D>(c.initial, settings);
  if (jitter) {
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < arrays.size(); ++i) {
      state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
      const int ulps = static_cast<int>(state >> 29) % 5 - 2;
      Real& rho = arrays.density[i];
      for (int k = 0; k < (ulps < 0 ? -ulps : ulps); ++k)
        rho = std::nextafter(rho, ulps < 0 ? Real(0) : std::numeric_limits<Real>::infinity());
      arrays.density_old[i] = rho;
    }
  }
  Simulation<D> sim(settings, std::move(arrays), SolverCounters{}, backend);
  set_default_cpu_force_loop(previous_loop);
  for (int k = 0; k < steps; ++k) sim.step();
  omp_set_num_threads(previous);
  RunResult<D> r;
  r.time = sim.counters().time;
  const ParticleArrays<D>& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    r.by_id[p.id[i]] = ParticleState<D>{p.position[i], p.velocity[i], p.density[i]};
  return r;
}

/// Largest differences between two runs, per field.
struct Divergence {
  double time = 0, position = 0, velocity = 0, density = 0;
};

template <int D>
Divergence divergence(const RunResult<D>& a, const RunResult<D>& b) {
  Divergence d;
  d.time = std::fabs(a.time - b.time);
  for (const auto& [id, x] : a.by_id) {
    const ParticleState<D>& y = b.by_id.at(id);
    for (int k = 0; k < D; ++k) {
      d.position = std::max(d.position, std::fabs(x.position[k] - y.position[k]));
      d.velocity = std::max(d.velocity, std::fabs(x.velocity[k] - y.velocity[k]));
    }
    d.density = std::max(d.density, std::fabs(x.density - y.density));
  }
  return d;
}

template <int D>
void check_parity(const std::string& backend, const LoadedCase& c, int steps) {
  if (backend == "cuda") {
    const std::string why = cuda_unavailable_reason();
    if (!why.empty()) GTEST_SKIP() << "no CUDA backend here: " << why;
  }
  const RunResult<D> oracle = run_case<D>(c, c.settings, "cpu", steps, 1);
  const RunResult<D> tested = run_case<D>(c, c.settings, backend, steps, 2);
  ASSERT_EQ(tested.by_id.size(), oracle.by_id.size()) << "a different set of particles was excluded";
  for (const auto& entry : oracle.by_id) ASSERT_TRUE(tested.by_id.count(entry.first)) << "id " << entry.first;
  const Divergence got = divergence(oracle, tested);

  // The calibration: what the two ulp-sized perturbations (see the top of
  // the file) do to the CPU's own run. The case must not amplify ulps to visible sizes in this many steps, or the
  // comparison would say nothing: keep it far below dp. (Checked by the cpu
  // stamp too, so a machine without a GPU tests the calibration.)
  SolverSettings perturbed = c.settings;
  const double inf = std::numeric_limits<double>::infinity();
  perturbed.speed_of_sound = std::nextafter(std::nextafter(perturbed.speed_of_sound, inf), inf);
  const Divergence systematic = divergence(oracle, run_case<D>(c, perturbed, "cpu", steps, 1));
  const Divergence jittered = divergence(oracle, run_case<D>(c, c.settings, "cpu", steps, 1, true));
  const Divergence scale{std::max(systematic.time, jittered.time),
                         std::max(systematic.position, jittered.position),
                         std::max(systematic.velocity, jittered.velocity),
                         std::max(systematic.density, jittered.density)};
  ASSERT_LT(scale.position, 1e-6 * c.settings.dp) << "the case is too chaotic for a parity test";
  ASSERT_GT(scale.position, 0.0) << "the perturbation must be felt, or it calibrates nothing";

  if (backend == "cpu") {
    // Same code, another thread count: bit for bit.
    EXPECT_EQ(got.time, 0.0);
    EXPECT_EQ(got.position, 0.0);
    EXPECT_EQ(got.velocity, 0.0);
    EXPECT_EQ(got.density, 0.0);
    std::printf("[parity cpu] %d steps: c0 + 2 ulp moves particles by %.3g m, %.3g m/s, %.3g kg/m3; "
                "+-2 ulp of initial density by %.3g m, %.3g m/s, %.3g kg/m3\n",
                steps, systematic.position, systematic.velocity, systematic.density, jittered.position,
                jittered.velocity, jittered.density);
    return;
  }

  const double ulp = std::numeric_limits<double>::epsilon();
  double extent = 0;  // the largest coordinate, m: the scale of a position's ulp
  for (const auto& entry : oracle.by_id)
    for (int k = 0; k < D; ++k) extent = std::max(extent, std::fabs(entry.second.position[k]));
  const double speed = std::sqrt(9.81 * 2 * c.settings.hswl);  // dam-break front speed scale
  const double floor_position = 64 * ulp * extent;
  const double floor_velocity = 64 * ulp * speed;
  const double floor_density = 64 * ulp * c.settings.rho0;
  const double floor_time = 64 * ulp * oracle.time;
  EXPECT_LE(got.position, 10 * scale.position + floor_position) << "calibration: " << scale.position;
  EXPECT_LE(got.velocity, 10 * scale.velocity + floor_velocity) << "calibration: " << scale.velocity;
  EXPECT_LE(got.density, 10 * scale.density + floor_density) << "calibration: " << scale.density;
  EXPECT_LE(got.time, 10 * scale.time + floor_time) << "calibration: " << scale.time;
  std::printf("[parity %s] %d steps: max |dx| %.3g m, |dv| %.3g m/s, |drho| %.3g kg/m3, |dt| %.3g s "
              "(calibration on the CPU: %.3g, %.3g, %.3g, %.3g)\n",
              backend.c_str(), steps, got.position, got.velocity, got.density, got.time, scale.position,
              scale.velocity, scale.density, scale.time);
}

/// A 3D dam break in the settings of the GPU benchmark (Verlet, Wendland,
/// h = 2 dp, artificial viscosity 0.02, Molteni-Colagrossi 0.1, DBC) with a
/// gate that lifts at 1 m/s after 5 ms: the sort, the pair loops of fluid
/// and boundary particles, the Verlet and Euler steps and the motion.
std::string gated_dam_break_3d() {
  return R"(<?xml version="1.0"?>
<case><casedef>
  <constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/>
    <gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/>
    <speedsound value="0" auto="true"/><hdp value="2.0"/><cflnumber value="0.2"/></constantsdef>
  <geometry><definition dp="0.02"><pointmin x="-0.05" y="-0.05" z="-0.05"/><pointmax x="1" y="0.5" z="0.6"/></definition>
    <commands><mainlist><setdrawmode mode="full"/>
      <setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0.02" y="0.02" z="0.02"/><size x="0.16" y="0.2" z="0.2"/></drawbox>
      <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right | front | back</boxfill><point x="0" y="0" z="0"/><size x="0.6" y="0.24" z="0.3"/></drawbox>
      <setmkbound mk="1"/><drawbox><boxfill>left</boxfill><point x="0.2" y="0.02" z="0.02"/><size x="0" y="0.2" z="0.26"/></drawbox>
    </mainlist></commands></geometry>
  <motion><objreal ref="1"><begin mov="1" start="0"/>
    <wait id="1" duration="0.005" next="2"/><mvrect id="2" duration="1"><vel x="0" y="0" z="1"/></mvrect></objreal></motion>
</casedef>
<execution><parameters>
  <parameter key="StepAlgorithm" value="1"/><parameter key="VerletSteps" value="40"/><parameter key="Kernel" value="2"/>
  <parameter key="ViscoTreatment" value="1"/><parameter key="Visco" value="0.02"/><parameter key="ViscoBoundFactor" value="1"/>
  <parameter key="DensityDT" value="1"/><parameter key="DensityDTValue" value="0.1"/>
  <parameter key="TimeMax" value="1"/><parameter key="TimeOut" value="0.1"/></parameters>
  <simulationdomain><posmin x="default" y="default" z="default"/><posmax x="default" y="default" z="default + 100%"/></simulationdomain>
</execution></case>)";
}

/// gated_dam_break_3d() cut at the symmetry plane y = 0 (no front wall;
/// the lattice puts the nearest particles at y = dp/2), Symmetry on.
LoadedCase gated_half_dam_break_3d() {
  std::string xml = gated_dam_break_3d();
  const std::string walls = "bottom | left | right | front | back";
  const std::size_t at = xml.find(walls);
  if (at == std::string::npos) throw std::logic_error("gated_dam_break_3d() has no front wall to cut");
  xml.replace(at, walls.size(), "bottom | left | right | back");
  LoadedCase c = testing_support::load_case_text(xml);
  c.settings.symmetry = true;
  return c;
}

/// The same half with mDBC walls (slip mode 1, the default): the tank's
/// normals for the water's region up to the gate (x = 0.2), whose face is
/// its wall.
LoadedCase gated_half_mdbc() {
  LoadedCase c = gated_half_dam_break_3d();
  const double dp = c.settings.dp;
  testing_support::set_box_tank_normals(c.initial, Point3{dp / 2, -1, dp / 2},
                                        Point3{0.2 - dp / 2, 0.24 - dp / 2, 1});
  c.settings.boundary = 2;
  return c;
}

class BackendParity : public ::testing::TestWithParam<std::string> {};

// The shipped 2D dam break: symplectic, Wendland, Fourtakas diffusion.
TEST_P(BackendParity, DamBreak2DSymplectic) {
  check_parity<2>(GetParam(), testing_support::load_case(testing_support::source_path("cases/dambreak-2d.xml")),
                  300);
}

// The same with double pair terms (--precision double): on the GPU, the
// derived fields in double, the other layout of its memory (derived_layout.hpp).
TEST_P(BackendParity, DamBreak2DSymplecticDoublePairs) {
  LoadedCase c = testing_support::load_case(testing_support::source_path("cases/dambreak-2d.xml"));
  ASSERT_EQ(c.settings.pair_precision, 2);  // the case's default: mixed
  c.settings.pair_precision = 1;
  check_parity<2>(GetParam(), c, 300);
}

TEST_P(BackendParity, DamBreak3DVerletWithLiftingGate) {
  const LoadedCase c = testing_support::load_case_text(gated_dam_break_3d());
  ASSERT_EQ(c.settings.motions.size(), 1u);
  check_parity<3>(GetParam(), c, 200);
}

std::string backend_name(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

// The same case cut at the symmetry plane y = 0 (no front wall; the
// lattice puts the nearest particles at y = dp/2): the mirror pass.
TEST_P(BackendParity, DamBreak3DSymmetryPlane) {
  check_parity<3>(GetParam(), gated_half_dam_break_3d(), 100);
}

// mDBC no-slip walls (the extrapolation pass, the wall pairs of the
// per-pair loops) and shifting (its pass), in the shipped 2D dam break with
// its tank's normals written by hand.
TEST_P(BackendParity, DamBreak2DMdbcNoSlipShifting) {
  LoadedCase c = testing_support::load_case(testing_support::source_path("cases/dambreak-2d.xml"));
  const double dp = c.settings.dp;
  testing_support::set_box_tank_normals(c.initial, Point3{dp / 2, 0, dp / 2}, Point3{1.6 - dp / 2, 0, 0.7 - dp / 2});
  c.settings.boundary = 2;
  c.settings.slip_mode = 2;
  c.settings.shifting = 3;
  c.settings.shift_tfs = 1.5;
  check_parity<2>(GetParam(), c, 300);
}

// mDBC slip mode 1 in 3D with the symmetry plane and the lifting gate: the
// ghost nodes' mirror pass, a moving wall's normals, the vectorised loops.
TEST_P(BackendParity, DamBreak3DMdbcSymmetryPlaneGate) {
  check_parity<3>(GetParam(), gated_half_mdbc(), 100);
}

/// The friction must act in the parity runs, or their parity says nothing
/// about it: the same steps without it move the water by more than the
/// perturbations do (below 2e-8 m/s). Measured: 4.8e-6 m/s (2D, 300 steps)
/// and 1.8e-6 m/s (3D, 100 steps), the Manning deceleration g n^2 u^2 /
/// y^(4/3) of water just set moving (u well under 1 m/s) over a few ms;
/// 1e-7 m/s is a tenth of the smaller and five times the perturbations'.
template <int D>
void expect_friction_felt(const LoadedCase& c, int steps) {
  SolverSettings off = c.settings;
  off.bed_manning = 0;
  const Divergence d = divergence(run_case<D>(c, c.settings, "cpu", steps, 2), run_case<D>(c, off, "cpu", steps, 2));
  EXPECT_GT(d.velocity, 1e-7) << "bed friction did not act";
  std::printf("[parity cpu] %d steps without the bed friction: max |dv| %.3g m/s\n", steps, d.velocity);
}

// Bed friction (BedFrictionManning: the columns' two passes) in the shipped
// 2D dam break, DBC walls: every water column stands on the tank's floor.
TEST_P(BackendParity, DamBreak2DBedFriction) {
  LoadedCase c = testing_support::load_case(testing_support::source_path("cases/dambreak-2d.xml"));
  c.settings.bed_manning = 0.0093;  // the thesis' PVC plain
  check_parity<2>(GetParam(), c, 300);
  if (GetParam() == "cpu") expect_friction_felt<2>(c, 300);
}

// The flood walls of the user guide ("Choosing the walls": mDBC slip mode 1,
// ViscoBoundFactor 0, bed friction) in 3D with the symmetry plane and the
// lifting gate: the columns over a plane's 3 x 3 neighbourhoods, the gate's
// particles (moving: in no column's wall height).
TEST_P(BackendParity, DamBreak3DFloodWalls) {
  LoadedCase c = gated_half_mdbc();
  c.settings.slip_mode = 1;
  c.settings.visco_bound_factor = 0;
  c.settings.bed_manning = 0.0093;
  check_parity<3>(GetParam(), c, 100);
  if (GetParam() == "cpu") expect_friction_felt<3>(c, 100);
}

INSTANTIATE_TEST_SUITE_P(Backends, BackendParity, ::testing::Values("cpu", "cuda"), backend_name);

// Where the CUDA backend cannot run (not compiled in, or no GPU), asking for
// it is a clear error: exit 1, the reason named, and no run folder created.
TEST(CudaBackend, UnavailableIsAClearErrorThatCreatesNothing) {
  const std::string why = cuda_unavailable_reason();
  if (why.empty()) GTEST_SKIP() << "this machine has a usable GPU: " << cuda_device_description();
  const std::string out = testing_support::fresh_directory("cuda-unavailable") + "/run";
  const auto run = testing_support::run_damsph("run " + testing_support::source_path("cases/dambreak-2d.xml") +
                                               " -o " + out + " --backend cuda -q");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("backend 'cuda': " + why), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto bench = testing_support::run_damsph("bench --backend cuda --dp 0.05 --steps 1");
  EXPECT_EQ(bench.exit_code, 1) << bench.output;
  EXPECT_NE(bench.output.find("backend 'cuda'"), std::string::npos) << bench.output;
}

}  // namespace
}  // namespace damsph
