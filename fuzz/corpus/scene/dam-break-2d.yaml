# Martin & Moyce (1952) column collapse, H = 2a with a = 2.25 in (0.05715 m), in 2D: the surge
# front Z = x/a against T = t sqrt(2g/a). The tank (8a long) is long enough that the front is
# still on the floor at T = 3.5 (t = 0.189 s); frames every 5 ms give 38 before T = 3.5.
name: dam-break-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 15.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.00142875, h_over_dx: 1.3}   # a / 40
time: {end: 0.2, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.4572, 0.1715]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.05715, 0.1143]}
probes:
  - {name: front, quantity: front}
  - {name: column, quantity: free-surface, at: [0.001]}
output: {every: 0.005, probes_every: 0.001}
validation:
  dx: [0.0028575, 0.00142875, 0.000714375]         # a/20, a/40, a/80
  reference: reference/martin_moyce_1952_a_2.25in.txt
  metric: front-position
  length_scale: 0.05715
  window: [0.8, 3.5]
