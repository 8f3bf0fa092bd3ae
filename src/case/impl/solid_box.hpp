// GenCase's solid box when the draw mode is not "full": the rule measured on
// GenCase v5.0's particles (../shared/reference/gencase-oracle, 60 random
// fluid boxes: count and first/last node on each axis all matched; see
// docs/case-format.md, "How GenCase places the nodes").
//
// The box's corners go to their nearest nodes (X0..X1, Y0..Y1, Z0..Z1, as
// in full mode). The nodes strictly inside that node box are drawn; the
// nodes on its faces are not, except on the four vertical faces the columns
// (i, j) that lie within 0.6 dp of the diagonal from (X0, Y0) to (X1, Y1) of
// the horizontal section, for the same inner layers Z0 + 1 .. Z1 - 1. The
// exception looks like the trace of a vertical ray test through the two
// triangles of the box's top and bottom faces; whatever GenCase does inside,
// this is what its output shows (2 to 10 columns, more for long thin boxes).
// Distances of exactly 0.6 dp (boxes with 3-4-5 sides) are decided by the
// double rounding of the expression in solid_box.cpp, which reproduces the
// three such boxes of the table.
#pragma once

#include <vector>

#include "case/impl/lattice.hpp"

namespace damsph::case_impl {

/// The nodes of a solid box: a block of whole columns plus single columns
/// on the vertical faces, both over the layers of `inner`.
struct SolidBoxNodes {
  IndexBox inner;                        // X0+1..X1-1, Y0+1..Y1-1, Z0+1..Z1-1 (may be empty)
  std::vector<std::array<std::int64_t, 2>> face_columns;  // (i, j) on the vertical faces
};

/// The rule above for the node box `corners` (the nearest nodes of the box's
/// corners) on a lattice of spacing dp (3D only: a 2D case has no such data).
SolidBoxNodes solid_box_nodes(const IndexBox& corners, double dp);

}  // namespace damsph::case_impl
