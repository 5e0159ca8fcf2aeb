// Limits that a scene must respect before set-up allocates anything: an absurd resolution.dx, a
// domain a million metres wide or a start time of 1e299 s is bad input (exit code 2, a message
// naming the key), not a bad_alloc, an integer overflow or a run that never advances.
#pragma once
#include <cstdint>
#include <string>

#include "flotsam/core/errors.hpp"
#include "flotsam/io/scene.hpp"

namespace flotsam {

// Particle ids and lattice indices are 32-bit; neighbour-grid cells are counted in 32 bits.
inline constexpr double kMaxParticles = 2147483647.0;  // INT32_MAX
inline constexpr double kMaxGridCells = 2147483647.0;

// The neighbour grid of cells `cell` (2h) over `domain` must have at most kMaxGridCells cells.
// Throws InputError naming resolution.dx in the scene's file.
void check_grid_fits(const Scene& scene, const Box& domain, double cell);

// A lattice of spacing dx over `bounds` (a fluid block's box or its mesh's bounds) must hold at
// most kMaxParticles points together with the `before` particles of earlier blocks. Throws
// InputError at `where` (the block).
void check_lattice_fits(const Box& bounds, double dx, int dim, double before,
                        const SourceLocation& where);

// What a box fluid block loses to its lattice: cell-centred, the lattice fills only whole cells,
// so a side that is not a whole number of spacings ends short of the block's face, and the water
// with it (a 131 mm deep block at dx = 4 mm holds 32 rows: its surface is 128 mm high). Returns
// the set-up note that says so at `where` (the block), naming the side and how much water is
// missing, or "" where every side is whole. `g` tells the height from the other sides.
std::string block_shortfall_note(const Box& box, double dx, int dim, const Vec3& g,
                                 const SourceLocation& where);

// A step of dt at t = time.start must move the clock (t + dt > t in doubles); past about 1e16
// steps of dt it does not, and the run would never end. Throws InputError naming time.start.
void check_clock_advances(const Scene& scene, double dt);

}  // namespace flotsam
