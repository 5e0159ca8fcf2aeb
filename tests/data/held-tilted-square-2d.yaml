# A 0.05 m square held still, 15 deg from the fluid lattice, its top 0.019 m under the surface
# of a 0.2 m wide, 0.1 m deep pool (2D), after the water has settled round it. Archimedes: rho g
# A = 24.53 N/m up, and no moment. It reproduces the README's "A held body at an angle to the
# fluid lattice", and BodyCases.SquareHeldAtAnAngleToTheLatticeFeelsArchimedesBuoyancy asserts it
# (the half-spacing removal of METHOD.md gave 14% too much).
# Vary the angle with --set bodies.0.orientation.angle=..., the depth with bodies.0.position.
name: held-tilted-square-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 15.0, artificial_viscosity: 1.0, density_diffusion: 0.1,
        body_mirror_fill: true}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.5, cfl: 0.1, settle: 0.5}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.2, 0.2]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.2, 0.1]}
bodies:
  - name: square
    mesh: square-0.05-prism.obj
    position: [0.1, 0.05]
    orientation: {axis: [0, 1, 0], angle: 15}
    motion: kinematic
    script:   # held still: rows t, vx, vy, vz, wx, wy, wz
      velocity_table: [[0.0, 0, 0, 0, 0, 0, 0], [10.0, 0, 0, 0, 0, 0, 0]]
output: {every: 0.5, bodies_every: 0.005, fields: false}
