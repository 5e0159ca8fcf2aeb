#include "flotsam/io/probes_csv.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace flotsam {

namespace {

// Probe names come from the scene, so a comma or a quote in one must not split the row
// (RFC 4180 quoting).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// %.12g keeps output times exact enough to tell frames apart without printing rounding noise
// (0.15, not 0.15000000000000002); %.9g is well below any probe's measurement error.
std::string format(const char* spec, double v) {
  std::array<char, 40> buf{};
  std::snprintf(buf.data(), buf.size(), spec, v);
  return buf.data();
}

}  // namespace

ProbesWriter::ProbesWriter(const std::filesystem::path& file)
    : out_(file, std::ios::trunc), file_(file) {
  if (!out_) throw std::runtime_error(file_.string() + ": cannot open for writing");
  out_ << "t,probe,quantity,value\n" << std::flush;
}

void ProbesWriter::write(double t, const std::string& probe, const std::string& quantity,
                         double value) {
  // Flushed per row: a run that is killed keeps every value it measured.
  out_ << format("%.12g", t) << ',' << csv_field(probe) << ',' << csv_field(quantity) << ','
       << format("%.9g", value) << '\n'
       << std::flush;
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

}  // namespace flotsam
