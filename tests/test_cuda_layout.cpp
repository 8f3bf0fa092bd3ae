// The CUDA backend's layout of its derived fields (derived_layout.hpp), which
// this test checks on any machine: in each block the arrays of a capacity of
// particles do not overlap and fit, each is aligned for its scalar, the
// sort's scratch (keys and alternate order in spare, the order in extra)
// fits, and the bytes per particle are the documented ones (123 B in 3D in
// mixed precision: docs/performance.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "backends/cuda/derived_layout.hpp"

namespace damsph::cuda {
namespace {

void check_layout(int dimension, std::size_t scalar) {
  const DerivedLayout l = derived_layout(dimension, scalar);
  EXPECT_EQ(l.spare_bytes, 8u * dimension);  // a vector field's size: spare swaps with them
  struct Array {
    DerivedSlot slot;
    std::size_t bytes;  // per particle
  };
  const std::vector<Array> arrays = {{l.acceleration, scalar * dimension},
                                     {l.density_rate, scalar},
                                     {l.sound_speed, scalar},
                                     {l.pressure_term, scalar}};
  std::size_t total = 0;
  for (int block = 0; block < 2; ++block) {
    std::vector<std::pair<std::size_t, std::size_t>> used;
    for (const Array& a : arrays)
      if (a.slot.block == block) used.emplace_back(a.slot.offset, a.slot.offset + a.bytes);
    std::sort(used.begin(), used.end());
    const std::size_t size = block == 0 ? l.spare_bytes : l.extra_bytes;
    for (std::size_t k = 0; k < used.size(); ++k) {
      EXPECT_LE(used[k].second, size) << "block " << block;
      if (k > 0) {
        EXPECT_LE(used[k - 1].second, used[k].first) << "overlap in block " << block;
      }
      // An array starts at offset * capacity bytes: aligned for its scalar
      // whatever the capacity when the offset is a multiple of the scalar.
      EXPECT_EQ(used[k].first % scalar, 0u);
      total += used[k].second - used[k].first;
    }
  }
  EXPECT_EQ(total, scalar * (dimension + 3));  // every field placed once
  EXPECT_GE(l.extra_bytes, DerivedLayout::kOrderBytes);
  EXPECT_LE(DerivedLayout::kSortSpareBytes, l.spare_bytes);
  // Nothing wasted: extra holds what spare cannot, or the order alone.
  EXPECT_EQ(l.spare_bytes + l.extra_bytes,
            std::max(l.spare_bytes + DerivedLayout::kOrderBytes, scalar * (dimension + 3)));
}

TEST(CudaDerivedLayout, FitsAndDoesNotOverlap) {
  for (int d : {2, 3})
    for (std::size_t s : {sizeof(float), sizeof(double)}) {
      SCOPED_TRACE(testing::Message() << d << "D, " << s << "-byte scalar");
      check_layout(d, s);
    }
}

TEST(CudaDerivedLayout, BytesPerParticle) {
  // State 24 D + 16, labels 7, derived and scratch spare + extra.
  const auto per_particle = [](int d, std::size_t s) {
    const DerivedLayout l = derived_layout(d, s);
    return 24u * d + 16 + 7 + l.spare_bytes + l.extra_bytes;
  };
  EXPECT_EQ(per_particle(3, sizeof(float)), 123u);
  EXPECT_EQ(per_particle(2, sizeof(float)), 91u);
  EXPECT_EQ(per_particle(3, sizeof(double)), 143u);
  EXPECT_EQ(per_particle(2, sizeof(double)), 111u);
}

}  // namespace
}  // namespace damsph::cuda
