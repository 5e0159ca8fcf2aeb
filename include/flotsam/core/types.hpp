// Small linear-algebra types shared by every module.
#pragma once
#include <Eigen/Dense>

namespace flotsam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// 2D scenes live in the x-z plane: y is kept in every vector and stays 0.
enum class Dimensions { Two = 2, Three = 3 };

}  // namespace flotsam
