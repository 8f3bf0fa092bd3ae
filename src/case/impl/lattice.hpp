// The GenCase lattice: nodes pointmin + (i, j, k) dp inside [pointmin,
// pointmax] (one y plane in 2D), and which of them hold a particle, of which
// mk. Later draws overwrite earlier ones on the same node, as in GenCase.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "case/case_spec.hpp"

namespace damsph::case_impl {

using Index3 = std::array<std::int64_t, 3>;

/// Inclusive index ranges along x, y, z.
struct IndexBox {
  Index3 low{}, high{};
  bool empty() const {
    return low[0] > high[0] || low[1] > high[1] || low[2] > high[2];
  }
  bool contains(const Index3& n) const {
    for (int d = 0; d < 3; ++d)
      if (n[d] < low[d] || n[d] > high[d]) return false;
    return true;
  }
};

/// Thrown by Lattice::paint when more nodes hold particles than the limit
/// allows (set_node_limit): the memory check of build_particles, which
/// turns it into a CaseError.
struct NodeLimitReached {
  std::size_t nodes;
};

/// What a node holds.
struct NodeOwner {
  std::uint16_t mk = 0;
  bool fluid = false;
};

/// The state of the geometry script: what the next draw writes.
struct Pen {
  enum class Ink { None, Fluid, Bound, Void };
  Ink ink = Ink::None;
  std::uint16_t mk = 0;
  DrawMode mode = DrawMode::Default;  // no setdrawmode yet
};

class Lattice {
 public:
  /// Throws CaseError at where if the lattice would be too large to index.
  Lattice(const Point3& pointmin, const Point3& pointmax, double dp, bool two_d,
          const SourceLocation& where);

  bool two_d() const { return two_d_; }
  double dp() const { return dp_; }
  const Index3& count() const { return count_; }
  IndexBox all() const { return {{0, 0, 0}, {count_[0] - 1, count_[1] - 1, count_[2] - 1}}; }

  /// The node nearest to coordinate x along axis (ties round up); 0 for y in 2D.
  std::int64_t nearest_index(int axis, double x) const;
  /// As nearest_index, also for y in 2D (where only index 0 is on the lattice):
  /// for shapes whose y extent matters in 2D (prisms, STL files: their cut by the plane).
  std::int64_t true_index(int axis, double x) const;
  const Point3& pointmin() const { return pointmin_; }
  Index3 nearest_node(const Point3& p) const;
  /// The nodes nearest to the ends of [low, high] on each axis; not clipped.
  IndexBox nearest_box(const Point3& low, const Point3& high) const;
  IndexBox clipped(const IndexBox& box) const;

  Point3 position(const Index3& n) const;
  Index3 index_of(std::uint64_t key) const;
  std::uint64_t key(const Index3& n) const {
    return static_cast<std::uint64_t>(n[0]) +
           static_cast<std::uint64_t>(count_[0]) *
               (static_cast<std::uint64_t>(n[1]) +
                static_cast<std::uint64_t>(count_[1]) * static_cast<std::uint64_t>(n[2]));
  }

  /// Writes the pen's ink at node n (Void erases), which must be on the lattice.
  void paint(const Index3& n, const Pen& pen);
  bool occupied(const Index3& n) const { return nodes_.count(key(n)) != 0; }
  /// What node n holds, or nullptr when it is empty.
  const NodeOwner* owner(const Index3& n) const {
    const auto found = nodes_.find(key(n));
    return found == nodes_.end() ? nullptr : &found->second;
  }
  /// Room for extra more nodes (never beyond the node limit).
  void reserve_more(std::size_t extra) { nodes_.reserve(std::min(nodes_.size() + extra, node_limit_)); }
  /// From now on paint throws NodeLimitReached when more than limit nodes
  /// would hold particles (none by default).
  void set_node_limit(std::size_t limit) { node_limit_ = limit; }
  /// Frees the nodes (the lattice's geometry stays: position, index_of).
  void release_nodes() { std::unordered_map<std::uint64_t, NodeOwner>().swap(nodes_); }
  const std::unordered_map<std::uint64_t, NodeOwner>& nodes() const { return nodes_; }

 private:
  Point3 pointmin_;
  double dp_;
  bool two_d_;
  Index3 count_{};
  std::unordered_map<std::uint64_t, NodeOwner> nodes_;
  std::size_t node_limit_ = static_cast<std::size_t>(-1);
};

}  // namespace damsph::case_impl
