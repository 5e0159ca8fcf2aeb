// checkpoint.h5 (DESIGN.md contract): everything a run needs to continue exactly where it was,
// as named arrays of doubles and of integers (one HDF5 dataset each, at the root), plus the
// scene it belongs to. Written atomically: to DIR/checkpoint.h5.tmp, then renamed over
// DIR/checkpoint.h5, so a run killed while writing leaves the previous checkpoint whole.
// What the arrays are is the Simulation's and the runner's business (Simulation::snapshot); this
// file only stores them.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flotsam {

struct Checkpoint {
  std::string scene;    // the scene file it was written for (a check, and the message)
  std::string version;  // flotsam's: a checkpoint continues bit for bit in the same build only
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;

  // The array `name`, which must exist and hold `size` values (0: any): InputError otherwise,
  // naming the file given to read_checkpoint.
  const std::vector<double>& real(const std::string& name, std::size_t size = 0) const;
  const std::vector<std::int64_t>& integer(const std::string& name, std::size_t size = 0) const;
  std::filesystem::path file;  // where it was read from (messages)
};

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

// InputError naming the file when it is missing, unreadable or not a flotsam checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace flotsam
