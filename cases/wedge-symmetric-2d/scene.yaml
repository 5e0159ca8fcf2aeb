# Yettou et al. (2006): a 25 deg deadrise wedge, 1.2 m breadth, 94 kg per metre, in free fall,
# hits still water at 5.05 m/s; the run starts at first contact (keel on the surface) and the
# wedge may only move vertically, as in the experiment's guided drop. Its downward speed
# against the experiment over 40 ms.
name: wedge-symmetric-2d
dimensions: 2
gravity: [0, 0, -9.81]
fluid: {density: 1000, sound_speed: 60.0, artificial_viscosity: 0.05, density_diffusion: 0.1,
        body_mirror_fill: true}   # no ghosts in the air the keel crosses: README.md
resolution: {dx: 0.005, h_over_dx: 1.3, body_dx_ratio: 2}
time: {end: 0.04, cfl: 0.1}
frontiers:
  - {name: tank, box: {min: [0, 0], max: [2.5, 1.6]}}
fluid_blocks:
  - box: {min: [0, 0], max: [2.5, 1.1]}
bodies:
  # The keel is 0.186523 m below the centroid (assets/wedge-25deg-1.2m-prism.obj).
  - name: wedge
    mesh: ../../assets/wedge-25deg-1.2m-prism.obj
    mass: 94
    position: [1.25, 1.286523]
    velocity: [0, 0, -5.05]
    free: [z]
output: {every: 0.005, probes_every: 0.0005, bodies_every: 0.0002}
validation:
  dx: [0.01, 0.0071, 0.005]
  metric: body-series
  body: wedge
  column: vz
  reference: reference/sun_2015_2d_water_wedge_entry_experimental_Yettou_2016_velocity_data.csv
  time_scale: 0.001     # the reference's time is in ms
  value_scale: -1       # and its speed is downward
  wedge: {deadrise: 25, half_breadth: 0.6}   # the plot draws Wagner's momentum theory too
