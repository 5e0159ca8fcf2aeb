#include "flotsam/io/resume_outputs.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "flotsam/io/summary_json.hpp"  // write_text_atomically
#include "flotsam/run/series.hpp"      // csv_cells

namespace flotsam {

void keep_rows_up_to(const std::filesystem::path& csv, double t) {
  if (!std::filesystem::exists(csv)) return;
  std::ifstream in(csv);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream lines(text);
  std::string header, line, kept;
  if (!std::getline(lines, header)) return;
  const std::size_t columns = csv_cells(header).size();
  kept = header + "\n";
  // Times are written with 12 significant digits: a row at the checkpoint's own time reads back
  // within 1e-12 of it.
  const double limit = t + 1e-11 * std::max(1.0, std::abs(t));
  std::size_t consumed = header.size() + 1;
  while (std::getline(lines, line)) {
    consumed += line.size() + 1;
    const bool complete = consumed <= text.size() || text.back() == '\n';
    if (!complete || csv_cells(line).size() != columns) break;
    try {
      if (std::stod(line) > limit) break;
    } catch (const std::exception&) {
      break;
    }
    kept += line + "\n";
  }
  write_text_atomically(csv, kept);
}

}  // namespace flotsam
