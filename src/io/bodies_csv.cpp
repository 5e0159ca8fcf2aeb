#include "flotsam/io/bodies_csv.hpp"

#include <stdexcept>

#include "flotsam/io/csv_text.hpp"

namespace flotsam {

BodiesWriter::BodiesWriter(const std::filesystem::path& file, bool append)
    : out_(file, append ? std::ios::app : std::ios::trunc), file_(file) {
  if (!out_) throw std::runtime_error(file_.string() + ": cannot open for writing");
  if (append && std::filesystem::file_size(file) > 0) return;
  out_ << "t,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx_fluid,fy_fluid,fz_fluid,mx_fluid,"
          "my_fluid,mz_fluid,fx_contact,fy_contact,fz_contact\n"
       << std::flush;
}

void BodiesWriter::write(double t, const BodyRow& r) {
  out_ << csv_time(t) << ',' << csv_field(r.body);
  const auto put = [&](const Vec3& v) {
    for (int k = 0; k < 3; ++k) out_ << ',' << csv_value(v[k]);
  };
  put(r.centre);
  out_ << ',' << csv_value(r.rotation.w());
  put(r.rotation.vec());
  put(r.velocity);
  put(r.angular_velocity);
  put(r.fluid_force);
  put(r.fluid_moment);
  put(r.contact_force);
  out_ << '\n' << std::flush;
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

}  // namespace flotsam
