// The CUDA backend (see cuda_backend.hpp): device memory, the cell sort and
// the launches of the loops of device_kernels.cuh.
//
// Device memory per particle (docs/performance.md), the state in double and
// the derived fields in the run's pair scalar S (4 B in mixed precision,
// the default; 8 B in double), as the CPU keeps them:
//   state        position, velocity (2 x 8D), density (8)          16D + 8
//   previous     velocity_old (8D), density_old (8)                8D + 8
//   labels       id (4), mk (2), kind (1)                          7
//   derived      acceleration (D S), density_rate, sound_speed,
//                pressure_term (3 S), in the blocks spare (8D) and
//                extra (the rest, at least 4: derived_layout.hpp)  max(8D + 4, (D + 3) S)
//   = 123 B in 3D and 91 B in 2D in mixed precision, 143 B and 111 B in
//   double, for either scheme (neither keeps r^n: time_integration.hpp),
//   plus 4 B per cell (cells of h: about 0.6 per particle in SPHERIC Test 2
//   at dp 0.0053), the cub sort's temporary storage, and with moving
//   boundaries 4 B per id up to the largest moving one plus 24 B per moving
//   particle.
// The sort needs no second copy of the fields: the derived fields are
// recomputed after every sort, so their blocks are its scratch. The cub
// keys and the alternate values live in spare, the order in extra; each
// vector field is gathered into spare and the buffers swapped, each other
// field gathered through spare and copied back.
#include "backends/cuda/cuda_backend.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cub/device/device_radix_sort.cuh>
#include <stdexcept>
#include <utility>
#include <vector>

#include "backends/cuda/derived_layout.hpp"
#include "backends/cuda/device_buffer.cuh"
#include "backends/cuda/device_kernels.cuh"

namespace damsph {

namespace {

using cuda::DeviceBuffer;
using cuda::Point3Raw;

unsigned int blocks_for(std::size_t n, int block) {
  return static_cast<unsigned int>((n + static_cast<std::size_t>(block) - 1) / static_cast<std::size_t>(block));
}

/// Device count, or the runtime's reason why there is none.
int device_count(std::string* why) {
  int count = 0;
  const cudaError_t status = cudaGetDeviceCount(&count);
  if (status != cudaSuccess) {
    cudaGetLastError();  // clear the sticky error of a failed probe
    if (why) *why = std::string(cudaGetErrorName(status)) + ": " + cudaGetErrorString(status);
    return 0;
  }
  if (count == 0 && why) *why = "the CUDA runtime sees no device";
  return count;
}

template <int D>
class CudaBackend final : public Backend<D> {
 public:
  explicit CudaBackend(ParticleArrays<D> particles) : host_(std::move(particles)) {
    // The host copy holds the device's rates, in the device's scalar
    // (float until a rates evaluation in double says otherwise).
    host_.template use_derived<float>();
    host_.resize(host_.size());
    DAMSPH_CUDA_CHECK(cudaMalloc(reinterpret_cast<void**>(&summary_), sizeof(cuda::DeviceSummary)));
    DAMSPH_CUDA_CHECK(cudaMalloc(reinterpret_cast<void**>(&flagged_), sizeof(unsigned int)));
    upload_all();
  }
  ~CudaBackend() override {
    cudaFree(summary_);
    cudaFree(flagged_);
  }

  const char* name() const override { return "cuda"; }
  ParticleArrays<D>& host_particles() override { return host_; }
  std::size_t size() const override { return n_; }

  void sync_to_host() override;
  void sync_to_device() override { upload_all(); }
  void sort(const CellGridShape<D>& shape) override;
  RateSummary compute_rates(const PhysicsParams<D>& params) override;
  void compute_shifting(const PhysicsParams<D>& params, Real dt) override;
  void apply_shifting(bool mirror_y0) override;
  void symplectic_predictor(Real dt, Real rho0) override;
  void symplectic_corrector(Real dt, Real rho0, bool mirror_y0) override;
  void verlet_step(Real dt, bool euler, Real rho0, bool mirror_y0) override;
  void move_boundaries(const std::vector<BodyMotionState>& bodies,
                       const std::vector<int>& slot_of_mk, Real plane_y) override;
  void flag_exclusions(const ExclusionLimits<D>& limits, std::vector<std::uint32_t>& index,
                       std::vector<ExclusionReason>& reason) override;
  void remove(const std::vector<std::uint32_t>& index) override;

 private:
  void upload_all();
  void allocate(std::size_t capacity);
  /// The derived fields in S from now on (the layout, and extra's size).
  void use_scalar(std::size_t scalar_bytes);
  template <class S>
  S* derived_field(const cuda::DerivedSlot& slot) const;
  template <class S>
  cuda::DeviceParticles<D, S> view();
  /// f(S{}) for the derived fields' scalar S.
  template <class F>
  void with_scalar(F&& f) {
    if (scalar_bytes_ == sizeof(float))
      f(float{});
    else
      f(Real{});
  }
  template <class Kernel>
  RateSummary rates_with(const PhysicsParams<D>& params, const Kernel& kernel);
  /// Bed friction (backends/bed_columns.hpp) on the rates just computed:
  /// the largest acceleration it left on a particle it changed (0: none).
  Real add_bed_friction(const PhysicsParams<D>& params);
  template <class T>
  void permute(DeviceBuffer<T>& field, DeviceBuffer<T>& scratch, const std::uint32_t* order);
  template <class T>
  void permute_through(DeviceBuffer<T>& field, void* scratch, const std::uint32_t* order);

  ParticleArrays<D> host_;
  std::size_t n_ = 0, capacity_ = 0;
  DeviceBuffer<Vec<D>> position_, velocity_, velocity_old_;
  DeviceBuffer<Real> density_, density_old_;
  // The derived fields and the sort's scratch (derived_layout.hpp): spare
  // takes turns with the vector fields in the sort.
  DeviceBuffer<Vec<D>> spare_;
  DeviceBuffer<unsigned char> extra_;
  std::size_t scalar_bytes_ = sizeof(float);
  cuda::DerivedLayout layout_ = cuda::derived_layout(D, sizeof(float));
  DeviceBuffer<std::uint32_t> id_;
  DeviceBuffer<std::uint16_t> mk_;
  DeviceBuffer<ParticleKind> kind_;
  // Moving boundaries: reference positions by id (positions are transform(reference)).
  DeviceBuffer<int> moving_slot_by_id_;
  DeviceBuffer<Point3Raw> moving_reference_;
  DeviceBuffer<BodyMotionState> bodies_;
  // mDBC: the normals by id, and the wall fields of slip modes 2 and 3.
  DeviceBuffer<Vec<D>> wall_normal_by_id_, wall_reference_normal_by_id_, wall_continuity_shift_;
  DeviceBuffer<Real> wall_mass_factor_;
  bool wall_fields_ = false;
  // Shifting: the displacements between compute_shifting and apply_shifting.
  DeviceBuffer<Vec<D>> shift_;
  std::size_t shift_count_ = 0;
  // Bed friction: the water columns' sums, and the largest acceleration's bits.
  DeviceBuffer<std::int64_t> bed_volume_;
  DeviceBuffer<Real> bed_low_water_, bed_top_wall_;
  DeviceBuffer<unsigned long long> bed_max_acceleration_;
  DeviceBuffer<int> slot_of_mk_;
  // The cell grid and scratch of the sort and the reductions.
  CellGridShape<D> shape_{};
  DeviceBuffer<std::uint32_t> cell_begin_;
  DeviceBuffer<unsigned char> sort_temp_;
  DeviceBuffer<cuda::DeviceSummary> partials_;
  cuda::DeviceSummary* summary_ = nullptr;
  unsigned int* flagged_ = nullptr;
  bool sorted_ = false;
};

template <int D>
void CudaBackend<D>::allocate(std::size_t capacity) {
  if (capacity > 0xFFFFFFFFull) throw std::runtime_error("the CUDA backend holds at most 2^32 - 1 particles");
  capacity_ = capacity;
  for (auto* b : {&position_, &velocity_, &velocity_old_, &spare_}) b->allocate(capacity);
  for (auto* b : {&density_, &density_old_}) b->allocate(capacity);
  extra_.allocate(layout_.extra_bytes * capacity);
  id_.allocate(capacity);
  mk_.allocate(capacity);
  kind_.allocate(capacity);
  partials_.allocate(std::max<std::size_t>(1, blocks_for(capacity, cuda::kRatesBlock)));
}

template <int D>
void CudaBackend<D>::use_scalar(std::size_t scalar_bytes) {
  if (scalar_bytes == scalar_bytes_) return;
  scalar_bytes_ = scalar_bytes;
  layout_ = cuda::derived_layout(D, scalar_bytes);
  // The derived fields are about to be recomputed: extra's contents go.
  if (capacity_ > 0) extra_.allocate(layout_.extra_bytes * capacity_);
}

template <int D>
template <class S>
S* CudaBackend<D>::derived_field(const cuda::DerivedSlot& slot) const {
  auto* block = slot.block == 0 ? reinterpret_cast<unsigned char*>(spare_.data()) : extra_.data();
  return reinterpret_cast<S*>(block + slot.offset * capacity_);
}

template <int D>
void CudaBackend<D>::upload_all() {
  ParticleArrays<D>& h = host_;
  n_ = h.size();
  if (n_ > capacity_ || capacity_ == 0) allocate(std::max<std::size_t>(n_, 1));
  position_.upload(h.position.data(), n_);
  velocity_.upload(h.velocity.data(), n_);
  density_.upload(h.density.data(), n_);
  velocity_old_.upload(h.velocity_old.data(), n_);
  density_old_.upload(h.density_old.data(), n_);
  id_.upload(h.id.data(), n_);
  mk_.upload(h.mk.data(), n_);
  kind_.upload(h.kind.data(), n_);
  // The reference positions of the moving particles, looked up by id.
  const MovingReferences& moving = h.moving;
  if (moving.empty()) {
    moving_slot_by_id_.release();
    moving_reference_.release();
  } else {
    std::vector<int> slot(static_cast<std::size_t>(moving.id.back()) + 1, -1);
    std::vector<Point3Raw> reference(moving.size());
    for (std::size_t k = 0; k < moving.size(); ++k) {
      slot[moving.id[k]] = static_cast<int>(k);
      for (int a = 0; a < 3; ++a) reference[k].x[a] = moving.position[k][a];
    }
    moving_slot_by_id_.allocate(slot.size());
    moving_slot_by_id_.upload(slot.data(), slot.size());
    moving_reference_.allocate(reference.size());
    moving_reference_.upload(reference.data(), reference.size());
  }
  const std::vector<Vec<D>>& normals = h.walls.normal_by_id;
  if (normals.empty()) {
    wall_normal_by_id_.release();
    wall_reference_normal_by_id_.release();
  } else {
    wall_normal_by_id_.allocate(normals.size());
    wall_normal_by_id_.upload(normals.data(), normals.size());
    wall_reference_normal_by_id_.allocate(normals.size());
    wall_reference_normal_by_id_.upload(h.walls.reference_normal_by_id.data(), normals.size());
  }
  sorted_ = false;
}

template <int D>
void CudaBackend<D>::sync_to_host() {
  ParticleArrays<D>& h = host_;
  // (The moving references are by id: the device's sorts leave them valid.)
  h.resize(n_);
  position_.download(h.position.data(), n_);
  velocity_.download(h.velocity.data(), n_);
  density_.download(h.density.data(), n_);
  velocity_old_.download(h.velocity_old.data(), n_);
  density_old_.download(h.density_old.data(), n_);
  id_.download(h.id.data(), n_);
  mk_.download(h.mk.data(), n_);
  kind_.download(h.kind.data(), n_);
  // mDBC: the normals as the moving walls have turned them.
  if (!wall_normal_by_id_.empty()) wall_normal_by_id_.download(h.walls.normal_by_id.data(), wall_normal_by_id_.size());
  // The host keeps the device's rates in the device's scalar.
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    DerivedFields<D, S>& d = h.template use_derived<S>();
    if (n_ == 0) return;
    // The device keeps the two fields apart, the host side by side
    // (ParticleRate): each field copied whole into a buffer, then placed.
    std::vector<Vec<D, S>> acceleration(n_);
    std::vector<S> density_rate(n_);
    DAMSPH_CUDA_CHECK(cudaMemcpy(acceleration.data(), derived_field<Vec<D, S>>(layout_.acceleration),
                                 n_ * sizeof(Vec<D, S>), cudaMemcpyDeviceToHost));
    DAMSPH_CUDA_CHECK(cudaMemcpy(density_rate.data(), derived_field<S>(layout_.density_rate),
                                 n_ * sizeof(S), cudaMemcpyDeviceToHost));
    for (std::size_t i = 0; i < n_; ++i) d.rate[i] = ParticleRate<D, S>{acceleration[i], density_rate[i]};
  });
}

template <int D>
template <class S>
cuda::DeviceParticles<D, S> CudaBackend<D>::view() {
  return cuda::DeviceParticles<D, S>{position_.data(), velocity_.data(), density_.data(),
                                     velocity_old_.data(), density_old_.data(),
                                     id_.data(), mk_.data(), kind_.data(),
                                     derived_field<S>(layout_.pressure_term),
                                     derived_field<S>(layout_.sound_speed),
                                     derived_field<Vec<D, S>>(layout_.acceleration),
                                     derived_field<S>(layout_.density_rate),
                                     moving_slot_by_id_.data(), moving_reference_.data(),
                                     static_cast<std::uint32_t>(n_),
                                     wall_normal_by_id_.data(),
                                     static_cast<std::uint32_t>(wall_normal_by_id_.size()),
                                     wall_reference_normal_by_id_.data(),
                                     wall_fields_ ? wall_mass_factor_.data() : nullptr,
                                     wall_fields_ ? wall_continuity_shift_.data() : nullptr};
}

template <int D>
template <class T>
void CudaBackend<D>::permute(DeviceBuffer<T>& field, DeviceBuffer<T>& scratch,
                             const std::uint32_t* order) {
  cuda::gather_kernel<T><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(field.data(), scratch.data(),
                                                                       order, static_cast<std::uint32_t>(n_));
  DAMSPH_CUDA_LAUNCHED("gather_kernel");
  field.swap(scratch);
}

template <int D>
template <class T>
void CudaBackend<D>::permute_through(DeviceBuffer<T>& field, void* scratch, const std::uint32_t* order) {
  T* out = static_cast<T*>(scratch);
  cuda::gather_kernel<T><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(field.data(), out, order,
                                                                       static_cast<std::uint32_t>(n_));
  DAMSPH_CUDA_LAUNCHED("gather_kernel");
  DAMSPH_CUDA_CHECK(cudaMemcpyAsync(field.data(), out, n_ * sizeof(T), cudaMemcpyDeviceToDevice));
}

template <int D>
void CudaBackend<D>::sort(const CellGridShape<D>& shape) {
  shape_ = shape;
  const std::int64_t cells = shape.cell_count();
  if (cells >= 0xFFFFFFFFll) throw std::runtime_error("the CUDA backend's cell grid holds at most 2^32 - 2 cells");
  if (cell_begin_.size() < static_cast<std::size_t>(cells) + 1)
    cell_begin_.allocate(static_cast<std::size_t>(cells) + 1);
  const auto n = static_cast<std::uint32_t>(n_);
  // The keys (double-buffered) and the alternate order in spare, the order
  // in extra, which the gathers through spare leave alone.
  static_assert(cuda::DerivedLayout::kSortSpareBytes <= 8 * D, "the sort's keys fit in spare");
  auto* spare = reinterpret_cast<std::uint32_t*>(spare_.data());
  auto* order = reinterpret_cast<std::uint32_t*>(extra_.data());
  cub::DoubleBuffer<std::uint32_t> keys(spare, spare + capacity_), values(order, spare + 2 * capacity_);
  if (n > 0) {
    cuda::cell_keys_kernel<D><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(position_.data(), n, shape,
                                                                            keys.Current(), values.Current());
    DAMSPH_CUDA_LAUNCHED("cell_keys_kernel");
    int end_bit = 1;
    while (end_bit < 32 && (std::int64_t{1} << end_bit) < cells) ++end_bit;
    // A stable LSD radix sort of (cell, index) pairs with index = current
    // position: the order of the CPU's counting sort, cell then index.
    std::size_t temp_bytes = 0;
    DAMSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, keys, values, static_cast<int>(n), 0, end_bit));
    if (sort_temp_.size() < temp_bytes) sort_temp_.allocate(temp_bytes);
    DAMSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(sort_temp_.data(), temp_bytes, keys, values,
                                                      static_cast<int>(n), 0, end_bit));
  }
  const auto cell_total = static_cast<std::uint32_t>(cells);
  cuda::cell_begin_kernel<<<blocks_for(static_cast<std::size_t>(cells) + 1, cuda::kBlock), cuda::kBlock>>>(
      keys.Current(), n, cell_total, cell_begin_.data());
  DAMSPH_CUDA_LAUNCHED("cell_begin_kernel");
  if (n > 0) {
    // The order where the gathers do not write (the keys are spent once
    // cell_begin_kernel, enqueued before, has read them).
    if (values.Current() != order)
      DAMSPH_CUDA_CHECK(cudaMemcpyAsync(order, values.Current(), n_ * sizeof(std::uint32_t),
                                        cudaMemcpyDeviceToDevice));
    permute(position_, spare_, order);
    permute(velocity_, spare_, order);
    permute(velocity_old_, spare_, order);
    // (spare is now the old velocity_old's memory.)
    void* scratch = spare_.data();
    permute_through(density_, scratch, order);
    permute_through(density_old_, scratch, order);
    permute_through(id_, scratch, order);
    permute_through(mk_, scratch, order);
    permute_through(kind_, scratch, order);
  }
  sorted_ = true;
}

template <int D>
template <class Kernel>
RateSummary CudaBackend<D>::rates_with(const PhysicsParams<D>& params, const Kernel& kernel) {
  RateSummary s;
  if (n_ == 0) return s;
  if (!sorted_) throw std::logic_error("CudaBackend::compute_rates before sort()");
  using S = typename Kernel::Scalar;
  use_scalar(sizeof(S));
  if (params.walls.model == BoundaryModel::Mdbc) {
    if (wall_normal_by_id_.empty())
      throw std::logic_error("mDBC walls without normals (the case's <normals> make them)");
    wall_fields_ = mdbc_wall_pairs(params.walls);
    if (wall_fields_ && wall_mass_factor_.size() < n_) {
      wall_mass_factor_.allocate(capacity_);
      wall_continuity_shift_.allocate(capacity_);
    }
    // In double, as on the CPU (the kernel's Scalar is the pair terms').
    const cuda::DeviceParticles<D, S> walls = view<S>();
    const auto extrapolate = [&](const auto& wall_kernel) {
      cuda::wall_extrapolation_kernel<<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(
          walls, shape_, cell_begin_.data(), params, wall_kernel);
      DAMSPH_CUDA_LAUNCHED("wall_extrapolation_kernel");
    };
    if (params.kernel == KernelType::CubicSpline)
      extrapolate(CubicSpline<D, Real>::make(params.h));
    else
      extrapolate(WendlandC2<D, Real>::make(params.h));
  }
  const cuda::DeviceParticles<D, S> p = view<S>();
  cuda::eos_kernel<D, typename Kernel::Scalar><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(p, params.eos);
  DAMSPH_CUDA_LAUNCHED("eos_kernel");
  const unsigned int blocks = blocks_for(n_, cuda::kRatesBlock);
  const PairConstants<D, typename Kernel::Scalar> pair =
      pair_constants<typename Kernel::Scalar>(params);
  cuda::rates_kernel<D, Kernel><<<blocks, cuda::kRatesBlock>>>(p, shape_, cell_begin_.data(), params,
                                                               pair, kernel, partials_.data());
  DAMSPH_CUDA_LAUNCHED("rates_kernel");
  cuda::finish_summary_kernel<<<1, cuda::kBlock>>>(partials_.data(), blocks, summary_);
  DAMSPH_CUDA_LAUNCHED("finish_summary_kernel");
  cuda::DeviceSummary total{};
  DAMSPH_CUDA_CHECK(cudaMemcpy(&total, summary_, sizeof total, cudaMemcpyDeviceToHost));
  s.min_force_dt = total.min_force_dt;
  s.min_courant_dt = total.min_courant_dt;
  s.max_acceleration = total.max_acceleration;
  s.non_finite = total.non_finite;
  return s;
}

template <int D>
Real CudaBackend<D>::add_bed_friction(const PhysicsParams<D>& params) {
  if (n_ == 0) return 0;
  // The columns of the solver's whole grid (shape_, from sort()), as on the CPU.
  const BedColumnGrid<D> grid = BedColumnGrid<D>::of(shape_, params.dp);
  const Real unit = bed_volume_unit(params.mass_fluid, params.eos.rho0);
  const std::size_t columns = grid.count();
  if (bed_volume_.size() < columns) {
    bed_volume_.allocate(columns);
    bed_low_water_.allocate(columns);
    bed_top_wall_.allocate(columns);
  }
  if (bed_max_acceleration_.empty()) bed_max_acceleration_.allocate(1);
  cuda::bed_columns_reset_kernel<<<blocks_for(columns, cuda::kBlock), cuda::kBlock>>>(
      bed_volume_.data(), bed_low_water_.data(), bed_top_wall_.data(), columns);
  DAMSPH_CUDA_LAUNCHED("bed_columns_reset_kernel");
  DAMSPH_CUDA_CHECK(cudaMemsetAsync(bed_max_acceleration_.data(), 0, sizeof(unsigned long long)));  // +0.0
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    const cuda::DeviceParticles<D, S> p = view<S>();
    cuda::bed_columns_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(
        p, grid, params.mass_fluid, unit, bed_volume_.data(), bed_low_water_.data(), bed_top_wall_.data());
    DAMSPH_CUDA_LAUNCHED("bed_columns_kernel");
    const BedColumnSums sums{bed_volume_.data(), bed_low_water_.data(), bed_top_wall_.data()};
    cuda::bed_friction_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(
        p, grid, sums, params, unit, bed_max_acceleration_.data());
    DAMSPH_CUDA_LAUNCHED("bed_friction_kernel");
  });
  unsigned long long bits = 0;
  bed_max_acceleration_.download(&bits, 1);
  Real max_acc = 0;
  static_assert(sizeof bits == sizeof max_acc, "the bits of a double");
  std::memcpy(&max_acc, &bits, sizeof max_acc);
  return max_acc;
}

template <int D>
RateSummary CudaBackend<D>::compute_rates(const PhysicsParams<D>& params) {
  RateSummary s;
  if (params.pair_precision == PairPrecision::Mixed) {
    if (params.kernel == KernelType::CubicSpline)
      s = rates_with(params, CubicSpline<D, float>::make(params.h));
    else
      s = rates_with(params, WendlandC2<D, float>::make(params.h));
  } else if (params.kernel == KernelType::CubicSpline) {
    s = rates_with(params, CubicSpline<D>::make(params.h));
  } else {
    s = rates_with(params, WendlandC2<D>::make(params.h));
  }
  if (params.bed_friction.manning > 0) {
    // As the CPU backend: the force limit taken again from the largest
    // acceleration the friction left.
    const Real max_acc = add_bed_friction(params);
    if (max_acc > s.max_acceleration) {
      s.max_acceleration = max_acc;
      s.min_force_dt = std::min(s.min_force_dt, force_time_step(params.h, max_acc));
    }
  }
  return s;
}

template <int D>
void CudaBackend<D>::compute_shifting(const PhysicsParams<D>& params, Real dt) {
  shift_count_ = n_;
  if (n_ == 0) return;
  if (shift_.size() < n_) shift_.allocate(capacity_);
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    const auto run = [&](const auto& kernel) {
      cuda::shifting_kernel<<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(
          view<S>(), shape_, cell_begin_.data(), params, kernel, dt, shift_.data());
      DAMSPH_CUDA_LAUNCHED("shifting_kernel");
    };
    if (params.kernel == KernelType::CubicSpline)
      run(CubicSpline<D, Real>::make(params.h));
    else
      run(WendlandC2<D, Real>::make(params.h));
  });
}

template <int D>
void CudaBackend<D>::apply_shifting(bool mirror_y0) {
  if (shift_count_ != n_) throw std::logic_error("apply_shifting without compute_shifting");
  if (n_ == 0) return;
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::apply_shifting_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(view<S>(), shift_.data(),
                                                                                    mirror_y0);
    DAMSPH_CUDA_LAUNCHED("apply_shifting_kernel");
  });
}

template <int D>
void CudaBackend<D>::symplectic_predictor(Real dt, Real rho0) {
  if (n_ == 0) return;
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::symplectic_predictor_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(view<S>(), dt, rho0);
    DAMSPH_CUDA_LAUNCHED("symplectic_predictor_kernel");
  });
}

template <int D>
void CudaBackend<D>::symplectic_corrector(Real dt, Real rho0, bool mirror_y0) {
  if (n_ == 0) return;
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::symplectic_corrector_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(view<S>(), dt, rho0,
                                                                                          mirror_y0);
    DAMSPH_CUDA_LAUNCHED("symplectic_corrector_kernel");
  });
}

template <int D>
void CudaBackend<D>::verlet_step(Real dt, bool euler, Real rho0, bool mirror_y0) {
  if (n_ == 0) return;
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::verlet_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(view<S>(), dt, euler, rho0,
                                                                            mirror_y0);
    DAMSPH_CUDA_LAUNCHED("verlet_kernel");
  });
}

template <int D>
void CudaBackend<D>::move_boundaries(const std::vector<BodyMotionState>& bodies,
                                     const std::vector<int>& slot_of_mk, Real) {
  // (2D: the x-z plane; motions keep y, as on the CPU.)
  if (n_ == 0 || moving_reference_.empty() || bodies.empty()) return;
  if (bodies_.size() < bodies.size()) bodies_.allocate(bodies.size());
  if (slot_of_mk_.size() < slot_of_mk.size()) slot_of_mk_.allocate(slot_of_mk.size());
  bodies_.upload(bodies.data(), bodies.size());
  slot_of_mk_.upload(slot_of_mk.data(), slot_of_mk.size());
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::move_boundaries_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(
        view<S>(), bodies_.data(), slot_of_mk_.data());
    DAMSPH_CUDA_LAUNCHED("move_boundaries_kernel");
  });
}

template <int D>
void CudaBackend<D>::flag_exclusions(const ExclusionLimits<D>& limits, std::vector<std::uint32_t>& index,
                                     std::vector<ExclusionReason>& reason) {
  index.clear();
  reason.clear();
  if (n_ == 0) return;
  // One byte per particle in pressure_term (recomputed at the next rates;
  // the displacements the test reads are in sound_speed).
  auto* flags = reinterpret_cast<std::uint8_t*>(derived_field<unsigned char>(layout_.pressure_term));
  DAMSPH_CUDA_CHECK(cudaMemsetAsync(flagged_, 0, sizeof(unsigned int)));
  with_scalar([&](auto scalar) {
    using S = decltype(scalar);
    cuda::flag_exclusions_kernel<D, S><<<blocks_for(n_, cuda::kBlock), cuda::kBlock>>>(view<S>(), limits, flags,
                                                                                     flagged_);
    DAMSPH_CUDA_LAUNCHED("flag_exclusions_kernel");
  });
  unsigned int flagged = 0;
  DAMSPH_CUDA_CHECK(cudaMemcpy(&flagged, flagged_, sizeof flagged, cudaMemcpyDeviceToHost));
  if (flagged == 0) return;  // the usual case: 4 bytes copied back
  std::vector<std::uint8_t> all(n_);
  DAMSPH_CUDA_CHECK(cudaMemcpy(all.data(), flags, n_, cudaMemcpyDeviceToHost));
  for (std::size_t i = 0; i < n_; ++i) {
    if (all[i] == 0) continue;
    index.push_back(static_cast<std::uint32_t>(i));
    reason.push_back(static_cast<ExclusionReason>(all[i]));
  }
}

template <int D>
void CudaBackend<D>::remove(const std::vector<std::uint32_t>& index) {
  if (index.empty()) return;
  // Rare (a few particles leaving the domain): compacted on the host, as the
  // CPU backend does, and sent back.
  sync_to_host();
  host_.remove(index);
  upload_all();
}

}  // namespace

std::string cuda_unavailable_reason() {
  std::string why;
  if (device_count(&why) > 0) return "";
  return "no usable CUDA device (" + why + "); use --backend cpu";
}

std::string cuda_device_description() {
  std::string why;
  if (device_count(&why) == 0) return "none (" + why + ")";
  int device = 0;
  cudaDeviceProp prop{};
  if (cudaGetDevice(&device) != cudaSuccess || cudaGetDeviceProperties(&prop, device) != cudaSuccess)
    return "unknown device";
  char text[512];
  std::snprintf(text, sizeof text, "%s (sm_%d%d, %.1f GiB)", prop.name, prop.major, prop.minor,
                static_cast<double>(prop.totalGlobalMem) / (1024.0 * 1024.0 * 1024.0));
  return text;
}

DeviceMemoryInfo cuda_memory_info() {
  DeviceMemoryInfo info;
  if (device_count(nullptr) == 0) return info;
  if (cudaMemGetInfo(&info.free, &info.total) != cudaSuccess) return DeviceMemoryInfo{};
  return info;
}

template <int D>
std::unique_ptr<Backend<D>> make_cuda_backend(ParticleArrays<D> particles) {
  const std::string why = cuda_unavailable_reason();
  if (!why.empty()) throw BackendUnavailable("backend 'cuda': " + why);
  return std::make_unique<CudaBackend<D>>(std::move(particles));
}

template std::unique_ptr<Backend<2>> make_cuda_backend<2>(ParticleArrays<2>);
template std::unique_ptr<Backend<3>> make_cuda_backend<3>(ParticleArrays<3>);

}  // namespace damsph
