// --set KEY=VALUE overrides, applied to a scene's YAML tree before it is read, so that an
// overridden value is checked exactly like one written in the file.
// Internal to scene parsing (src/io/scene*.cpp).
#pragma once
#include <yaml-cpp/yaml.h>

#include <vector>

#include "flotsam/io/scene.hpp"
#include "flotsam/io/scene_reader.hpp"

namespace flotsam::scene_yaml {

// Writes each override into `root` (a mapping), in order. KEY is a dotted path: list items by
// integer index (which must exist), a missing mapping key is created. Returns the parts of the
// tree each override wrote, so that later errors there name "--set KEY" instead of a line.
std::vector<OverriddenPath> apply_overrides(YAML::Node root,
                                            const std::vector<Override>& overrides);

}  // namespace flotsam::scene_yaml
