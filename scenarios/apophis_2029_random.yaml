# Apophis 2029, 30 random encounter orientations (uniform on SO(3) at perigee, seed 2029),
# the statistics sample of the seed paper (Kim et al. 2023: 30 orientations).
# Each case k = 0..29 is the attitude random_attitude(seed, k) at perigee (t = 0), met by
# shooting; case k depends on (seed, k) only, so it is reproducible on its own (delete the sweep
# block and --set components.spin.orientation.random_index=k).
# The sweep below runs the graph once per index, into DIR/case_<k>/, and tables every case's
# summary values (spin period change, slope statistics, ...) in DIR/cases.csv; finished cases
# are skipped on a rerun (--fresh recomputes).
sweep:
  key: components.spin.orientation.random_index
  range: {from: 0, count: 30}
  name: case

scenario:
  name: apophis_2029_random
  description: Dynamics stage of the 2029 flyby, 30 random orientations at perigee (one per case).

time:
  epoch: 2029-04-13T21:46:12.746 TDB   # t = 0 at perigee
  start: -3 h
  stop: 3 h
  sync: 60 s

components:
  body:
    type: body.shape
    file: ../data/shapes/apophis_brozovic2018.obj   # Brozovic et al. 2018 radar model, 3996 facets, km
    unit: 1 km
    # Uniform bulk density 2000 kg/m^3 (2 g/cm^3). docs/design.md gives none for the body (its 2.2 g/cm^3 is
    # the DEM bed's); slopes scale with it through the gravity/rotation/tide balance.
    density: 2000 kg/m^3

  gravity:
    type: gravity.polyhedron        # Werner & Scheeres (1997), exact at the centroids

  earth:
    type: ephemeris.hyperbola       # JPL close-approach data (defaults): q = 38011.5 km, v_inf = 5.8414 km/s
    perigee_epoch: 2029-04-13T21:46:12.746 TDB

  spin:
    type: spin.cvode
    rtol: 1e-10
    spin:
      mode: principal               # pre-encounter spin about body z
      period: 30.6 h
    orientation:
      random_index: 0               # case k: uniform SO(3) attitude at perigee, met by shooting
      random_seed: 2029

  surface:
    type: surface.acceleration
    tide: exact

  tape:
    type: output.tape               # DIR/tape.bin + tape.json

  vtk:
    type: output.vtk_surface        # DIR/surface.vtp, DIR/slopes.pvd
    series: true

  facets:
    type: output.facets_csv         # DIR/facets.csv

  spin_csv:
    type: output.csv
    file: spin.csv
    channels: [body.attitude, body.omega, body.spin_period]
    units: [1, 1, 1, 1, 1, 1, 1, h]   # SI but the period: columns ...,wz_radps,period_h

  figures:
    type: output.figures            # DIR/max_slope_change_map.png, DIR/slope_history.png
    views: [+x, -x]

outputs: [tape, vtk, facets, spin_csv, figures]
