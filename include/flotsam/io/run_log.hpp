// The run's log: DIR/run.log, one line per event with the wall-clock time since start; lines
// can also be echoed to stderr.
#pragma once
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace flotsam {

class RunLog {
 public:
  RunLog(const std::filesystem::path& file, bool echo, bool append = false);
  void line(const std::string& text);

 private:
  std::ofstream out_;
  bool echo_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace flotsam
