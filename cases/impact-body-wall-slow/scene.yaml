name: impact-body-wall-slow
# The paper's dry impact test: a 0.05 m cube of 0.0625 kg set moving at 0.1 m/s towards a floor (the paper: whole bodies impinging at low velocity), no fluid,
# no gravity. Elastic and frictionless: it must come back at 0.1 m/s (README.md).
dimensions: 3
gravity: [0, 0, 0]
# No fluid: the sound speed only sets the time step (the paper's impact tests: K = 1e5 Pa).
fluid: {density: 1000, sound_speed: 10.0, artificial_viscosity: 0.05}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.3, cfl: 0.1}
frontiers:
  - {name: box, box: {min: [-0.1, -0.1, 0], max: [0.1, 0.1, 0.2]}}
bodies:
  - {name: cube, mesh: ../../assets/cube-0.05.obj, mass: 0.0625, position: [0, 0, 0.04], velocity: [0, 0, -0.1]}
impact: {model: boundary-force, restitution: 1.0, friction: 0.0}
output: {every: 0.01, bodies_every: 0.001}
