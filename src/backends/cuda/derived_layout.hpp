// Where the CUDA backend keeps its derived fields (plain C++, so that the
// layout is tested without a GPU: tests/test_cuda_layout.cpp).
//
// The derived fields (acceleration, density rate, sound speed, P / rho^2)
// are stored in the run's pair scalar S, as the CPU stores them (float in
// mixed precision), and recomputed after every sort. So they share their
// memory with the sort's scratch: two blocks, `spare` (one Vec<D> of
// doubles per particle, the size of a vector field, so that the sort
// gathers position, velocity and velocity_old into it and swaps the
// buffers) and `extra` (the derived fields that do not fit in spare, and at
// least the sort's order, 4 bytes per particle, which must outlive the
// gathers through spare). Each field is one array of `capacity` elements
// starting at `offset * capacity` bytes into its block.
#pragma once

#include <algorithm>
#include <cstddef>

namespace damsph::cuda {

struct DerivedSlot {
  int block = 0;            // 0: spare, 1: extra
  std::size_t offset = 0;   // bytes per particle before the array in its block
};

struct DerivedLayout {
  std::size_t spare_bytes = 0;  // per particle: sizeof(Vec<D>) = 8 D
  std::size_t extra_bytes = 0;  // per particle: the rest of the fields, at least kOrderBytes
  DerivedSlot acceleration, density_rate, sound_speed, pressure_term;
  static constexpr std::size_t kOrderBytes = 4;  // the sort's order (uint32) at offset 0 of extra
  /// The sort's keys (two arrays) and the alternate order (one), 4 bytes
  /// per particle each, at offsets 0, 4 and 8 of spare.
  static constexpr std::size_t kSortSpareBytes = 12;
};

/// The layout for D dimensions and derived fields of scalar_bytes (4 or 8)
/// bytes: the acceleration (D scalars) first in spare, then the density
/// rate, the sound speed and P / rho^2 in spare while they fit, else in extra.
inline DerivedLayout derived_layout(int dimension, std::size_t scalar_bytes) {
  DerivedLayout l;
  l.spare_bytes = 8 * static_cast<std::size_t>(dimension);
  l.acceleration = DerivedSlot{0, 0};
  std::size_t spare_used = scalar_bytes * static_cast<std::size_t>(dimension), extra_used = 0;
  for (DerivedSlot* s : {&l.density_rate, &l.sound_speed, &l.pressure_term}) {
    if (spare_used + scalar_bytes <= l.spare_bytes) {
      *s = DerivedSlot{0, spare_used};
      spare_used += scalar_bytes;
    } else {
      *s = DerivedSlot{1, extra_used};
      extra_used += scalar_bytes;
    }
  }
  l.extra_bytes = std::max(extra_used, DerivedLayout::kOrderBytes);
  return l;
}

}  // namespace damsph::cuda
