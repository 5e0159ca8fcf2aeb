// Continuing an output directory from a checkpoint at time t (flotsam run --restart): what the
// interrupted run wrote after its last checkpoint is taken out, so that the continued run appends
// exactly what the uninterrupted run would have written.
#pragma once
#include <filesystem>

namespace flotsam {

// Keeps the header and the complete rows of a CSV output whose time (first column, as written by
// csv_time) is at most t; a row cut short by a kill goes too. Rewritten atomically; a missing
// file is left missing.
void keep_rows_up_to(const std::filesystem::path& csv, double t);

}  // namespace flotsam
