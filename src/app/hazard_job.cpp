// `damsph hazard`: vulnerability u*y and hazard classes in the model and,
// by Froude similarity, in the prototype; envelopes as CSV, GeoTIFF and PNG;
// a table at points (the thesis' Tables 6.3 to 6.5), the points' envelopes
// and the wetted area per class. Of a simulation run, or of an experiment
// (`--experiment`: the depth maps of `damsph lab depth` with the front
// celerity as the speed), through the same HazardEnvelope.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "app/experiment_maps.hpp"
#include "app/map_input.hpp"
#include "app/map_jobs.hpp"
#include "app/python_script.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/geotiff.hpp"
#include "post/hazard_maps.hpp"
#include "post/hazard_summary.hpp"


namespace damsph {
namespace fs = std::filesystem;
namespace {

HazardSettings settings_of(const HazardOptions& o) {
  if (!(o.scale > 0)) throw std::invalid_argument("--scale: the length scale must be positive");
  if (!(o.probability >= 0)) throw std::invalid_argument("--probability must not be negative");
  if (!o.origin.empty() && o.origin.size() != 2)
    throw std::invalid_argument("--origin: give X,Y (m) of the model's origin in the prototype CRS");
  HazardSettings s;
  s.scale.length = o.scale;
  s.land = parse_debris_land(o.debris);
  s.defra_top = o.defra_top;
  if (!o.exposure.empty()) {
    s.has_exposure = true;
    s.exposure = parse_exposure(o.exposure);
  }
  s.probability = o.probability;
  for (const std::string& z : o.exposure_zones) s.zones.push_back(ExposureZone::parse(z));
  return s;
}

// Where the maps go and on which grid: a run's or an experiment's.
struct HazardTarget {
  GridSpec grid;
  std::string output_dir;
  double wet_depth = 0;
};

void write_envelope_csv(const HazardTarget& run, const HazardEnvelope& h, const HazardEnvelope::Maps& m) {
  const MapEnvelope& e = h.envelope();
  write_raster_csv((fs::path(run.output_dir) / "hazard_envelope.csv").string(), run.grid,
                   {{"max_depth_model", "m", &e.max_depth},
                    {"max_speed_model", "m/s", &e.max_speed},
                    {"max_unit_discharge_model", "m2/s", &e.max_unit_discharge},
                    {"arrival_time_model", "s", &e.arrival_time},
                    {"max_depth_prototype", "m", &m.depth},
                    {"max_speed_prototype", "m/s", &m.speed},
                    {"max_unit_discharge_prototype", "m2/s", &m.unit_discharge},
                    {"arrival_time_prototype", "s", &m.arrival_time},
                    {"defra_hazard_rating", "-", &m.hazard_rating},
                    {"resba_loss", "%", &m.resba},
                    {"clausen_clark_class", "", &m.clausen_clark},
                    {"arr2019_class", "", &m.arr2019},
                    {"defra_class", "", &m.defra},
                    {"swiss_intensity", "", &m.swiss},
                    {"risk_index", "-", &m.risk}});
}

void write_geotiffs(const HazardTarget& run, const HazardOptions& o, const HazardEnvelope& h,
                    const HazardEnvelope::Maps& m) {
  const MapEnvelope& e = h.envelope();
  write_geotiff((fs::path(run.output_dir) / "hazard_model.tif").string(), model_geogrid(run.grid),
                {{"max depth [m]", e.max_depth.values}, {"max speed [m/s]", e.max_speed.values},
                 {"max u*y [m2/s]", e.max_unit_discharge.values},
                 {"arrival time [s]", e.arrival_time.values}},
                kMapNoData);
  GeoGrid p = model_geogrid(run.grid);
  p.x0 = (o.origin.empty() ? 0 : o.origin[0]) + o.scale * run.grid.x0;
  p.y0 = (o.origin.empty() ? 0 : o.origin[1]) + o.scale * run.grid.y0;
  p.cell = o.scale * run.grid.cell;
  p.epsg = o.epsg;
  std::vector<GeoTiffBand> bands{
      {"max depth [m]", m.depth.values},
      {"max speed [m/s]", m.speed.values},
      {"max u*y [m2/s]", m.unit_discharge.values},
      {"arrival time [s]", m.arrival_time.values},
      {"Defra hazard rating HR [-]", m.hazard_rating.values},
      {"RESBA loss [%] (0 V0, 30 V30, 70 V70, 100 V100)", m.resba.values},
      {"Clausen-Clark (1 inundation, 2 partial damage, 3 total destruction)", m.clausen_clark.values},
      {"ARR 2019 hazard class (1..6 = H1..H6)", m.arr2019.values},
      {"Defra class (1 low, 2 some, 3 most, 4 all)", m.defra.values},
      {"Swiss intensity (1 low, 2 moderate, 3 high)", m.swiss.values}};
  if (!o.exposure.empty() || !o.exposure_zones.empty())
    bands.push_back({"RESBA risk index R = P V E [-]", m.risk.values});
  write_geotiff((fs::path(run.output_dir) / "hazard_prototype.tif").string(), p, bands, kMapNoData);
}

// The thesis' points (section 6.3): the breach axis at x = 0.30 ... 1.00 m.
std::vector<std::array<double, 2>> table_points(const HazardOptions& o) {
  std::vector<std::array<double, 2>> out;
  for (const std::string& t : o.points) {
    const std::vector<double> xy = parse_numbers(t, 2, "--point");
    out.push_back({xy[0], xy[1]});
  }
  if (o.points.empty())
    for (double x : {0.30, 0.50, 0.70, 0.90, 1.00}) out.push_back({x, 0.0});
  return out;
}

// The column fields at a point of the instant of the table; nullopt where
// they are unknown (an experiment's cell without a speed estimate).
using PointSampler = std::function<std::optional<ColumnValue>(double, double)>;

void write_point_table(const HazardTarget& run, const HazardOptions& o, const HazardSettings& s, double time,
                       const PointSampler& sample) {
  const double ox = o.origin.empty() ? 0 : o.origin[0], oy = o.origin.empty() ? 0 : o.origin[1];
  write_through_temporary((fs::path(run.output_dir) / "points.csv").string(), [&](const std::string& tmp) {
    CsvWriter csv(tmp, {{"point", ""}, {"x_model", "m"}, {"y_model", "m"}, {"x_prototype", "m"},
                        {"y_prototype", "m"}, {"time_model", "s"}, {"time_prototype", "s"},
                        {"depth_model", "m"}, {"speed_model", "m/s"}, {"unit_discharge_model", "m2/s"},
                        {"depth_prototype", "m"}, {"speed_prototype", "m/s"},
                        {"unit_discharge_prototype", "m2/s"}, {"defra_hazard_rating", "-"},
                        {"resba", ""}, {"clausen_clark", ""}, {"arr2019", ""}, {"defra", ""},
                        {"swiss", ""}, {"risk_index", "-"}});
    auto num = [](double x) { return fmt::format("{}", x); };
    int k = 0;
    for (const auto& xy : table_points(o)) {
      const std::optional<ColumnValue> value = sample(xy[0], xy[1]);
      if (!value) {
        const std::string none = "no estimate";
        csv.row(std::vector<std::string>{fmt::format("P{}", ++k), num(xy[0]), num(xy[1]), num(ox + o.scale * xy[0]),
                                         num(oy + o.scale * xy[1]), num(time), num(s.scale.time(time)), "", "", "",
                                         "", "", "", "", none, none, none, none, none, ""});
        continue;
      }
      const ColumnValue& v = *value;
      const HazardPoint p = classify_model(v.depth, v.speed(), v.unit_discharge(), s);
      const bool dry = !(v.depth > run.wet_depth);  // as on the maps: no class
      const auto grade = exposure_at(s, xy[0], xy[1]);
      const std::string risk = grade && !dry ? num(risk_index(p.resba, *grade, s.probability)) : "";
      csv.row(std::vector<std::string>{
          fmt::format("P{}", ++k), num(xy[0]), num(xy[1]), num(ox + o.scale * xy[0]),
          num(oy + o.scale * xy[1]), num(time), num(s.scale.time(time)), num(v.depth),
          num(v.speed()), num(v.unit_discharge()), num(p.depth), num(p.speed), num(p.unit_discharge),
          num(p.hazard_rating), dry ? "dry" : resba_name(p.resba),
          dry ? "dry" : clausen_clark_name(p.clausen_clark), dry ? "dry" : fmt::format("H{}", p.arr2019),
          dry ? "dry" : defra_class_name(p.defra), dry ? "dry" : swiss_intensity_name(p.swiss),
          risk});
    }
  });
}

// The same points over every instant: maxima, arrival and their classes.
void write_point_envelope(const std::string& output_dir, const HazardOptions& o, const PointEnvelope& points) {
  const double ox = o.origin.empty() ? 0 : o.origin[0], oy = o.origin.empty() ? 0 : o.origin[1];
  write_through_temporary((fs::path(output_dir) / "points_envelope.csv").string(), [&](const std::string& tmp) {
    CsvWriter csv(tmp, {{"point", ""}, {"x_model", "m"}, {"y_model", "m"}, {"x_prototype", "m"},
                        {"y_prototype", "m"}, {"arrival_time_model", "s"}, {"arrival_time_prototype", "s"},
                        {"max_depth_model", "m"}, {"max_speed_model", "m/s"},
                        {"max_unit_discharge_model", "m2/s"}, {"max_depth_prototype", "m"},
                        {"max_speed_prototype", "m/s"}, {"max_unit_discharge_prototype", "m2/s"},
                        {"defra_hazard_rating", "-"}, {"resba", ""}, {"clausen_clark", ""},
                        {"arr2019", ""}, {"defra", ""}, {"swiss", ""}, {"risk_index", "-"}});
    auto num = [](double x) { return fmt::format("{}", x); };
    int k = 0;
    for (const PointEnvelope::Row& r : points.rows()) {
      const HazardPoint& p = r.prototype;
      const std::string none = num(kMapNoData);
      auto wet = [&](const std::string& text) { return r.wet ? text : std::string("dry"); };
      csv.row(std::vector<std::string>{
          fmt::format("P{}", ++k), num(r.x), num(r.y), num(ox + o.scale * r.x), num(oy + o.scale * r.y),
          r.wet ? num(r.arrival_time) : none, r.wet ? num(r.arrival_time_prototype) : none,
          num(r.max_depth), num(r.max_speed), num(r.max_unit_discharge),
          r.wet ? num(p.depth) : none, r.wet ? num(p.speed) : none, r.wet ? num(p.unit_discharge) : none,
          r.wet ? num(p.hazard_rating) : none, wet(resba_name(p.resba)),
          wet(clausen_clark_name(p.clausen_clark)), wet(fmt::format("H{}", p.arr2019)),
          wet(defra_class_name(p.defra)), wet(swiss_intensity_name(p.swiss)),
          r.wet && p.risk != kMapNoData ? num(p.risk) : ""});
    }
  });
}

// The wetted area of each class of each convention.
void write_areas(const std::string& output_dir, const HazardSettings& s, const HazardEnvelope::Maps& m) {
  write_through_temporary((fs::path(output_dir) / "areas.csv").string(), [&](const std::string& tmp) {
    CsvWriter csv(tmp, {{"scheme", ""}, {"class", ""}, {"code", "-"}, {"cells", "-"},
                        {"area_model", "m2"}, {"area_prototype", "m2"}});
    for (const ClassArea& a : class_areas(m, s.scale))
      csv.row(std::vector<std::string>{a.scheme, a.name, std::to_string(a.code), std::to_string(a.cells),
                                       fmt::format("{}", a.area_model), fmt::format("{}", a.area_prototype)});
  });
}

// PNG maps by scripts/plot_hazard.py: a missing or failing Python is a
// warning, never a failure of the maps already written.
void plot(const std::string& output_dir) {
  if (!run_plot_script("hazard", "plot_hazard.py", {output_dir}))
    std::cerr << "damsph hazard: the CSV and GeoTIFF maps are complete; the PNG maps can be drawn "
                 "later with: /usr/bin/python3 scripts/plot_hazard.py " << output_dir << "\n";
}

void write_outputs(const HazardTarget& target, const HazardOptions& o, const HazardSettings& s,
                   const HazardEnvelope& h, double table_time, const PointSampler& sample) {
  const HazardEnvelope::Maps m = h.maps();
  write_envelope_csv(target, h, m);
  write_geotiffs(target, o, h, m);
  write_point_table(target, o, s, table_time, sample);
  write_areas(target.output_dir, s, m);
}

int run_hazard_of_run(const HazardOptions& o, const HazardSettings& s) {
  const MapRun run = open_map_run(o.input, "hazard");
  const HazardTarget target{run.grid, run.output_dir, run.wet_depth};
  HazardEnvelope h(run.grid, run.wet_depth, s);
  PointEnvelope points(table_points(o), run.wet_depth, s);
  for (const SnapshotEntry& e : run.snapshots) {
    const ColumnSampler sampler(read_snapshot(e.path), run.constants, run.column);
    h.add(e.time, column_fields(sampler, run.grid));
    points.add(e.time, sampler);
  }
  const SnapshotEntry& e = nearest_snapshot(run.snapshots, o.time >= 0 ? o.time : 0.99);
  const ColumnSampler sampler(read_snapshot(e.path), run.constants, run.column);
  write_outputs(target, o, s, h, e.time, [&](double x, double y) { return std::optional<ColumnValue>(sampler.at(x, y)); });
  write_point_envelope(run.output_dir, o, points);
  if (o.plots) plot(run.output_dir);
  std::cout << fmt::format("damsph hazard: {} snapshots on a {} x {} grid, scale 1:{} -> {}\n",
                           run.snapshots.size(), run.grid.nx, run.grid.ny, o.scale, run.output_dir);
  return 0;
}

// The options that shape a run's maps have no meaning for an experiment's,
// whose grid and depths `damsph lab depth` fixed.
void refuse_run_options(const MapInput& in) {
  if (!in.run_dir.empty()) throw std::invalid_argument("give either a run directory or --experiment, not both");
  if (!in.grid.empty())
    throw std::invalid_argument("--grid: the experiment's maps keep the grid of damsph lab depth --grid");
  if (in.h2 != 0 || in.z_min != -1e300 || in.z_max != 1e300)
    throw std::invalid_argument("--smoothing, --z-min and --z-max shape a run's maps; an experiment has none");
}

void write_celerity(const HazardTarget& target, const ExperimentFlow& f) {
  const FrontCelerity& c = f.celerity;
  const std::string stem = (fs::path(target.output_dir) / "celerity").string();
  write_raster_csv(stem + ".csv", target.grid,
                   {{"arrival_time", "s", &f.arrival.time()}, {"celerity", "m/s", &c.speed},
                    {"velocity_x", "m/s", &c.velocity_x}, {"velocity_y", "m/s", &c.velocity_y},
                    {"fit_cells", "", &c.cells}});
  write_geotiff(stem + ".tif", model_geogrid(target.grid),
                {{"arrival time, interpolated [s]", f.arrival.time().values}, {"front celerity [m/s]", c.speed.values},
                 {"velocity_x [m/s]", c.velocity_x.values}, {"velocity_y [m/s]", c.velocity_y.values}},
                kMapNoData);
}

int run_hazard_of_experiment(const HazardOptions& o, const HazardSettings& s) {
  refuse_run_options(o.input);
  const ExperimentDepth e = open_experiment_depth(o.experiment, o.fps);
  ExperimentFlowOptions fo;
  if (o.input.wet_depth > 0) fo.wet_depth = o.input.wet_depth;
  fo.fronts = o.experiment_fronts;
  fo.radius = o.celerity_radius;
  const HazardTarget target{e.grid,
                            o.input.output_dir.empty() ? (fs::path(o.experiment) / "hazard").string() : o.input.output_dir,
                            fo.wet_depth};
  if (fs::exists(target.output_dir) && !fs::is_empty(target.output_dir) && !o.input.overwrite)
    throw std::invalid_argument(target.output_dir + ": exists and is not empty (give --overwrite to write into it)");
  fs::create_directories(target.output_dir);
  const ExperimentFlow flow = experiment_flow(e, fo);
  HazardEnvelope h(e.grid, fo.wet_depth, s);
  const double table_time = o.time >= 0 ? o.time : 0.99;
  const MapInstantFile* table = &e.instants.front();
  for (const MapInstantFile& m : e.instants) {
    h.add(e.time(m), experiment_fields(read_experiment_depth(e, m), flow.celerity));
    if (std::abs(e.time(m) - table_time) < std::abs(e.time(*table) - table_time)) table = &m;
  }
  const Raster table_depth = read_experiment_depth(e, *table);
  write_celerity(target, flow);
  write_outputs(target, o, s, h, e.time(*table), [&](double x, double y) -> std::optional<ColumnValue> {
    const double depth = interpolate_valid(table_depth, x, y, kMapNoData);
    const double vx = interpolate_valid(flow.celerity.velocity_x, x, y, kMapNoData);
    const double vy = interpolate_valid(flow.celerity.velocity_y, x, y, kMapNoData);
    if (std::isnan(depth)) return std::nullopt;
    ColumnValue v;
    v.depth = depth;
    if (!(depth > fo.wet_depth)) return v;  // dry: no speed needed
    if (std::isnan(vx) || std::isnan(vy)) return std::nullopt;
    v.velocity_x = vx;
    v.velocity_y = vy;
    return v;
  });
  if (o.plots) plot(target.output_dir);
  std::vector<double> speeds;
  for (double u : flow.celerity.speed.values)
    if (u != kMapNoData) speeds.push_back(u);
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
  std::cout << fmt::format(
      "damsph hazard: experiment, {} depth maps on a {} x {} grid; arrival from {}; front celerity (fitted within "
      "{:.3g} m) estimated in {} of the {} cells ever wet (median {:.3g} m/s), the others left out; scale 1:{} -> {}\n",
      e.instants.size(), e.grid.nx, e.grid.ny, flow.source, flow.radius, speeds.size(), flow.wet_cells,
      speeds.empty() ? std::nan("") : speeds[speeds.size() / 2], o.scale, target.output_dir);
  return 0;
}

int run_hazard(const HazardOptions& o) {
  const HazardSettings s = settings_of(o);
  table_points(o);  // bad points are an error before the maps are computed
  if (!o.experiment.empty()) return run_hazard_of_experiment(o, s);
  if (!o.experiment_fronts.empty()) throw std::invalid_argument("--fronts goes with --experiment");
  return run_hazard_of_run(o, s);
}

}  // namespace

int hazard_job(const HazardOptions& options) {
  try {
    return run_hazard(options);
  } catch (const std::exception& e) {
    std::cerr << "damsph hazard: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
