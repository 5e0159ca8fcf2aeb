# From tests/scene_test.cpp (kFull3D), its paths made to resolve from cases/dam-break-2d/.
name: tank-3d
dimensions: 3
gravity: [0, 0, -9.806]
fluid: {density: 1000, bulk_modulus: 6.0e4, artificial_viscosity: 0.02, density_diffusion: 0,
        kernel: wendland-c2, pressure_gradient_kernel: same}
resolution: {dx: 0.0125, h_over_dx: 1.5}
time: {start: 2.0, end: 6.5, cfl: 0.2}
domain: {min: [-1, -1, -1], max: [4, 2, 2]}
frontiers:
  - {name: channel, mesh: ../../tests/data/open-box.obj, kind: semi-analytic}
  - name: post
    box: {min: [1, 0, 0], max: [1.2, 0.2, 0.5]}
    kind: particles
    side: outside
    open_top: true
    orientation: {axis: [0, 0, 1], angle: 90}
    position: [1.1, 0.1, 0.25]
    scale: 2
  - mesh: ../../tests/data/open-box.obj
    orientation: {quaternion: [0, 0, 0, 2]}
fluid_blocks:
  - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.35]}
    velocity: [0.1, 0, 0]
  - mesh: ../../tests/data/open-box.obj
probes:
  - {name: H1, quantity: free-surface, at: [2.495, 0.135]}
  - {name: P1, quantity: pressure, at: [0, 0.25, 0.01]}
  - {name: F, quantity: front, direction: [2, 0, 0]}
output: {every: 0.1, probes_every: 0.01, checkpoint_every: 0, fields: false}
watchdog: {min_density_ratio: 0.8, max_density_ratio: 1.2, min_dt_ratio: 0.01}
validation: {dx: [0.025, 0.0125], reference: reference/koshizuka_oka_1996.txt, metric: front-position,
             window: [1, 3], length_scale: 0.057}
