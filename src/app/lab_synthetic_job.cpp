// `damsph lab synthetic`: laboratory data of known truth (lab/synthetic.hpp)
// for trying the lab commands, the tests and the user guide's pictures.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/lab_jobs.hpp"

namespace damsph {
namespace fs = std::filesystem;

int lab_synthetic_job(const LabSyntheticOptions& o) {
  try {
    if (fs::is_directory(o.output_dir) && !fs::is_empty(o.output_dir) && !o.overwrite)
      throw std::runtime_error(o.output_dir + ": not empty (--overwrite writes into it)");
    const int files = lab::write_synthetic(o.output_dir, o.setup);
    std::cout << fmt::format("damsph lab synthetic: {} files ({} frames of {} x {} px, {} chessboards) -> {}\n", files,
                             o.setup.frames, o.setup.width, o.setup.height, o.setup.boards, o.output_dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "damsph lab synthetic: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace damsph
