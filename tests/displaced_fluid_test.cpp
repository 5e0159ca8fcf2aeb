// The fluid a body displaces at set-up (displaced_fluid.hpp): as many lattice particles as the
// body's volume in the block holds, the deepest inside it first; where points tie, mirror images
// go together and a part of a row is spread along it.
#include "flotsam/body/displaced_fluid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "flotsam/geometry/lattice_fill.hpp"

namespace flotsam {
namespace {

constexpr double kDx = 0.005;

// A 2D body with the closed outline through `corners` (x-z), its centre at `centre`.
BodyModel polygon(const std::vector<Vec3>& corners, const Vec3& centre) {
  BodyModel body;
  body.name = "polygon";
  body.centre = centre;
  body.bounds = Box{corners[0], corners[0]};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    body.outline.push_back({corners[i], corners[(i + 1) % corners.size()], Vec3::Zero()});
    body.bounds.min = body.bounds.min.cwiseMin(corners[i]);
    body.bounds.max = body.bounds.max.cwiseMax(corners[i]);
  }
  return body;
}

// The rectangle of half-sides (a, b) about `centre`, turned `degrees` about y.
BodyModel rectangle(const Vec3& centre, double a, double b, double degrees) {
  const double t = degrees * std::numbers::pi / 180.0;
  auto corner = [&](double u, double w) {
    return Vec3(centre.x() + u * std::cos(t) + w * std::sin(t), 0.0,
                centre.z() - u * std::sin(t) + w * std::cos(t));
  };
  return polygon({corner(-a, -b), corner(a, -b), corner(a, b), corner(-a, b)}, centre);
}

// A regular polygon of `sides` with circumradius r about `centre`: a disc.
BodyModel disc(const Vec3& centre, double r, int sides) {
  std::vector<Vec3> corners;
  for (int i = 0; i < sides; ++i) {
    const double t = 2.0 * std::numbers::pi * (i + 0.5) / sides;
    corners.push_back(centre + r * Vec3(std::cos(t), 0.0, std::sin(t)));
  }
  return polygon(corners, centre);
}

struct Displaced {
  std::vector<Vec3> points;
  std::vector<Fate> fate;
  bool taken(std::size_t i) const { return fate[i] == Fate::taken; }
  long count() const {
    return static_cast<long>(std::count(fate.begin(), fate.end(), Fate::taken));
  }
};

// The lattice of the 0.2 x 0.2 m block at the origin, and what `body` takes of it.
Displaced displace(const BodyModel& body, double top = 0.2) {
  Displaced d;
  d.points = fill_box(Box{Vec3(0, 0, 0), Vec3(0.2, 0, top)}, kDx, 2);
  d.fate.assign(d.points.size(), Fate::kept);
  displace_fluid(body, d.points, kDx, 2, d.fate);
  return d;
}

// Signed distance to the body's surface, negative inside, in spacings.
double depth(const BodyModel& body, const Vec3& p) {
  const double d = distance_to_surface(body, p, 2) / kDx;
  return body_contains(body, p, 2) ? -d : d;
}

// A 0.05 m square is 100 cells of the lattice, at any angle: it takes out 100 particles (the
// half-spacing rule took 120 at 15 deg and 30 deg), none farther than half a cell's diagonal
// outside it, and none of those kept is nearer it than dx/2 (those the count keeps nearer, or
// just inside, are moved out to dx/2).
TEST(DisplacedFluid, ASquareAtAnyAngleTakesOutItsAreaInParticles) {
  for (const double degrees : {0.0, 5.0, 15.0, 30.0, 45.0}) {
    for (const Vec3& centre : {Vec3(0.1, 0, 0.1), Vec3(0.1013, 0, 0.1008)}) {
      const BodyModel body = rectangle(centre, 0.025, 0.025, degrees);
      const Displaced d = displace(body);
      EXPECT_EQ(d.count(), 100) << degrees << " deg at " << centre.transpose();
      for (std::size_t i = 0; i < d.points.size(); ++i) {
        const double s = depth(body, d.points[i]);
        if (d.taken(i))
          EXPECT_LT(s, std::sqrt(0.5)) << degrees << " deg";
        else
          EXPECT_GE(s, 0.5 - 1e-9) << degrees << " deg";
      }
    }
  }
}

// Faces on the cell planes: exactly the particles inside go, and the rows dx/2 off stay where
// they are.
TEST(DisplacedFluid, FacesOnTheCellPlanesTakeOutExactlyTheParticlesInside) {
  const BodyModel body = rectangle(Vec3(0.1, 0, 0.1), 0.025, 0.025, 0.0);
  const Displaced d = displace(body);
  const std::vector<Vec3> lattice = fill_box(Box{Vec3(0, 0, 0), Vec3(0.2, 0, 0.2)}, kDx, 2);
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    EXPECT_EQ(d.taken(i), body_contains(body, d.points[i], 2)) << d.points[i].transpose();
    EXPECT_EQ(d.points[i], lattice[i]);
  }
}

// A 10.25 dx wide, 10 dx high rectangle with its left face on a cell plane: its right face cuts
// a column of 10 cells a quarter in, so 102.5 cells of water: the 100 inside and 2 or 4 of that
// column go (mirror pairs about the rectangle's middle), and those are not neighbours (spread
// along the face, not a clump at one end).
TEST(DisplacedFluid, APartRowIsTakenInMirrorPairsSpreadAlongTheFace) {
  const double a = 0.5 * 10.25 * kDx;
  const BodyModel body = rectangle(Vec3(0.075 + a, 0, 0.1), a, 0.025, 0.0);
  const Displaced d = displace(body);
  std::vector<double> column;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (d.taken(i) && !body_contains(body, d.points[i], 2)) {
      EXPECT_NEAR(d.points[i].x(), 0.075 + 10.5 * kDx, 1e-9);
      column.push_back(d.points[i].z());
    }
  EXPECT_EQ(d.count(), 100 + static_cast<long>(column.size()));
  EXPECT_NEAR(static_cast<double>(d.count()), 102.5, 2.0);
  ASSERT_GE(column.size(), 2u);
  std::sort(column.begin(), column.end());
  for (std::size_t j = 0; j < column.size(); ++j)
    EXPECT_NEAR(column[j] - 0.1, 0.1 - column[column.size() - 1 - j], 1e-9);
  for (std::size_t j = 1; j < column.size(); ++j) EXPECT_GT(column[j] - column[j - 1], 1.5 * kDx);
  // The rest of the column, a quarter spacing off the face, is moved out to dx/2.
  long moved = 0;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (!d.taken(i) && std::abs(d.points[i].z() - 0.1) < 0.025 &&
        std::abs(d.points[i].x() - (0.075 + 10.75 * kDx)) < 1e-9)
      ++moved;
  EXPECT_EQ(moved, 10 - static_cast<long>(column.size()));
}

// A disc centred on a cell corner: its rings of points tie, and the water taken out is the same
// on both sides of each axis through the centre (no sideways force at set-up), within half a
// ring (4 points) of the disc's area, 314.1 cells.
TEST(DisplacedFluid, ADiscCentredOnTheLatticeTakesOutSymmetricWater) {
  const Vec3 centre(0.1, 0, 0.1);
  const BodyModel body = disc(centre, 0.05, 256);
  const Displaced d = displace(body);
  const double area = 0.5 * 256 * 0.05 * 0.05 * std::sin(2.0 * std::numbers::pi / 256);
  EXPECT_NEAR(static_cast<double>(d.count()), area / (kDx * kDx), 4.0);
  Vec3 moment = Vec3::Zero();
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (d.taken(i)) moment += d.points[i] - centre;
  EXPECT_NEAR(moment.x(), 0.0, 1e-9);
  EXPECT_NEAR(moment.z(), 0.0, 1e-9);
}

// Half out of the water, a square tilted 15 deg takes out the water of its part under the
// block's top: 50 cells.
TEST(DisplacedFluid, ABodyThroughTheSurfaceTakesOutItsWetVolume) {
  const BodyModel body = rectangle(Vec3(0.1, 0, 0.1), 0.025, 0.025, 15.0);
  EXPECT_EQ(displace(body, 0.1).count(), 50);
}

// The share of a cell inside a body, sampled on 8 x 8 points: a face through the cell's middle
// leaves half, a face a quarter in a quarter.
TEST(DisplacedFluid, InsideShareOfACellCutByAFace) {
  const BodyModel body = rectangle(Vec3(0.1, 0, 0.1), 0.025, 0.025, 0.0);
  EXPECT_DOUBLE_EQ(inside_share(body, Vec3(0.125, 0, 0.1), kDx, 2), 0.5);
  EXPECT_DOUBLE_EQ(inside_share(body, Vec3(0.125 + 0.25 * kDx, 0, 0.1), kDx, 2), 0.25);
  EXPECT_DOUBLE_EQ(inside_share(body, Vec3(0.1, 0, 0.1), kDx, 2), 1.0);
}

}  // namespace
}  // namespace flotsam
