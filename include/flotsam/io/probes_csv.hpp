// probes.csv (DESIGN.md contract): header t,probe,quantity,value; one row per probe value per
// output time, flushed after every write so a killed run keeps what it measured.
// quantity is one of free-surface, pressure, velocity (the speed |u|; the components go in rows
// velocity-x, velocity-y, velocity-z), front.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace flotsam {

class ProbesWriter {
 public:
  // append: continue an existing file (a restart), writing the header only if it is empty.
  explicit ProbesWriter(const std::filesystem::path& file, bool append = false);
  void write(double t, const std::string& probe, const std::string& quantity, double value);

 private:
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace flotsam
