#include "post/front_celerity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "post/distance_transform.hpp"
#include "post/map_envelope.hpp"

namespace damsph {

FrontArrival::FrontArrival(const GridSpec& grid)
    : time_(grid, kMapNoData), interpolated_(grid.size(), 0), previous_(grid.size(), CellState::unseen) {}

void FrontArrival::add(double time, const std::vector<CellState>& state) {
  const GridSpec& g = time_.grid;
  if (state.size() != g.size()) throw std::invalid_argument("FrontArrival::add: a state of another grid");
  if (instants_ > 0 && !(time > previous_time_))
    throw std::invalid_argument("FrontArrival::add: instants must come in increasing time");
  std::vector<char> arriving(g.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (state[k] == CellState::wet && time_.values[k] == kMapNoData) {
      arriving[k] = 1;
      any = true;
    }
  if (any && instants_ == 0) {
    for (std::size_t k = 0; k < g.size(); ++k)
      if (arriving[k]) time_.values[k] = time;  // wet from the start: no time of arrival seen
  } else if (any) {
    // The area reached by the previous instant, and the area not reached by this one.
    std::vector<char> reached(g.size(), 0), unreached(g.size(), 0);
    for (std::size_t k = 0; k < g.size(); ++k) {
      reached[k] = time_.values[k] != kMapNoData;
      unreached[k] = state[k] == CellState::dry && !reached[k];
    }
    const std::vector<double> to_reached = squared_distance_to_set(reached, g.nx, g.ny);
    const std::vector<double> to_unreached = squared_distance_to_set(unreached, g.nx, g.ny);
    const double dt = time - previous_time_;
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (!arriving[k]) continue;
      if (!std::isfinite(to_reached[k]) || !std::isfinite(to_unreached[k])) {
        time_.values[k] = time;  // the water's first appearance, or nothing dry left to run into
        continue;
      }
      // Centre to centre, less half a cell: the distances to the edges.
      const double a = std::sqrt(to_reached[k]) - 0.5, b = std::sqrt(to_unreached[k]) - 0.5;
      time_.values[k] = previous_time_ + dt * a / (a + b);
      interpolated_[k] = 1;
      travel_.push_back((a + b) * g.cell);
    }
  }
  previous_ = state;
  previous_time_ = time;
  ++instants_;
}

double FrontArrival::travel() const {
  if (travel_.empty()) return 0;
  std::vector<double> t = travel_;
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

FrontCelerity front_celerity(const FrontArrival& arrival, double radius, int min_cells) {
  const Raster& t = arrival.time();
  const GridSpec& g = t.grid;
  if (!(radius >= g.cell)) throw std::invalid_argument("front celerity: the fitting radius must be at least one cell");
  if (min_cells < 3) throw std::invalid_argument("front celerity: a plane needs at least 3 cells");
  FrontCelerity out{Raster(g, kMapNoData), Raster(g, kMapNoData), Raster(g, kMapNoData), Raster(g, 0)};
  const int reach = static_cast<int>(std::floor(radius / g.cell + 1e-9));
  const double r2 = (radius / g.cell) * (radius / g.cell) + 1e-9;
  const std::vector<char>& use = arrival.interpolated();
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t c = static_cast<std::size_t>(iy) * g.nx + ix;
      if (!use[c]) continue;
      // Sums about the cell: offsets in m, times relative to the cell's.
      double n = 0, sx = 0, sy = 0, st = 0, sxx = 0, sxy = 0, syy = 0, sxt = 0, syt = 0;
      for (int dy = -reach; dy <= reach; ++dy) {
        const int jy = iy + dy;
        if (jy < 0 || jy >= g.ny) continue;
        for (int dx = -reach; dx <= reach; ++dx) {
          const int jx = ix + dx;
          if (jx < 0 || jx >= g.nx || dx * dx + dy * dy > r2) continue;
          const std::size_t k = static_cast<std::size_t>(jy) * g.nx + jx;
          if (!use[k]) continue;
          const double x = dx * g.cell, y = dy * g.cell, v = t.values[k] - t.values[c];
          n += 1;
          sx += x; sy += y; st += v;
          sxx += x * x; sxy += x * y; syy += y * y;
          sxt += x * v; syt += y * v;
        }
      }
      if (n < min_cells) continue;
      const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
      const double cxt = sxt - sx * st / n, cyt = syt - sy * st / n;
      const double det = cxx * cyy - cxy * cxy;
      if (!(det > 1e-6 * (cxx + cyy) * (cxx + cyy))) continue;  // the cells lie (nearly) on a line
      const double gx = (cyy * cxt - cxy * cyt) / det, gy = (cxx * cyt - cxy * cxt) / det;
      const double g2 = gx * gx + gy * gy;
      if (!(g2 > 0) || !std::isfinite(g2)) continue;
      out.speed.values[c] = 1 / std::sqrt(g2);
      out.velocity_x.values[c] = gx / g2;
      out.velocity_y.values[c] = gy / g2;
      out.cells.values[c] = n;
    }
  return out;
}

}  // namespace damsph
