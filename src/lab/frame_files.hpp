// The image files of a folder, in name order: frames, chessboards.
// Plain types (no OpenCV): the app layer includes it.
#pragma once

#include <string>
#include <vector>

namespace damsph::lab {

/// The image files of a folder that OpenCV reads (.tif .tiff .png .jpg
/// .jpeg .bmp), by name. std::runtime_error naming the folder if none.
std::vector<std::string> list_frames(const std::string& folder);

}  // namespace damsph::lab
