#include "flotsam/run/series.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "flotsam/core/errors.hpp"

namespace flotsam {

Series read_two_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the reference file " + file.string());
  Series out;
  std::string line;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double a, b;
    if (s >> a >> b) out.emplace_back(a, b);
  }
  if (out.empty()) throw InputError("the reference file " + file.string() + " holds no data");
  return out;
}

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

Series read_probe(const std::filesystem::path& file, const std::string& quantity,
                  const std::string& probe) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("no probes.csv in " + file.parent_path().string());
  Series out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() == 4 && cells[2] == quantity && (probe.empty() || cells[1] == probe))
      out.emplace_back(std::stod(cells[0]), std::stod(cells[3]));
  }
  return out;
}

double interpolate(const Series& s, double t) {
  if (s.empty()) return 0.0;
  if (t <= s.front().first) return s.front().second;
  if (t >= s.back().first) return s.back().second;
  auto it = std::lower_bound(s.begin(), s.end(), std::make_pair(t, -1e300));
  const auto& [t1, v1] = *it;
  const auto& [t0, v0] = *(it - 1);
  return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
}

}  // namespace flotsam
