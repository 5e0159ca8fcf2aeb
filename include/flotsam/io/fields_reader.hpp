// Reading particle frames back from fields.h5 (validation metrics, tests).
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "flotsam/core/types.hpp"

namespace flotsam {

struct LoadedFrame {
  double time = 0.0;
  std::vector<Vec3> position, velocity;
  std::vector<double> density, pressure;
  std::vector<std::int8_t> kind;
};

// Number of frames in the file.
int count_frames(const std::filesystem::path& h5);
// Frame `index` (negative counts from the end: -1 is the last). Throws std::runtime_error.
LoadedFrame load_frame(const std::filesystem::path& h5, int index);

}  // namespace flotsam
