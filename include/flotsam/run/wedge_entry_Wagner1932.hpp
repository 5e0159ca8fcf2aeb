// Momentum theory of a wedge dropped on still water (von Karman 1929, Wagner 1932;
// ../shared/data/ANALYTICAL.md section 5): the analytic estimate a wedge case's motion and loads
// are drawn against.
//
// The water the wedge has wetted moves with it as the added mass of a flat plate of the wetted
// width, m_a = (pi/8) rho (c_1 + c_2)^2, c_1 and c_2 the two sides' wetted widths from the keel
// (pi/2 rho c^2 for a symmetric wedge), so that, with V the downward speed and gravity kept,
//   d/dt [(M + m_a) V] = M g,    dc_i/dt = k V / tan(beta_i),
// where k = 1 (von Karman: the water surface stays level) or pi/2 (Wagner: the water piles up
// beside the wedge, and wets it sooner). Buoyancy is left out, as over the short impact it is
// small. A heeled wedge is the strip estimate: each side with its own deadrise, beta - heel on the
// side turned down and beta + heel on the other; ANALYTICAL.md calls it qualitative. The theory
// holds until a side's spray root reaches its chine, where the flow separates and the theory
// over-predicts the force, so the series ends there.
#pragma once

#include <vector>

namespace flotsam {

struct WedgeDrop {
  double mass = 0.0;          // per unit length [kg/m]
  double speed = 0.0;         // downward, at first contact [m/s]
  double deadrise_deg = 0.0;  // of each face from the horizontal, without heel
  double heel_deg = 0.0;      // turns one face down (beta - heel) and the other up (beta + heel)
  double half_breadth = 0.0;  // keel to chine, horizontally, without heel [m]
  double density = 1000.0;    // of the water [kg/m3]
  double gravity = 9.81;      // [m/s2]
};

enum class WettingModel { VonKarman, Wagner };

struct WedgeEntryPoint {
  double t = 0.0;             // since first contact [s]
  double penetration = 0.0;   // of the keel below the undisturbed surface [m]
  double speed = 0.0;         // downward [m/s]
  double acceleration = 0.0;  // vertical, upward positive [m/s2]: -g in free fall
};

// From first contact to t_end, or to the first chine if sooner, every dt (fourth-order
// Runge-Kutta on the penetration and the momentum (M + m_a) V). Throws std::invalid_argument for
// a drop that is not physical (a non-positive mass, deadrise or half-breadth, a heel of the
// deadrise or more, which would put a face level or beyond).
std::vector<WedgeEntryPoint> wedge_entry(const WedgeDrop& drop, WettingModel model, double t_end,
                                         double dt);

}  // namespace flotsam
