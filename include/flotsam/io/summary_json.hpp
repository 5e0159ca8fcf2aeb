// summary.json (DESIGN.md contract), written atomically (temporary name, then rename) at the
// start of a run (status "running"), and again at its end.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flotsam {

struct RunSummary {
  std::string version;
  std::string scene;  // path of the scene file
  int dimensions = 3;
  double dx = 0.0;
  long n_fluid = 0;
  long n_body_particles = 0;
  long n_wall_particles = 0;
  int n_bodies = 0;
  long steps = 0;
  double t_end = 0.0;  // simulated time reached
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  int threads = 1;
  std::vector<std::string> stages;
  std::map<std::string, double> stages_s;  // wall seconds spent in each stage
  std::string status = "ok";               // "ok" | "unstable" | "error" | "running"
  std::string message;
  std::map<std::string, double> extra;  // other numbers (dt_first, memory_mb, ...)
};

void write_summary(const std::filesystem::path& file, const RunSummary& summary);

// Minimal JSON string escaping, shared by the writers that emit JSON by hand.
std::string json_escape(const std::string& s);

// A JSON number: the shortest text that reads back as the same double; null if not finite
// (JSON has no NaN or infinity).
std::string json_number(double v);

// Writes text to file + ".tmp", then renames it over file, so a reader (or a run killed
// mid-write) never sees a half-written file. Throws std::runtime_error naming the file.
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace flotsam
