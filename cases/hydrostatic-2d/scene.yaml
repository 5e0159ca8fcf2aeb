# Still water in a 2D tank (x-z plane): the pressure must stay hydrostatic, p = rho g (H - z),
# and the water still. The tank is frontiers[0]: --set frontiers.0.kind=particles swaps the
# semi-analytic walls for particle walls.
name: hydrostatic-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.1, density_diffusion: 0.1}
resolution: {dx: 0.01, h_over_dx: 1.3}
time: {end: 2.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.5, 0.6]}, kind: semi-analytic}
fluid_blocks:
  - box: {min: [0, 0], max: [0.5, 0.4]}
probes:
  - {name: bottom, quantity: pressure, at: [0.25, 0.0]}
  - {name: level, quantity: free-surface, at: [0.25]}
output: {every: 0.1, probes_every: 0.01}
validation: {dx: [0.02, 0.01, 0.005], metric: hydrostatic-pressure}
