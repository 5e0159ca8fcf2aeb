name: stress-thin-plate
# A plate 0.006 m thick (less than 2h = 0.013 m) and 0.12 m long, density 500, dropped flat on
# still water from 0.01 m above it (2D). The body particles cannot fill 2h under its surface: a
# fluid particle under the plate sees the particles of its upper face too.
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 1.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.4, 0.3]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.4, 0.15]}
bodies:
  - {name: plate, mesh: ../../../assets/plate-0.12x0.006-prism.obj, density: 500, position: [0.2, 0.163]}
impact: {model: boundary-force}
output: {every: 0.05, bodies_every: 0.005}
