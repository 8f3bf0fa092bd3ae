// `damsph lab compare`: an experiment (the outputs of `damsph lab fronts`
// and `damsph lab depth`) against a simulation run, camera frame N against
// the run at t = N / fps: the fronts' distances and wetted-area overlap
// (by `damsph front --experiment`), the sector speeds of both (by
// `damsph sectors`), and the depths of both (post/depth_comparison.hpp):
// maps of experiment - model per frame on the experiment's grid, at points
// and along lines, with figures by scripts/plot_lab_compare.py.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/experiment_maps.hpp"
#include "app/front_jobs.hpp"
#include "app/lab_jobs.hpp"
#include "app/map_input.hpp"
#include "app/python_script.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/snapshot.hpp"
#include "post/camera_instants.hpp"
#include "post/column_fields.hpp"
#include "post/depth_comparison.hpp"
#include "post/line_profile.hpp"
#include "post/map_envelope.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

// A CSV of damsph's form with '#' comment lines above the header, written atomically.
void write_commented_csv(const std::string& path, const std::vector<std::string>& comments,
                         const std::vector<CsvColumn>& columns, const std::vector<std::vector<std::string>>& rows) {
  std::string text;
  for (const std::string& c : comments) text += "# " + c + "\n";
  for (std::size_t k = 0; k < columns.size(); ++k)
    text += (k ? "," : "") + csv_cell(columns[k].unit.empty() ? columns[k].name : columns[k].name + " [" + columns[k].unit + "]");
  text += "\n";
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) text += (k ? "," : "") + csv_cell(row[k]);
    text += "\n";
  }
  write_file_atomically(path, text);
}

std::string number(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

// A comparison line: its stations, and the rows of its CSV over the frames.
struct ComparedLine {
  LineSpec spec;
  std::vector<ProfileStation> stations;
  std::vector<std::vector<std::string>> rows;
};

// The camera frames that lie within the run's time span (half a frame
// either side), each with its nearest snapshot; the others are named in a
// warning (a run shorter than the experiment would repeat its last snapshot).
std::vector<std::pair<MapInstantFile, AnalysisInstant>> matched_frames(const ExperimentDepth& x,
                                                                       const std::vector<SnapshotEntry>& snapshots) {
  std::vector<int> numbers;
  for (const MapInstantFile& f : x.instants) numbers.push_back(f.number);
  const std::vector<AnalysisInstant> a = analysis_instants(snapshots, x.fps, numbers);
  const double half = 0.5 / x.fps * (1 + 1e-9);
  std::vector<std::pair<MapInstantFile, AnalysisInstant>> out;
  int outside = 0, far = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].target_time < snapshots.front().time - half || a[k].target_time > snapshots.back().time + half) {
      ++outside;
      continue;
    }
    far += a[k].far;
    out.emplace_back(x.instants[k], a[k]);
  }
  if (outside)
    std::cerr << fmt::format("damsph lab compare: warning: {} of the {} depth frames lie outside the run's "
                             "snapshots ({} .. {} s) and are not compared\n",
                             outside, a.size(), snapshots.front().time, snapshots.back().time);
  if (far)
    std::cerr << fmt::format("damsph lab compare: warning: for {} frames the nearest snapshot is more than half a "
                             "frame away (the run's output interval is longer than the camera's); the model time "
                             "column says which snapshot each was compared with\n",
                             far);
  if (out.empty())
    throw std::runtime_error(fmt::format("{}: none of its {} depth frames lies within the run's snapshots ({} .. {} s) "
                                         "at {} frames/s; check --fps",
                                         x.dir, a.size(), snapshots.front().time, snapshots.back().time, x.fps));
  return out;
}

// What the depth comparison collects over the frames, for its files.
struct DepthComparison {
  std::vector<std::pair<double, double>> points;
  std::vector<ComparedLine> lines;
  std::vector<std::vector<std::string>> point_rows, summary_rows;
  std::string dir;      // OUT/depth
  std::string matched;  // which frame met which snapshot, for the CSV comments
};

DepthComparison parse_depth_comparison(const LabCompareOptions& o) {
  DepthComparison c;
  for (const std::string& p : o.points) {
    const std::vector<double> v = parse_numbers(p, 2, "--point");
    c.points.emplace_back(v[0], v[1]);
  }
  for (const std::string& text : o.lines) {
    ComparedLine l;
    try {
      l.spec = LineSpec::parse(text);
      l.stations = profile_stations(l.spec);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--line '{}': {} (give x1,y1,x2,y2[,half_width,step] in m)", text, e.what()));
    }
    c.lines.push_back(std::move(l));
  }
  c.dir = (fs::path(o.output_dir) / "depth").string();
  c.matched = fmt::format("camera frame N of {} against the snapshot of {} nearest to t = N / {} Hz", o.depth_dir,
                          o.run_dir, o.fps);
  return c;
}

// One frame: the difference map, its summary row, the points' and lines' rows.
void compare_frame(DepthComparison& c, const LabCompareOptions& o, const ExperimentDepth& x, const MapInstantFile& file,
                   double model_time, const ColumnSampler& sampler) {
  const GridSpec& grid = x.grid;
  const Raster model = column_fields(sampler, grid).depth;
  const Raster experiment = read_experiment_depth(x, file);
  const DepthDifference d = depth_difference(experiment, model, o.wet_depth);
  const std::string n = fmt::format("{}", file.number), t = number(x.time(file)), tm = number(model_time);
  write_raster_csv((fs::path(c.dir) / fmt::format("difference_{:04d}.csv", file.number)).string(), grid,
                   {{"experiment_depth", "m", &experiment}, {"model_depth", "m", &model},
                    {"experiment_minus_model", "m", &d.difference}});
  c.summary_rows.push_back({n, t, tm, fmt::format("{}", d.compared), fmt::format("{}", d.wet_experiment),
                            fmt::format("{}", d.wet_model), fmt::format("{}", d.wet_both), number(d.mean),
                            number(d.rms), number(d.max_abs)});
  for (const auto& [px, py] : c.points) {
    const double h = experiment_depth_at(experiment, px, py), m = sampler.at(px, py).depth;
    c.point_rows.push_back({n, t, tm, number(px), number(py), number(h), number(m), number(h - m)});
  }
  for (ComparedLine& l : c.lines) {
    const std::vector<ProfileValue> values =
        line_profile(l.stations, [&](double px, double py) { return sampler.at(px, py); });
    for (std::size_t k = 0; k < l.stations.size(); ++k) {
      const ProfileStation& st = l.stations[k];
      const double h = experiment_depth_at(experiment, st);
      l.rows.push_back({n, t, tm, number(st.s), number(st.x), number(st.y), number(h), number(values[k].depth),
                        number(h - values[k].depth)});
    }
  }
}

void write_depth_comparison(const DepthComparison& c, const LabCompareOptions& o, const GridSpec& grid) {
  write_commented_csv((fs::path(c.dir) / "difference.csv").string(),
                      {fmt::format("damsph lab compare: experiment - model water depth per frame on the experiment's "
                                   "grid ({} x {} cells of {:.12g} m), in difference_NNNN.csv; cells without an "
                                   "experiment value, or dry in both (depth <= {:.12g} m), are left out",
                                   grid.nx, grid.ny, grid.cell, o.wet_depth),
                       c.matched},
                      {{"instant", ""}, {"experiment time", "s"}, {"model time", "s"}, {"compared cells", ""},
                       {"experiment wet cells", ""}, {"model wet cells", ""}, {"wet in both", ""},
                       {"mean difference", "m"}, {"rms difference", "m"}, {"max abs difference", "m"}},
                      c.summary_rows);
  const std::vector<CsvColumn> depths{{"experiment depth", "m"}, {"model depth", "m"}, {"experiment - model", "m"}};
  if (!c.points.empty()) {
    std::vector<CsvColumn> columns{{"instant", ""}, {"experiment time", "s"}, {"model time", "s"}, {"x", "m"}, {"y", "m"}};
    columns.insert(columns.end(), depths.begin(), depths.end());
    write_commented_csv((fs::path(o.output_dir) / "depth_points.csv").string(),
                        {"damsph lab compare: water depth at points; experiment: interpolated among its cells, "
                         "model: the column depth at the point (as damsph depth)",
                         c.matched},
                        columns, c.point_rows);
  }
  if (c.lines.empty()) return;
  std::vector<std::vector<std::string>> table;
  for (std::size_t k = 0; k < c.lines.size(); ++k) {
    const LineSpec& l = c.lines[k].spec;
    table.push_back({fmt::format("{}", k + 1), number(l.x1), number(l.y1), number(l.x2), number(l.y2),
                     number(l.half_width), number(l.step)});
    std::vector<CsvColumn> columns{{"instant", ""}, {"experiment time", "s"}, {"model time", "s"},
                                   {"s", "m"},       {"x", "m"},               {"y", "m"}};
    columns.insert(columns.end(), depths.begin(), depths.end());
    write_commented_csv((fs::path(c.dir) / fmt::format("line_{}.csv", k + 1)).string(),
                        {fmt::format("damsph lab compare: line {} from ({}, {}) to ({}, {}) m, stations every {} m (s "
                                     "along the line), each the mean over a band of half-width {} m for experiment "
                                     "and model alike",
                                     k + 1, l.x1, l.y1, l.x2, l.y2, l.step, l.half_width),
                         c.matched},
                        columns, c.lines[k].rows);
  }
  write_commented_csv((fs::path(c.dir) / "lines.csv").string(), {"damsph lab compare: the lines of line_K.csv"},
                      {{"line", ""}, {"x1", "m"}, {"y1", "m"}, {"x2", "m"}, {"y2", "m"}, {"half_width", "m"}, {"step", "m"}},
                      table);
}

void compare_depths(const LabCompareOptions& o) {
  DepthComparison c = parse_depth_comparison(o);  // bad points and lines before any work
  const ExperimentDepth x = open_experiment_depth(o.depth_dir, o.fps);
  const GridSpec& grid = x.grid;
  MapInput input;
  input.run_dir = o.run_dir;
  input.output_dir = c.dir;
  input.overwrite = true;
  input.grid = {grid.x0, grid.y0, grid.x0 + grid.nx * grid.cell, grid.y0 + grid.ny * grid.cell, grid.cell};
  const MapRun run = open_map_run(input, "depth");
  // The model's water counts inside the camera's field only: the reservoir
  // behind its wall would otherwise reach into it through the kernel.
  ColumnOptions column = run.column;
  column.x_min = grid.x0;
  column.y_min = grid.y0;
  column.x_max = grid.x0 + grid.nx * grid.cell;
  column.y_max = grid.y0 + grid.ny * grid.cell;
  std::size_t loaded = static_cast<std::size_t>(-1);
  SnapshotData snapshot;
  const auto frames = matched_frames(x, run.snapshots);
  for (const auto& [file, instant] : frames) {
    const SnapshotEntry& e = run.snapshots[instant.snapshot];
    if (instant.snapshot != loaded) {
      snapshot = read_snapshot(e.path);
      loaded = instant.snapshot;
    }
    compare_frame(c, o, x, file, e.time, ColumnSampler(snapshot, run.constants, column));
  }
  write_depth_comparison(c, o, grid);
  if (o.plot && !run_plot_script("lab compare", "plot_lab_compare.py", {c.dir}))
    std::cerr << "damsph lab compare: the CSV files are complete; the figures can be drawn later with: "
                 "/usr/bin/python3 scripts/plot_lab_compare.py " << c.dir << "\n";
  std::cout << fmt::format("damsph lab compare: depths over {} frames on {} x {} cells, {} points, {} lines -> {}\n",
                           frames.size(), grid.nx, grid.ny, c.points.size(), c.lines.size(), c.dir);
}

int run(const LabCompareOptions& o) {
  if (fs::is_directory(o.output_dir) && !fs::is_empty(o.output_dir) && !o.overwrite)
    throw std::runtime_error(o.output_dir + ": not empty (--overwrite writes into it)");
  fs::create_directories(o.output_dir);
  if (o.fronts.empty() && o.depth_dir.empty()) throw std::runtime_error("nothing to compare: give --fronts and/or --depth");
  if (o.depth_dir.empty() && !(o.points.empty() && o.lines.empty()))
    throw std::runtime_error("--point and --line compare depths: give --depth (the output folder of damsph lab depth)");
  if (!o.fronts.empty()) {
    FrontOptions f;
    f.run_dir = o.run_dir;
    f.output_dir = (fs::path(o.output_dir) / "front").string();
    f.fps = o.fps;
    f.experiment = o.fronts;
    f.plot = o.plot;
    f.overwrite = true;
    if (const int code = front_job(f); code != 0) return code;
    if (!o.impact.empty()) {
      SectorsOptions s;
      s.fronts = {(fs::path(f.output_dir) / "front.csv").string(), o.fronts};
      s.labels = {"model", "experiment"};
      s.output_dir = (fs::path(o.output_dir) / "sectors").string();
      s.impact = o.impact;
      s.plot = o.plot;
      s.overwrite = true;
      if (const int code = sectors_job(s); code != 0) return code;
    }
  }
  if (!o.depth_dir.empty()) compare_depths(o);
  return 0;
}

}  // namespace

int lab_compare_job(const LabCompareOptions& options) {
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "damsph lab compare: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
