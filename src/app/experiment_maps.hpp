// The experiment's maps as the map jobs use them: the depth maps of
// `damsph lab depth` (instants/depth_NNNN.csv or .tif, NNNN the camera
// frame, at t = NNNN / fps), and the flow speed a camera does not give,
// estimated by the front celerity (post/front_celerity.hpp) from the
// arrival of the water in those maps or in the fronts of `damsph lab fronts`.
#pragma once

#include <string>
#include <vector>

#include "post/column_fields.hpp"
#include "post/front_celerity.hpp"
#include "post/raster_file.hpp"

namespace damsph {

struct ExperimentDepth {
  std::string dir;
  GridSpec grid;                          // the maps' grid (that of the first)
  std::vector<MapInstantFile> instants;   // by frame number
  double fps = 41.388;
  double time(const MapInstantFile& f) const { return f.number / fps; }
};

/// `dir`: the output folder of `damsph lab depth` (or its instants folder).
/// IoError naming the folder if it holds no depth maps.
ExperimentDepth open_experiment_depth(const std::string& dir, double fps);

/// The depth map of one instant (its "depth" column or band); IoError
/// naming the file if it is on another grid than the first.
Raster read_experiment_depth(const ExperimentDepth& e, const MapInstantFile& f);

struct ExperimentFlowOptions {
  double wet_depth = 0.001;  // m: a cell is wet above this depth (the depth maps' arrival)
  std::string fronts;        // fronts.csv of `damsph lab fronts`: the wet areas from them instead
  /// m: the celerity's fitting radius; 0: the front's median travel between
  /// frames (so that a window spans a front-to-front band), at least 4 cells.
  double radius = 0;
};

struct ExperimentFlow {
  FrontArrival arrival;
  FrontCelerity celerity;
  double radius = 0;          // m: the fitting radius used
  std::size_t wet_cells = 0;  // cells ever wet
  std::string source;         // what the wet areas came from, for messages
};

/// The arrival times and the front celerity of the experiment.
ExperimentFlow experiment_flow(const ExperimentDepth& e, const ExperimentFlowOptions& o);

/// The column fields of an instant for the hazard maps: the depth, and the
/// celerity as the depth-averaged velocity. Cells without a celerity
/// estimate get depth kMapNoData (no value), so that no hazard class is
/// made up for them.
ColumnFields experiment_fields(const Raster& depth, const FrontCelerity& c);

}  // namespace damsph
