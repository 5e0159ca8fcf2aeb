// Fuzzes the scene reader: the input bytes are a scene file. parse_scene must either return a
// scene or throw InputError (bad input, exit code 2); any other exception escapes and ends the
// run as a finding, as do crashes and sanitizer reports.
#include <cstddef>
#include <cstdint>
#include <string>

#include "flotsam/core/errors.hpp"
#include "flotsam/io/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // As if the scene sat beside a case's own: the corpus's relative paths (../../assets/...,
  // reference/...) then name real files, so parsing goes past them. Paths are checked for
  // existence, never opened.
  static const std::string kScene =
      std::string(FLOTSAM_SOURCE_DIR) + "/cases/dam-break-2d/fuzz.yaml";
  try {
    flotsam::parse_scene(text, kScene, {});
  } catch (const flotsam::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
