// PNG plots drawn with gnuplot (Debian gnuplot-nox). Where gnuplot is missing, the data files
// are still written beside the PNG's name and one line on stderr says how to get the plots.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flotsam {

struct PlotSeries {
  std::string title;
  std::vector<std::pair<double, double>> points;
  std::string style = "lines lw 2";  // a gnuplot style: "points pt 7 ps 0.6", "linespoints" ...
};

// Returns true when the PNG was drawn.
bool plot_lines(const std::filesystem::path& png, const std::string& title,
                const std::string& xlabel, const std::string& ylabel,
                const std::vector<PlotSeries>& series, bool log_log = false);

}  // namespace flotsam
