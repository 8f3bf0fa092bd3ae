// `damsph lab fronts` as a library function: the wave front of every frame
// of an experiment (frame_source -> frame_normalisation -> front_extraction),
// frames processed in parallel (OpenMP), overlays written on the way.
// Plain types only: the app layer includes this without OpenCV.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace damsph::lab {

struct FrontSettings {
  double threshold = -1;   // normalised (0..1) wet threshold; < 0: Otsu per frame
  int smooth = 5;          // px: median filter side (odd) before binarising (0 or 1: none)
  std::array<double, 2> breach{0, 0};  // world m: the water kept is connected to this point
  int seed_radius = 25;    // px: search for wet pixels this far round the breach
  int edge_margin = 2;     // px: front points this close to hidden pixels are dropped
};

/// The front of one frame, in metres.
struct FrontLines {
  int frame = 0;           // number in the sequence (0 = first)
  double threshold = 0;    // normalised threshold used
  bool found = false;      // water at the breach
  std::vector<std::vector<std::array<double, 2>>> lines;  // world m: front pieces
  std::vector<bool> closed;                              // per piece
  double wetted_area = 0;  // m2: inside the outer boundary (holes filled)
  int wet_pixels = 0;
};

struct FrontsOptions {
  std::string frames;          // folder of images or a video file
  std::string calibration;     // damsph lab calibrate's file
  std::string background;      // background image; empty: frame background_frame of `frames`
  int background_frame = -1;
  std::string masks;           // masks file (masks.hpp); empty: none
  int every = 1;               // every K-th frame (previews)
  FrontSettings settings;
  std::string overlay_dir;     // PNG overlays here; empty: none
  double overlay_scale = 0;    // 0: 1/k, 800 px wide at most (the overlays cost time)
  int threads = 0;             // 0: OpenMP default
};

struct FrontsRun {
  std::vector<FrontLines> fronts;  // by frame number
  std::size_t frames = 0;
  double seconds = 0;              // wall time of the frame loop
  int width = 0, height = 0;
};

/// progress(done, total) is called from one thread after each frame.
/// std::runtime_error naming the file for bad input.
FrontsRun run_fronts(const FrontsOptions& options,
                     const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace damsph::lab
