# Water held behind a kinematic gate that lifts at 0.11 m/s (the paper's gate script) after a
# pause of 0.2 s. The gate follows its script exactly; no water passes it before it moves.
name: gate-still-water
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 20.0, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.6, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [1.0, 0.5]}}
fluid_blocks:
  - box: {min: [0, 0], max: [0.3, 0.3]}
bodies:
  # A gate 0.02 m thick and 0.4 m high standing on the floor just downstream of the water.
  - name: gate
    mesh: ../../assets/gate-0.02x0.4-prism.obj
    position: [0.31, 0.2]
    motion: kinematic
    script:   # rows t, vx, vy, vz, wx, wy, wz, linear in between
      velocity_table: [[0.0, 0, 0, 0, 0, 0, 0], [0.2, 0, 0, 0, 0, 0, 0],
                       [0.2, 0, 0, 0.11, 0, 0, 0], [1.0, 0, 0, 0.11, 0, 0, 0]]
probes:
  - {name: front, quantity: front}
output: {every: 0.02, probes_every: 0.005, bodies_every: 0.005}
