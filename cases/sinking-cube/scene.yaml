# Wu et al. (2014): a 20 mm cube of density 2120 kg/m3 released from rest half submerged in a
# 150 x 140 mm tank holding 131 mm of water; its centre's height z(t) against the experiment
# until it nears the floor.
name: sinking-cube
dimensions: 3
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 16.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.004, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.4, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0, 0], max: [0.15, 0.14, 0.16]}}
# The water: 33 whole rows at dx = 4 mm (132 mm). The lattice's 37 columns stop 2 mm short of
# x = 0.15 (set-up says so), and the water spreads there to 130.2 mm, the experiment's 131 within
# a quarter spacing; a block 131 mm high would hold 32 rows, 128 mm after spreading 126.3.
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.15, 0.14, 0.132]}
bodies:
  - {name: cube, mesh: ../../assets/cube-0.02.obj, density: 2120, position: [0.075, 0.07, 0.131]}
# The cube reaches the floor just after the data ends (0.40 s); Bullet's contacts hold it there
# (the paper's elastic model bounces it: `flotsam compare-impact`, README.md).
impact: {model: bullet, restitution: 0.0, friction: 0.5}
output: {every: 0.02, probes_every: 0.005, bodies_every: 0.002}
validation:
  dx: [0.005, 0.004, 0.003]
  metric: body-series
  body: cube
  column: z
  reference: reference/wu_2014_falling_solid_y_position_exp_data.csv
