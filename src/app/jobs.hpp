// The jobs of the damsph program, as library functions: the CLI only parses
// arguments and calls these (DESIGN.md §1, post and cli layers).
#pragma once

#include <string>
#include <vector>

namespace damsph {

struct BuildOptions {
  std::string case_file;
  std::string output_dir;
  double dp = 0;  // > 0 overrides the case's dp
  bool overwrite = false;
};

struct RunOptions {
  std::string case_file;   // empty with resume
  std::string output_dir;
  double dp = 0;           // > 0 overrides the case's dp
  double tmax = 0;         // > 0 overrides TimeMax
  int threads = 0;         // 0: OpenMP default
  std::string backend = "cpu";
  std::string precision = "mixed";  // pair terms: mixed (float on double differences) or double
  bool overwrite = false;
  bool resume = false;     // continue the run in output_dir from its checkpoint
  bool quiet = false;      // no progress output on the terminal
  double rebalance = 0.10; // parallel runs: new decomposition when max / mean - 1 of the ranks' work exceeds it
  // Parallel runs: "collective" (every rank writes its particles into each
  // snapshot and checkpoint, parallel HDF5), "gather" (rank 0 gathers and
  // writes them), "auto" (collective when this build has parallel HDF5).
  std::string parallel_output = "auto";
};

struct BenchOptions {
  std::vector<double> dp{0.013, 0.0085, 0.0062};
  double tmax = 0.02;
  int threads = 0;
  std::string backend = "cpu";
  std::string case_file;   // empty: the built-in dam break (scheme below)
  long long steps = 0;     // > 0: time this many steps instead of tmax
  std::string scheme = "verlet-cubic";  // or "symplectic-wendland"
  int repeat = 1;  // timed runs per resolution; the median run is reported
  std::string cells = "auto";  // neighbour cells: auto, 2h or h
  std::string precision = "mixed";  // pair terms: mixed or double
  std::string cpu_loop = "default";  // the CPU force loop: default, fast, pair-once or reference
  int copies_x = 1, copies_y = 1;  // the built-in case's tank repeated (weak scaling)
};

struct IsosurfaceOptions {
  std::string run_dir;
  std::string output_dir;   // empty: RUN_DIR/isosurface
  double spacing = 0;       // m, grid spacing; 0: dp / 2
  double level = 0.5;       // level of the colour function
  double h = 0;             // m, kernel smoothing length; 0: the run's h
  double t_begin = -1e300, t_end = 1e300;  // s: snapshots in this window
  bool quiet = false;
};

struct ReportOptions {
  std::string run_dir;
  std::string output;  // empty: RUN_DIR/report.html
};

struct MeasureOptions {
  std::string run_dir;
  std::vector<std::string> points;  // "x,y,z" each (--point)
  std::string points_file;          // MeasureTool points file (--points)
  std::string output_dir;           // default RUN_DIR/measure
  bool overwrite = false;
};

struct FlowOptions {
  std::string run_dir;
  std::string boxes_file;           // FlowTool-style boxes file (--boxes)
  std::string output_dir;           // default RUN_DIR/flow
  bool overwrite = false;
};

/// damsph vtk: ParaView files of a run directory (post/vtk_export.hpp).
struct VtkOptions {
  std::string run_dir;
  std::string output_dir;  // empty: RUN_DIR/vtk
  std::string fields = "position,velocity,density,pressure,id,mk,kind";
  std::string types = "fluid,bound,moving";
  std::vector<int> mks;    // empty: all
  double time_min = -1e300, time_max = 1e300;  // s
};

/// damsph validate: the benchmark suite (validation/suite.xml), DBC against mDBC.
struct ValidateOptions {
  std::string suite;               // empty: default_suite_path()
  std::string output_dir = "validation-results";
  std::vector<std::string> cases;  // run only these (by name, at full resolution)
  bool all = false;                // every case at full resolution (default: the quick ones, coarse)
  std::vector<int> resolutions;    // particles over each case's length, one run each (a convergence study)
  bool plot = true;
};
/// $DAMSPH_VALIDATION_DIR/suite.xml if set, else the source tree's validation/suite.xml.
std::string default_suite_path();

/// Each returns the process exit code and prints what a user needs; errors in
/// the input are reported as "file:line: error: ..." on stderr.
int build_job(const BuildOptions& options);
int run_job(const RunOptions& options);
int info_job(const std::string& run_dir);
int bench_job(const BenchOptions& options);
int isosurface_job(const IsosurfaceOptions& options);
int report_job(const ReportOptions& options);
int measure_job(const MeasureOptions& options);
int flow_job(const FlowOptions& options);
int vtk_job(const VtkOptions& options);
int validate_job(const ValidateOptions& options);

}  // namespace damsph
