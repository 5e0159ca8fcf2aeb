#include "flotsam/io/scene_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

namespace flotsam::scene_yaml {

namespace {

bool covers(const std::string& prefix, const std::string& key) {
  return key == prefix || (key.size() > prefix.size() &&
                           key.compare(0, prefix.size(), prefix) == 0 && key[prefix.size()] == '.');
}

// Plain Levenshtein distance (insert, delete, substitute all cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Parses the whole of `s` as a number; yaml-cpp's own conversion would accept ".nan" and ".inf",
// which a scene must never contain, so the text is read here and checked for finiteness apart.
bool parse_double(std::string s, double& out) {
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return !s.empty() && ec == std::errc() && ptr == end;
}

bool looks_non_finite(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* word :
       {".nan", "nan", ".inf", "+.inf", "-.inf", "inf", "+inf", "-inf", "infinity", "-infinity"})
    if (s == word) return true;
  return false;
}

int mark_line(const YAML::Node& node) { return node.Mark().line; }

}  // namespace

SourceLocation Source::locate(const std::string& key, int line0, int column0) const {
  // The latest override wins, as it does in the tree.
  for (auto it = overridden.rbegin(); it != overridden.rend(); ++it)
    if (covers(it->covers, key)) return SourceLocation{it->label, 0, 0, key};
  return SourceLocation{file, line0 >= 0 ? line0 + 1 : 0, column0 >= 0 ? column0 + 1 : 0, key};
}

std::string nearest_word(std::string_view word, const std::vector<std::string>& choices) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& choice : choices) {
    const std::size_t d = edit_distance(word, choice);
    if (d < best_distance) best_distance = d, best = choice;
  }
  // A typo changes a letter or two; beyond a third of the word it is another word.
  const std::size_t close = word.size() <= 3 ? 1 : std::max<std::size_t>(2, word.size() / 3);
  return best_distance <= close ? best : std::string();
}

std::string suggest(std::string_view word, const std::vector<std::string>& choices,
                    std::string_view what) {
  const std::string near = nearest_word(word, choices);
  if (!near.empty()) return "did you mean '" + near + "'?";
  return "valid " + std::string(what) + ": " + join(choices);
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

std::string show(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

Field::Field(const Source& source, YAML::Node node, std::string key, int line0, int column0)
    : source_(&source),
      node_(std::move(node)),
      key_(std::move(key)),
      line0_(line0),
      column0_(column0) {}

Field Field::root(const Source& source, YAML::Node node) {
  const YAML::Mark mark = node.Mark();
  return Field(source, node, "", mark.line, mark.column);
}

std::string Field::name() const {
  const auto dot = key_.rfind('.');
  return dot == std::string::npos ? key_ : key_.substr(dot + 1);
}

void Field::fail(const std::string& what) const { throw InputError(where(), what); }

std::string Field::describe_type() const {
  if (!present()) return "empty";
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a mapping";
  return "'" + node_.Scalar() + "'";
}

void Field::expect_map(const std::vector<std::string>& allowed) const {
  if (!present()) return;
  const std::string here = key_.empty() ? "the scene" : "'" + key_ + "'";
  if (!node_.IsMap())
    fail(here + " must be a mapping of keys (key: value), not " + describe_type());
  std::map<std::string, int> seen;  // key -> 1-based line of its first use
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Mark mark = it->first.Mark();
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : "?";
    const Field key_field(*source_, it->first, key_.empty() ? name : key_ + "." + name, mark.line,
                          mark.column);
    if (!it->first.IsScalar()) key_field.fail("a key in " + here + " must be a plain word");
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      key_field.fail("unknown key '" + name + "' in " + here + "; " +
                     suggest(name, allowed, "keys here"));
    if (const auto [first, fresh] = seen.emplace(name, mark.line + 1); !fresh)
      key_field.fail("'" + name + "' is given twice (also on line " +
                     std::to_string(first->second) + "); keep one");
  }
}

Field Field::operator[](const std::string& name) const {
  const std::string child_key = key_.empty() ? name : key_ + "." + name;
  if (present() && node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != name) continue;
      // A block list or mapping starts on the line after its key, and an empty value has the
      // mark of whatever follows it: the key's own line is the one a user looks for.
      const bool use_key = !it->second.IsScalar() || mark_line(it->second) < 0;
      const YAML::Mark mark = use_key ? it->first.Mark() : it->second.Mark();
      return Field(*source_, it->second, child_key, mark.line, mark.column);
    }
  }
  return Field(*source_, YAML::Node(YAML::NodeType::Undefined), child_key, line0_, column0_);
}

std::vector<Field> Field::items() const {
  if (!present()) return {};
  if (!node_.IsSequence())
    fail("must be a list ([a, b] or lines starting with '- '), not " + describe_type());
  std::vector<Field> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    const YAML::Mark mark = item.Mark();
    const bool own_mark = !item.IsNull() && mark.line >= 0;
    out.emplace_back(*source_, item, key_ + "." + std::to_string(i), own_mark ? mark.line : line0_,
                     own_mark ? mark.column : column0_);
  }
  return out;
}

std::string Field::text() const {
  if (node_.IsDefined() && node_.IsNull()) fail("has no value; give one or remove the key");
  if (!present()) fail("a value is required here");
  if (!node_.IsScalar()) fail("must be a single value, not " + describe_type());
  return node_.Scalar();
}

double Field::number() const {
  if (present() && !node_.IsScalar()) fail("must be a number, not " + describe_type());
  const std::string s = text();
  if (looks_non_finite(s)) fail("must be a finite number, not '" + s + "'");
  double value = 0.0;
  if (!parse_double(s, value)) fail("must be a number, not '" + s + "'");
  if (!std::isfinite(value)) fail("'" + s + "' is too large a number");
  return value;
}

int Field::integer() const {
  const double value = number();
  if (value != std::round(value) || std::abs(value) > 1e9)
    fail("must be a whole number, not " + show(value));
  return static_cast<int>(value);
}

bool Field::boolean() const {
  if (present() && !node_.IsScalar()) fail("must be true or false, not " + describe_type());
  bool value = false;
  if (!YAML::convert<bool>::decode(node_, value))
    fail("must be true or false, not '" + text() + "'");
  return value;
}

std::vector<double> Field::numbers() const {
  if (node_.IsDefined() && node_.IsNull()) fail("has no value; give a list of numbers [a, b, ...]");
  if (!present()) fail("a list of numbers is required here");
  std::vector<double> out;
  for (const Field& item : items()) out.push_back(item.number());
  return out;
}

double Field::positive() const {
  const double value = number();
  if (!(value > 0.0)) fail("must be > 0, not " + show(value));
  return value;
}

double Field::non_negative() const {
  const double value = number();
  if (!(value >= 0.0)) fail("must be >= 0, not " + show(value));
  return value;
}

void Field::fail_unknown_word(const std::string& w, const std::vector<std::string>& words) const {
  const std::string near = nearest_word(w, words);
  fail("unknown " + name() + " '" + w + "'; " +
       (near.empty() ? "" : "did you mean '" + near + "'? ") + "use one of: " + join(words));
}

}  // namespace flotsam::scene_yaml
