#include "flotsam/io/scene_override.hpp"

#include <string>

namespace flotsam {

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  const auto first = text.find_first_not_of(" \t");
  const auto last = eq == std::string::npos ? eq : text.find_last_not_of(" \t", eq - 1);
  if (eq == std::string::npos || first == eq || first == std::string::npos || last < first)
    throw InputError(SourceLocation{"--set " + text, 0, 0, ""},
                     "an override is KEY=VALUE, e.g. --set time.end=0.5 or "
                     "--set frontiers.0.kind=particles");
  return Override{text.substr(first, last - first + 1), text.substr(eq + 1)};
}

namespace scene_yaml {

namespace {

[[noreturn]] void fail(const std::string& label, const std::string& key, const std::string& what) {
  throw InputError(SourceLocation{label, 0, 0, key}, what);
}

std::vector<std::string> split_key(const std::string& key, const std::string& label) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const auto dot = key.find('.', begin);
    parts.push_back(key.substr(begin, dot == std::string::npos ? dot : dot - begin));
    if (parts.back().empty())
      fail(label, key, "'" + key + "' has an empty part; write a dotted path like time.end");
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

bool is_index(const std::string& part) {
  return !part.empty() && part.size() < 10 &&
         part.find_first_not_of("0123456789") == std::string::npos;
}

YAML::Node parse_value(const Override& o, const std::string& label) {
  try {
    return YAML::Load(o.value);
  } catch (const YAML::ParserException& e) {
    fail(label, o.key,
         "the value '" + o.value + "' is not valid YAML (" + e.msg +
             "); quote it or fix its brackets");
  }
}

// Walks `key` from the root and writes `value` there. Returns what it wrote: the first mapping it
// had to create on the way, or else the node it replaced.
OverriddenPath apply_one(YAML::Node root, const Override& o) {
  const std::string label = "--set " + o.key;
  const std::vector<std::string> parts = split_key(o.key, label);
  const YAML::Node value = parse_value(o, label);

  YAML::Node here = root;  // rebound with reset(): plain assignment would overwrite the tree
  std::string path;
  std::string created;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string parent = path.empty() ? "the scene" : "'" + path + "'";
    const std::string& part = parts[i];
    path += (path.empty() ? "" : ".") + part;
    const bool last = i + 1 == parts.size();
    if (here.IsSequence()) {
      if (!is_index(part))
        fail(label, path,
             parent + " is a list; name its items by index, e.g. " +
                 path.substr(0, path.rfind('.')) + ".0");
      const std::size_t index = std::stoul(part);
      if (index >= here.size())
        fail(label, path,
             "index " + part + " is out of range: " + parent + " has " +
                 std::to_string(here.size()) + " item(s)" +
                 (here.size() ? ", 0 to " + std::to_string(here.size() - 1) : ""));
      if (last) {
        here[index] = value;
      } else {
        YAML::Node next = here[index];
        here.reset(next);
      }
    } else if (here.IsMap() || here.IsNull()) {
      const YAML::Node& lookup = here;  // const access does not insert
      const YAML::Node existing = lookup[part];
      if (last) {
        here[part] = value;
      } else {
        if (!existing.IsDefined() || existing.IsNull()) {
          // A list item cannot be made up: its other keys would be missing.
          if (is_index(parts[i + 1]))
            fail(label, path + "." + parts[i + 1],
                 "index " + parts[i + 1] + " is out of range: '" + path +
                     "' has no items; add the list to the scene file");
          if (created.empty()) created = path;
          here[part] = YAML::Node(YAML::NodeType::Map);
        }
        YAML::Node next = here[part];
        here.reset(next);
      }
    } else {
      fail(label, path,
           parent + " is a single value, so it has no '" + part + "'; set " + parent + " itself");
    }
  }
  return OverriddenPath{created.empty() ? path : created, label};
}

}  // namespace

std::vector<OverriddenPath> apply_overrides(YAML::Node root,
                                            const std::vector<Override>& overrides) {
  std::vector<OverriddenPath> written;
  for (const Override& o : overrides) written.push_back(apply_one(root, o));
  return written;
}

}  // namespace scene_yaml
}  // namespace flotsam
