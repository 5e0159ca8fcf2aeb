// bodies.csv (DESIGN.md contract): header
// t,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx_fluid,fy_fluid,fz_fluid,mx_fluid,my_fluid,mz_fluid,
// fx_contact,fy_contact,fz_contact
// one row per body per output time: the centre of mass, the rotation from the set-up attitude
// (unit quaternion), the velocities, the fluid's pressure force and moment about the centre of
// mass (eq. 7-8) and the contact force, all in the world frame. Flushed after every row.
#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>

#include "flotsam/core/types.hpp"

namespace flotsam {

struct BodyRow {
  std::string body;
  Vec3 centre = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Vec3 fluid_force = Vec3::Zero(), fluid_moment = Vec3::Zero(), contact_force = Vec3::Zero();
};

class BodiesWriter {
 public:
  // append: continue an existing file (a restart), writing the header only if it is empty.
  explicit BodiesWriter(const std::filesystem::path& file, bool append = false);
  void write(double t, const BodyRow& row);

 private:
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace flotsam
