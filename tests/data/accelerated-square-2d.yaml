# A 0.05 m square 0.2 m under the surface of a 1.2 m wide pool (2D), moved sideways from rest
# at a constant 2.875 m/s2 (a kinematic body). In potential flow the water pushes back with
# m_a a, m_a = 4.754 rho (s/2)^2 (Newman 1977, Marine Hydrodynamics, table 4.2), whatever the
# hydrostatic pressure. The water is settled round the held square first, so that the set-up's
# gaps do not ring; c = 40 m/s and no artificial viscosity, so that neither an acoustic start
# nor a viscous drag blurs it. The side walls' echo of the start comes back after 28 ms.
name: accelerated-square-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 40.0, artificial_viscosity: 0.0, density_diffusion: 0.1,
        body_pressure_gradient: difference}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.015, cfl: 0.1, settle: 0.05}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [1.2, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [1.2, 0.4]}
bodies:
  - name: square
    mesh: square-0.05-prism.obj
    position: [0.6, 0.2]
    motion: kinematic
    script:   # rows t, vx, vy, vz, wx, wy, wz, linear in between
      velocity_table: [[0.0, 0, 0, 0, 0, 0, 0], [0.015, 0.043125, 0, 0, 0, 0, 0]]
output: {every: 0.015, bodies_every: 0.0005, fields: false}
