# A 0.05 m cube of density 500 (0.0625 kg) dropped, tilted 10 deg about x, onto still water 0.1 m
# deep in a 0.2 x 0.2 m tank. Floating face-up is unstable for a cube of relative density between
# 0.21 and 0.79 (metacentric height < 0), so it must roll away from face-up and settle half
# submerged, its centre on the waterline.
name: floating-cube
dimensions: 3
gravity: [0, 0, -9.81]
# alpha = 1.0 as in SPHERA's floating-cube runs (METHOD_NOTES 4.3): with 0.1 the tank's sloshing
# (period 0.53 s) trades its energy back and forth with the cube's rocking for longer than the run.
# body_mirror_fill: no ghosts in the air above the waterline (README.md).
fluid: {density: 1000, sound_speed: 15.0, artificial_viscosity: 1.0, density_diffusion: 0.1,
        body_mirror_fill: true}
resolution: {dx: 0.01, h_over_dx: 1.3, body_dx_ratio: 2}   # 0.005 stops at t = 0.37 s (README)
time: {end: 3.0, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}}
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.2, 0.2, 0.1]}
bodies:
  # Released with its lowest edge 1 mm above the water (0.025 (cos 10 + sin 10) = 0.0290).
  - name: cube
    mesh: ../../assets/cube-0.05.obj
    mass: 0.0625
    position: [0.1, 0.1, 0.130]
    orientation: {axis: [1, 0, 0], angle: 10}
probes:
  - {name: corner, quantity: free-surface, at: [0.02, 0.02]}
output: {every: 0.05, probes_every: 0.01, bodies_every: 0.005}
validation: {dx: [0.01, 0.0067, 0.005], metric: floating-equilibrium, body: cube, probe: corner}
