# Wu et al. (2014) via Qiu et al. (2017), in 2D: a 49 x 24 mm block of density 800.52 kg/m3
# released from the floor of a 150 mm wide tank with 52 mm of water; it rises and floats. Its
# centre's height z(t) against the experiment.
name: rising-block
dimensions: 2
gravity: [0, 0, -9.81]
# body_shifting: the water must fill the gap that opens under the block as it lifts off the
# floor; without it the rows under it stretch, their pressure falls, and it never rises.
# body-velocity: with the default mirrored flow the film left on its top face as it comes out of
# the water is thrown off, and it floats 9-15 mm too high (README).
fluid: {density: 1000, sound_speed: 10.0, artificial_viscosity: 0.05, density_diffusion: 0.1,
        body_shifting: true, body_continuity: body-velocity}
resolution: {dx: 0.001, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 1.5, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.15, 0.14]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.15, 0.052]}
bodies:
  # 2 mm above the floor, so that at least one row of water lies under it at every validation
  # resolution (with none, the fluid could only push it down): its centre starts at 14 mm.
  - {name: block, mesh: ../../assets/block-0.049x0.024-prism.obj, density: 800.52, position: [0.075, 0.014]}
output: {every: 0.02, probes_every: 0.005, bodies_every: 0.005}
validation:
  dx: [0.002, 0.0014, 0.001]
  metric: body-series
  body: block
  column: z
  reference: reference/qiu_2017_floating_solid_in_water_vertical_displacement_experimental.csv
