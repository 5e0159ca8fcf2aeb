// Text of CSV outputs (probes.csv, bodies.csv): quoting and number formats shared by writers.
#pragma once
#include <string>

namespace flotsam {

// Names come from the scene, so a comma or a quote in one must not split the row (RFC 4180
// quoting).
std::string csv_field(const std::string& s);

// %.12g keeps output times exact enough to tell frames apart without printing rounding noise
// (0.15, not 0.15000000000000002).
std::string csv_time(double t);
// %.9g: well below any measured value's error.
std::string csv_value(double v);

}  // namespace flotsam
