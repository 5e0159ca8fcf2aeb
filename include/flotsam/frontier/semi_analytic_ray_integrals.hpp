// Ray-cast semi-analytic wall terms at one point (Di Monaco et al. 2011, as in SPHERA's
// ComputeBoundaryVolumeIntegrals): rays from x_0 stop at the first face they meet
// (Moller-Trumbore); a ray that first meets a face from behind (r_hat . n > 0) adds nothing,
// otherwise the support beyond the hit adds the radial tails of
// semi_analytic_radial_integrals.hpp. Used at set-up (volume-map nodes, edge tables) and as a
// slow reference.
//
// Control variates. The estimate returned is T_rays - sum_planes P_rays - sum_pairs E_rays, the
// same rays applied to the terms of single infinite planes (P) and of convex wedges of two
// infinite planes (E = T_wedge - P_a - P_b); the caller adds back their exact values
// (PlaneIntegrals, EdgeTable). Per ray this is inclusion-exclusion: where the walls near x_0 are
// those planes, the integrand left is that of rays meeting three planes (corners), so the
// direction quadrature only has to resolve what the exact parts leave.
#pragma once
#include <span>
#include <utility>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/frontier/semi_analytic_faces.hpp"
#include "flotsam/frontier/semi_analytic_radial_integrals.hpp"

namespace flotsam::semi_analytic {

struct Direction {
  Vec3 u;         // unit
  double weight;  // solid angle (3D) or angle (2D)
};

// 3D product rule: Gauss-Legendre in cos(theta) about z times uniform azimuths, offset by half
// a step so that no ray lies in a coordinate plane (the walls of axis-aligned tanks).
std::vector<Direction> sphere_directions(int polar, int azimuth);
// 3D rule for integrands that jump only on meridians about `axis` (planes containing the axis,
// e.g. the walls of a wedge whose edge is the axis): Gauss-Legendre in eta = u . axis times
// Gauss-Legendre in the azimuth phi on each piece between the given breaks (angles of
// cos(phi) e1 + sin(phi) e2); spectrally accurate.
std::vector<Direction> meridian_directions(const Vec3& axis, const Vec3& e1, const Vec3& e2,
                                           std::vector<double> breaks, int n_eta, int per_piece);
// 2D: Gauss-Legendre on each piece of the circle between the given angles (in the x-z plane,
// angle atan2(z, x)).
std::vector<Direction> circle_directions(std::vector<double> breaks, int per_piece);
// Angle in the x-z plane of a direction, and the two angles where u . n changes sign.
double angle_xz(const Vec3& v);

struct ControlVariates {
  std::vector<int> planes;                 // groups with x on their fluid side (d >= 0)
  std::vector<std::pair<int, int>> pairs;  // convex wedges (both groups among planes)
};

// The estimate, with the face-split terms kept per group (continuity and viscosity of
// WallTerms are sum_g cont_g n_g and sum_g visc_g n_g n_g^T).
struct RayTerms {
  double gamma = 0.0;
  Vec3 grad = Vec3::Zero();
  Mat3 moment = Mat3::Zero();
  std::vector<int> ids;
  std::vector<Vec3> normals;
  std::vector<double> cont, visc;
  int group(int id, const Vec3& n);  // local index, added if new
};

class RayIntegrator {
 public:
  RayIntegrator(const PreparedWalls& walls, const RadialSet& radial);
  // faces: indices into walls.faces, every face within 2h of x among them.
  void integrate(const Vec3& x, std::span<const int> faces, const ControlVariates& cv,
                 std::span<const Direction> dirs, RayTerms& out) const;

 private:
  const PreparedWalls& walls_;
  const RadialSet& radial_;
};

}  // namespace flotsam::semi_analytic
