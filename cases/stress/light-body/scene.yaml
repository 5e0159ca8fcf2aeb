name: stress-light-body
# A square of density 50 (a twentieth of water's) released 0.1 m under the surface: it shoots up,
# leaves the water and falls back (2D). Huge buoyancy over a tiny mass: the mass ratio that
# makes explicit fluid-body couplings unstable.
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 1.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.4, 0.4]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.4, 0.2]}
bodies:
  - {name: square, mesh: ../../../assets/square-0.04-prism.obj, density: 50, position: [0.2, 0.1]}
impact: {model: boundary-force}
output: {every: 0.05, bodies_every: 0.005}
