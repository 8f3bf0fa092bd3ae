// The camera of a laboratory campaign: intrinsics and lens distortion from
// chessboard images (OpenCV calibrateCamera, pinhole model with distortion
// k1 k2 p1 p2 k3), and the mapping of the floor plane to metres, a
// homography from undistorted pixels to world (x, y), fitted to at least
// four marked ground points. One calibration file (YAML, OpenCV's
// FileStorage) holds both; `damsph lab fronts/depth` read it.
//
// Pixels: (u, v) with u to the right and v down, (0, 0) the centre of the
// top-left pixel (OpenCV's convention). "Raw" pixels are those of the
// camera's frames; "undistorted" pixels those of the same camera without
// lens distortion (same matrix K).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace damsph::lab {

struct Calibration {
  int width = 0, height = 0;                // px: the frames' size
  std::array<double, 9> camera_matrix{};    // K, row-major
  std::array<double, 5> distortion{};       // k1 k2 p1 p2 k3
  std::array<double, 9> pixel_to_world{};   // homography: undistorted px -> world m, row-major
  double reprojection_rms = 0;              // px: calibrateCamera's RMS over the chessboards
  int views = 0;                            // chessboard images used
  double ground_rms = 0;                    // m: RMS of the ground points through the homography
  int ground_points = 0;
};

struct ChessboardSpec {
  int columns = 9, rows = 6;  // inner corners
  double square = 0.025;      // m: side of a square
  /// Fit the sixth-order radial term k3 too. Off by default (k3 = 0), as
  /// OpenCV advises for all but wide-angle lenses: boards rarely fill the
  /// frame's corners, and a free k3 then bends the corners by pixels.
  bool fit_k3 = false;
};

/// Intrinsics and distortion from chessboard images. Images in which the
/// board is not found are skipped and named in `skipped`. Throws
/// std::runtime_error naming the file for an unreadable image or one of
/// another size, and when fewer than 3 views are found.
Calibration calibrate_intrinsics(const std::vector<std::string>& images, const ChessboardSpec& board,
                                 std::vector<std::string>* skipped = nullptr);

struct GroundPoint {
  double u = 0, v = 0;  // raw px
  double x = 0, y = 0;  // world m
};

/// The points of a text file, one "u v x y" a line (blank lines and '#'
/// comments skipped). Throws std::runtime_error naming file and line for a
/// line that is not four numbers, a pixel outside the image (when width > 0)
/// and fewer than four points.
std::vector<GroundPoint> read_ground_points(const std::string& path, int width = 0, int height = 0);

/// Fits the plane mapping of `calib` (its intrinsics set) to the points;
/// sets pixel_to_world, ground_rms and ground_points. Throws for fewer than
/// four points or points in a degenerate (collinear) layout.
void fit_ground_plane(Calibration& calib, const std::vector<GroundPoint>& points);

void write_calibration(const std::string& path, const Calibration& calib);
/// Throws std::runtime_error naming the file when it is missing or lacks a field.
Calibration read_calibration(const std::string& path);

/// World (m) of a raw pixel, and back.
std::array<double, 2> raw_pixel_to_world(const Calibration& calib, double u, double v);
std::array<double, 2> world_to_raw_pixel(const Calibration& calib, double x, double y);
/// World (m) of an undistorted pixel, and back.
std::array<double, 2> undistorted_to_world(const Calibration& calib, double u, double v);
std::array<double, 2> world_to_undistorted(const Calibration& calib, double x, double y);

}  // namespace damsph::lab
