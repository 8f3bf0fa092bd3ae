// The OpenMP CPU backend: particles in host memory, loops in parallel over
// particles, deterministic for any thread count (fixed neighbour order and
// order of every sum: gather form, or pair-once with tiles that fix which
// thread's terms reach a particle in which order; min/max reductions only).
#pragma once

#include <utility>
#include <vector>

#include "backends/backend.hpp"
#include "backends/cpu/rates_fast.hpp"

namespace damsph {

/// Which loop computes the rates. Reference: the plain gather loop, kept to
/// check the others. Ordered: neighbour lists, same pairs in the same order,
/// the same results to the last bit. Fast: Ordered with the pair terms of
/// fluid particles vectorised, again the same results to the last bit (the
/// CUDA backend's order: the oracle of the parity tests). PairOnce
/// (default): each fluid pair evaluated once for both particles
/// (rates_pair_once.hpp; the sums in another order, so equal to the others
/// within rounding); Fast where its vectorised pair terms do not apply.
/// Each runs its pair terms in the scalar of PhysicsParams::pair_precision.
enum class CpuForceLoop { Fast, Ordered, Reference, PairOnce };

/// The loop of CpuBackends constructed from now on (tests select the reference).
void set_default_cpu_force_loop(CpuForceLoop loop);
CpuForceLoop default_cpu_force_loop();
/// "fast", "ordered", "reference" or "pair-once".
const char* cpu_force_loop_name(CpuForceLoop loop);

template <int D>
class CpuBackend final : public Backend<D> {
 public:
  explicit CpuBackend(ParticleArrays<D> particles);

  const char* name() const override { return "cpu"; }
  ParticleArrays<D>& host_particles() override { return particles_; }
  void sync_to_host() override {}
  void sync_to_device() override {}
  std::size_t size() const override { return particles_.size(); }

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
  void set_parallel_cells(const OwnedCells<D>* owned) override;
  void drop_halos() override;
  void set_bed_column_reduction(BedColumnReduction<D> reduce) override { bed_reduction_ = std::move(reduce); }

  const CellGrid<D>& grid() const { return grid_; }
  CpuForceLoop force_loop() const { return force_loop_; }
  void set_force_loop(CpuForceLoop loop) { force_loop_ = loop; }

 private:
  template <class T>
  RateSummary rates_in(const PhysicsParams<D>& params);  // pair terms in T
  /// mDBC: the walls' state from their ghost nodes (backends/wall_extrapolation.hpp).
  void extrapolate_walls(const PhysicsParams<D>& params);
  /// mDBC: the normal of moving wall particle i turned with its body as of
  /// the last move_boundaries (none without a body or a normal).
  void turn_wall_normal(std::size_t i);

  ParticleArrays<D> particles_;
  CellGrid<D> grid_;
  FastRatesScratch<D> fast_;
  std::vector<Vec<D>> shift_;  // compute_shifting's displacements, per particle
  std::vector<std::uint64_t> wall_fluid_cells_;  // extrapolate_walls' fluid bits of grid_ (neighbors/fluid_cells.hpp)
  CpuForceLoop force_loop_ = default_cpu_force_loop();
  CellGridShape<D> sort_shape_{};  // the last sort's whole grid (not cut to the occupied cells): bed columns
  std::vector<BodyMotionState> bodies_;  // the last move_boundaries'
  std::vector<int> slot_of_mk_;
  // Parallel runs: own cells, and per particle (after a sort) 1 for a halo copy.
  bool parallel_ = false;
  OwnedCells<D> owned_{};
  std::vector<std::uint8_t> halo_;
  CpuForceLoop serial_loop_ = force_loop_;  // the loop outside parallel runs
  BedColumnReduction<D> bed_reduction_;  // parallel runs with bed friction
};

extern template class CpuBackend<2>;
extern template class CpuBackend<3>;

}  // namespace damsph
