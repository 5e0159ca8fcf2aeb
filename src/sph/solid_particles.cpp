#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

void SolidParticles::push_back(const Vec3& pos, const Vec3& normal_into_solid, double vol,
                               std::int8_t k, std::int32_t b, std::int32_t source_index) {
  x.push_back(pos.x()), y.push_back(pos.y()), z.push_back(pos.z());
  for (auto* a : {&vx, &vy, &vz, &ax, &ay, &az, &p, &depth, &gx, &gy, &gz}) a->push_back(0.0);
  nx.push_back(normal_into_solid.x()), ny.push_back(normal_into_solid.y());
  nz.push_back(normal_into_solid.z());
  volume.push_back(vol);
  mirror_fill.push_back(1.0);
  kind.push_back(k);
  body.push_back(b);
  source.push_back(source_index);
}

namespace {
template <class T>
void gather(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}
}  // namespace

void SolidParticles::permute(const std::vector<std::uint32_t>& order) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &nx, &ny, &nz, &volume, &p, &depth,
                  &gx, &gy, &gz, &mirror_fill})
    gather(*a, order);
  gather(kind, order);
  gather(body, order);
  gather(source, order);
}

}  // namespace flotsam
