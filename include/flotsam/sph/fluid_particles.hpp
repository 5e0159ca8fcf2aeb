// Fluid particle state as flat arrays (structure of arrays): the hot loops stream through
// these, and the neighbour grid reorders them into cell order every step.
#pragma once
#include <cstdint>
#include <vector>

#include "flotsam/core/types.hpp"

namespace flotsam {

struct FluidParticles {
  // State at the start of a step (after the step: at its end).
  std::vector<double> x, y, z;     // position [m]
  std::vector<double> vx, vy, vz;  // velocity [m/s]
  std::vector<double> rho;         // density [kg/m3]
  // Rates of the last evaluation (reused by the next step's first half-kick).
  std::vector<double> ax, ay, az;  // acceleration [m/s2]
  std::vector<double> drho;        // density rate [kg/m3/s]
  std::vector<std::int32_t> id;    // index at creation, kept through reordering
  // Predicted fields at the evaluation point (scratch, not reordered).
  std::vector<double> pvx, pvy, pvz, prho, p;
  std::vector<double> inv_rho, p_over_rho2;  // 1/rho* and p*/rho*^2, scratch of the rates

  std::size_t size() const { return x.size(); }
  // Bytes held by the arrays (capacities), scratch included.
  std::size_t memory_bytes() const;
  void resize(std::size_t n);
  void push_back(const Vec3& pos, const Vec3& vel, double density, std::int32_t ident);
  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }

  // Reorders the persistent arrays so that new index k holds old index order[k].
  void permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch,
               std::vector<std::int32_t>& scratch_id);
};

}  // namespace flotsam
