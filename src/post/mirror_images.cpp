#include "post/mirror_images.hpp"

namespace damsph {

namespace {
/// The fields both kinds of particle set share, images appended.
template <class Particles>
void append_images(const Particles& half, Particles& full) {
  const std::size_t n = half.size();
  for (std::size_t i = 0; i < n; ++i) {
    full.position.push_back({half.position[i][0], -half.position[i][1], half.position[i][2]});
    full.velocity.push_back({half.velocity[i][0], -half.velocity[i][1], half.velocity[i][2]});
    full.density.push_back(half.density[i]);
    full.pressure.push_back(half.pressure[i]);
    full.id.push_back(half.id[i]);
  }
}
}  // namespace

SnapshotData with_mirror_images(const SnapshotData& half) {
  SnapshotData full = half;
  append_images(half, full);
  full.mk.insert(full.mk.end(), half.mk.begin(), half.mk.end());
  full.kind.insert(full.kind.end(), half.kind.begin(), half.kind.end());
  return full;
}

FluidSample with_mirror_images(const FluidSample& half) {
  FluidSample full = half;
  append_images(half, full);
  return full;
}

}  // namespace damsph
