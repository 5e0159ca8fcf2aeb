name: stress-body-on-wall
# A dam break (0.2 x 0.2 m of water) runs into a square of density 1500 standing 1 mm from the
# far wall and from the floor, and presses it into that corner for the rest of the run (2D): a
# body squeezed between the flow and a frontier.
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 1.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.6, 0.3]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.2, 0.2]}
bodies:
  - {name: square, mesh: ../../../assets/square-0.04-prism.obj, density: 1500, position: [0.579, 0.021]}
impact: {model: bullet, restitution: 0.0, friction: 0.5}   # resting contacts: README.md
output: {every: 0.05, bodies_every: 0.005}
