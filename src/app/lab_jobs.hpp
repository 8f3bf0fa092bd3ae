// The laboratory jobs (`damsph lab ...`): camera calibration, wave fronts
// and water depths from camera frames, and synthetic data of known truth.
// The image work is in src/lab (OpenCV); these wrap it with the output
// folders, CSV, GeoTIFF and messages of the other jobs.
#pragma once

#include <string>
#include <vector>

#include "lab/depth_map.hpp"
#include "lab/fronts.hpp"
#include "lab/synthetic.hpp"

namespace damsph {

struct LabCalibrateOptions {
  std::vector<std::string> chessboards;  // image files or folders of them
  int columns = 9, rows = 6;             // inner corners
  double square = 0.025;                 // m
  bool fit_k3 = false;                   // fit the radial term k3 too
  std::string ground_points;             // "u v x y" a line, at least 4
  std::string output;                    // the calibration file (YAML)
  bool overwrite = false;
};

struct LabFrontsOptions {
  lab::FrontsOptions fronts;
  std::string output_dir;
  double fps = 41.388;     // the thesis' camera (Hz): frame N at t = N / fps
  bool overlays = true;
  bool overwrite = false;
  bool quiet = false;
};

struct LabDepthOptions {
  lab::DepthMapOptions depth;
  std::string grid;        // "xmin,ymin,xmax,ymax,cell" (m), required
  std::string output_dir;
  double fps = 41.388;
  std::vector<std::string> known;  // "IMAGE:DEPTH_M": calibrate a and b from images of known depth
  bool geotiff = false;    // a GeoTIFF per instant too (the envelope always has one)
  bool overwrite = false;
  bool quiet = false;
};

struct LabSyntheticOptions {
  lab::SyntheticSetup setup;
  /// A depth map of `damsph depth` (.csv or .tif) or a folder of them (its
  /// output folder): frames of that flood instead of the disc.
  std::string depth_maps;
  std::string output_dir;
  bool overwrite = false;
};

struct LabCompareOptions {
  std::string run_dir;          // the simulation
  std::string output_dir;
  std::string fronts;           // `damsph lab fronts`' fronts.csv; empty: no front comparison
  std::string depth_dir;        // `damsph lab depth`'s output folder; empty: no depth comparison
  double fps = 41.388;          // camera frame N <-> the run at t = N / fps
  std::vector<std::string> points;  // "x,y" (m): depths compared there
  std::vector<std::string> lines;   // "x1,y1,x2,y2[,half_width,step]" (m), as `damsph depth --line`
  double wet_depth = 0.001;         // m: the difference maps leave out cells dry in both
  std::vector<double> impact;   // x y (m): sector analysis of both fronts; empty: none
  bool plot = true;
  bool overwrite = false;
};

int lab_calibrate_job(const LabCalibrateOptions& options);
int lab_fronts_job(const LabFrontsOptions& options);
int lab_depth_job(const LabDepthOptions& options);
int lab_synthetic_job(const LabSyntheticOptions& options);
int lab_compare_job(const LabCompareOptions& options);

}  // namespace damsph
