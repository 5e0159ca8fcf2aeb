// Runs a scene from start (or a checkpoint) to end and writes the output directory (DESIGN.md
// contracts): summary.json, run.log, fields.h5 + fields.xdmf, probes.csv, bodies.csv, and
// checkpoint.h5 every output.checkpoint_every seconds of simulated time and at the end. A watchdog stop leaves every file
// written so far readable and summary.json with status "unstable" and the diagnosis.
#pragma once
#include <filesystem>

#include "flotsam/io/scene.hpp"
#include "flotsam/io/summary_json.hpp"

namespace flotsam {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  // A checkpoint.h5 to continue from (empty: start at time.start). The outputs in out_dir are
  // continued: what was written after the checkpoint is replaced by the continued run's.
  std::filesystem::path restart;
  int threads = 0;      // 0: OpenMP's default
  bool quiet = false;   // no progress bar, no log echo
};

struct RunResult {
  RunSummary summary;
  int exit_code = 0;    // 0 done, 3 stopped by the watchdog
};

// Throws InputError for a scene that cannot be built (after writing summary.json "error").
RunResult run_scene(const Scene& scene, const RunOptions& options);

// Makes the -o folder if need be; throws InputError naming the option when it cannot be made or
// written to.
void prepare_output_folder(const std::filesystem::path& dir);

// The version string written into summaries.
const char* flotsam_version();

}  // namespace flotsam
