# A kinematic disc of radius 0.05 m spinning at 2 rad/s in still water (2D): with free slip the
# water need not move at all, and no torque acts.
name: spinning-disc-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.15, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.6, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.6, 0.4]}
bodies:
  - name: disc
    mesh: ../../tests/data/disc-r0.05-prism.obj
    position: [0.3, 0.2]
    motion: kinematic
    script: {velocity_table: [[0, 0, 0, 0, 0, 2.0, 0]]}
output: {every: 0.1, bodies_every: 0.005}
