# Four real DEM patches, to check the cost estimate of `tidesurf validate` (issue 14: within a
# factor of 2 of the measured cost; docs/performance.md "Cost estimate against four patches").
# One orientation (x), the quick study's window (-1.5 h .. +0.5 h), a table of 4 patches run one
# at a time (unit_threads 1) on a 4 m bed of 1785 grains (the seed's 7141 per 64 m^2) with the
# seed's contact (contact_law seed_table) and tilt and settle shortened to 0.1 h each. Its own
# bed cache in the run folder, so the bed build is measured too.
#   build/release/tidesurf validate bench/study_cost/four_patches.yaml
#   OMP_NUM_THREADS=1 nice -n 10 /usr/bin/time -v build/release/tidesurf run bench/study_cost/four_patches.yaml --out DIR
scenario:
  name: study_cost_four_patches
  description: Four seed_table patches of 1785 grains, one at a time, to measure against the cost estimate.

time:
  epoch: 2029-04-13T21:46:12.746 TDB
  start: -1.5 h
  stop: 0.5 h
  sync: 60 s

components:
  body:
    type: body.shape
    file: ../../data/shapes/apophis_brozovic2018.obj
    unit: 1 km
    density: 2000 kg/m^3
  gravity:
    type: gravity.polyhedron
  earth:
    type: ephemeris.hyperbola
  spin:
    type: spin.cvode
    rtol: 1e-10
    spin: {mode: principal, period: 30.6 h}
    orientation: {earth_axis: x}
  surface:
    type: surface.acceleration
  study:
    type: study.resurfacing
    patches: 4
    unit_threads: 1
    particles: 1785
    box: 4 m
    contact_law: seed_table
    sleep_speed: 0 m/s      # the full computation, as the estimate assumes (the active set is on by default since 12-21)
    tilt_time: 0.1 h
    settle_time: 0.1 h
    record_interval: 300 s

outputs: [study]
