#include "app/experiment_maps.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/io_error.hpp"
#include "post/front_curves.hpp"
#include "post/map_envelope.hpp"

namespace damsph {
namespace {

bool same_grid(const GridSpec& a, const GridSpec& b) {
  const double tol = 1e-6 * a.cell;
  return a.nx == b.nx && a.ny == b.ny && std::abs(a.cell - b.cell) <= tol && std::abs(a.x0 - b.x0) <= tol &&
         std::abs(a.y0 - b.y0) <= tol;
}

std::string grid_text(const GridSpec& g) {
  return fmt::format("{} x {} cells of {} m from ({}, {})", g.nx, g.ny, g.cell, g.x0, g.y0);
}

}  // namespace

ExperimentDepth open_experiment_depth(const std::string& dir, double fps) {
  if (!(fps > 0)) throw std::invalid_argument("the camera's frame rate must be positive");
  ExperimentDepth e;
  e.dir = dir;
  e.fps = fps;
  e.instants = list_map_instants(dir, "depth");
  e.grid = read_raster_file(e.instants.front().path).band("depth").grid;
  return e;
}

Raster read_experiment_depth(const ExperimentDepth& e, const MapInstantFile& f) {
  Raster r = read_raster_file(f.path).band("depth");
  if (!same_grid(r.grid, e.grid))
    throw IoError(fmt::format("{}: a grid of {}, but {} has {}; the maps of one experiment share a grid", f.path,
                              grid_text(r.grid), e.instants.front().path, grid_text(e.grid)));
  return r;
}

ExperimentFlow experiment_flow(const ExperimentDepth& e, const ExperimentFlowOptions& o) {
  if (!(o.wet_depth > 0)) throw std::invalid_argument("the wet depth must be positive");
  ExperimentFlow f{FrontArrival(e.grid), FrontCelerity{Raster(e.grid), Raster(e.grid), Raster(e.grid), Raster(e.grid)}, 0,
                   0, ""};
  // What the camera sees: the cells with a depth in the first map (masks
  // and the frame's border are the same in every frame).
  const Raster first = read_experiment_depth(e, e.instants.front());
  std::vector<CellState> state(e.grid.size());
  if (o.fronts.empty()) {
    f.source = fmt::format("the depth maps of {} (wet above {} m)", e.dir, o.wet_depth);
    for (const MapInstantFile& m : e.instants) {
      const Raster d = &m == &e.instants.front() ? first : read_experiment_depth(e, m);
      for (std::size_t k = 0; k < state.size(); ++k)
        state[k] = d.values[k] == kMapNoData ? CellState::unseen
                                             : d.values[k] > o.wet_depth ? CellState::wet : CellState::dry;
      f.arrival.add(e.time(m), state);
    }
  } else {
    f.source = fmt::format("the fronts of {}", o.fronts);
    for (const FrontInstant& front : read_front_csv(o.fronts)) {
      const std::vector<char> inside = inside_mask(front.lines, e.grid);
      for (std::size_t k = 0; k < state.size(); ++k)
        state[k] = first.values[k] == kMapNoData ? CellState::unseen : inside[k] ? CellState::wet : CellState::dry;
      f.arrival.add(front.time, state);
    }
  }
  for (double t : f.arrival.time().values) f.wet_cells += t != kMapNoData;
  f.radius = o.radius > 0 ? o.radius : std::max(4 * e.grid.cell, f.arrival.travel());
  f.celerity = front_celerity(f.arrival, f.radius);
  return f;
}

ColumnFields experiment_fields(const Raster& depth, const FrontCelerity& c) {
  const GridSpec& g = depth.grid;
  ColumnFields f{Raster(g, kMapNoData), Raster(g, 0), Raster(g, 0), Raster(g, 0), Raster(g, 0)};
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double h = depth.values[k], u = c.speed.values[k];
    if (h == kMapNoData || u == kMapNoData) continue;
    f.depth.values[k] = h;
    f.velocity_x.values[k] = c.velocity_x.values[k];
    f.velocity_y.values[k] = c.velocity_y.values[k];
    f.speed.values[k] = u;
    f.unit_discharge.values[k] = u * std::max(h, 0.0);
  }
  return f;
}

}  // namespace damsph
