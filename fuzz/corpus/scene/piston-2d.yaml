# A kinematic piston filling the width of a 0.2 m wide tank (2D) lifts a water column 0.3 m deep
# with a constant acceleration of 2 m/s2 from rest: the water must move with it, and the force on
# it is rho (g + a) H W = 708.6 N per metre, about which the weakly compressible column rings with
# the period 4 H / c = 0.06 s.
name: piston-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.15, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.2, 0.8]}}
fluid_blocks:
  - box: {min: [0, 0.05], max: [0.2, 0.35]}
bodies:
  - name: piston
    mesh: ../../tests/data/piston-0.2x0.05-prism.obj
    position: [0.1, 0.025]
    motion: kinematic
    script: {velocity_table: [[0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 2, 0, 0, 0]]}
output: {every: 0.05, bodies_every: 0.002, fields: false}
