#include "flotsam/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace flotsam {

namespace {

constexpr double kRedrawSeconds = 0.2;  // a few redraws a second read smoothly and cost nothing
constexpr int kBarWidth = 20;

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = std::lround(seconds);
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf.data();
}

}  // namespace

Progress::Progress(double t_start, double t_end, bool enabled)
    : t0_(t_start),
      t1_(t_end),
      // A bar written into a file or a pipe is only noise: draw on a terminal only.
      enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      t_(t_start) {}

std::string Progress::format_line(double t, double t_start, double t_end, double wall_s,
                                  double steps_per_s) {
  const double span = t_end - t_start;
  const double frac = span > 0 ? std::clamp((t - t_start) / span, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(frac * kBarWidth);
  const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
  // The remaining time assumes the simulated-time rate so far holds; dt varies little.
  const double eta = frac > 0 ? wall_s * (1.0 - frac) / frac : NAN;
  std::array<char, 160> buf{};
  std::snprintf(buf.data(), buf.size(), "t = %.3f / %.3f s  [%s]%4d%%  %.0f steps/s  ETA %s", t,
                t_end, bar.c_str(), static_cast<int>(frac * 100), steps_per_s,
                clock_text(eta).c_str());
  return buf.data();
}

void Progress::update(double t, long steps) {
  if (!enabled_) return;
  if (steps0_ < 0) steps0_ = steps;
  t_ = t;
  steps_ = steps;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && std::chrono::duration<double>(now - last_).count() < kRedrawSeconds) return;
  last_ = now;
  draw();
}

void Progress::draw() {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = wall > 0 ? static_cast<double>(steps_ - std::max(steps0_, 0L)) / wall : 0;
  // "\x1b[K" clears what a longer previous line left to the right.
  std::fprintf(stderr, "\r%s\x1b[K", format_line(t_, t0_, t1_, wall, rate).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (!drawn_) return;
  draw();
  std::fputc('\n', stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace flotsam
