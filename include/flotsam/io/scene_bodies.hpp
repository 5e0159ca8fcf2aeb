// The rigid-body parts of a scene: `bodies` (meshes, mass properties, scripts) and `impact`.
// Internal to scene parsing (src/io/scene*.cpp).
#pragma once
#include <filesystem>
#include <vector>

#include "flotsam/io/scene.hpp"
#include "flotsam/io/scene_reader.hpp"

namespace flotsam::scene_yaml {

std::vector<BodySpec> read_bodies(const Field& f, int dimensions,
                                  const std::filesystem::path& folder);
ImpactSpec read_impact(const Field& f);

}  // namespace flotsam::scene_yaml
