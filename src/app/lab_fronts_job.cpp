// `damsph lab fronts`: the wave front and wetted area of every camera frame,
// in the CSV form `damsph front --experiment` reads, with overlays.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/lab_jobs.hpp"
#include "app/progress.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "post/front_curves.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

void prepare_folder(const std::string& dir, bool overwrite) {
  if (fs::exists(dir) && !fs::is_directory(dir)) throw std::runtime_error(dir + ": exists and is not a folder");
  if (fs::is_directory(dir) && !fs::is_empty(dir) && !overwrite)
    throw std::runtime_error(dir + ": not empty (--overwrite writes into it)");
  fs::create_directories(dir);
}

int run(const LabFrontsOptions& o) {
  prepare_folder(o.output_dir, o.overwrite);
  lab::FrontsOptions f = o.fronts;
  if (o.overlays) f.overlay_dir = (fs::path(o.output_dir) / "overlays").string();
  Progress bar(0, 1, !o.quiet, stderr);
  bool started = false;
  const lab::FrontsRun run = lab::run_fronts(f, [&](std::size_t done, std::size_t total) {
    if (!started) { bar = Progress(0, static_cast<double>(total), !o.quiet, stderr); started = true; }
    bar.update_items(done, "frames");
  });
  bar.finish();
  std::vector<FrontInstant> fronts;
  int found = 0;
  for (const lab::FrontLines& l : run.fronts) {
    if (!l.found) continue;
    ++found;
    FrontInstant fi;
    fi.instant = l.frame;
    fi.time = l.frame / o.fps;
    for (std::size_t k = 0; k < l.lines.size(); ++k) {
      Polyline p;
      p.closed = l.closed[k];
      for (const auto& q : l.lines[k]) p.points.push_back(Point2{{q[0], q[1]}});
      fi.lines.push_back(p);
    }
    fronts.push_back(fi);
  }
  const std::string fronts_csv = (fs::path(o.output_dir) / "fronts.csv").string();
  if (!fronts.empty()) write_front_csv(fronts_csv, fronts);
  const std::string areas_csv = (fs::path(o.output_dir) / "areas.csv").string();
  write_through_temporary(areas_csv, [&](const std::string& tmp) {
    CsvWriter w(tmp, {{"instant", ""}, {"time", "s"}, {"wetted area", "m2"}, {"threshold", "normalised"},
                      {"wet pixels", ""}, {"found", ""}});
    for (const lab::FrontLines& l : run.fronts)
      w.row({static_cast<double>(l.frame), l.frame / o.fps, l.wetted_area, l.threshold,
             static_cast<double>(l.wet_pixels), l.found ? 1.0 : 0.0});
  });
  const double rate = static_cast<double>(run.frames) / std::max(run.seconds, 1e-9);
  std::cout << fmt::format(
      "damsph lab fronts: {} frames of {} x {} px in {:.2f} s ({:.1f} frames/s{}); water at the breach in {}; "
      "-> {}{}, {}{}\n",
      run.frames, run.width, run.height, run.seconds, rate, o.overlays ? ", overlays included" : "", found,
      fronts.empty() ? "" : fronts_csv, fronts.empty() ? "no fronts" : "", areas_csv,
      o.overlays ? ", " + f.overlay_dir : "");
  return 0;
}

}  // namespace

int lab_fronts_job(const LabFrontsOptions& options) {
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "damsph lab fronts: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
