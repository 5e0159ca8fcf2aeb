// wedge_entry (von Karman / Wagner momentum theory): against the values ANALYTICAL.md section 5
// gives (quoted there to the digits checked here), the constant-speed force of the same section,
// and the chine where the theory stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flotsam/run/wedge_entry_Wagner1932.hpp"

namespace flotsam {
namespace {

double peak_g(const std::vector<WedgeEntryPoint>& s, double g) {
  double peak = 0.0;
  for (const WedgeEntryPoint& p : s) peak = std::max(peak, p.acceleration / g);
  return peak;
}

double speed_at(const std::vector<WedgeEntryPoint>& s, double t) {
  for (const WedgeEntryPoint& p : s)
    if (p.t >= t - 1e-12) return p.speed;
  return NAN;
}

// "SPHERA medium wedge without heel, beta = 20 deg, M = 120.08 kg/m, V0 = 3.459 m/s: Wagner peak
// ~ 9.5 g, von Karman ~ 6.0 g."
TEST(WedgeEntry, MediumWedgePeaksAsAnalyticalSays) {
  const WedgeDrop d{.mass = 120.08, .speed = 3.459, .deadrise_deg = 20, .half_breadth = 0.305};
  EXPECT_NEAR(peak_g(wedge_entry(d, WettingModel::Wagner, 0.05, 1e-6), 9.81), 9.5, 0.05);
  EXPECT_NEAR(peak_g(wedge_entry(d, WettingModel::VonKarman, 0.05, 1e-6), 9.81), 6.0, 0.05);
}

// "Yettou symmetric wedge, beta = 25 deg, M = 94 kg/m, V0 = 5.05 m/s, Wagner with gravity:
// V = 4.58 / 3.71 / 2.52 / 1.91 / 1.56 m/s at t = 5 / 10 / 20 / 30 / 40 ms."
TEST(WedgeEntry, YettouWedgeSlowsAsAnalyticalSays) {
  const WedgeDrop d{.mass = 94, .speed = 5.05, .deadrise_deg = 25, .half_breadth = 0.6};
  const auto s = wedge_entry(d, WettingModel::Wagner, 0.04, 1e-5);
  const double t[] = {0.005, 0.01, 0.02, 0.03, 0.04}, v[] = {4.58, 3.71, 2.52, 1.91, 1.56};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(speed_at(s, t[i]), v[i], 0.005) << "t = " << t[i];
}

// A wedge too heavy to slow, without gravity, feels the constant-speed force:
// Wagner rho pi^3 V^3 t / (4 tan^2 beta), von Karman rho pi V^3 t / tan^2 beta.
TEST(WedgeEntry, HeavyWedgeFeelsTheConstantSpeedForce) {
  const double rho = 1000, v = 2.0, beta = 30 * std::numbers::pi / 180,
               tan2 = std::tan(beta) * std::tan(beta);
  const WedgeDrop d{.mass = 1e9,
                    .speed = v,
                    .deadrise_deg = 30,
                    .half_breadth = 1.0,
                    .density = rho,
                    .gravity = 0.0};
  const double t = 0.05;
  const auto wagner = wedge_entry(d, WettingModel::Wagner, t, 1e-4);
  const auto karman = wedge_entry(d, WettingModel::VonKarman, t, 1e-4);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(
      wagner.back().acceleration * d.mass / (rho * pi * pi * pi * v * v * v * t / (4 * tan2)), 1.0,
      1e-3);
  EXPECT_NEAR(karman.back().acceleration * d.mass / (rho * pi * v * v * v * t / tan2), 1.0, 1e-3);
}

// Heeled, the face turned down (beta - heel) wets faster and reaches its chine first: the series
// stops there, with that side's wetted width (pi/2) z / tan(beta - heel) at the face's reach.
TEST(WedgeEntry, HeeledWedgeStopsWhereTheLowerFaceIsWetToItsChine) {
  const WedgeDrop d{
      .mass = 120.08, .speed = 3.459, .deadrise_deg = 20, .heel_deg = 5, .half_breadth = 0.305};
  const auto s = wedge_entry(d, WettingModel::Wagner, 1.0, 1e-6);
  const double deg = std::numbers::pi / 180;
  const double reach = 0.305 / std::cos(20 * deg) * std::cos(15 * deg);
  const double wetted = std::numbers::pi / 2 * s.back().penetration / std::tan(15 * deg);
  EXPECT_LT(s.back().t, 1.0);
  EXPECT_NEAR(wetted, reach, 1e-4);
  // Its flatter face makes it slam harder than the wedge without heel.
  const WedgeDrop level{.mass = 120.08, .speed = 3.459, .deadrise_deg = 20, .half_breadth = 0.305};
  EXPECT_GT(peak_g(s, 9.81), peak_g(wedge_entry(level, WettingModel::Wagner, 1.0, 1e-6), 9.81));
}

TEST(WedgeEntry, RefusesADropThatIsNotPhysical) {
  const WedgeDrop level_face{
      .mass = 1, .speed = 1, .deadrise_deg = 10, .heel_deg = 10, .half_breadth = 0.3};
  EXPECT_THROW(wedge_entry(level_face, WettingModel::Wagner, 0.1, 1e-4), std::invalid_argument);
  const WedgeDrop massless{.mass = 0, .speed = 1, .deadrise_deg = 10, .half_breadth = 0.3};
  EXPECT_THROW(wedge_entry(massless, WettingModel::Wagner, 0.1, 1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace flotsam
