#include "parallel/decomposition.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace damsph {

namespace {

template <int D>
struct Splitter {
  const AxisCounts<D>& counts;
  Decomposition<D>& out;

  void split(const CellBox<D>& box, int first, int ranks) {
    if (ranks == 1) {
      out.boxes[static_cast<std::size_t>(first)] = box;
      return;
    }
    // The axis along which the box's particles spread over the most cells
    // (first and last occupied cell); an empty box, or one whose particles
    // all sit in one cell on every axis, is cut along its longest side.
    int axis = -1, best_extent = 0;
    std::vector<std::int64_t> hist;
    for (int a = 0; a < D; ++a) {
      if (box.hi[a] - box.lo[a] < 2) continue;
      std::vector<std::int64_t> h = counts(box, a);
      int first_cell = -1, last_cell = -1;
      for (int k = 0; k < static_cast<int>(h.size()); ++k)
        if (h[static_cast<std::size_t>(k)] > 0) {
          if (first_cell < 0) first_cell = k;
          last_cell = k;
        }
      const int extent = first_cell < 0 ? 0 : last_cell - first_cell + 1;
      if (axis < 0 || extent > best_extent) {
        axis = a;
        best_extent = extent;
        hist = std::move(h);
      }
    }
    if (best_extent <= 1) {  // nothing to divide by count: the longest side
      int longest = -1;
      for (int a = 0; a < D; ++a)
        if (box.hi[a] - box.lo[a] >= 2 && (longest < 0 || box.hi[a] - box.lo[a] > box.hi[longest] - box.lo[longest]))
          longest = a;
      if (longest >= 0 && longest != axis) {
        axis = longest;
        hist = counts(box, axis);
      }
    }
    const int left_ranks = ranks / 2, right_ranks = ranks - left_ranks;
    if (axis < 0) {
      // One cell: the first rank takes it, the others own nothing.
      out.boxes[static_cast<std::size_t>(first)] = box;
      for (int r = first + 1; r < first + ranks; ++r) {
        CellBox<D> empty = box;
        for (int a = 0; a < D; ++a) empty.hi[a] = empty.lo[a];
        out.boxes[static_cast<std::size_t>(r)] = empty;
      }
      return;
    }
    const int length = box.hi[axis] - box.lo[axis];
    const std::int64_t total = std::accumulate(hist.begin(), hist.end(), std::int64_t{0});
    int cut = 1;
    if (total == 0) {
      cut = static_cast<int>(std::lround(static_cast<double>(length) * left_ranks / ranks));
    } else {
      // The first cell boundary whose prefix count is nearest the target.
      const double target = static_cast<double>(total) * left_ranks / ranks;
      double best = 1e300;
      std::int64_t prefix = 0;
      for (int k = 1; k < length; ++k) {
        prefix += hist[static_cast<std::size_t>(k - 1)];
        const double miss = std::abs(static_cast<double>(prefix) - target);
        if (miss < best) {
          best = miss;
          cut = k;
        }
      }
    }
    cut = std::clamp(cut, 1, length - 1);
    CellBox<D> left = box, right = box;
    left.hi[axis] = box.lo[axis] + cut;
    right.lo[axis] = box.lo[axis] + cut;
    split(left, first, left_ranks);
    split(right, first + left_ranks, right_ranks);
  }
};

}  // namespace

template <int D>
int Decomposition<D>::owner(const int* c) const {
  for (int r = 0; r < ranks(); ++r)
    if (boxes[static_cast<std::size_t>(r)].contains(c)) return r;
  return -1;
}

template <int D>
int Decomposition<D>::owner_of(const Vec<D>& x) const {
  int c[D];
  for (int a = 0; a < D; ++a) c[a] = shape.coordinate(x[a], a);
  return owner(c);
}

template <int D>
Decomposition<D> bisect(const CellGridShape<D>& shape, int ranks, const AxisCounts<D>& counts) {
  if (ranks < 1) throw std::invalid_argument("bisect: at least one rank");
  Decomposition<D> d;
  d.shape = shape;
  d.boxes.resize(static_cast<std::size_t>(ranks));
  CellBox<D> all;
  for (int a = 0; a < D; ++a) {
    all.lo[a] = 0;
    all.hi[a] = shape.dims[a];
  }
  Splitter<D>{counts, d}.split(all, 0, ranks);
  return d;
}

template <int D>
AxisCounts<D> local_axis_counts(const CellGridShape<D>& shape, const std::vector<Vec<D>>& position,
                                std::vector<std::int64_t> weight) {
  if (!weight.empty() && weight.size() != position.size())
    throw std::invalid_argument("local_axis_counts: one weight per particle");
  // The particles' cells, once.
  auto cells = std::make_shared<std::vector<std::array<int, D>>>(position.size());
  for (std::size_t i = 0; i < position.size(); ++i)
    for (int a = 0; a < D; ++a) (*cells)[i][static_cast<std::size_t>(a)] = shape.coordinate(position[i][a], a);
  auto weights = std::make_shared<const std::vector<std::int64_t>>(std::move(weight));
  return [cells, weights](const CellBox<D>& box, int axis) {
    std::vector<std::int64_t> h(static_cast<std::size_t>(std::max(0, box.hi[axis] - box.lo[axis])), 0);
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const auto& c = (*cells)[i];
      if (box.contains(c.data()))
        h[static_cast<std::size_t>(c[static_cast<std::size_t>(axis)] - box.lo[axis])] += weights->empty() ? 1 : (*weights)[i];
    }
    return h;
  };
}

LoadBalance load_balance(const std::vector<std::int64_t>& load) {
  LoadBalance b;
  b.load = load;
  if (load.empty()) return b;
  const double mean =
      static_cast<double>(std::accumulate(load.begin(), load.end(), std::int64_t{0})) / static_cast<double>(load.size());
  const double most = static_cast<double>(*std::max_element(load.begin(), load.end()));
  b.imbalance = mean > 0 ? most / mean - 1 : 0;
  return b;
}

std::string LoadBalance::describe() const {
  std::string s;
  for (std::size_t r = 0; r < load.size(); ++r) s += fmt::format("{}rank {}: {}", r ? ", " : "", r, load[r]);
  return s + fmt::format(" (max / mean - 1 = {:.1f} %)", 100 * imbalance);
}

template struct Decomposition<2>;
template struct Decomposition<3>;
template Decomposition<2> bisect<2>(const CellGridShape<2>&, int, const AxisCounts<2>&);
template Decomposition<3> bisect<3>(const CellGridShape<3>&, int, const AxisCounts<3>&);
template AxisCounts<2> local_axis_counts<2>(const CellGridShape<2>&, const std::vector<Vec<2>>&,
                                            std::vector<std::int64_t>);
template AxisCounts<3> local_axis_counts<3>(const CellGridShape<3>&, const std::vector<Vec<3>>&,
                                            std::vector<std::int64_t>);

}  // namespace damsph
