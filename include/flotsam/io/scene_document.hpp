// The one YAML document of a scene file, or an InputError naming the file and line. Internal to
// scene parsing (src/io/scene*.cpp).
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

namespace flotsam::scene_yaml {

// The document of `text`, which must be a mapping and the only document in it. `file` names the
// text in messages.
YAML::Node load_scene_document(const std::string& text, const std::string& file);

}  // namespace flotsam::scene_yaml
