#include "cli/map_commands.hpp"

#include <iostream>

#include "app/map_input.hpp"

namespace damsph::cli {
namespace {

void add_input_options(CLI::App* cmd, MapInput& in, std::string& grid, bool run_required = true) {
  auto* run = cmd->add_option("run", in.run_dir, run_required ? "Run directory" : "Run directory (or --experiment)")
                  ->check(CLI::ExistingDirectory);
  if (run_required) run->required();
  cmd->add_option("-o,--output", in.output_dir, "Output folder (default: RUN/<command>)");
  cmd->add_option("--grid", grid, "xmin,ymin,xmax,ymax,cell (m); default: the run's extent, cell h");
  cmd->add_option("--z-min", in.z_min, "Count fluid particles with z >= this (m)");
  cmd->add_option("--z-max", in.z_max, "Count fluid particles with z <= this (m)");
  cmd->add_option("--smoothing", in.h2, "Smoothing length of the maps' 2D kernel (m); default: the run's h")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--wet-depth", in.wet_depth,
                  run_required ? "A cell is wet above this depth (m); default: one dp"
                               : "A cell is wet above this depth (m); default: one dp (--experiment: 0.001)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--overwrite", in.overwrite, "Allow writing into a non-empty output folder");
}

// CLI11 does not split "a,b,c" into one string option; a parse error is
// reported like a usage error.
bool parse_grid(const std::string& text, MapInput& in, const char* command) {
  if (text.empty()) return true;
  try {
    in.grid = parse_numbers(text, 5, "--grid");
    return true;
  } catch (const std::exception& e) {
    std::cerr << "damsph " << command << ": " << e.what() << " (xmin,ymin,xmax,ymax,cell)\n";
    return false;
  }
}

}  // namespace

void add_map_commands(CLI::App& app, MapCommands& m) {
  m.depth = app.add_subcommand("depth", "Water depth and velocity maps, envelopes, arrival time, profiles");
  add_input_options(m.depth, m.depth_options.input, m.depth_grid);
  m.depth->add_option("--times", m.depth_options.times, "Instants to map (s, nearest snapshots); default: all")
      ->delimiter(',')
      ->allow_extra_args(false);
  m.depth->add_option("--line", m.depth_options.lines,
                      "Profile line x1,y1,x2,y2[,half_width,step] (m), repeatable; default: the thesis' "
                      "lines y = -0.35, 0, 0.35 with band 0.0075 and step 0.002")
      ->allow_extra_args(false);
  m.depth->add_flag("--geotiff", m.depth_options.geotiff_instants, "Also a GeoTIFF per instant");

  m.hazard = app.add_subcommand("hazard", "Vulnerability u*y and hazard classes, model and prototype; GeoTIFF/PNG maps");
  HazardOptions& h = m.hazard_options;
  add_input_options(m.hazard, h.input, m.hazard_grid, false);
  m.hazard->add_option("--experiment", h.experiment,
                       "Output folder of `damsph lab depth`: the experiment's hazard (speed = front celerity) "
                       "instead of a run's; -o defaults to EXPERIMENT/hazard")
      ->check(CLI::ExistingDirectory);
  m.hazard->add_option("--fronts", h.experiment_fronts,
                       "With --experiment: fronts.csv of `damsph lab fronts`, the arrival times from these fronts "
                       "(default: from the depth maps)")
      ->check(CLI::ExistingFile);
  m.hazard->add_option("--fps", h.fps, "With --experiment: camera frame rate (Hz), frame N at N / fps (default 41.388)")
      ->check(CLI::PositiveNumber);
  m.hazard->add_option("--celerity-radius", h.celerity_radius,
                       "With --experiment: radius of the arrival-time plane fit for the celerity (m; default: the front's "
                       "median travel between frames, at least 4 cells)")
      ->check(CLI::PositiveNumber);
  m.hazard->add_option("--scale", h.scale, "Froude length scale L = prototype/model (30 for 1:30)")
      ->check(CLI::PositiveNumber);
  m.hazard->add_option("--debris", h.debris, "Defra debris factor land use")
      ->check(CLI::IsMember({"pasture", "woodland", "urban"}));
  m.hazard->add_option("--defra-top", h.defra_top, "Defra HR above which 'danger for all' (2.0; some use 2.5)")
      ->check(CLI::PositiveNumber);
  m.hazard->add_option("--exposure", h.exposure, "RESBA exposure grade for the risk index")
      ->check(CLI::IsMember({"E1", "E2", "E3"}));
  m.hazard->add_option("--exposure-zone", h.exposure_zones,
                       "GRADE:xmin,ymin,xmax,ymax (model m): a zone with its own exposure grade, repeatable")
      ->allow_extra_args(false);
  m.hazard->add_option("--probability", h.probability, "P of the risk index R = P V E (default 1)")
      ->check(CLI::NonNegativeNumber);
  m.hazard->add_option("--epsg", h.epsg, "EPSG code of the prototype GeoTIFF's CRS")->check(CLI::PositiveNumber);
  m.hazard->add_option("--origin", m.hazard_origin, "X,Y of the model's origin in the prototype CRS (m)");
  m.hazard->add_option("--point", h.points, "Table point x,y (model, m), repeatable; default: the thesis' five")
      ->allow_extra_args(false);
  m.hazard->add_option("--time", h.time, "Instant of the table (s, nearest snapshot); default 0.99")
      ->check(CLI::NonNegativeNumber);
  m.hazard->add_flag("--no-plots", m.no_plots, "Do not draw the PNG maps");
}

int run_map_commands(MapCommands& m) {
  if (m.depth && *m.depth) {
    if (!parse_grid(m.depth_grid, m.depth_options.input, "depth")) return 2;
    return depth_job(m.depth_options);
  }
  if (m.hazard && *m.hazard) {
    if (!parse_grid(m.hazard_grid, m.hazard_options.input, "hazard")) return 2;
    if (m.hazard_options.input.run_dir.empty() && m.hazard_options.experiment.empty()) {
      std::cerr << "damsph hazard: give a run directory, or --experiment LAB_DEPTH_DIR (damsph lab depth's output)\n";
      return 2;
    }
    if (!m.hazard_origin.empty()) {
      try {
        m.hazard_options.origin = parse_numbers(m.hazard_origin, 2, "--origin");
      } catch (const std::exception& e) {
        std::cerr << "damsph hazard: " << e.what() << "\n";
        return 2;
      }
    }
    m.hazard_options.plots = !m.no_plots;
    return hazard_job(m.hazard_options);
  }
  return -1;
}

}  // namespace damsph::cli
