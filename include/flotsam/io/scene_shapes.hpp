// The geometric values of a scene (points, vectors, boxes, orientations, file paths), read and
// checked from a Field. Internal to scene parsing (src/io/scene*.cpp).
#pragma once
#include <filesystem>
#include <string>

#include "flotsam/core/types.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/io/scene_reader.hpp"

namespace flotsam::scene_yaml {

// A point: [x, y, z] in 3D; in 2D (the x-z plane) [x, z] stored as (x, 0, z), or [x, y, z] with
// y stored as 0.
Vec3 read_point(const Field& f, int dimensions);
// A vector (gravity, velocity, direction): always [x, y, z]; in 2D its y must be 0.
Vec3 read_vector(const Field& f, int dimensions);
// A free-surface probe's horizontal position, stored (x, y, 0): in 3D [x, y] or [x, y, z]
// (z ignored); in 2D [x], [x, z] or [x, y, z] (only x used).
Vec3 read_horizontal(const Field& f, int dimensions);
// {min: point, max: point}, min below max in every direction the scene uses.
Box read_box(const Field& f, int dimensions);
// {quaternion: [w, x, y, z]} or {axis: [x, y, z], angle: degrees}; in 2D only about y.
Orientation read_orientation(const Field& f, int dimensions);
// A file that must exist; a relative path starts from `folder` (the scene's). Stored absolute.
std::filesystem::path read_existing_file(const Field& f, const std::filesystem::path& folder);

}  // namespace flotsam::scene_yaml
