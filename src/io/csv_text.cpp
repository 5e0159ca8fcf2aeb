#include "flotsam/io/csv_text.hpp"

#include <array>
#include <cstdio>

namespace flotsam {
namespace {

std::string format(const char* spec, double v) {
  std::array<char, 40> buf{};
  std::snprintf(buf.data(), buf.size(), spec, v);
  return buf.data();
}

}  // namespace

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_time(double t) { return format("%.12g", t); }
std::string csv_value(double v) { return format("%.9g", v); }

}  // namespace flotsam
