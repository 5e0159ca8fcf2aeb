# The Martin & Moyce (1952) column collapse (H = 2a, a = 2.25 in) as a 3D flow: a column
# a x 2a x 2a between free-slip side walls, front Z = x/a against T = t sqrt(2g/a).
name: dam-break-3d
dimensions: 3
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 15.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.0028575, h_over_dx: 1.3}   # a / 20
time: {end: 0.2, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0, 0], max: [0.4572, 0.1143, 0.1715]}}
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.05715, 0.1143, 0.1143]}
probes:
  - {name: front, quantity: front}
  - {name: column, quantity: free-surface, at: [0.003, 0.057]}
output: {every: 0.01, probes_every: 0.001}
validation:
  dx: [0.0057150, 0.0038100, 0.0028575]            # a/10, a/15, a/20
  reference: reference/martin_moyce_1952_a_2.25in.txt
  metric: front-position
  length_scale: 0.05715
  window: [0.8, 3.5]
