// `flotsam validate --all CASES_DIR -o OUT_DIR`: every case under CASES_DIR (each folder holding
// a scene.yaml, found recursively, in sorted order) through `validate`, into
// OUT_DIR/<path relative to CASES_DIR>/, with the report (report.hpp) rewritten after each case.
//
// A failing case does not stop the walk: a run stopped by the watchdog, a scene that does not
// read or build (InputError) or any other error is recorded, its message shown in the report,
// and the next case runs. Scenes without a validation section are listed, not run. Before a case
// runs, what an earlier `validate` left in its output folder (validation.csv, error_vs_runtime.*,
// dx-*/) is removed, so the report never shows another run's results as this one's.
#pragma once
#include <filesystem>
#include <string>

#include "flotsam/run/validation.hpp"

namespace flotsam {

struct ValidateAllOptions {
  ValidateOptions validate;  // validate.run.out_dir is OUT_DIR; levels and overrides for every case
  std::string command_line;  // as the report shows it
};

// The process exit code: 0 when no case failed; otherwise 1 if any case met an internal error,
// else 2 if any had bad input, else 3 (a run stopped as unstable). Throws InputError when
// CASES_DIR is no folder or OUT_DIR is CASES_DIR itself (the outputs would land in the cases).
int validate_all(const std::filesystem::path& cases_dir, const ValidateAllOptions& options);

}  // namespace flotsam
