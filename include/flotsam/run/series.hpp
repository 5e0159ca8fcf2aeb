// Time series that validation reads: reference files and the run's CSV outputs.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flotsam {

using Series = std::vector<std::pair<double, double>>;

// Two numeric columns, separated by spaces, tabs or commas; lines that do not start with two
// numbers (headers, citations) are skipped. InputError when unreadable or empty.
Series read_two_columns(const std::filesystem::path& file);

// probes.csv rows of one probe quantity (all probes, or only `probe` when given), in time order.
Series read_probe(const std::filesystem::path& file, const std::string& quantity,
                  const std::string& probe = "");

// The comma-separated cells of one line of a CSV output (no quoting: flotsam's own columns).
std::vector<std::string> csv_cells(const std::string& line);

// Linear interpolation, held constant beyond the ends.
double interpolate(const Series& s, double t);

}  // namespace flotsam
