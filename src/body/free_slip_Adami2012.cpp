#include "flotsam/body/free_slip_Adami2012.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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
    s.depth[j] = std::max(0.0, (model.offset[m] - model.surface_offset[m]).dot(model.normal[m]));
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
    // A dry particle (no fluid in its support, or only fluid in tension: p_s = 0, see eq. (14))
    // carries no pressure: the extrapolation below is the fluid's, and without fluid it would put
    // a spurious -rho g dx_s/2 on every dry upward face (and a push under an impact's a_s).
    if (!(s.p[j] > 0.0)) continue;
    const BodyKinematics& b = kin[model.body[m]];
    const Vec3 n_s(s.nx[j], s.ny[j], s.nz[j]);
    const Vec3 a_s(s.ax[j], s.ay[j], s.az[j]);
    const Vec3 x_s(s.x[j], s.y[j], s.z[j]);
    const Vec3 r_surface = b.rotation * model.surface_offset[m];
    const Vec3 x_surface = b.centre + r_surface;
    const double p_surface = std::max(
        0.0, s.p[j] + k.rho_ref * (k.g - a_s).dot(n_s) * (x_surface - x_s).dot(n_s));
    const Vec3 force = p_surface * model.area[m] * n_s;  // n_s into the solid: the push on it
    BodyLoad& load = loads[model.body[m]];
    load.force += force;                                  // eq. (7)
    load.moment += r_surface.cross(force);                // eq. (8)
  }
  return loads;
}

void add_body_safety_reaction(const FluidConstants& k, const BodyParticleModel& model,
                              const std::vector<BodyKinematics>& kin, const SolidParticles& s,
                              const NeighbourGrid& solid_grid, const NeighbourGrid& fluid_grid,
                              FluidParticles& f, std::vector<BodyLoad>& loads,
                              SafetyScratch& scratch) {
  const std::size_t n = f.size();
  const double support2 = 4.0 * k.h * k.h, reach = 0.25 * k.dx;
  std::vector<Vec3>& reaction = scratch.push;
  std::vector<std::int32_t>& pushed_by = scratch.pushed_by;
  reaction.resize(n);
  pushed_by.assign(n, -1);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::array<NeighbourGrid::Range, 9> rows;
    const Vec3 x = f.position(i);
    const int nr = solid_grid.neighbour_rows(fluid_grid.cell_of_sorted(i), rows);
    double best = std::numeric_limits<double>::infinity();
    std::int32_t nearest = -1;
    for (int r = 0; r < nr; ++r)
      for (std::uint32_t j = rows[r].first; j < rows[r].second; ++j) {
        const std::int32_t m = s.source[j];
        if (m < 0 || model.area[m] == 0.0) continue;
        const Vec3 surface = kin[model.body[m]].centre +
                             kin[model.body[m]].rotation * model.surface_offset[m];
        const double d2 = (surface - x).squaredNorm();
        if (d2 < best && d2 < support2) best = d2, nearest = static_cast<std::int32_t>(j);
      }
    if (nearest < 0) continue;
    const std::int32_t m = s.source[nearest];
    const Vec3 n_s(s.nx[nearest], s.ny[nearest], s.nz[nearest]);  // into the solid
    const Vec3 surface =
        kin[model.body[m]].centre + kin[model.body[m]].rotation * model.surface_offset[m];
    const double distance = (surface - x).dot(n_s);  // > 0 on the fluid side
    const Vec3 relative = Vec3(f.pvx[i], f.pvy[i], f.pvz[i]) -
                          Vec3(s.vx[nearest], s.vy[nearest], s.vz[nearest]);
    if (distance >= reach || relative.dot(n_s) <= 0.0) continue;
    const double arg = std::max((k.h + distance - reach) / k.h, 0.1);
    reaction[i] = (k.c * k.c * std::log(arg) / k.h) * n_s;  // ln < 0: along -n_s, out of the body
    pushed_by[i] = nearest;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (pushed_by[i] < 0) continue;
    f.ax[i] += reaction[i].x();
    f.ay[i] += reaction[i].y();
    f.az[i] += reaction[i].z();
    // The body takes the opposite push, at the fluid particle's place.
    const std::int32_t m = s.source[pushed_by[i]];
    const BodyKinematics& b = kin[model.body[m]];
    const Vec3 force = -k.mass * reaction[i];
    loads[model.body[m]].force += force;
    loads[model.body[m]].moment += (f.position(i) - b.centre).cross(force);
  }
}

}  // namespace flotsam
