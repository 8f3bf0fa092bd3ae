// One bit per cell of a sorted cell grid: whether the cell holds a fluid
// particle. The gathers whose sums only fluid neighbours enter (a wall
// particle's rates in the fast loops, the mDBC ghost nodes) leave out the
// rows of cells without fluid: the same terms in the same order, so the
// same bits, and no scan of the wall particles away from the water.
#pragma once

#include <cstdint>

#include "physics/host_device.hpp"

namespace damsph {

/// Whether any of the cells [first, last) (at most 64) holds fluid; bits
/// has 64 cells per word and one word past the last cell's (this may read
/// the word after the last).
DAMSPH_HD inline bool any_fluid_cell(const std::uint64_t* bits, std::int64_t first, std::int64_t last) {
  const int count = static_cast<int>(last - first);
  const std::int64_t word = first >> 6;
  const int offset = static_cast<int>(first & 63);
  std::uint64_t v = bits[word] >> offset;
  if (offset + count > 64) v |= bits[word + 1] << (64 - offset);
  const std::uint64_t mask = count >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
  return (v & mask) != 0;
}

}  // namespace damsph
