# Apophis 2029, the README default: the response table computed on this machine with the
# default patch (data/response/apophis_2029_table/, made by scenarios/apophis_2029_table.yaml
# from the 3 representative and 30 random orientations) mapped onto the three representative
# orientations, and two of its patches rerun live beside it.
#   scripts/tidesurf run scenarios/apophis_2029_quick.yaml
# Computed live (~15-25 min on 2 cores):
#   - the dynamics stage for Earth on the body's x, y and z axis at perigee, over the table's
#     window (-3 h .. +3 h, 60 s sync): the same drive tapes as the table's, so that a patch
#     rerun here has the table's own inputs;
#   - `spot_checks: 2`: two of the table's patches, from its most active bins among the x, y
#     and z facets, each a full default patch (4 x 4 m, 1785 grains, the seed's contact, 4 h
#     tilt + 2 h settle + 6 h encounter, the active set; ~11 min of one core each, the two at
#     once), printed beside the table's result for the same patch and its bin.
# Taken from the committed table: every facet's expected resurfacing (the bin of its initial
# slope and slope variation), hence the global fraction and its 95 % interval per orientation.
# The DEM keys below are the table's; the table's digest is checked, so a change here is refused
# with the differing key named. The committed table is whole (120 patches, 2026-12-21); a table
# still being computed is shown as an interim view (its finished pilot patches), every line says so.
# Recompute the table: scenarios/apophis_2029_table.yaml (its header gives the command and cost).
scenario:
  name: apophis_2029_quick
  description: Apophis 2029 resurfacing from the committed response table, mapped onto x, y and z, with two patches rerun live.

time:
  epoch: 2029-04-13T21:46:12.746 TDB   # t = 0 at perigee
  start: -3 h
  stop: 3 h
  sync: 60 s

components:
  body:
    type: body.shape
    file: ../data/shapes/apophis_brozovic2018.obj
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
    orientation: {earth_axis: x}        # replaced per case by the sweep below
  surface:
    type: surface.acceleration
  study:
    type: study.resurfacing
    response_table: ../data/response/apophis_2029_table
    spot_checks: 2
    # The table's DEM parameters (scenarios/apophis_2029_table.yaml).
    particles: 1785
    box: 4 m
    bed_seeds: 5
    contact_law: seed_table
    preparation: poured
    cache_dir: ../out/bed_cache
  map:
    type: output.vtk_surface
  facets:
    type: output.facets_csv

outputs: [study, map, facets]

sweep:
  cases:
    x: {components.spin.orientation: {earth_axis: x}}
    y: {components.spin.orientation: {earth_axis: y}}
    z: {components.spin.orientation: {earth_axis: z}}
