name: impact-body-body
# The paper's dry body-body test: two equal 0.05 m cubes of 0.0625 kg meet head-on at 1 m/s each,
# no fluid, no gravity, no frontier. Elastic: they exchange their velocities (README.md).
# scene-offset.yaml is the same with the second cube half a side higher, so that they spin.
dimensions: 3
gravity: [0, 0, 0]
# No fluid: the sound speed only sets the time step (the paper's impact tests: K = 1e5 Pa).
fluid: {density: 1000, sound_speed: 10.0, artificial_viscosity: 0.05}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.05, cfl: 0.1}
domain: {min: [-0.3, -0.2, -0.2], max: [0.3, 0.2, 0.2]}
bodies:
  - {name: left, mesh: ../../assets/cube-0.05.obj, mass: 0.0625, position: [-0.04, 0, 0], velocity: [1, 0, 0]}
  - {name: right, mesh: ../../assets/cube-0.05.obj, mass: 0.0625, position: [0.04, 0, 0], velocity: [-1, 0, 0]}
impact: {model: boundary-force, restitution: 1.0, friction: 0.0}
output: {every: 0.01, bodies_every: 0.0002}
