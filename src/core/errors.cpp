#include "flotsam/core/errors.hpp"

#include <sstream>

namespace flotsam {

std::string SourceLocation::describe() const {
  std::ostringstream s;
  s << file;
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  if (!key.empty()) s << (file.empty() ? "" : " ") << '(' << key << ')';
  return s.str();
}

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

std::string number_text(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

InputError::InputError(SourceLocation where, const std::string& what)
    : std::runtime_error(where.describe().empty() ? what : where.describe() + ": " + what),
      where_(std::move(where)),
      detail_(what) {}

}  // namespace flotsam
