// Node membership (inferred from GenCase's particle counts, see
// particle_builder.cpp): the lattice is anchored at pointmin, and a shape's
// bound at coordinate x lies on the node round((x - pointmin) / dp).
#include "case/impl/lattice.hpp"

#include <algorithm>
#include <cmath>

#include "case/impl/number_text.hpp"

namespace damsph::case_impl {

namespace {
// A node within 1e-6 dp of pointmax still counts as inside the definition
// (so that pointmax = pointmin + n dp keeps its last node despite rounding).
constexpr double inside_tolerance = 1e-6;
constexpr double max_nodes = 4.0e18;  // keys are 64-bit
}  // namespace

Lattice::Lattice(const Point3& pointmin, const Point3& pointmax, double dp, bool two_d,
                 const SourceLocation& where)
    : pointmin_(pointmin), dp_(dp), two_d_(two_d) {
  double total = 1;
  for (int d = 0; d < 3; ++d) {
    const double steps = std::floor((pointmax[d] - pointmin[d]) / dp + inside_tolerance);
    total *= steps + 1;
    if (!(total < max_nodes)) {
      throw CaseError(where, "the definition holds about " + number_text(total) +
                                 " lattice nodes, too many to index; reduce pointmax - pointmin "
                                 "or raise dp");
    }
    count_[d] = static_cast<std::int64_t>(steps) + 1;
  }
  if (two_d_) count_[1] = 1;
}

std::int64_t Lattice::nearest_index(int axis, double x) const {
  if (two_d_ && axis == 1) return 0;
  // Clamped so that far-away coordinates cannot overflow the cast.
  const double index = std::floor((x - pointmin_[axis]) / dp_ + 0.5);
  return static_cast<std::int64_t>(std::clamp(index, -max_nodes, max_nodes));
}

std::int64_t Lattice::true_index(int axis, double x) const {
  const double index = std::floor((x - pointmin_[axis]) / dp_ + 0.5);
  return static_cast<std::int64_t>(std::clamp(index, -max_nodes, max_nodes));
}

Index3 Lattice::nearest_node(const Point3& p) const {
  return {nearest_index(0, p[0]), nearest_index(1, p[1]), nearest_index(2, p[2])};
}

IndexBox Lattice::nearest_box(const Point3& low, const Point3& high) const {
  return {nearest_node(low), nearest_node(high)};
}

IndexBox Lattice::clipped(const IndexBox& box) const {
  IndexBox result = box;
  for (int d = 0; d < 3; ++d) {
    if (result.low[d] < 0) result.low[d] = 0;
    if (result.high[d] > count_[d] - 1) result.high[d] = count_[d] - 1;
  }
  return result;
}

Point3 Lattice::position(const Index3& n) const {
  Point3 p;
  for (int d = 0; d < 3; ++d) p[d] = pointmin_[d] + static_cast<double>(n[d]) * dp_;
  return p;
}

Index3 Lattice::index_of(std::uint64_t key) const {
  const auto nx = static_cast<std::uint64_t>(count_[0]);
  const auto ny = static_cast<std::uint64_t>(count_[1]);
  return {static_cast<std::int64_t>(key % nx), static_cast<std::int64_t>((key / nx) % ny),
          static_cast<std::int64_t>(key / nx / ny)};
}

void Lattice::paint(const Index3& n, const Pen& pen) {
  switch (pen.ink) {
    case Pen::Ink::Void: nodes_.erase(key(n)); break;
    case Pen::Ink::Fluid: nodes_[key(n)] = {pen.mk, true}; break;
    case Pen::Ink::Bound: nodes_[key(n)] = {pen.mk, false}; break;
    case Pen::Ink::None: break;
  }
  if (nodes_.size() > node_limit_) throw NodeLimitReached{nodes_.size()};
}

}  // namespace damsph::case_impl
