// `damsph report`: one self-contained HTML page of a run, made by
// scripts/report.py from what the run and its analyses wrote.
#include <iostream>

#include <fmt/format.h>

#include "app/jobs.hpp"
#include "app/python_script.hpp"
#include "post/snapshot_series.hpp"

namespace damsph {

int report_job(const ReportOptions& o) {
  try {
    list_snapshots(o.run_dir);  // a clear error if this is not a run folder
    const std::string script = find_script("report.py");
    if (script.empty())
      throw std::runtime_error("scripts/report.py not found: set DAMSPH_SCRIPTS_DIR to damsph's scripts folder");
    const std::string out = o.output.empty() ? o.run_dir + "/report.html" : o.output;
    const int rc = run_python_script(script, {o.run_dir, out});
    if (rc == 3)  // report.py's "a file of the run is not as damsph writes it", named above
      throw std::runtime_error(fmt::format("{}: no report: a file of {} is not as damsph writes it (above)",
                                           script, o.run_dir));
    if (rc != 0)
      throw std::runtime_error(fmt::format(
          "{} failed (exit {}): it needs Debian's /usr/bin/python3 with python3-h5py and "
          "python3-matplotlib (scripts/install-deps.sh installs them)",
          script, rc));
    fmt::print("report: {}\n", out);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "damsph report: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
