# 2D: the rising block's 49 x 24 mm section, density 800.52, released at its floating draft
# (19.2 mm) on still water 0.1 m deep. Face-up is stable for it (GM = b^2/12d - (H - d)/2 = 8 mm),
# so it must stay face-up. Its faces are not at half a spacing from the water's lattice (the
# gaps are 1.25 dx at the sides, 0.9 dx under it): the water first settles round it, held.
name: floating-block-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 10.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.002, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 1.0, cfl: 0.1, settle: 0.2}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.3, 0.16]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.3, 0.1]}
bodies:
  - {name: block, mesh: ../../assets/block-0.049x0.024-prism.obj, density: 800.52, position: [0.15, 0.0928]}
output: {every: 1.0, bodies_every: 0.01, fields: false}
