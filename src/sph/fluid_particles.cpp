#include "flotsam/sph/fluid_particles.hpp"

namespace flotsam {

void FluidParticles::resize(std::size_t n) {
  for (auto* a :
       {&x, &y, &z, &vx, &vy, &vz, &rho, &ax, &ay, &az, &drho, &pvx, &pvy, &pvz, &prho, &p})
    a->resize(n, 0.0);
  id.resize(n, -1);
}

std::size_t FluidParticles::memory_bytes() const {
  std::size_t doubles = 0;
  for (const auto* a : {&x, &y, &z, &vx, &vy, &vz, &rho, &ax, &ay, &az, &drho, &pvx, &pvy, &pvz,
                        &prho, &p, &inv_rho, &p_over_rho2})
    doubles += a->capacity();
  return doubles * sizeof(double) + id.capacity() * sizeof(std::int32_t);
}

void FluidParticles::push_back(const Vec3& pos, const Vec3& vel, double density,
                               std::int32_t ident) {
  const std::size_t n = size();
  resize(n + 1);
  x[n] = pos.x(), y[n] = pos.y(), z[n] = pos.z();
  vx[n] = vel.x(), vy[n] = vel.y(), vz[n] = vel.z();
  rho[n] = density;
  id[n] = ident;
}

void FluidParticles::permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch,
                             std::vector<std::int32_t>& scratch_id) {
  const std::size_t n = order.size();
  scratch.resize(n);
  scratch_id.resize(n);
  std::vector<double>* arrays[] = {&x, &y, &z, &vx, &vy, &vz, &rho, &ax, &ay, &az, &drho};
  // One parallel region for all arrays: forking a team per array costs more than the copy
  // itself for small scenes.
#pragma omp parallel if (n > 8192)
  for (std::vector<double>* a : arrays) {
    const std::vector<double>& src = *a;
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) scratch[k] = src[order[k]];
#pragma omp single
    {
      a->swap(scratch);
      // scratch now holds the old array: when `order` keeps fewer particles than there were
      // (fluid taken out), the next array must not inherit its length.
      scratch.resize(n);
    }
  }
  for (std::size_t k = 0; k < n; ++k) scratch_id[k] = id[order[k]];
  id.swap(scratch_id);
}

}  // namespace flotsam
