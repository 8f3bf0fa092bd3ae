// `damsph lab synthetic`: laboratory data of known truth (lab/synthetic.hpp)
// for trying the lab commands, the tests and the user guide's pictures: an
// analytic spreading disc, or a simulated flood rendered from the depth
// maps of `damsph depth`.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/lab_jobs.hpp"
#include "post/map_envelope.hpp"
#include "post/raster_file.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

// The maps of `path` (a file, or a folder of depth_NNNN maps) in frame order.
lab::SyntheticFlood read_flood(const std::string& path) {
  lab::SyntheticFlood flood;
  if (fs::is_directory(path)) {
    const std::vector<MapInstantFile> maps = list_map_instants(path, "depth");
    for (const MapInstantFile& m : maps) {
      flood.depth.push_back(read_raster_file(m.path).band("depth"));
      flood.sources.push_back(fmt::format("{} (instant {})", m.path, m.number));
    }
    for (std::size_t k = 0; k < maps.size(); ++k)
      if (maps[k].number != static_cast<int>(k)) {
        std::cerr << fmt::format(
            "damsph lab synthetic: warning: {}: the maps are not instants 0, 1, 2, ...; the lab commands number "
            "frames by their position, so frame {} shows instant {} (truth.txt lists them all)\n",
            path, k, maps[k].number);
        break;
      }
  } else {
    flood.depth.push_back(read_raster_file(path).band("depth"));
    flood.sources.push_back(path);
  }
  return flood;
}

}  // namespace

int lab_synthetic_job(const LabSyntheticOptions& o) {
  try {
    if (fs::is_directory(o.output_dir) && !fs::is_empty(o.output_dir) && !o.overwrite)
      throw std::runtime_error(o.output_dir + ": not empty (--overwrite writes into it)");
    if (o.depth_maps.empty()) {
      const int files = lab::write_synthetic(o.output_dir, o.setup);
      std::cout << fmt::format("damsph lab synthetic: {} files ({} frames of {} x {} px, {} chessboards) -> {}\n",
                               files, o.setup.frames, o.setup.width, o.setup.height, o.setup.boards, o.output_dir);
      return 0;
    }
    const lab::SyntheticFlood flood = read_flood(o.depth_maps);
    lab::SyntheticSetup setup = o.setup;
    lab::view_covering(setup, flood.depth.front().grid);
    std::size_t deep = 0;
    for (const Raster& r : flood.depth)
      for (double h : r.values) deep += h != kMapNoData && h > setup.law.peak_depth();
    if (deep)
      std::cerr << fmt::format("damsph lab synthetic: warning: {} cell-frames are deeper than {:.4f} m, the end of "
                               "the Lambert-Beer law's monotone branch: rendered as that depth (lab depth will "
                               "count them saturated)\n",
                               deep, setup.law.peak_depth());
    const int files = lab::write_synthetic(o.output_dir, setup, &flood);
    std::cout << fmt::format(
        "damsph lab synthetic: {} files ({} frames of {} x {} px from the depth maps of {}, the camera aimed at "
        "({:.3g}, {:.3g}) m from {:.3g} times the disc's distance; {} chessboards) -> {}\n",
        files, flood.depth.size(), setup.width, setup.height, o.depth_maps, setup.view_x, setup.view_y,
        setup.view_scale, setup.boards, o.output_dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "damsph lab synthetic: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
