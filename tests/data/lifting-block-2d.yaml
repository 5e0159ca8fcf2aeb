# 2D: the rising block (a 49 x 24 mm block of density 800.52, 2 mm above the floor of a 150 mm
# tank with 52 mm of water, dx = 2 mm: one row of water under it) with fluid.body_shifting. Its
# net buoyancy is 2.3 N/m; to rise it must draw water into the gap that opens under it.
name: lifting-block-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 10.0, artificial_viscosity: 0.05, density_diffusion: 0.1,
        body_shifting: true}
resolution: {dx: 0.002, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.5, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.15, 0.14]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.15, 0.052]}
bodies:
  - {name: block, mesh: ../../assets/block-0.049x0.024-prism.obj, density: 800.52, position: [0.075, 0.014]}
output: {every: 0.5, bodies_every: 0.01, fields: false}
