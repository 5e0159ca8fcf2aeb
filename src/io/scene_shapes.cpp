#include "flotsam/io/scene_shapes.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace flotsam::scene_yaml {

namespace {

std::string show_list(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + show(values[i]);
  return s + "]";
}

std::vector<double> required_numbers(const Field& f, const std::string& shape) {
  if (!f.present()) f.fail("a value is required here: " + shape);
  return f.numbers();
}

Vec3 exactly_three(const Field& f, const std::string& shape) {
  const std::vector<double> v = required_numbers(f, shape);
  if (v.size() != 3) f.fail("must be " + shape + ", not " + show_list(v));
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace

Vec3 read_point(const Field& f, int dimensions) {
  if (dimensions == 3) return exactly_three(f, "3 numbers [x, y, z]");
  const std::string shape = "[x, z] or [x, y, z] (a 2D scene lives in the x-z plane)";
  const std::vector<double> v = required_numbers(f, shape);
  if (v.size() == 2) return Vec3(v[0], 0.0, v[1]);
  if (v.size() == 3) return Vec3(v[0], 0.0, v[2]);
  f.fail("must be " + shape + ", not " + show_list(v));
}

Vec3 read_vector(const Field& f, int dimensions) {
  const Vec3 v = exactly_three(f, "3 numbers [x, y, z]");
  if (dimensions == 2 && v.y() != 0.0)
    f.fail("y is " + show(v.y()) + ", but a 2D scene lives in the x-z plane; set y to 0");
  return v;
}

Vec3 read_horizontal(const Field& f, int dimensions) {
  const std::string shape = dimensions == 3 ? "[x, y] (a horizontal position; [x, y, z] ignores z)"
                                            : "[x] (a horizontal position; [x, z] uses only x)";
  const std::vector<double> v = required_numbers(f, shape);
  const std::size_t fewest = dimensions == 3 ? 2 : 1;
  if (v.size() < fewest || v.size() > 3) f.fail("must be " + shape + ", not " + show_list(v));
  return dimensions == 3 ? Vec3(v[0], v[1], 0.0) : Vec3(v[0], 0.0, 0.0);
}

Box read_box(const Field& f, int dimensions) {
  if (!f.present()) f.fail("a box needs {min: [...], max: [...]}");
  f.expect_map({"min", "max"});
  Box box{read_point(f["min"], dimensions), read_point(f["max"], dimensions)};
  // y is not a direction of a 2D scene: both corners hold y = 0 there.
  for (int axis : dimensions == 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2}) {
    const std::string name(1, "xyz"[axis]);
    if (!(box.min[axis] < box.max[axis]))
      f["max"].fail("min " + name + " = " + show(box.min[axis]) + " is not below max " + name +
                    " = " + show(box.max[axis]) + "; min must be below max in each direction");
  }
  return box;
}

Orientation read_orientation(const Field& f, int dimensions) {
  Orientation o;
  if (!f.present()) return o;
  f.expect_map({"quaternion", "axis", "angle"});
  const Field quaternion = f["quaternion"], axis = f["axis"], angle = f["angle"];
  if (quaternion.present() == (axis.present() || angle.present()))
    f.fail(
        "an orientation is either {quaternion: [w, x, y, z]} or {axis: [x, y, z], angle: "
        "degrees}; give exactly one of the two");
  if (quaternion.present()) {
    const std::vector<double> q = quaternion.numbers();
    if (q.size() != 4) quaternion.fail("must be 4 numbers [w, x, y, z], not " + show_list(q));
    o.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (!(o.rotation.norm() > 1e-12)) quaternion.fail("the quaternion must not be zero");
    o.rotation.normalize();
  } else {
    if (!axis.present() || !angle.present())
      f.fail("an axis-angle orientation needs both 'axis' ([x, y, z]) and 'angle' (degrees)");
    const Vec3 a = exactly_three(axis, "3 numbers [x, y, z]");
    if (!(a.norm() > 1e-12)) axis.fail("the rotation axis must not be zero");
    o.rotation = Eigen::AngleAxisd(angle.number() * std::numbers::pi / 180.0, a.normalized());
  }
  // A 2D scene's shapes are prisms along y: only a turn about y keeps them in the x-z plane.
  if (dimensions == 2 && std::abs((o.rotation * Vec3::UnitY()).y()) < 1.0 - 1e-9)
    f.fail("a 2D scene (x-z plane) can only turn shapes about y; use axis: [0, 1, 0]");
  return o;
}

std::filesystem::path read_existing_file(const Field& f, const std::filesystem::path& folder) {
  const std::string text = f.text();
  if (text.empty()) f.fail("the path is empty; give a file name");
  std::filesystem::path path(text);
  if (path.is_relative()) path = folder / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    f.fail("file '" + path.string() + "' does not exist (a relative path starts from the " +
           "scene's folder, " + folder.string() + ")");
  if (std::filesystem::is_directory(path, ec))
    f.fail("'" + path.string() + "' is a folder; give a file");
  return path;
}

}  // namespace flotsam::scene_yaml
