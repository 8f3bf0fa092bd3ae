// `damsph lab ...`: the laboratory subcommands (calibrate, fronts, depth,
// compare, synthetic), kept out of main.cpp so that main only registers and
// dispatches them.
#pragma once

#include <CLI/CLI.hpp>

#include "app/lab_jobs.hpp"

namespace damsph::cli {

struct LabCommands {
  CLI::App* lab = nullptr;
  CLI::App *calibrate = nullptr, *fronts = nullptr, *depth = nullptr, *synthetic = nullptr, *compare = nullptr;
  LabCalibrateOptions calibrate_options;
  LabFrontsOptions fronts_options;
  LabDepthOptions depth_options;
  LabSyntheticOptions synthetic_options;
  LabCompareOptions compare_options;
  std::vector<double> breach{0, 0};
  bool eight_bit = false;
};

void add_lab_commands(CLI::App& app, LabCommands& l);
/// The exit code of the lab command that was given, or -1 if none was.
int run_lab_commands(LabCommands& l);

}  // namespace damsph::cli
