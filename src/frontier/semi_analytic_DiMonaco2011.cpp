// Semi-analytic fixed frontiers (Di Monaco et al. 2011; the paper's eq. 1-2 frontier terms):
// exact for planes, wedges (edges) and open-mesh rims, ray-cast at corners and other features,
// and cheap at run time through a precomputed cell grid and volume map (Bender et al. 2019).
// Set-up is in semi_analytic_setup.cpp, the state in semi_analytic_impl.hpp.
//
// What is integrated. V' is the part of the support ball (radius 2h) around x_0 that lies
// beyond the walls along rays from x_0: a ray stops at the first face it meets, and one that
// meets a face from behind adds nothing (SPHERA's ComputeBoundaryVolumeIntegrals). Along a ray
// the support beyond the hit q_X = r_X/h adds exact piecewise-polynomial tails of the kernel
// (semi_analytic_radial_integrals: SPHERA's IWro2dro/JdWsRn in closed form, all three shapes).
//
// Design, and why (numbers: the unit tests and a benchmark on the 1.6 x 0.6 x 0.6 m closed
// tank, h = 0.013 m, 2 threads; errors on the O(1) scales gamma, |grad| h, |moment|,
// |continuity| h, |viscosity| h^2, against brute-force volume quadrature of V'):
//  1. Planes (semi_analytic_plane_integrals): six scalars of d/h from 1D Gauss-Legendre
//     integrals over the ray angle on dyadic pieces [d/2h, d/h], [d/h, 2d/h], ... (the
//     integrand varies on the scale d near mu ~ d/h), tabulated on 2048 intervals, 4-point
//     Lagrange: 1e-10 (1e-8 right at the wall). gamma = 1/2, moment = -I/2 at d = 0 (round-off).
//  2. Edges (semi_analytic_edge_integrals): two planes meeting in a convex wedge are
//     P_a + P_b + E(d_a, d_b). By inclusion-exclusion E is minus the integrals over the part of
//     the support behind both planes, plus the per-face split of the continuity and viscosity
//     terms, which depends on the direction from the edge and is not smooth in x there: the
//     first version, a trilinear volume map of all terms on h/3 nodes, was off by 0.5-1% at
//     (0.4h, 0.4h) from an edge and by 5-30% in the split terms within h/3 of it. E is therefore
//     tabulated per dihedral angle in polar coordinates about the edge, where it is smooth,
//     from ray rules with the polar axis along the edge: every jump of the integrand is then on
//     a meridian and every C^2 kink (q = 1, 2) on a known curve; breaking the rule there, with
//     a geometric grading towards the planes' horizons, is spectral (1e-8 at 8 x 8 nodes per
//     piece; without the grading 3e-4 next to a wall). Table 48 x 16 in (rho, tan psi),
//     psi <= pi/4, the rest by mirror symmetry, floats: 3e-6; 0.27 s per 3D table, 0.01 s 2D.
//     Box edge at (0.5h, 0.7h): 2e-4 in 3D (the brute force's own error), 4e-5 in 2D.
//  3. Rims of open meshes (semi_analytic_rim_integrals): a half-plane with a straight border,
//     tabulated the same way in polar coordinates about the rim: 7e-4 (was 1.5% by rays).
//  4. The grid: cells of ~h (stretched per axis so that the walls' bounds fall on cell faces,
//     which puts axis-aligned tank walls on volume-map node planes) over the walls' bounds +
//     2h, each with a conservative list of the faces (and rims) within 2h + its half-diagonal.
//       empty:   no face: terms() returns false (6 ns);
//       planar:  one coplanar group, no rim: plane terms at the distance to the plane, d <= 0
//                read as d = 0 (gamma = 1/2 on and behind the wall) (35 ns);
//       complex: distance and normal exactly from the nearest face of the list (in a convex
//                polyhedral cell, the nearest plane), terms by kind (140 ns at tank edges,
//                340 ns at corners):
//         polyhedral (at most three planes whose faces bound the intersection of their
//           half-spaces, no rim): T = sum P_k + sum E_kl + C. C, the integral over rays that
//           meet all three planes, is nonzero only at corners; it alone is mapped (below).
//           Edges away from corners need no map (tank set-up 2.3 s -> 0.5 s);
//         rim: one plane with one straight rim: the rim table;
//         general (rim corners, obstacles, curved meshes): a map of R = T - sum of the plane
//           terms of the planes the cell's field really contains (every fluid node on the
//           plane's fluid side with its foot on the plane's faces). Subtracting a plane whose
//           extension crosses the fluid, or which an obstacle only shadows, made errors worse
//           (4% at an obstacle's outer corner), so those planes stay in R.
//  5. The volume map: nodes on a sub-grid of spacing ~h/3, shared between complex cells of the
//     same kind and plane set, trilinear (2D bilinear), 19 floats per node. Node values by
//     ray casting at set-up (OpenMP over nodes) with the cell's planes and wedges as control
//     variates: their exact values replace their ray estimates, so the rays resolve only the
//     rest. 3D: 16 Gauss-Legendre polar x 32 azimuths (a finer rule changed corner values by
//     < 1e-3); 2D: Gauss-Legendre between every direction where the integrand jumps
//     (spectral). Box corner at (0.5h, 0.7h, 0.9h): 1.4e-3; random corner points: mean 6e-4,
//     max 5e-3 (interpolation). Obstacle and rim-corner points: 3e-3 to 1.4e-2.
//  6. Nodes behind a wall are used only by the interpolation of fluid points next to them, so
//     they carry the linear extrapolation of the fluid-side field along the grid axis closest
//     to the wall normal: the constant, projected extension leaves O(h/3 x slope) errors at a
//     wall that cuts a sub-cell (up to 0.06 in gamma). Where the crossed plane is not
//     subtracted, the rest is extrapolated and the plane's own smooth continuation
//     (PlaneIntegrals::extended) added, instead of extending its steep profile linearly (which
//     gave 0.39 for gamma = 0.5 on an obstacle's face). Deeper nodes share a zero slot.
//  7. terms() behind a wall (d < 0) evaluates the integrals at the projection onto the nearest
//     face, nudged 1e-6 h into the fluid, and returns the true signed distance and normal.
// Tank (h = 0.013 m, -O3): set-up 0.43 s on 2 threads (0.7 s on 1), 4.1 MB; 2D tank 0.03 s.
#include "flotsam/frontier/semi_analytic_DiMonaco2011.hpp"

#include <chrono>
#include <stdexcept>

#include "flotsam/frontier/semi_analytic_impl.hpp"

namespace flotsam {
namespace sa = semi_analytic;
using sa::add_ray_terms;
using sa::Cell;
using sa::clear_integrals;
using sa::ComplexCell;
using sa::kComplex;
using sa::kEmpty;
using sa::kPlanar;
using sa::RimLine;

SemiAnalyticWalls::SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base,
                                     const Kernel& pressure)
    : SemiAnalyticWalls(walls, base, pressure, SemiAnalyticSettings{}) {}

SemiAnalyticWalls::SemiAnalyticWalls(const WallGeometry& walls, const Kernel& base,
                                     const Kernel& pressure, const SemiAnalyticSettings& settings) {
  if (base.dim != walls.dim || pressure.dim != walls.dim)
    throw std::invalid_argument("SemiAnalyticWalls: kernel dim differs from the walls' dim");
  if (std::abs(base.h - pressure.h) > 1e-12 * base.h || !(base.h > 0.0))
    throw std::invalid_argument("SemiAnalyticWalls: the two kernels need one positive h");
  const auto t0 = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(walls, base, pressure, settings);
  impl_->setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

SemiAnalyticWalls::~SemiAnalyticWalls() = default;
SemiAnalyticWalls::SemiAnalyticWalls(SemiAnalyticWalls&&) noexcept = default;
SemiAnalyticWalls& SemiAnalyticWalls::operator=(SemiAnalyticWalls&&) noexcept = default;

bool SemiAnalyticWalls::terms(const Vec3& x0, WallTerms& out) const {
  const Impl& im = *impl_;
  std::array<int, 3> c;
  const long ci = im.locate(x0, c);
  if (ci < 0 || im.cells[ci].kind == kEmpty) return false;
  const sa::Nearest near = im.cell_distance(ci, x0);
  if (near.face < 0 || near.distance >= 2.0 * im.h) return false;
  if (near.distance >= 0.0 || im.cells[ci].kind == kPlanar) {
    im.evaluate(x0, ci, c, out);  // planar cells clamp d <= 0 to d = 0 themselves
  } else {
    const Vec3 x = im.project_inside(x0, near, [&](const Vec3& p) {
      std::array<int, 3> cp;
      const long k = im.locate(p, cp);
      return k < 0 ? sa::Nearest{} : im.cell_distance(k, p);
    });
    std::array<int, 3> cx;
    const long k = im.locate(x, cx);
    if (k >= 0)
      im.evaluate(x, k, cx, out);
    else
      clear_integrals(out);
  }
  out.distance = near.distance;
  out.normal = near.normal;
  return true;
}

bool SemiAnalyticWalls::reference_terms(const Vec3& x0, WallTerms& out) const {
  const Impl& im = *impl_;
  std::vector<int> all(im.walls.faces.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const sa::Nearest near = sa::nearest_face(im.walls.faces, all, x0, im.dim);
  if (near.face < 0 || near.distance >= 2.0 * im.h) return false;
  const Vec3 x = im.project_inside(
      x0, near, [&](const Vec3& p) { return sa::nearest_face(im.walls.faces, all, p, im.dim); });
  std::vector<int> close, groups;
  for (int i : all)
    if ((sa::closest_point(im.walls.faces[i], x, im.dim) - x).norm() < 2.0 * im.h) {
      close.push_back(i);
      const int g = im.walls.faces[i].group;
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    }
  // Control variates: the planes in reach with x on their fluid side, and, in a polyhedral
  // cell, its wedges (the same exact parts as terms(), the rays at x itself for the rest).
  sa::ControlVariates cv;
  for (int g : groups)
    if (im.plane_distance(g, x) >= -1e-9 * im.h) cv.planes.push_back(g);
  std::array<int, 3> c;
  const long ci = im.locate(x, c);
  const ComplexCell* cc = nullptr;
  if (ci >= 0 && im.cells[ci].kind == kComplex) {
    cc = &im.complex[im.cells[ci].index];
    bool polyhedral = false;
    for (int q = 0; q < 3; ++q) polyhedral = polyhedral || cc->pair_table[q] >= 0;
    if (!polyhedral) cc = nullptr;
  }
  if (cc) {
    cv.planes.assign(cc->planes.begin(), cc->planes.begin() + cc->plane_count);
    constexpr int kA[3] = {0, 0, 1}, kB[3] = {1, 2, 2};
    for (int q = 0; q < 3; ++q)
      if (cc->pair_table[q] >= 0) cv.pairs.push_back({cc->planes[kA[q]], cc->planes[kB[q]]});
  }
  clear_integrals(out);
  sa::RayTerms rt;
  im.ray_terms(x, close, cv, rt);
  add_ray_terms(rt, out);
  if (cc)
    im.exact_parts(cc->planes, cc->plane_count, cc->pair_table, x, 1.0, out);
  else
    for (int g : cv.planes) im.plane_terms(g, im.plane_distance(g, x), 1.0, out);
  out.distance = near.distance;
  out.normal = near.normal;
  return true;
}

SemiAnalyticWalls::CellKind SemiAnalyticWalls::cell_kind(const Vec3& x0) const {
  std::array<int, 3> c;
  const long ci = impl_->locate(x0, c);
  if (ci < 0) return CellKind::Outside;
  switch (impl_->cells[ci].kind) {
    case kPlanar:
      return CellKind::Planar;
    case kComplex:
      return CellKind::Complex;
    default:
      return CellKind::Empty;
  }
}

SemiAnalyticStats SemiAnalyticWalls::stats() const { return impl_->stats; }

std::size_t SemiAnalyticWalls::memory_bytes() const {
  const Impl& im = *impl_;
  std::size_t bytes =
      sizeof(Impl) + im.cells.capacity() * sizeof(Cell) +
      im.complex.capacity() * sizeof(ComplexCell) + im.complex_faces.capacity() * sizeof(int) +
      im.slots.capacity() * sizeof(std::uint32_t) + im.nodes.capacity() * sizeof(float) +
      im.walls.faces.capacity() * sizeof(sa::Face) +
      im.walls.groups.capacity() * sizeof(sa::PlaneGroup) +
      im.walls.rims.capacity() * sizeof(sa::RimEdge) + im.plane.memory_bytes() +
      im.sphere.capacity() * sizeof(sa::Direction);
  for (const auto& e : im.edges) bytes += e->memory_bytes();
  if (im.rim_table) bytes += im.rim_table->memory_bytes();
  bytes += im.rim_lines.capacity() * sizeof(RimLine);
  return bytes;
}

double SemiAnalyticWalls::setup_seconds() const { return impl_->setup_s; }

}  // namespace flotsam
