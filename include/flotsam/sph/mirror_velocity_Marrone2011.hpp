// The fluid velocity mirrored into a body, for the continuity term eq. (12) (after the fixed
// ghost particles of Marrone et al. 2011, CMAME 200:1526, and Adami et al. 2012's extrapolated
// wall velocity).
//
// Why: eq. (12) as the paper writes it mirrors only the fluid particle's OWN normal velocity,
// Delta u = 2 [(u_s - u_0).n_s] n_s, the same for every body particle in the support. The body
// side of the kernel then carries no velocity gradient along the wall: where the flow turns
// round a body (a stagnation point, d u_n/dn = -d u_t/dt), the fluid half of the support sees
// about half of div u = 0 and the body half sees only the normal part, so the sum is
// -(1/2) d u_t/dt instead of 0. That spurious source raises the density at a front stagnation
// point and lowers it at the rear: measured on a 0.05 m square moved at 0.1 m/s, +270 Pa and
// -56 Pa next to the faces (53 times the dynamic pressure), a drag of 16.9 N/m (C_d ~ 65), and
// a start-up added mass 50% too large.
//
// The mirror image of the flow fixes it: each body particle s at depth d_s under the surface
// takes the fluid velocity u_m interpolated at its mirror point x_m = x_s - 2 d_s n_s (in the
// fluid), with the normal part mirrored about the body's:
//   u_g = u_m - 2 [(u_m - u_s) . n_s] n_s,
// and eq. (12) becomes the ordinary SPH continuity sum with that neighbour velocity,
//   drho_0/dt += rho_0 sum_s V_s (u_0 - u_g,s) . grad_0 W_0s.
// For a fluid moving uniformly this is eq. (12) exactly (u_m = u_0); for a linear velocity
// field the body particles carry its mirror image, so the divergence is exact up to the wall.
// A fluid particle that does not see s ((x_s - x_0).n_s <= 0: round a corner, s mirrored about
// another face) keeps eq. (12) as written: the mirror image of the top face's flow is not the
// flow a particle beside the rear face continues, and using it there (the fluid beside a corner
// moves against the fluid above it) turned the drag into a thrust of 12.6 N/m.
// u_m is a first-order (linear MLS) fit over the fluid particles that see s (as in eq. 14),
// falling back to Shepard where the fit is ill-posed (too few particles, a free surface), and to
// the body's own velocity where no fluid is near.
//
// Where the mirror point is not in the fluid (above a free surface, in the air beside a jet or
// a keel about to touch the water), there is nothing to mirror: a ghost stands for the fluid
// at its mirror point, so each body particle counts in eq. (12)-(13) with the share of its
// mirror point's support that fluid, walls or other bodies fill (mirror_fill). Without it
// every body particle within 2h of a free surface compressed the fluid as if water filled the
// gap: a keel reaching still water felt the acoustic pressure rho c V over the 2h-wide band
// that its particles saw, not over the wetted width, and the Yettou wedge lost twice
// Wagner's momentum in the first 5 ms (vz-rms 0.94 m/s at dx = 0.01 m; with the fill, 0.30).
#pragma once
#include "flotsam/frontier/semi_analytic_plane_integrals.hpp"
#include "flotsam/frontier/wall_geometry.hpp"
#include "flotsam/sph/fluid_particles.hpp"
#include "flotsam/sph/fluid_rates.hpp"
#include "flotsam/sph/neighbour_grid.hpp"
#include "flotsam/sph/solid_particles.hpp"

namespace flotsam {

// The kernel's share beyond a flat face at each distance (PlaneIntegrals::at(d).gamma): what
// the fill weighs a mirror point's support against. Built once per run, for
// fluid.body_mirror_fill only.
semi_analytic::PlaneIntegrals flat_face_integrals(const FluidConstants& k);

// Fills gx, gy, gz of the body particles (kind 1) from the predicted fluid velocities and, when
// `fill` is given (fluid.body_mirror_fill: flat_face_integrals(k)), their mirror_fill; without
// it every body particle counts whole. The fill counts, beside the fluid, the solid particles
// of other bodies and of particle walls (solid_grid: s in cell order) and the semi-analytic
// walls `walls` (their virtual continuum fills the support beyond their faces).
void compute_mirror_velocities(const FluidConstants& k, const FluidParticles& f,
                               const NeighbourGrid& grid, const NeighbourGrid& solid_grid,
                               const WallGeometry& walls, const semi_analytic::PlaneIntegrals* fill,
                               SolidParticles& s);

}  // namespace flotsam
