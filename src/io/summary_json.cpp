#include "flotsam/io/summary_json.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace flotsam {

std::string json_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        // Other control characters are not allowed raw in a JSON string; bytes >= 0x80 are
        // passed through so UTF-8 text (scene paths, messages) stays readable.
        if (static_cast<unsigned char>(c) < 0x20) {
          std::array<char, 8> buf{};
          std::snprintf(buf.data(), buf.size(), "\\u%04x", static_cast<unsigned>(c));
          out += buf.data();
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  // std::to_chars without a precision gives the shortest round-trip form ("0.1", not
  // "0.10000000000000001"), and its output ("1e-05", "3") is always valid JSON.
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

void write_text_atomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out << text;
    out.close();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw std::runtime_error(file.string() + ": cannot rename from " + tmp.string() + ": " +
                             ec.message());
}

namespace {

std::string quoted(const std::string& s) {
  std::string out(1, '"');
  out.append(json_escape(s)).push_back('"');
  return out;
}

// The keys write_summary emits itself; an `extra` entry may not reuse one, or the JSON would
// hold the key twice and readers would silently keep only one of the values.
constexpr std::array<std::string_view, 17> kFixedKeys = {"version",
                                                         "scene",
                                                         "dimensions",
                                                         "dx",
                                                         "n_fluid",
                                                         "n_body_particles",
                                                         "n_bodies",
                                                         "steps",
                                                         "t_end",
                                                         "wall_s",
                                                         "particle_steps_per_s",
                                                         "threads",
                                                         "stages",
                                                         "status",
                                                         "message",
                                                         "n_wall_particles",
                                                         "stages_s"};

bool is_fixed_key(const std::string& key) {
  return std::find(kFixedKeys.begin(), kFixedKeys.end(), key) != kFixedKeys.end();
}

std::string string_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quoted(items[i]);
  return out + "]";
}

std::string number_object(const std::map<std::string, double>& items) {
  std::string out = "{";
  bool first = true;
  for (const auto& [key, value] : items) {
    out += (first ? "" : ", ") + quoted(key) + ": " + json_number(value);
    first = false;
  }
  return out + "}";
}

}  // namespace

void write_summary(const std::filesystem::path& file, const RunSummary& s) {
  for (const auto& [key, value] : s.extra) {
    if (is_fixed_key(key))
      throw std::invalid_argument(file.string() + ": summary extra key '" + key +
                                  "' clashes with a fixed key");
  }
  // One "key": value pair per line keeps the file diff-friendly and easy to grep.
  std::vector<std::pair<std::string, std::string>> fields = {
      {"version", quoted(s.version)},
      {"scene", quoted(s.scene)},
      {"dimensions", std::to_string(s.dimensions)},
      {"dx", json_number(s.dx)},
      {"n_fluid", std::to_string(s.n_fluid)},
      {"n_body_particles", std::to_string(s.n_body_particles)},
      {"n_wall_particles", std::to_string(s.n_wall_particles)},
      {"n_bodies", std::to_string(s.n_bodies)},
      {"steps", std::to_string(s.steps)},
      {"t_end", json_number(s.t_end)},
      {"wall_s", json_number(s.wall_s)},
      {"particle_steps_per_s", json_number(s.particle_steps_per_s)},
      {"threads", std::to_string(s.threads)},
      {"stages", string_list(s.stages)},
      {"stages_s", number_object(s.stages_s)},
      {"status", quoted(s.status)},
      {"message", quoted(s.message)},
  };
  for (const auto& [key, value] : s.extra) fields.emplace_back(key, json_number(value));

  std::ostringstream out;
  out << "{\n";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    out << "  " << quoted(fields[i].first) << ": " << fields[i].second
        << (i + 1 < fields.size() ? ",\n" : "\n");
  }
  out << "}\n";
  write_text_atomically(file, out.str());
}

}  // namespace flotsam
