# Still water in a 3D tank: p = rho g (H - z) and no motion. The tank is frontiers[0]:
# --set frontiers.0.kind=particles swaps the semi-analytic walls for particle walls.
name: hydrostatic-3d
dimensions: 3
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 17.0, artificial_viscosity: 0.1, density_diffusion: 0.1}
resolution: {dx: 0.02, h_over_dx: 1.3}
time: {end: 2.0, cfl: 0.1}
frontiers:
  - {name: tank, mesh: ../../assets/tank-0.3x0.3x0.4.obj, side: inside, kind: semi-analytic}
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.3, 0.3, 0.3]}
probes:
  - {name: bottom, quantity: pressure, at: [0.15, 0.15, 0.0]}
  - {name: level, quantity: free-surface, at: [0.15, 0.15]}
output: {every: 0.1, probes_every: 0.01}
validation: {dx: [0.03, 0.02, 0.015], metric: hydrostatic-pressure}
