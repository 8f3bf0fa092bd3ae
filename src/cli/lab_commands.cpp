#include "cli/lab_commands.hpp"

namespace damsph::cli {
namespace {

// What fronts and depth share: the frames, the camera, background and masks.
void add_frame_options(CLI::App* cmd, std::string& frames, std::string& calibration, std::string& background,
                       int& background_frame, std::string& masks, int& every, int& threads) {
  cmd->add_option("frames", frames, "Folder of frames (16-bit TIFF, 8-bit PNG/JPEG; sorted by name) or a video file")
      ->required();
  cmd->add_option("-c,--calibration", calibration, "Calibration file of `damsph lab calibrate`")->required();
  cmd->add_option("--background", background, "Background image (the floor without water)");
  cmd->add_option("--background-frame", background_frame, "Use this frame of FRAMES as the background (0 = first)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--masks", masks, "Mask polygons file: 'pixel|world x1 y1 x2 y2 ...' a line (gate, walls)");
  cmd->add_option("--every", every, "Only every K-th frame (previews)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", threads, "Threads (default: OMP_NUM_THREADS, else all cores)")->check(CLI::PositiveNumber);
}

}  // namespace

void add_lab_commands(CLI::App& app, LabCommands& l) {
  l.lab = app.add_subcommand("lab", "The laboratory side: camera calibration, fronts and depths from camera frames");
  l.lab->require_subcommand(1);

  LabCalibrateOptions& c = l.calibrate_options;
  l.calibrate = l.lab->add_subcommand("calibrate", "Camera intrinsics and distortion from chessboard images, and the "
                                                   "floor plane in metres from marked ground points");
  l.calibrate->add_option("chessboards", c.chessboards, "Chessboard images, or folders of them")->required();
  l.calibrate->add_option("--ground-points", c.ground_points, "Text file: 'u v x y' a line (raw px, m), at least 4")
      ->required();
  l.calibrate->add_option("--columns", c.columns, "Inner corners of the chessboard along a row (default 9)")
      ->check(CLI::Range(2, 100));
  l.calibrate->add_option("--rows", c.rows, "Inner corners along a column (default 6)")->check(CLI::Range(2, 100));
  l.calibrate->add_option("--square", c.square, "Side of a chessboard square (m) (default 0.025)")
      ->check(CLI::PositiveNumber);
  l.calibrate->add_flag("--k3", c.fit_k3, "Fit the radial distortion term k3 too (wide-angle lenses; default k3 = 0)");
  l.calibrate->add_option("-o,--output", c.output, "Calibration file to write (YAML)")->required();
  l.calibrate->add_flag("--overwrite", c.overwrite, "Replace an existing calibration file");

  LabFrontsOptions& f = l.fronts_options;
  l.fronts = l.lab->add_subcommand("fronts", "Wave front polylines (m), wetted areas and overlays of every frame");
  add_frame_options(l.fronts, f.fronts.frames, f.fronts.calibration, f.fronts.background, f.fronts.background_frame,
                    f.fronts.masks, f.fronts.every, f.fronts.threads);
  l.fronts->add_option("-o,--output", f.output_dir, "Output folder")->required();
  l.fronts->add_option("--fps", f.fps, "Camera frame rate (Hz): frame N at t = N / fps (default 41.388, the thesis')")
      ->check(CLI::PositiveNumber);
  l.fronts->add_option("--breach", l.breach, "World point x y (m) the water must be connected to (default 0 0)")
      ->expected(2);
  l.fronts->add_option("--threshold", f.fronts.settings.threshold,
                       "Wet above this normalised value (background - frame) / background (default: Otsu per frame)")
      ->check(CLI::Range(0.0, 1.0));
  l.fronts->add_option("--smooth", f.fronts.settings.smooth, "Median filter side before binarising (odd, px; default 5, 1: none)")
      ->check(CLI::Range(1, 51));
  l.fronts->add_option("--edge-margin", f.fronts.settings.edge_margin,
                       "Front points this close to a mask or the frame's edge are left out (px; default 2)")
      ->check(CLI::Range(0, 100));
  l.fronts->add_option("--overlay-scale", f.fronts.overlay_scale, "Scale of the overlay PNGs (default: 800 px wide at most)")
      ->check(CLI::Range(0.05, 4.0));
  l.fronts->add_flag("!--no-overlays", f.overlays, "No overlay PNGs");
  l.fronts->add_flag("--overwrite", f.overwrite, "Write into a non-empty output folder");
  l.fronts->add_flag("-q,--quiet", f.quiet, "No progress bar");

  LabDepthOptions& d = l.depth_options;
  l.depth = l.lab->add_subcommand("depth", "Water depth maps of the frames by Lambert-Beer (the files of `damsph depth`)");
  add_frame_options(l.depth, d.depth.frames, d.depth.calibration, d.depth.background, d.depth.background_frame,
                    d.depth.masks, d.depth.every, d.depth.threads);
  l.depth->add_option("-o,--output", d.output_dir, "Output folder")->required();
  l.depth->add_option("--grid", d.grid, "xmin,ymin,xmax,ymax,cell (m) of the depth maps")->required();
  l.depth->add_option("--fps", d.fps, "Camera frame rate (Hz) (default 41.388)")->check(CLI::PositiveNumber);
  l.depth->add_option("--a", d.depth.law.a, "k'(h) = a ln(h) + b: a (default -0.102, the thesis')");
  l.depth->add_option("--b", d.depth.law.b, "b (default 0.3025, the thesis')");
  l.depth->add_option("--factor", d.depth.law.factor,
                      "Campaign factor c in I/I0 = exp(-c k'(h) h) (default 1.5, the thesis' runs without the cone; 2.3 with it)")
      ->check(CLI::PositiveNumber);
  l.depth->add_option("--unit", d.depth.law.unit, "Metres per unit of h in the law (default 0.01: h in cm)")
      ->check(CLI::PositiveNumber);
  l.depth->add_option("--known", d.known, "IMAGE:DEPTH_M of uniform known depth, repeatable: fit a and b to them");
  l.depth->add_option("--smooth", d.depth.smooth, "Box filter of I/I0 before sampling (px; default 1: none)")
      ->check(CLI::Range(1, 51));
  l.depth->add_flag("--geotiff", d.geotiff, "Also a GeoTIFF per instant");
  l.depth->add_flag("--overwrite", d.overwrite, "Write into a non-empty output folder");
  l.depth->add_flag("-q,--quiet", d.quiet, "No progress bar");

  LabCompareOptions& m = l.compare_options;
  l.compare = l.lab->add_subcommand("compare", "Experiment against a simulation run: fronts (distance, overlap), "
                                               "sector speeds, depth differences (maps, points, lines)");
  l.compare->add_option("run", m.run_dir, "Run directory (3D)")->required()->check(CLI::ExistingDirectory);
  l.compare->add_option("-o,--output", m.output_dir, "Output folder (default RUN/lab-compare, which `damsph report` shows)");
  l.compare->add_option("--fronts", m.fronts, "fronts.csv of `damsph lab fronts`")->check(CLI::ExistingFile);
  l.compare->add_option("--depth", m.depth_dir,
                        "Output folder of `damsph lab depth`: maps of experiment - model depth per frame")
      ->check(CLI::ExistingDirectory);
  l.compare->add_option("--point", m.points, "x,y (m) where depths are compared, repeatable")->allow_extra_args(false);
  l.compare->add_option("--line", m.lines,
                        "x1,y1,x2,y2[,half_width,step] (m): depths compared along the line, repeatable (as "
                        "`damsph depth --line`; defaults 0.0075 and 0.002)")
      ->allow_extra_args(false);
  l.compare->add_option("--wet-depth", m.wet_depth,
                        "The difference maps leave out cells no deeper than this in both (m; default 0.001)")
      ->check(CLI::NonNegativeNumber);
  l.compare->add_option("--impact", m.impact, "Impact point x y (m): sector speeds of both fronts")->expected(2);
  l.compare->add_option("--fps", m.fps, "Camera frame rate (Hz): frame N against the run at N / fps (default 41.388)")
      ->check(CLI::PositiveNumber);
  l.compare->add_flag("!--no-plot", m.plot, "No PNG figures");
  l.compare->add_flag("--overwrite", m.overwrite, "Write into a non-empty output folder");

  LabSyntheticOptions& s = l.synthetic_options;
  l.synthetic = l.lab->add_subcommand("synthetic", "Synthetic lab data of known truth (chessboards, ground points, "
                                                   "masks, background, frames of a spreading disc or of depth maps)");
  l.synthetic->add_option("-o,--output", s.output_dir, "Output folder")->required();
  l.synthetic->add_option("--width", s.setup.width, "Frame width (px) (default 640)")->check(CLI::Range(64, 10000));
  l.synthetic->add_option("--height", s.setup.height, "Frame height (px) (default 480)")->check(CLI::Range(64, 10000));
  l.synthetic->add_option("--frames", s.setup.frames, "Frames (default 12)")->check(CLI::Range(1, 100000));
  l.synthetic->add_option("--boards", s.setup.boards, "Chessboard views (default 12; 0: none)")->check(CLI::Range(0, 100));
  l.synthetic->add_option("--noise", s.setup.noise, "Relative Gaussian noise (default 0.004)")->check(CLI::Range(0.0, 0.5));
  l.synthetic->add_flag("--8bit", l.eight_bit, "8-bit PNG frames instead of 16-bit TIFF");
  l.synthetic->add_option("--depth-maps", s.depth_maps,
                          "A depth map of `damsph depth` (CSV or GeoTIFF) or its output folder: frames of that "
                          "simulated flood instead of the disc (frame k = the k-th map)")
      ->check(CLI::ExistingPath);
  l.synthetic->add_flag("--overwrite", s.overwrite, "Write into a non-empty output folder");
}

int run_lab_commands(LabCommands& l) {
  if (!l.lab || !*l.lab) return -1;
  if (*l.calibrate) return lab_calibrate_job(l.calibrate_options);
  if (*l.fronts) {
    l.fronts_options.fronts.settings.breach = {l.breach[0], l.breach[1]};
    return lab_fronts_job(l.fronts_options);
  }
  if (*l.depth) return lab_depth_job(l.depth_options);
  if (*l.compare) {
    if (l.compare_options.output_dir.empty()) l.compare_options.output_dir = l.compare_options.run_dir + "/lab-compare";
    return lab_compare_job(l.compare_options);
  }
  if (*l.synthetic) {
    l.synthetic_options.setup.sixteen_bit = !l.eight_bit;
    return lab_synthetic_job(l.synthetic_options);
  }
  return 2;
}

}  // namespace damsph::cli
