#include "flotsam/io/run_log.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace flotsam {

RunLog::RunLog(const std::filesystem::path& file, bool echo, bool append)
    : out_(file, append ? std::ios::app : std::ios::trunc), echo_(echo), start_(std::chrono::steady_clock::now()) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot open for writing");
}

void RunLog::line(const std::string& text) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::array<char, 32> stamp{};
  std::snprintf(stamp.data(), stamp.size(), "[%6.1f s] ", s);
  // Flushed per line so the log of a killed or hung run shows how far it got.
  out_ << stamp.data() << text << '\n' << std::flush;
  if (echo_) {
    // On a terminal a progress bar may be sitting on the current line: clear it first (the bar
    // redraws itself on its next update) so the message does not run into it.
    const char* clear = isatty(STDERR_FILENO) ? "\r\x1b[K" : "";
    std::cerr << clear << stamp.data() << text << '\n' << std::flush;
  }
}

}  // namespace flotsam
