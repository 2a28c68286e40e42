# The tiny swept study of the ecosystem checks (cluster_scripts.sh, paraview_views.py): 2
# orientations, a 3-patch table of 50 grains, seconds of DEM. @SRC@ and @WORK@ are replaced.
time: {start: -0.15 h, stop: 0 h, sync: 60 s}
components:
  body: {type: body.shape, file: @SRC@/data/shapes/apophis_brozovic2018.obj}
  gravity: {type: gravity.point_mass}
  earth: {type: ephemeris.hyperbola, perigee_radius: 3 R_earth}
  spin: {type: spin.cvode, orientation: {earth_axis: x}}
  surface: {type: surface.acceleration}
  study:
    type: study.resurfacing
    patches: 3
    particles: 50
    box: 1.2 m
    tilt_time: 0.003 h
    settle_time: 0.003 h
    contact_law: constant_stiffness
    expected_speed: 0.001 m/s
    record_interval: 120 s
    cache_dir: @WORK@/beds
outputs: [study]
sweep:
  cases:
    x: {components.spin.orientation: {earth_axis: x}}
    y: {components.spin.orientation: {earth_axis: y}}
