// `damsph lab compare`: an experiment (the outputs of `damsph lab fronts`
// and `damsph lab depth`) against a simulation run, camera frame N against
// the run at t = N / fps: the fronts' distances and wetted-area overlap
// (by `damsph front --experiment`), the sector speeds of both (by
// `damsph sectors`), and the depths of both at points.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "app/front_jobs.hpp"
#include "app/lab_jobs.hpp"
#include "app/map_input.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/snapshot.hpp"
#include "post/column_fields.hpp"
#include "post/map_envelope.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

struct DepthCell {
  double x, y, depth;
};

// The cells of a depth CSV (x [m],y [m],depth [m],...): IoError-like
// runtime_error naming file and line.
std::vector<DepthCell> read_depth_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the depth map");
  std::vector<DepthCell> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1) continue;  // header
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    DepthCell c{};
    if (!(s >> c.x >> c.y >> c.depth))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected x,y,depth numbers");
    out.push_back(c);
  }
  return out;
}

// The experiment's depth at (x, y): the nearest cell's, NaN where it has none.
double depth_at(const std::vector<DepthCell>& cells, double x, double y) {
  double best = std::numeric_limits<double>::infinity(), depth = std::nan("");
  for (const DepthCell& c : cells) {
    const double d = (c.x - x) * (c.x - x) + (c.y - y) * (c.y - y);
    if (d < best) {
      best = d;
      depth = c.depth == kMapNoData ? std::nan("") : c.depth;
    }
  }
  return depth;
}

void compare_depths(const LabCompareOptions& o) {
  std::vector<std::pair<double, double>> points;
  for (const std::string& p : o.points) {
    const std::vector<double> v = parse_numbers(p, 2, "--point");
    points.emplace_back(v[0], v[1]);
  }
  MapInput input;
  input.run_dir = o.run_dir;
  input.output_dir = (fs::path(o.output_dir) / "depth").string();
  input.overwrite = true;
  const MapRun run = open_map_run(input, "depth");
  std::vector<std::pair<int, std::string>> instants;  // frame, file
  const fs::path dir = fs::path(o.depth_dir) / "instants";
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such folder (damsph lab depth's output?)");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    int frame = 0;
    if (e.path().extension() == ".csv" && std::sscanf(name.c_str(), "depth_%d.csv", &frame) == 1)
      instants.emplace_back(frame, e.path().string());
  }
  std::sort(instants.begin(), instants.end());
  if (instants.empty()) throw std::runtime_error(dir.string() + ": no depth_NNNN.csv maps");
  const std::string csv = (fs::path(o.output_dir) / "depth_points.csv").string();
  write_through_temporary(csv, [&](const std::string& tmp) {
    CsvWriter w(tmp, {{"instant", ""}, {"experiment time", "s"}, {"model time", "s"}, {"x", "m"}, {"y", "m"},
                      {"experiment depth", "m"}, {"model depth", "m"}, {"model - experiment", "m"}});
    for (const auto& [frame, file] : instants) {
      const double t = frame / o.fps;
      const SnapshotEntry& e = nearest_snapshot(run.snapshots, t);
      const SnapshotData s = read_snapshot(e.path);
      const ColumnSampler sampler(s, run.constants, run.column);
      const std::vector<DepthCell> cells = read_depth_csv(file);
      for (const auto& [x, y] : points) {
        const double exp = depth_at(cells, x, y), model = sampler.at(x, y).depth;
        w.row({static_cast<double>(frame), t, e.time, x, y, exp, model, model - exp});
      }
    }
  });
  std::cout << fmt::format("damsph lab compare: depths at {} points over {} frames -> {}\n", points.size(),
                           instants.size(), csv);
}

int run(const LabCompareOptions& o) {
  if (fs::is_directory(o.output_dir) && !fs::is_empty(o.output_dir) && !o.overwrite)
    throw std::runtime_error(o.output_dir + ": not empty (--overwrite writes into it)");
  fs::create_directories(o.output_dir);
  if (o.fronts.empty() && (o.depth_dir.empty() || o.points.empty()))
    throw std::runtime_error("nothing to compare: give --fronts, or --depth with --point");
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
  if (!o.depth_dir.empty() && !o.points.empty()) compare_depths(o);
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
