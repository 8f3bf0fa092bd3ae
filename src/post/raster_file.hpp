// The map files damsph writes, read back as rasters: the CSV form of the
// map jobs (app/map_input.hpp's write_raster_csv: `x [m],y [m],NAME [UNIT],...`,
// one row per cell centre, south row first; '#' comment lines and blank
// lines skipped) and the GeoTIFFs of io/geotiff.hpp (north-up, square
// cells). `damsph depth` and `damsph lab depth` write both for their
// instants (instants/depth_NNNN.csv and .tif), so the experiment's maps and
// a simulation's read alike.
#pragma once

#include <string>
#include <vector>

#include "post/raster.hpp"

namespace damsph {

struct RasterFile {
  std::string path;
  GridSpec grid;
  std::vector<std::string> names;  // columns (after x, y) or band descriptions, as in the file: "depth [m]"
  std::vector<Raster> bands;       // one per name; kMapNoData where the file has no value

  /// The band whose name, without its unit, is `name` ("depth" matches
  /// "depth [m]"). IoError naming the file and the bands it has otherwise.
  const Raster& band(const std::string& name) const;
};

/// A map file by its extension: .csv (the grid is that of the cell centres,
/// which must lie on a regular square lattice; cells without a row get
/// kMapNoData) or .tif/.tiff (its nodata value becomes kMapNoData). IoError
/// naming the file, and the line for a CSV, on anything else: a header that
/// does not start with `x [m],y [m]`, a row of another length or with a
/// word that is not a number, centres off the lattice, a cell given twice,
/// a rotated or non-square GeoTIFF grid.
RasterFile read_raster_file(const std::string& path);

/// One map of a series: instants/depth_NNNN.csv, NNNN its number.
struct MapInstantFile {
  int number = 0;
  std::string path;
};

/// The maps STEM_NNNN.csv (or .tif where there is no CSV of that number)
/// of DIR/instants, or of DIR itself if it has no `instants` folder: the
/// output folders of `damsph depth` and `damsph lab depth`. By number.
/// IoError naming the folder if it is missing or holds none.
std::vector<MapInstantFile> list_map_instants(const std::string& dir, const std::string& stem = "depth");

}  // namespace damsph
