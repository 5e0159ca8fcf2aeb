# The symmetric wedge of wedge-symmetric-2d (25 deg, 1.2 m, 94 kg/m) entering still water at
# 15 m/s, three times the experiment: slamming pressures ~ rho c V and a flow at a quarter of the
# sound speed (c = 60 m/s), beyond what weakly compressible SPH is built for (V << c).
name: stress-fast-wedge
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 60.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.01, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.02, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [2.5, 1.6]}}
fluid_blocks:
  - box: {min: [0, 0], max: [2.5, 1.1]}
bodies:
  # The keel is 0.186523 m below the centroid (assets/wedge-25deg-1.2m-prism.obj).
  - name: wedge
    mesh: ../../../assets/wedge-25deg-1.2m-prism.obj
    mass: 94
    position: [1.25, 1.286523]
    velocity: [0, 0, -15]
    free: [z]
output: {every: 0.005, probes_every: 0.0005, bodies_every: 0.0002}
