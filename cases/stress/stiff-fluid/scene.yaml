name: stress-stiff-fluid
# A floating square on still water with a bulk modulus of 1e8 Pa (sound speed 316 m/s, 20 times
# the usual choice): the time step shrinks to match, and the stiff pressure must not ring (2D).
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, bulk_modulus: 1.0e8, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.1, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.3, 0.25]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.3, 0.15]}
bodies:
  - {name: square, mesh: ../../../assets/square-0.04-prism.obj, density: 500, position: [0.15, 0.15]}
impact: {model: boundary-force}
output: {every: 0.02, bodies_every: 0.001}
