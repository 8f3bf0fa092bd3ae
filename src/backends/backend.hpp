// The narrow interface between the solver and a backend (CPU now, CUDA and
// others later). A backend owns the particle arrays in its memory space and
// runs the loops; the physics comes from src/physics, identical everywhere.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/bed_columns.hpp"
#include "backends/particle_arrays.hpp"
#include "neighbors/cell_grid.hpp"
#include "physics/motion.hpp"
#include "physics/parameters.hpp"

namespace damsph {

template <int D>
struct DomainBox {
  Vec<D> lo, hi;
};

/// Reductions over the fluid particles after an evaluation of the rates.
struct RateSummary {
  Real min_force_dt = 1e30;    // min_a sqrt(h / |f_a|)
  Real min_courant_dt = 1e30;  // min_a h / (c_a + max_b |mu_ab|)
  Real max_acceleration = 0;   // max_a |f_a| (m/s2)
  std::int64_t non_finite = -1;  // index of a particle with a non-finite rate, or -1
};

/// The state of one moving body at a time: positions are transform(reference),
/// velocities v + w u x (x - p).
struct BodyMotionState {
  Rigid3 transform = Rigid3::identity();
  double linear_velocity[3] = {0, 0, 0};
  double angular_velocity = 0;
  double axis_point[3] = {0, 0, 0};
  double axis_direction[3] = {0, 0, 1};
};

enum class ExclusionReason : std::uint8_t {
  None = 0,
  OutOfDomain = 1,
  DensityOutOfRange = 2,
  TooFast = 3,  // moved more than 0.9 cell in one step
  NotFinite = 4,
};

template <int D>
struct ExclusionLimits {
  DomainBox<D> domain;
  Real density_min, density_max;
  Real max_displacement;  // per step (m)
};

/// A parallel run's own cells: the box [lo, hi) of the global cell grid
/// (src/parallel/decomposition.hpp) whose particles this process owns; the
/// others it holds are halo copies, whose rates are not computed.
template <int D>
struct OwnedCells {
  int lo[D], hi[D];
};

template <int D>
class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;

  /// The particles as host arrays: valid after sync_to_host(); after changing
  /// them, call sync_to_device(). (The CPU backend works on them in place.)
  virtual ParticleArrays<D>& host_particles() = 0;
  virtual void sync_to_host() = 0;
  virtual void sync_to_device() = 0;
  virtual std::size_t size() const = 0;

  /// Sorts the particles by cell and builds the cell ranges.
  virtual void sort(const CellGridShape<D>& shape) = 0;
  /// Sound speed, P / rho^2, acceleration and density rate of every particle
  /// at the current state (after sort()).
  virtual RateSummary compute_rates(const PhysicsParams<D>& params) = 0;

  /// Particle shifting (physics/shifting.hpp): every fluid particle's
  /// displacement over dt from the present state (after compute_rates, in
  /// its order), kept until apply_shifting adds it to the positions (and
  /// reflects a particle it takes below the symmetry plane y = 0).
  virtual void compute_shifting(const PhysicsParams<D>& params, Real dt) = 0;
  virtual void apply_shifting(bool mirror_y0) = 0;

  /// Symplectic: saves r, v, rho as the state at t^n, then the predictor.
  virtual void symplectic_predictor(Real dt, Real rho0) = 0;
  virtual void symplectic_corrector(Real dt, Real rho0, bool mirror_y0) = 0;
  /// Verlet (Euler every VerletSteps when euler is true).
  virtual void verlet_step(Real dt, bool euler, Real rho0, bool mirror_y0) = 0;

  /// Puts the moving boundaries at the given states; slot_of_mk[mk] indexes
  /// bodies (or -1 for an mk without motion).
  virtual void move_boundaries(const std::vector<BodyMotionState>& bodies,
                               const std::vector<int>& slot_of_mk, Real plane_y) = 0;

  /// Indices (ascending) and reasons of particles that must be excluded
  /// (after a corrector or a Verlet step: the displacement it tests is the
  /// step's, which the integration leaves in sound_speed).
  virtual void flag_exclusions(const ExclusionLimits<D>& limits, std::vector<std::uint32_t>& index,
                               std::vector<ExclusionReason>& reason) = 0;
  /// Removes the particles at the given ascending indices, keeping the order of the rest.
  virtual void remove(const std::vector<std::uint32_t>& index) = 0;

  /// Parallel runs (src/parallel): from the next sort on, each cell's
  /// particles in id order (an order that does not depend on how the
  /// particles are split over processes), and the particles outside `owned`
  /// (halo copies) left out of the reductions (null: none). With the same
  /// order in every cell, each own particle's sums run in the order one
  /// process gives them: N processes give one process's result to the bit.
  /// Backends without it throw std::logic_error.
  virtual void set_parallel_cells(const OwnedCells<D>* owned) {
    (void)owned;
    throw std::logic_error(std::string("backend '") + name() + "' does not run in parallel runs yet");
  }
  /// Drops the particles outside the owned cells (after compute_rates, or
  /// after compute_shifting: their rates and shifts, and those of the rest,
  /// stay aligned with them).
  virtual void drop_halos() { throw std::logic_error("drop_halos: not a parallel backend"); }
  /// Parallel runs with bed friction: `reduce` combines the water columns
  /// this process sums over its own particles with the other processes'
  /// (backends/bed_columns.hpp) before the friction is applied.
  virtual void set_bed_column_reduction(BedColumnReduction<D> reduce) {
    (void)reduce;
    throw std::logic_error(std::string("backend '") + name() + "' does not take bed friction in parallel runs yet");
  }
};

}  // namespace damsph
