// A symmetric half run (Symmetry 1, the solver's plane y = 0) seen as the
// full run: its particles followed by their mirror images across y = 0
// (y and v_y negated, every other field copied), in the same order. The
// post-processing tools that read a half run read this, so that what lies
// near or across the plane is the full run's.
#pragma once

#include "io/snapshot.hpp"
#include "post/fluid_sample.hpp"

namespace damsph {

SnapshotData with_mirror_images(const SnapshotData& half);
FluidSample with_mirror_images(const FluidSample& half);

}  // namespace damsph
