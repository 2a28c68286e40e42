# Apophis 2029, encounter orientation "x": Earth on the body's +x axis (the long axis, smallest
# moment) at perigee, body +z along the orbit's angular momentum (issue 4 convention).
# Run:   scripts/tidesurf run scenarios/apophis_2029_x.yaml
# Writes to out/apophis_2029_x/: tape.bin + tape.json (per-facet patch-frame acceleration for the
# DEM patches), surface.vtp + slopes.pvd (ParaView), facets.csv, spin.csv, the PNG figures, and
# manifest.json. t_s = seconds from perigee. Results: docs/results-apophis.md.
scenario:
  name: apophis_2029_x
  description: Dynamics stage of the 2029 flyby, Earth on body +x at perigee.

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
      earth_axis: x                 # target at perigee, met by shooting (1e-10 rad)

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
