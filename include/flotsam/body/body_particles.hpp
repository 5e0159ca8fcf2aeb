// Sampling a rigid body (a closed, outward triangle mesh in world coordinates) into SPH body
// particles: a shell of lattice particles 2h deep (METHOD.md sec. 3, METHOD_NOTES 6.3), whose
// surface layer carries vector areas S_s gathered from the mesh (SPHERA's CAE rule, [DOC] eq.
// 6.61-6.63, METHOD_NOTES 1.2 (g) and 6.4). Edge and corner particles get a diagonal normal and
// |S_s| < the sum of their face areas, so a box's edges do not overstate forces by sqrt 2
// (METHOD.md sec. 6 item 3).
#pragma once
#include <cstddef>
#include <vector>

#include "flotsam/core/types.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {

// Surface particles come first: indices [0, surface_count()) are surface particles, the rest
// interior; each group is in lattice order (x fastest, then y, then z), as fill_mesh.
struct BodyParticleSet {
  double spacing = 0;               // dx_s
  double volume = 0;                // V_s = dx_s^d (d = 2 in 2D: per metre of length)
  std::vector<Vec3> position;       // world coordinates at set-up
  std::vector<Vec3> normal;         // unit, INTO the solid: a surface particle's n_s = S_s/|S_s|;
                                    // an interior particle takes its proxy's
  std::vector<double> area;         // A_s = |S_s| (m^2; 2D: m per metre); 0 for interior
  std::vector<Vec3> surface_point;  // surface: area-weighted centroid of the mesh area given to
                                    // it: on the mesh where that area is flat, a fraction of
                                    // dx_s inside it on edges and corners (dx_s/4 from each face
                                    // on a box edge); interior: its proxy's
  std::vector<int> proxy;           // nearest surface particle (itself for surface particles):
                                    // whose normal and, later, acceleration it uses

  std::size_t size() const { return position.size(); }
  std::size_t surface_count() const;
};

// One piece of the mesh surface, as given to the particles: the mesh cut by the lattice's cell
// planes and again at a quarter of the spacing, so each piece lies in one cell and spans at
// most dx_s/4 along each axis. In 2D the pieces are pieces of the y = 0 cross-section's
// segments (area = length, per metre).
struct SurfaceSample {
  Vec3 centroid;
  Vec3 inward_normal;  // minus the outward unit normal of the triangle (segment) it is cut from
  double area = 0;
};

// The pieces sample_body distributes (exposed for checks: their areas add up to the mesh's,
// and their vector areas to zero on a closed mesh). The lattice is fill_mesh's (anchored at the
// bounding-box minimum).
std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double dx_s, int dim);

// dim 3: mesh is closed and outward. dim 2: the body is the mesh's y = 0 cross-section (a prism
// along y). Particles are fill_mesh(mesh, dx_s, dim)'s lattice points that lie inside and within
// depth + dx_s of the surface (depth: how deep the fill must reach, the caller passes the kernel
// support 2h; deeper particles are seen by no fluid particle). A particle within (sqrt(d)/2)
// dx_s of the surface (its cell touches it) is a surface particle if some sample is nearer to it
// than to any other surface particle; S_s = sum of a_k n_k over those samples.
// sum_s p(surface_point_s) A_s n_s integrates a linear pressure exactly over particles whose
// samples share one normal; an edge or corner particle errs by O(rho g dx_s^3), which makes
// O((dx_s/L)^2) of the buoyancy (0.5 % for a cube 20 dx_s a side; see the tests).
// Throws InputError when the body is too thin to hold a particle at dx_s.
BodyParticleSet sample_body(const TriangleMesh& mesh, double dx_s, double depth, int dim);

}  // namespace flotsam
