name: stress-heavy-body
# A square of density 8000 (steel) released at the surface of 0.15 m of water: it sinks fast and
# lands on the floor (2D). The impact model must stop it on the floor with no fluid squeezed
# through, and the water must not be thrown about by a body eight times heavier than itself.
dimensions: 2
gravity: [0, 0, -9.81]
# c = 40 m/s: the water squeezed from under the landing body meets it at about 6 m/s, and with
# c = 20 its water hammer rho c U took the density to the watchdog's 1.5 rho (README.md).
fluid: {density: 1000, sound_speed: 40.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.6, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.3, 0.3]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.3, 0.15]}
bodies:
  - {name: square, mesh: ../../../assets/square-0.04-prism.obj, density: 8000, position: [0.15, 0.13]}
impact: {model: boundary-force}
output: {every: 0.05, bodies_every: 0.002}
