// A checked reader over a yaml-cpp tree: every value is fetched through a Field that knows its
// dotted key and its line, so that any problem becomes an InputError naming file, line and key.
// Internal to scene parsing (src/io/scene*.cpp); the rest of flotsam sees only scene.hpp.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flotsam/core/errors.hpp"

namespace flotsam::scene_yaml {

// A part of the tree that a --set override wrote: errors at `covers` or below it point at the
// option (`label`, e.g. "--set time.end") instead of a line of the file.
struct OverriddenPath {
  std::string covers;  // dotted key of the first node the override created or replaced
  std::string label;   // "--set KEY"
};

// Where the tree came from, shared by every Field read from it.
struct Source {
  std::string file;
  std::vector<OverriddenPath> overridden;

  // The location of `key`, at 0-based yaml-cpp line/column (or -1 when unknown).
  SourceLocation locate(const std::string& key, int line0, int column0) const;
};

// The nearest of `choices` to `word` when it is close enough to be a likely typo, else "".
std::string nearest_word(std::string_view word, const std::vector<std::string>& choices);
// "did you mean 'x'?" when a choice is close, else "valid <what>: a, b, c".
std::string suggest(std::string_view word, const std::vector<std::string>& choices,
                    std::string_view what);
std::string join(const std::vector<std::string>& words);
// A number as a user would write it (%g), for messages.
std::string show(double value);

// One value of the tree (possibly absent) with its key and position.
class Field {
 public:
  Field(const Source& source, YAML::Node node, std::string key, int line0, int column0);
  static Field root(const Source& source, YAML::Node node);

  // Given with a value; exists() is true also for a key written with no value ("bodies:").
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  bool exists() const { return node_.IsDefined(); }
  bool is_list() const { return node_.IsSequence(); }
  const std::string& key() const { return key_; }
  // The last part of the key ("kind" for "frontiers.0.kind").
  std::string name() const;
  SourceLocation where() const { return source_->locate(key_, line0_, column0_); }
  [[noreturn]] void fail(const std::string& what) const;

  // A mapping whose keys must all be in `allowed` (an unknown one names the nearest valid key,
  // a repeated one is an error). An absent field reads as an empty mapping.
  void expect_map(const std::vector<std::string>& allowed) const;
  // The child `name` of a mapping (absent when not given); the key becomes "key.name".
  Field operator[](const std::string& name) const;
  // The items of a list, keyed "key.0", "key.1"...; an absent field has none.
  std::vector<Field> items() const;

  double number() const;  // a finite number (nan, inf and words are errors)
  // The *_or readers take the fallback only when the key is not written at all: "key:" with no
  // value is an error, not a silent default.
  double number_or(double fallback) const { return exists() ? number() : fallback; }
  int integer() const;
  bool boolean() const;
  std::string text() const;             // a scalar, as written
  std::vector<double> numbers() const;  // a list of finite numbers

  // A word out of `choices` (pairs of word and value); an unknown word lists the valid ones.
  template <class T>
  T word(const std::vector<std::pair<std::string, T>>& choices) const {
    const std::string w = text();
    std::vector<std::string> words;
    for (const auto& [name, value] : choices) {
      if (name == w) return value;
      words.push_back(name);
    }
    fail_unknown_word(w, words);
  }

  // A number with a range check; the message says the rule and the value found.
  double positive() const;
  double non_negative() const;
  double positive_or(double fallback) const { return exists() ? positive() : fallback; }
  double non_negative_or(double fallback) const { return exists() ? non_negative() : fallback; }

 private:
  [[noreturn]] void fail_unknown_word(const std::string& w,
                                      const std::vector<std::string>& words) const;
  std::string describe_type() const;

  const Source* source_;
  YAML::Node node_;
  std::string key_;
  int line0_;
  int column0_;
};

}  // namespace flotsam::scene_yaml
