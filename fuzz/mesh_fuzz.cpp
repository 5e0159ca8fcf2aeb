// Fuzzes mesh loading as a body's mesh is loaded: assimp import, our welding, the closedness
// and orientation checks, then the mass properties of a 3D body and of a 2D one (its
// cross-section at y = 0). The first input byte picks the file's
// extension (assimp chooses its reader by it): 'o' .obj, 's' .stl, 'p' .ply, any other byte by
// its value mod 3; the rest is the file. InputError is the expected answer to a bad mesh.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "flotsam/core/errors.hpp"
#include "flotsam/geometry/mass_properties.hpp"
#include "flotsam/geometry/mesh_import.hpp"

namespace {

const char* extension_for(std::uint8_t selector) {
  switch (selector) {
    case 'o':
      return ".obj";
    case 's':
      return ".stl";
    case 'p':
      return ".ply";
    default: {
      static const char* const kAll[] = {".obj", ".stl", ".ply"};
      return kAll[selector % 3];
    }
  }
}

// One folder per fuzzing process (libFuzzer's -jobs run several side by side).
const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    const auto f = std::filesystem::temp_directory_path() /
                   ("flotsam-mesh-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::filesystem::path file =
      scratch_folder() / (std::string("mesh") + extension_for(data[0]));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  const flotsam::SourceLocation where{"fuzz.yaml", 1, 1, "bodies.0"};
  flotsam::TriangleMesh mesh;
  try {
    mesh = flotsam::import_checked_mesh(file, where, /*allow_open=*/false);
  } catch (const flotsam::InputError&) {
    return 0;  // the expected answer to a bad mesh
  }
  // A closed mesh may still enclose no volume, or not cross y = 0: InputError again.
  try {
    flotsam::volume_properties(mesh);
  } catch (const flotsam::InputError&) {
  }
  try {
    flotsam::area_properties(flotsam::cross_section_y0(mesh));
  } catch (const flotsam::InputError&) {
  }
  return 0;
}
