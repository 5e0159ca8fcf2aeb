#include "flotsam/body/free_slip_Adami2012.hpp"

namespace flotsam {

long place_body_particles(const BodyParticleModel& model, const std::vector<BodyKinematics>& kin,
                          double acceleration_cap, SolidParticles& s) {
  long capped = 0;
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static) reduction(+ : capped) if (n > 8192)
  for (std::size_t j = 0; j < n; ++j) {
    const std::int32_t m = s.source[j];
    if (m < 0) continue;
    const BodyKinematics& b = kin[model.body[m]];
    const Vec3 r = b.rotation * model.offset[m];
    const Vec3 x = b.centre + r;
    const Vec3 u = b.velocity + b.angular_velocity.cross(r);  // eq. (10)
    const Vec3 n_s = b.rotation * model.normal[m];
    // Interior particles take the acceleration of their proxy surface particle.
    const Vec3 rp = b.rotation * model.offset[model.proxy[m]];
    Vec3 a = b.acceleration + b.angular_acceleration.cross(rp) +
             b.angular_velocity.cross(b.angular_velocity.cross(rp));
    if (const double norm = a.norm(); norm > acceleration_cap) {
      a *= acceleration_cap / norm;
      ++capped;
    }
    s.x[j] = x.x(), s.y[j] = x.y(), s.z[j] = x.z();
    s.vx[j] = u.x(), s.vy[j] = u.y(), s.vz[j] = u.z();
    s.nx[j] = n_s.x(), s.ny[j] = n_s.y(), s.nz[j] = n_s.z();
    s.ax[j] = a.x(), s.ay[j] = a.y(), s.az[j] = a.z();
  }
  return capped;
}

std::vector<BodyLoad> body_loads(const FluidConstants& k, const BodyParticleModel& model,
                                 const std::vector<BodyKinematics>& kin,
                                 const SolidParticles& s) {
  std::vector<BodyLoad> loads(kin.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    const std::int32_t m = s.source[j];
    if (m < 0 || model.area[m] == 0.0) continue;  // walls and interior particles
    const BodyKinematics& b = kin[model.body[m]];
    const Vec3 n_s(s.nx[j], s.ny[j], s.nz[j]);
    const Vec3 a_s(s.ax[j], s.ay[j], s.az[j]);
    const Vec3 x_s(s.x[j], s.y[j], s.z[j]);
    const Vec3 r_surface = b.rotation * model.surface_offset[m];
    const Vec3 x_surface = b.centre + r_surface;
    const double p_surface =
        s.p[j] + k.rho_ref * (k.g - a_s).dot(n_s) * (x_surface - x_s).dot(n_s);
    const Vec3 force = p_surface * model.area[m] * n_s;  // n_s into the solid: the push on it
    BodyLoad& load = loads[model.body[m]];
    load.force += force;                                  // eq. (7)
    load.moment += r_surface.cross(force);                // eq. (8)
  }
  return loads;
}

}  // namespace flotsam
