name: stress-resting-stack
# Two squares of density 2000 stacked on the floor under 0.15 m of water, left for 2 s (2D):
# resting contacts, body on body and body on floor, that must neither drift, sink into each other
# nor jitter apart.
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 2.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.3, 0.25]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.3, 0.15]}
bodies:
  # 1 mm gaps: a body may not start touching another or the floor.
  - {name: lower, mesh: ../../../assets/square-0.04-prism.obj, density: 2000, position: [0.15, 0.021]}
  - {name: upper, mesh: ../../../assets/square-0.04-prism.obj, density: 2000, position: [0.15, 0.062]}
impact: {model: bullet, restitution: 0.0, friction: 0.5}   # resting contacts: README.md
output: {every: 0.1, bodies_every: 0.01}
