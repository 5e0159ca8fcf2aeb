# The paper's 3D dam break with a floating cube (Amicarelli et al. 2015, Sec. III.B; the UniBas
# experiment): 0.35 m of water behind a gate that lifts at 0.11 m/s from t = 2.00 s runs down a
# 3.5 m channel past two obstacles and carries a 0.054 m cube resting on the floor beside the first
# one. The clock is the experiment's: the run starts at 2.00 s, when the gate starts lifting.
# Everything comes from the meshes in assets/ (make_assets.py says how they were made).
name: dam-break-floating-cube
dimensions: 3
gravity: [0, 0, -9.81]
# The paper's input: K = 6e4 Pa (c = 7.75 m/s), alpha = 0.05.
fluid: {density: 1000, bulk_modulus: 6.0e4, artificial_viscosity: 0.05, density_diffusion: 0.1}
resolution: {dx: 0.0125, h_over_dx: 1.3, body_dx_ratio: 1.6666666667}   # dx/dx_s = 5/3
# To 7.0 s: the account's cube moves back at about 5.5 s. A return that starts at the end of the
# window (6.0 s) needs most of a second, at the return flow's 0.1-0.3 m/s, to carry the cube from
# beside obstacle 2 to 3 cm upstream of its face, where moves-back counts it. A run to 6.2 s cut
# such returns off.
time: {start: 2.0, end: 7.0, cfl: 0.1}
frontiers:
  - {name: channel, mesh: ../../assets/channel-3.5x0.5x0.5-open.obj, side: inside}
  - {name: obstacle-1, mesh: ../../assets/obstacle-0.15x0.15x0.75.obj, side: outside,
     position: [2.575, 0.135, 0.375]}                 # x 2.50-2.65, y 0.06-0.21
  - {name: obstacle-2, mesh: ../../assets/obstacle-0.15x0.15x0.75.obj, side: outside,
     position: [3.025, 0.365, 0.375]}                 # x 2.95-3.10, y 0.29-0.44
fluid_blocks:
  - {mesh: ../../assets/reservoir-0.5x0.5x0.35.obj}
bodies:
  - name: gate                                        # x 0.5002-0.5378, standing on the floor
    mesh: ../../assets/gate-0.0376x0.5x0.4.obj
    position: [0.519, 0.25, 0.2]
    motion: kinematic
    script:   # rows t, vx, vy, vz, wx, wy, wz: lifts 0.33 m from 2.00 s to 5.00 s
      velocity_table: [[2.0, 0, 0, 0.11, 0, 0, 0], [5.0, 0, 0, 0.11, 0, 0, 0],
                       [5.0, 0, 0, 0, 0, 0, 0], [10.0, 0, 0, 0, 0, 0, 0]]
  - {name: cube, mesh: ../../assets/cube-0.054.obj, mass: 0.073, position: [2.532, 0.309, 0.027]}
# The paper's model; `flotsam compare-impact` runs Bullet's contacts beside it.
impact: {model: boundary-force, restitution: 1.0, friction: 0.0}
probes:
  - {name: obstacle-1-upstream, quantity: free-surface, at: [2.495, 0.135]}
  - {name: obstacle-2-upstream, quantity: free-surface, at: [2.945, 0.365]}
  - {name: front, quantity: front}
output: {every: 0.1, probes_every: 0.01, bodies_every: 0.01}
# With the paper's K the front runs at up to 2 sqrt(g H) = 3.7 m/s, Mach 0.48: where it strikes an
# obstacle or the end wall the water-hammer density rho (1 + u/c) reaches 1.48 rho, above the
# default bound of 1.5 rho with the SPH noise on it (a run at dx = 0.0177 m met 1.51 at 3.95 s,
# behind obstacle 2). A blow-up still goes far beyond 1.7.
watchdog: {max_density_ratio: 1.7}
validation:
  dx: [0.025, 0.0176777, 0.0125]       # each sqrt(2) finer: 2.8 times the particles
  impact_models: [boundary-force, bullet]   # each resolution with each
  metric: body-events
  body: cube
  reference: reference/events.csv
  events:   # each looked for after the previous one
    - {name: starts-moving, when: moves, distance: 0.01}
    - {name: reaches-obstacle-2, when: reaches, frontier: obstacle-2, distance: 0.01}
    - {name: leaves-obstacle-2, when: moves, axis: y, distance: 0.03}
    - {name: passes-obstacle-2, when: crosses, axis: x, value: 2.95}
    # carried back upstream of obstacle 2 by the main flow: the start of the retreat that takes it
    # back past x = 2.95 (to 3 cm short of it), not a drift into the obstacle's lee that ends in
    # another advance
    - {name: moves-back, when: turns-back, axis: x, distance: 0.03, value: 2.95}
