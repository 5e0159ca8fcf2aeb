// Errors carry what a user needs to fix the input: the file, the line and the object at fault.
// The command line maps InputError to exit code 2, UnstableRun to 3, anything else to 1.
#pragma once
#include <stdexcept>
#include <string>

#include "flotsam/core/types.hpp"

namespace flotsam {

// Where in an input file something was found. line is 1-based; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  // dotted scene path, e.g. "frontiers.0.kind"

  // "scene.yaml:12:5 (frontiers.0.kind)", leaving out what is unknown.
  std::string describe() const;
};

// A point as messages show it: "(x, y, z)", 6 significant digits.
std::string point_text(const Vec3& p);
// A number as messages show it: 6 significant digits, "1e+300" rather than 300 digits.
std::string number_text(double value);

// Bad input: a scene, a mesh or an option. Exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& what);
  explicit InputError(const std::string& what) : std::runtime_error(what), detail_(what) {}
  const SourceLocation& where() const { return where_; }
  // What is wrong, without the location: for a caller that adds what it knows ("body 'cube': ").
  const std::string& detail() const { return detail_; }

 private:
  SourceLocation where_;
  std::string detail_;
};

// The watchdog stopped the run (NaN, density out of range, dt collapse...). Exit code 3.
class UnstableRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flotsam
