// A one-line progress bar on stderr (simulated time, steps per second, ETA), drawn only when
// stderr is a terminal and not --quiet, at most a few times a second.
#pragma once
#include <chrono>
#include <string>

namespace flotsam {

class Progress {
 public:
  Progress(double t_start, double t_end, bool enabled);
  void update(double t, long steps);
  void finish();  // redraws the last state and ends the line

  // The bar's text for simulated time t of [t_start, t_end], after wall_s seconds and
  // steps_per_s: "t = 1.234 / 5.000 s  [#####...............]  25%  812 steps/s  ETA 0:01:12".
  static std::string format_line(double t, double t_start, double t_end, double wall_s,
                                 double steps_per_s);

 private:
  void draw();
  double t0_, t1_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
  long steps0_ = -1;  // steps at the first update: a restarted run does not start at 0
  double t_ = 0.0;    // the last update's values, redrawn by finish()
  long steps_ = 0;
};

}  // namespace flotsam
