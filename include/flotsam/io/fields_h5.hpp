// Particle frames in HDF5 with an XDMF index for ParaView (DESIGN.md contract):
// fields.h5: group /frames/NNNNNN (6 digits from 000000), attribute `time` (double), datasets
// position (N x 3 double), velocity (N x 3 double), density (N double), pressure (N double),
// kind (N int8: 0 fluid, 1 body particle, 2 wall particle), body (N int32, -1 if none).
// fields.xdmf indexes every frame written so far. A run killed at any point leaves both files
// readable: the HDF5 file is closed after every frame, and the XDMF is rewritten to a temporary
// name and renamed over the old one once the frame is on disk.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flotsam {

struct ParticleFrame {
  double time = 0.0;
  std::span<const double> x, y, z;      // positions
  std::span<const double> vx, vy, vz;   // velocities
  std::span<const double> density, pressure;
  std::span<const std::int8_t> kind;
  std::span<const std::int32_t> body;
};

class FieldsWriter {
 public:
  // Creates (truncates) dir/fields.h5 and dir/fields.xdmf. Throws std::runtime_error naming the
  // file when it cannot. With resume_at (a restart from a checkpoint at that time), an existing
  // fields.h5 is continued: its frames up to that time are kept, later ones removed.
  explicit FieldsWriter(const std::filesystem::path& dir,
                        std::optional<double> resume_at = std::nullopt);
  void write(const ParticleFrame& frame);
  int frames_written() const { return static_cast<int>(times_.size()); }

 private:
  void write_xdmf() const;
  std::filesystem::path h5_, xdmf_;
  std::vector<double> times_;
  std::vector<std::size_t> counts_;
};

}  // namespace flotsam
