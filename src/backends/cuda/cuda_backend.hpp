// The CUDA backend: particles in GPU memory, one thread per particle in the
// gather form of the CPU backend, calling the same src/physics functions
// (compiled __host__ __device__). The sort by cell (cub radix sort, stable,
// so cell then current index, as the CPU's counting sort), the neighbour
// order and the arithmetic (double state and sums, pair terms in the run's
// pair precision, no FMA contraction) are the CPU's, so the CPU is an oracle
// for it (tests/test_backend_parity.cpp).
//
// This header is plain C++: the solver includes it without CUDA. Without
// CUDA compiled in, make_cuda_backend() throws BackendUnavailable.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "backends/backend.hpp"

namespace damsph {

/// The backend cannot run here: not compiled in, or no usable device.
class BackendUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why the CUDA backend cannot run in this process, or "" when it can.
std::string cuda_unavailable_reason();

/// The device the backend would use, e.g. "NVIDIA H100 80GB HBM3 (sm_90, 79.1 GiB)".
std::string cuda_device_description();

/// cudaMemGetInfo of the current device (bytes); both 0 without a device.
struct DeviceMemoryInfo {
  std::size_t free = 0, total = 0;
};
DeviceMemoryInfo cuda_memory_info();

/// The particles moved to GPU memory; throws BackendUnavailable.
template <int D>
std::unique_ptr<Backend<D>> make_cuda_backend(ParticleArrays<D> particles);

}  // namespace damsph
