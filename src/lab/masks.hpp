// Mask polygons: the parts of a frame to hide (gate, walls, anything not
// floor), read from a text file, one polygon a line:
//
//     pixel x1 y1 x2 y2 x3 y3 ...   # raw pixels of the camera's frames
//     world x1 y1 x2 y2 x3 y3 ...   # metres on the floor plane
//
// at least three vertices; blank lines and '#' comments are skipped.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace damsph::lab {

struct MaskPolygon {
  bool world = false;                        // vertices in m (else raw px)
  std::vector<std::array<double, 2>> points;
  int line = 0;                              // line in the file, for messages
};

/// std::runtime_error naming file and line for a bad line.
std::vector<MaskPolygon> read_masks(const std::string& path);

}  // namespace damsph::lab
