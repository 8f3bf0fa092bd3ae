// The map jobs of the damsph program: `damsph depth` (water depth and
// depth-averaged velocity maps, envelopes, arrival time, profiles along
// lines) and `damsph hazard` (vulnerability and hazard classes in the model
// and the prototype, GeoTIFF and PNG maps, a table at points). The CLI only
// parses arguments and calls these.
#pragma once

#include <string>
#include <vector>

namespace damsph {

/// What both map jobs share: the run, the grid and the column options.
struct MapInput {
  std::string run_dir;
  std::string output_dir;        // default: RUN_DIR/depth or RUN_DIR/hazard
  std::vector<double> grid;      // xmin,ymin,xmax,ymax,cell (m); empty: the run's extent, cell h
  double z_min = -1e300, z_max = 1e300;  // m: fluid particles counted
  double h2 = 0;                 // m: smoothing length of the maps; 0: the run's h
  double wet_depth = 0;          // m: wet above this depth; 0: one dp
  bool overwrite = false;
};

struct DepthOptions {
  MapInput input;
  std::vector<double> times;       // s: instants mapped (nearest snapshots); empty: all
  std::vector<std::string> lines;  // "x1,y1,x2,y2[,half_width,step]"; empty: the thesis' lines
  bool geotiff_instants = false;   // also a GeoTIFF per instant
};

struct HazardOptions {
  MapInput input;                   // run_dir empty with `experiment`
  /// `damsph lab depth`'s output folder: the hazard of the experiment, its
  /// speed estimated by the front celerity (app/experiment_maps.hpp).
  std::string experiment;
  std::string experiment_fronts;    // fronts.csv of `damsph lab fronts`: the arrival from these
  double fps = 41.388;              // the camera's: frame N at N / fps
  double celerity_radius = 0;       // m: the celerity's fitting radius; 0: the front's travel per frame, >= 4 cells
  double scale = 1;                 // Froude length scale L (prototype / model)
  std::string debris = "urban";     // Defra debris factor: pasture, woodland, urban
  double defra_top = 2.0;
  std::string exposure;             // "", E1, E2, E3
  std::vector<std::string> exposure_zones;  // "E3:xmin,ymin,xmax,ymax" (model m)
  double probability = 1;           // P of the risk index
  int epsg = 0;                     // CRS of the prototype GeoTIFF
  std::vector<double> origin;       // prototype X,Y of the model's origin (m)
  std::vector<std::string> points;  // "x,y" (model, m) for the table
  double time = -1;                 // s: instant of the table (nearest snapshot or frame); < 0: 0.99
  bool plots = true;                // PNG maps by scripts/plot_hazard.py
};

int depth_job(const DepthOptions& options);
int hazard_job(const HazardOptions& options);

}  // namespace damsph
