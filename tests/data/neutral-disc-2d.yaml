# A disc of radius 0.05 m with the density of water, released 0.2 m deep in still water (2D):
# it must stay where it is. The fluid first settles for 1 s round the disc held still
# (time.settle): without that, the water's set-up skin round the disc lifts it 0.13 m in 0.5 s.
name: neutral-disc-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.5, cfl: 0.1, settle: 1.0}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.6, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.6, 0.4]}
bodies:
  - {name: disc, mesh: disc-r0.05-prism.obj, density: 1000, position: [0.3, 0.2]}
output: {every: 0.5, bodies_every: 0.01, fields: false}
