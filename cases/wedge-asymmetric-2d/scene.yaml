# The paper's Sec. III.A case: a 20 deg deadrise wedge (base 0.61 m, height 0.111 m, 120.08 kg
# per metre, I = 4.4877 kg m), heeled 5 deg, hits still water at 3.459 m/s; the run starts at
# first contact (keel on the surface) and the wedge is free in its plane. The paper's numerics:
# dx = 0.002 m, dx/dx_s = 2, h/dx = 1.3, CFL 0.1, K = 3.5e5 Pa.
name: wedge-asymmetric-2d
dimensions: 2
gravity: [0, 0, -9.81]
# Eq. (12) in Adami's form (README.md): with the mirrored flow the jet root over-compresses,
# past 1.8 rho at 2.5 ms.
fluid: {density: 1000, bulk_modulus: 3.5e5, artificial_viscosity: 0.05, density_diffusion: 0.1,
        body_continuity: body-velocity}
# The paper's soft K must hold the jet root's own pressure, about (rho/2) (pi V / (2 tan 15 deg))^2
# = 206 kPa on the face turned down (ANALYTICAL.md section 5): 1.59 rho with p = K (rho/rho0 - 1),
# past the default 1.5. Measured: 1.46 / 1.59 / 1.52 rho at dx = 0.004 / 0.0028 / 0.002 m.
watchdog: {max_density_ratio: 1.8}
resolution: {dx: 0.002, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.03, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [1.5, 0.9]}}
fluid_blocks:
  - box: {min: [0, 0], max: [1.5, 0.6]}
bodies:
  # Keel 0.074007 m below the centroid; heeled 5 deg it is at (-0.00645, -0.07372) from it.
  - name: wedge
    mesh: ../../assets/wedge-20deg-0.61m-prism.obj
    mass: 120.08
    inertia: 4.4877
    position: [0.75645, 0.67372]
    orientation: {axis: [0, 1, 0], angle: 5}
    velocity: [0, 0, -3.459]
output: {every: 0.005, probes_every: 0.0005, bodies_every: 0.0001}
validation:
  dx: [0.004, 0.0028, 0.002]
  metric: body-peak-loads
  body: wedge
  wedge: {deadrise: 20, heel: 5, half_breadth: 0.305}   # the momentum theory drawn beside a_z

