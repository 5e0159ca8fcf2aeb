#include "flotsam/run/wedge_entry_Wagner1932.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flotsam {

namespace {

struct Sides {
  std::array<double, 2> cot;    // 1 / tan(beta_i)
  std::array<double, 2> chine;  // the horizontal reach of each face from the keel
};

Sides sides_of(const WedgeDrop& d) {
  constexpr double deg = std::numbers::pi / 180.0;
  const double beta = d.deadrise_deg * deg, heel = d.heel_deg * deg;
  const double face = d.half_breadth / std::cos(beta);  // keel to chine, along the face
  Sides s;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? beta - heel : beta + heel;
    s.cot[i] = 1.0 / std::tan(side);
    s.chine[i] = face * std::cos(side);
  }
  return s;
}

}  // namespace

std::vector<WedgeEntryPoint> wedge_entry(const WedgeDrop& d, WettingModel model, double t_end,
                                         double dt) {
  if (!(d.mass > 0.0 && d.deadrise_deg > 0.0 && d.deadrise_deg < 90.0 && d.half_breadth > 0.0 &&
        std::abs(d.heel_deg) < d.deadrise_deg && d.density > 0.0 && dt > 0.0))
    throw std::invalid_argument(
        "wedge_entry: the drop needs a positive mass, density and half-breadth, a deadrise in "
        "(0, 90) deg and a heel smaller than the deadrise");
  const Sides s = sides_of(d);
  const double k = model == WettingModel::Wagner ? std::numbers::pi / 2.0 : 1.0;
  const double width_per_depth = k * (s.cot[0] + s.cot[1]);  // (c_1 + c_2) / penetration
  const double plate = std::numbers::pi / 8.0 * d.density * width_per_depth * width_per_depth;
  auto added_mass = [&](double z) { return plate * z * z; };  // m_a = (pi/8) rho (c_1 + c_2)^2
  auto speed = [&](double z, double momentum) { return momentum / (d.mass + added_mass(z)); };
  auto wetted_a_chine = [&](double z) {
    for (int i = 0; i < 2; ++i)
      if (k * z * s.cot[i] >= s.chine[i]) return true;
    return false;
  };
  std::vector<WedgeEntryPoint> out;
  double t = 0.0, z = 0.0, momentum = d.mass * d.speed;
  const double weight = d.mass * d.gravity;  // d momentum / dt
  while (t <= t_end + 0.5 * dt && !wetted_a_chine(z)) {
    const double v = speed(z, momentum);
    // dV/dt = (M g - V dm_a/dt) / (M + m_a), with dm_a/dt = 2 plate z V.
    const double dv_dt = (weight - 2.0 * plate * z * v * v) / (d.mass + added_mass(z));
    out.push_back({t, z, v, -dv_dt});
    // RK4 on (z, momentum): dz/dt = V(z, momentum), d momentum/dt = M g.
    const double k1 = speed(z, momentum);
    const double k2 = speed(z + 0.5 * dt * k1, momentum + 0.5 * dt * weight);
    const double k3 = speed(z + 0.5 * dt * k2, momentum + 0.5 * dt * weight);
    const double k4 = speed(z + dt * k3, momentum + dt * weight);
    z += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    momentum += dt * weight;
    t += dt;
  }
  return out;
}

}  // namespace flotsam
