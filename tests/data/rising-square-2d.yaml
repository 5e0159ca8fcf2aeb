# A 0.05 m square of density 500 released from rest in the middle of a 0.6 x 0.4 m pool (2D):
# its first acceleration is (rho - rho_b) g V / (m + m_a), with the potential-flow added mass of
# a square m_a = 4.754 rho (s/2)^2 (Newman 1977, Marine Hydrodynamics, table 4.2).
name: rising-square-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.01, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [0.6, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.6, 0.4]}
bodies:
  - {name: square, mesh: square-0.05-prism.obj, density: 500, position: [0.3, 0.2]}
output: {every: 0.01, bodies_every: 0.0005, fields: false}
