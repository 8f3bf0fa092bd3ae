// The loops of the CUDA backend, one thread per particle. Each kernel is the
// body of the matching CPU loop (src/backends/cpu/rates_loop.hpp,
// cpu_backend.cpp) around the same src/physics functions, so both backends
// do the same arithmetic in the same order; only the loop is different.
#pragma once

#include <cuda_runtime.h>

#include <cmath>
#include <cstdint>
#include <cub/block/block_reduce.cuh>

#include "backends/backend.hpp"
#include "backends/bed_columns.hpp"
#include "backends/particle_rates.hpp"
#include "backends/shifting_pass.hpp"
#include "backends/wall_extrapolation.hpp"
#include "neighbors/cell_grid.hpp"
#include "physics/eos.hpp"
#include "physics/interaction.hpp"
#include "physics/motion.hpp"
#include "physics/time_integration.hpp"
#include "physics/time_step.hpp"

namespace damsph::cuda {

/// A 3D point as plain doubles (Point3 is a std::array, whose members are
/// not device functions).
struct Point3Raw {
  double x[3];
};
static_assert(sizeof(Point3Raw) == sizeof(Point3), "Point3 must be three packed doubles");

/// The device arrays, by value into every kernel (trivially copyable); the
/// derived fields in S, the run's pair scalar, as the CPU stores them
/// (ParticleArrays' DerivedFields: float in mixed precision).
template <int D, class S>
struct DeviceParticles {
  Vec<D>* position;
  Vec<D>* velocity;
  Real* density;
  Vec<D>* velocity_old;
  Real* density_old;
  std::uint32_t* id;
  std::uint16_t* mk;
  ParticleKind* kind;
  S* pressure_term;  // P / rho^2
  S* sound_speed;    // c(rho); after an integration: |r^{n+1} - r^n|^2
  Vec<D, S>* acceleration;
  S* density_rate;
  const int* moving_slot_by_id;         // index into moving_reference, or -1; nullptr without motion
  const Point3Raw* moving_reference;    // reference positions of the moving boundary particles
  std::uint32_t n;
  // mDBC (MdbcWallFields): the normals by id (wall_normal_count of them), and
  // in slip modes 2 and 3 the wall fields per particle (null otherwise).
  Vec<D>* wall_normal_by_id = nullptr;
  std::uint32_t wall_normal_count = 0;
  const Vec<D>* wall_reference_normal_by_id = nullptr;
  Real* wall_mass_factor = nullptr;
  Vec<D>* wall_continuity_shift = nullptr;
};

__device__ inline std::uint32_t thread_index() {
  return blockIdx.x * blockDim.x + threadIdx.x;
}

/// What compute_rates reduces; the combination (min, min, max, max) is exact
/// and order-independent, so it equals the CPU's OpenMP reduction.
struct DeviceSummary {
  Real min_force_dt;
  Real min_courant_dt;
  Real max_acceleration;
  long long non_finite;
};

struct CombineSummary {
  __device__ DeviceSummary operator()(const DeviceSummary& a, const DeviceSummary& b) const {
    return DeviceSummary{a.min_force_dt < b.min_force_dt ? a.min_force_dt : b.min_force_dt,
                         a.min_courant_dt < b.min_courant_dt ? a.min_courant_dt : b.min_courant_dt,
                         a.max_acceleration > b.max_acceleration ? a.max_acceleration : b.max_acceleration,
                         a.non_finite > b.non_finite ? a.non_finite : b.non_finite};
  }
};

__device__ inline DeviceSummary empty_summary() { return DeviceSummary{1e30, 1e30, 0, -1}; }

// ---- cell sort ----------------------------------------------------------

template <int D>
__global__ void cell_keys_kernel(const Vec<D>* position, std::uint32_t n, CellGridShape<D> shape,
                                 std::uint32_t* keys, std::uint32_t* order) {
  const std::uint32_t i = thread_index();
  if (i >= n) return;
  keys[i] = static_cast<std::uint32_t>(shape.cell_of(position[i]));
  order[i] = i;
}

/// begin[c] = number of particles in cells below c (lower bound of c in the
/// sorted keys), for c = 0 .. cells: the CPU's cell ranges.
__global__ void cell_begin_kernel(const std::uint32_t* sorted_keys, std::uint32_t n,
                                  std::uint32_t cells, std::uint32_t* begin) {
  const std::uint32_t c = thread_index();
  if (c > cells) return;
  std::uint32_t lo = 0, hi = n;
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (sorted_keys[mid] < c)
      lo = mid + 1;
    else
      hi = mid;
  }
  begin[c] = lo;
}

template <class T>
__global__ void gather_kernel(const T* in, T* out, const std::uint32_t* order, std::uint32_t n) {
  const std::uint32_t k = thread_index();
  if (k < n) out[k] = in[order[k]];
}

// ---- rates --------------------------------------------------------------

/// The equation of state in double, stored in S (the CPU fast loop's).
template <int D, class S>
__global__ void eos_kernel(DeviceParticles<D, S> p, TaitEos eos) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  const Real rho = p.density[i];
  p.sound_speed[i] = static_cast<S>(eos.sound_speed(rho));
  p.pressure_term[i] = static_cast<S>(eos.pressure(rho) / (rho * rho));
}

/// The rates of particle i (backends/particle_rates.hpp, the body of the
/// CPU's loop too) and its share of the reductions. The device keeps no
/// pressure array: the pair terms read P / rho^2 only.
template <int D, class Kernel>
__device__ DeviceSummary particle_summary(const DeviceParticles<D, typename Kernel::Scalar>& p,
                                          const CellGridShape<D>& shape,
                                          const std::uint32_t* begin, const PhysicsParams<D>& params,
                                          const PairConstants<D, typename Kernel::Scalar>& pair,
                                          const Kernel& kernel, std::uint32_t i) {
  using S = typename Kernel::Scalar;  // the CPU's storage of the rates
  const RatesInput<D, S> in{p.position,      p.velocity, p.density,          p.sound_speed,
                            p.pressure_term, p.kind,     p.wall_mass_factor, p.wall_continuity_shift};
  const ParticleRates<D> r = particle_rates(in, shape, begin, params, pair, kernel, i);
  p.acceleration[i] = vec_cast<S>(r.acceleration);
  p.density_rate[i] = static_cast<S>(r.density_rate);
  DeviceSummary s = empty_summary();
  if (!(isfinite(r.acceleration_norm) && isfinite(r.density_rate))) s.non_finite = i;
  if (r.acceleration_norm > s.max_acceleration) s.max_acceleration = r.acceleration_norm;
  if (r.force_dt < s.min_force_dt) s.min_force_dt = r.force_dt;
  if (r.courant_dt < s.min_courant_dt) s.min_courant_dt = r.courant_dt;
  return s;
}

/// mDBC: wall particle i's state from its ghost node (the CPU backend's
/// extrapolate_walls, the same body: backends/wall_extrapolation.hpp).
/// Reads fluid particles only, writes wall particles only.
template <int D, class S, class Kernel>
__global__ void wall_extrapolation_kernel(DeviceParticles<D, S> p, CellGridShape<D> shape,
                                          const std::uint32_t* begin, PhysicsParams<D> params,
                                          Kernel kernel) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  const bool fields = p.wall_mass_factor != nullptr;
  if (p.kind[i] == ParticleKind::Fluid) {
    if (fields) {
      p.wall_mass_factor[i] = 1;
      p.wall_continuity_shift[i] = Vec<D>::zero();
    }
    return;
  }
  const WallInput<D> in{p.position, p.velocity, p.density, p.kind, p.id, p.wall_normal_by_id,
                        p.wall_normal_count};
  Vec<D> wall_velocity;
  const WallState<D> st = extrapolated_wall_state(in, shape, begin, params, kernel, i, wall_velocity);
  if (st.density_set) p.density[i] = st.density;
  if (fields) {
    p.velocity[i] = st.velocity;
    p.wall_mass_factor[i] = st.mass_factor;
    p.wall_continuity_shift[i] = st.velocity - wall_velocity;
  }
}

/// Shifting: the CPU backend's compute_shifting and apply_shifting, the
/// same bodies (backends/shifting_pass.hpp, physics/time_integration.hpp).
template <int D, class S, class Kernel>
__global__ void shifting_kernel(DeviceParticles<D, S> p, CellGridShape<D> shape, const std::uint32_t* begin,
                                PhysicsParams<D> params, Kernel kernel, Real dt, Vec<D>* shift) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  const ShiftingInput<D> in{p.position, p.velocity, p.density, p.kind, p.wall_mass_factor};
  shift[i] = particle_shift(in, shape, begin, params, kernel, i, dt);
}

template <int D, class S>
__global__ void apply_shifting_kernel(DeviceParticles<D, S> p, const Vec<D>* shift, bool mirror_y0) {
  const std::uint32_t i = thread_index();
  if (i >= p.n || p.kind[i] != ParticleKind::Fluid) return;
  p.position[i] += shift[i];
  if (mirror_y0) reflect_below_symmetry_plane<D>(p.position[i], p.velocity[i], &p.velocity_old[i]);
}

constexpr int kRatesBlock = 128;
constexpr int kBlock = 256;

template <int D, class Kernel>
__global__ void __launch_bounds__(kRatesBlock)
    rates_kernel(DeviceParticles<D, typename Kernel::Scalar> p, CellGridShape<D> shape, const std::uint32_t* begin,
                 PhysicsParams<D> params, PairConstants<D, typename Kernel::Scalar> pair,
                 Kernel kernel, DeviceSummary* partials) {
  using Reduce = cub::BlockReduce<DeviceSummary, kRatesBlock>;
  __shared__ typename Reduce::TempStorage temp;
  const std::uint32_t i = thread_index();
  const DeviceSummary mine =
      i < p.n ? particle_summary(p, shape, begin, params, pair, kernel, i) : empty_summary();
  const DeviceSummary block = Reduce(temp).Reduce(mine, CombineSummary{});
  if (threadIdx.x == 0) partials[blockIdx.x] = block;
}

/// One block: the partials of rates_kernel down to one summary.
__global__ void __launch_bounds__(kBlock)
    finish_summary_kernel(const DeviceSummary* partials, std::uint32_t count, DeviceSummary* out) {
  using Reduce = cub::BlockReduce<DeviceSummary, kBlock>;
  __shared__ typename Reduce::TempStorage temp;
  DeviceSummary mine = empty_summary();
  for (std::uint32_t k = threadIdx.x; k < count; k += blockDim.x) mine = CombineSummary{}(mine, partials[k]);
  const DeviceSummary total = Reduce(temp).Reduce(mine, CombineSummary{});
  if (threadIdx.x == 0) *out = total;
}

// ---- integration (the CPU backend's loops) --------------------------------

// The rates are read as doubles (a float converts exactly), as on the CPU.

template <int D, class S>
__global__ void symplectic_predictor_kernel(DeviceParticles<D, S> p, Real dt, Real rho0) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  p.velocity_old[i] = p.velocity[i];
  p.density_old[i] = p.density[i];
  symplectic_predictor_step(p.kind[i] == ParticleKind::Fluid, dt, rho0, p.velocity_old[i],
                            p.density_old[i], vec_cast<Real>(p.acceleration[i]),
                            Real(p.density_rate[i]), p.position[i], p.velocity[i], p.density[i]);
}

/// Also leaves |r^{n+1} - r^n|^2 in sound_speed (free until the next rates;
/// in S, as the CPU keeps it) for the "moved too far" exclusion.
template <int D, class S>
__global__ void symplectic_corrector_kernel(DeviceParticles<D, S> p, Real dt, Real rho0, bool mirror_y0) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  p.sound_speed[i] = static_cast<S>(symplectic_corrector_step(
      p.kind[i] == ParticleKind::Fluid, dt, rho0, mirror_y0, p.velocity_old[i], p.density_old[i],
      vec_cast<Real>(p.acceleration[i]), Real(p.density_rate[i]), p.position[i], p.velocity[i],
      p.density[i]));
}

/// Verlet keeps no r^n: the displacement it needs for the exclusions goes to
/// sound_speed, as in the corrector.
template <int D, class S>
__global__ void verlet_kernel(DeviceParticles<D, S> p, Real dt, bool euler, Real rho0, bool mirror_y0) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  const Vec<D> before = p.position[i];
  verlet_step_particle(p.kind[i] == ParticleKind::Fluid, dt, euler, rho0, mirror_y0, p.position[i],
                       p.velocity[i], p.velocity_old[i], p.density[i], p.density_old[i],
                       vec_cast<Real>(p.acceleration[i]), Real(p.density_rate[i]));
  p.sound_speed[i] = static_cast<S>(norm2(p.position[i] - before));
}

// ---- moving boundaries and exclusions -------------------------------------

template <int D, class S>
__global__ void move_boundaries_kernel(DeviceParticles<D, S> p, const BodyMotionState* bodies,
                                       const int* slot_of_mk) {
  const std::uint32_t i = thread_index();
  if (i >= p.n || p.kind[i] != ParticleKind::MovingBound) return;
  const int slot = slot_of_mk[p.mk[i]];
  if (slot < 0) return;
  const BodyMotionState& b = bodies[slot];
  const int reference = p.moving_slot_by_id[p.id[i]];
  double x[3], v[3];
  b.transform.apply(p.moving_reference[reference].x, x);
  rigid_velocity(b.linear_velocity, b.angular_velocity, b.axis_point, b.axis_direction, x, v);
  if constexpr (D == 3) {
    for (int a = 0; a < 3; ++a) {
      p.position[i][a] = x[a];
      p.velocity[i][a] = v[a];
    }
  } else {
    p.position[i] = Vec<2>{{x[0], x[2]}};
    p.velocity[i] = Vec<2>{{v[0], v[2]}};
  }
  // mDBC: the wall's normal turns with its body (the CPU's move_boundaries).
  const std::uint32_t id = p.id[i];
  if (id < p.wall_normal_count)
    p.wall_normal_by_id[id] = turned_normal(b.transform, p.wall_reference_normal_by_id[id]);
}

/// The CPU's flag_exclusions test of particle i; the displacement comes from
/// the last integration (sound_speed).
template <int D, class S>
__global__ void flag_exclusions_kernel(DeviceParticles<D, S> p, ExclusionLimits<D> limits,
                                       std::uint8_t* reason, unsigned int* flagged) {
  const std::uint32_t i = thread_index();
  if (i >= p.n) return;
  ExclusionReason why = ExclusionReason::None;
  if (p.kind[i] == ParticleKind::Fluid) {
    const Real max_move2 = limits.max_displacement * limits.max_displacement;
    const Vec<D> x = p.position[i];
    bool finite = isfinite(p.density[i]);
    for (int a = 0; a < D; ++a) finite = finite && isfinite(x[a]) && isfinite(p.velocity[i][a]);
    if (!finite) {
      why = ExclusionReason::NotFinite;
    } else {
      for (int a = 0; a < D; ++a)
        if (x[a] < limits.domain.lo[a] || x[a] > limits.domain.hi[a]) why = ExclusionReason::OutOfDomain;
      if (why == ExclusionReason::None &&
          (p.density[i] < limits.density_min || p.density[i] > limits.density_max))
        why = ExclusionReason::DensityOutOfRange;
      if (why == ExclusionReason::None && Real(p.sound_speed[i]) > max_move2) why = ExclusionReason::TooFast;
    }
  }
  reason[i] = static_cast<std::uint8_t>(why);
  if (why != ExclusionReason::None) atomicAdd(flagged, 1u);
}

// ---- bed friction (backends/bed_columns.hpp): the CPU's two passes ---------

// The columns' min and max heights by compare-and-swap (there is no double
// atomicMin); each gives the exact min or max whatever the order.
__device__ inline void atomic_min_real(Real* address, Real value) {
  auto* bits = reinterpret_cast<unsigned long long*>(address);
  unsigned long long old = *bits;
  while (value < __longlong_as_double(static_cast<long long>(old))) {
    const unsigned long long seen = atomicCAS(bits, old, static_cast<unsigned long long>(__double_as_longlong(value)));
    if (seen == old) return;
    old = seen;
  }
}

__device__ inline void atomic_max_real(Real* address, Real value) {
  auto* bits = reinterpret_cast<unsigned long long*>(address);
  unsigned long long old = *bits;
  while (value > __longlong_as_double(static_cast<long long>(old))) {
    const unsigned long long seen = atomicCAS(bits, old, static_cast<unsigned long long>(__double_as_longlong(value)));
    if (seen == old) return;
    old = seen;
  }
}

/// The columns' sums as BedColumns starts them: no water, no wall.
__global__ void bed_columns_reset_kernel(std::int64_t* volume, Real* low_water, Real* top_wall, std::size_t count) {
  const std::size_t c = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (c >= count) return;
  volume[c] = 0;
  low_water[c] = 1e300;
  top_wall[c] = -1e300;
}

/// The first pass: each particle into its column (the volumes in fixed
/// point, so the atomic sum is exact in any order).
template <int D, class S>
__global__ void bed_columns_kernel(DeviceParticles<D, S> p, BedColumnGrid<D> grid, Real mass_fluid, Real unit,
                                   std::int64_t* volume, Real* low_water, Real* top_wall) {
  static_assert(sizeof(std::int64_t) == sizeof(unsigned long long), "the volumes are summed as 64-bit integers");
  const std::uint32_t k = thread_index();
  if (k >= p.n) return;
  const BedColumnEntry<D> e = bed_column_entry(grid, p.kind[k], p.position[k], p.density[k], mass_fluid, unit);
  if (e.fluid) {
    // (two's complement: an unsigned add is the signed one)
    atomicAdd(reinterpret_cast<unsigned long long*>(volume + e.column), static_cast<unsigned long long>(e.volume));
    atomic_min_real(low_water + e.column, e.z);
  } else if (e.wall) {
    atomic_max_real(top_wall + e.column, e.z);
  }
}

/// The second pass: the friction added to each bedded fluid particle's
/// acceleration; the largest acceleration it left, as the bits of a
/// non-negative double (which order as unsigned integers), in max_bits.
template <int D, class S>
__global__ void bed_friction_kernel(DeviceParticles<D, S> p, BedColumnGrid<D> grid, BedColumnSums sums,
                                    PhysicsParams<D> params, Real unit, unsigned long long* max_bits) {
  const std::uint32_t k = thread_index();
  if (k >= p.n || p.kind[k] != ParticleKind::Fluid) return;
  Vec<D> acc = vec_cast<Real>(p.acceleration[k]);
  if (!add_particle_bed_friction(grid, sums, params, unit, p.position[k], p.velocity[k], acc)) return;
  p.acceleration[k] = vec_cast<S>(acc);
  atomicMax(max_bits, static_cast<unsigned long long>(__double_as_longlong(norm(acc))));
}

}  // namespace damsph::cuda
