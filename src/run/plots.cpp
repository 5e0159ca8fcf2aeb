#include "flotsam/run/plots.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>

namespace flotsam {
namespace {

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool plot_lines(const std::filesystem::path& png, const std::string& title,
                const std::string& xlabel, const std::string& ylabel,
                const std::vector<PlotSeries>& series, bool log_log) {
  const std::filesystem::path data = png.parent_path() / (png.stem().string() + ".dat");
  std::ofstream d(data);
  d.precision(10);
  for (const PlotSeries& s : series) {
    d << "# " << s.title << "\n";
    for (const auto& [x, y] : s.points) d << x << " " << y << "\n";
    d << "\n\n";  // gnuplot index separator
  }
  d.close();
  if (!have_gnuplot()) {
    std::cerr << "flotsam: no gnuplot, so " << png.string() << " was not drawn (data in "
              << data.string() << "); install it with: apt-get install gnuplot-nox\n";
    return false;
  }
  const std::filesystem::path script = png.parent_path() / (png.stem().string() + ".gp");
  std::ofstream g(script);
  const bool key_beside = series.size() > 6;
  g << "set terminal pngcairo size " << (key_beside ? "1300" : "900") << ",600 noenhanced\n"
    << "set output " << quoted(png.string()) << "\n"
    << "set title " << quoted(title) << "\nset xlabel " << quoted(xlabel) << "\nset ylabel "
    << quoted(ylabel) << "\nset grid\n";
  // Many curves (a case scored on several metrics, each with two impact models) would hide the
  // data behind their legend: it goes beside the plot then.
  g << (key_beside ? "set key outside right top\n" : "set key left top\n");
  if (log_log) g << "set logscale xy\n";
  g << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    g << (i ? ", " : "") << quoted(data.string()) << " index " << i << " with "
      << series[i].style << " title "
      << quoted(series[i].title);
  if (series.empty()) g << "0 notitle";
  g << "\n";
  g.close();
  const std::string cmd = "gnuplot " + quoted(script.string()) + " 2>/dev/null";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace flotsam
