# A 0.05 m square moved at 0.1 m/s (after a 0.05 s ramp), its centre 0.2 m deep in still water
# (2D): the water must keep holding it up with Archimedes' rho g A = 24.5 N/m and resist its motion.
name: translating-square-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1,
        body_continuity: body-velocity}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.6, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.6, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.6, 0.4]}
bodies:
  - name: square
    mesh: square-0.05-prism.obj
    position: [0.25, 0.2]
    motion: kinematic
    script: {velocity_table: [[0, 0, 0, 0, 0, 0, 0], [0.05, 0.1, 0, 0, 0, 0, 0], [5, 0.1, 0, 0, 0, 0, 0]]}
output: {every: 0.6, bodies_every: 0.01, fields: false}
