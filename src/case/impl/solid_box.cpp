// See solid_box.hpp for the rule and where it comes from.
#include "case/impl/solid_box.hpp"

#include <cmath>

namespace damsph::case_impl {

namespace {
// Columns of the vertical faces within this distance of the section's
// diagonal are drawn (dp units). The 60 boxes of the table bracket it to
// [0.5988, 0.6075) dp; the boxes with 3-4-5 sides sit on it.
constexpr double diagonal_reach = 0.6;
}  // namespace

SolidBoxNodes solid_box_nodes(const IndexBox& corners, double dp) {
  SolidBoxNodes nodes;
  const Index3& lo = corners.low;
  const Index3& hi = corners.high;
  nodes.inner = {{lo[0] + 1, lo[1] + 1, lo[2] + 1}, {hi[0] - 1, hi[1] - 1, hi[2] - 1}};
  if (hi[2] - lo[2] < 2 || hi[0] < lo[0] || hi[1] < lo[1]) {
    nodes.inner.high[2] = nodes.inner.low[2] - 1;  // no inner layer: nothing at all
    return nodes;
  }
  // Positions relative to pointmin, in this order: the ties at exactly
  // diagonal_reach come out as GenCase's do (see solid_box.hpp).
  const auto at = [dp](std::int64_t i) { return static_cast<double>(i) * dp; };
  const double dx = at(hi[0]) - at(lo[0]), dy = at(hi[1]) - at(lo[1]);
  const double length = std::sqrt(dx * dx + dy * dy);
  const auto near_diagonal = [&](std::int64_t i, std::int64_t j) {
    if (length == 0) return true;
    const double cross = (at(i) - at(lo[0])) * dy - (at(j) - at(lo[1])) * dx;
    return std::abs(cross) / length <= diagonal_reach * dp;
  };
  const auto consider = [&](std::int64_t i, std::int64_t j) {
    if (near_diagonal(i, j)) nodes.face_columns.push_back({i, j});
  };
  // Each column of the vertical faces once: the two x faces whole, then
  // the two y faces without their ends.
  for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
    consider(lo[0], j);
    if (hi[0] != lo[0]) consider(hi[0], j);
  }
  for (std::int64_t i = lo[0] + 1; i < hi[0]; ++i) {
    consider(i, lo[1]);
    if (hi[1] != lo[1]) consider(i, hi[1]);
  }
  return nodes;
}

}  // namespace damsph::case_impl
