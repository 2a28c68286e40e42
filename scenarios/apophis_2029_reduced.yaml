# Apophis 2029, the whole two-stage pipeline computed live, reduced to finish in under 30 minutes
# on a 2-core machine: dynamics for the three representative orientations, then one response
# table of small DEM patches drawn from the facets of all three, mapped onto each orientation.
# A pipeline check: its patches are too small for the percentages to mean much (the README
# default, apophis_2029_quick.yaml, maps the table computed with the default patch instead).
# Until 12-21 this was apophis_2029_quick.yaml; docs/performance.md's "quick study" rows are it.
#   scripts/tidesurf run scenarios/apophis_2029_reduced.yaml
# Writes out/apophis_2029_reduced/response/ (patches.csv, bins.csv, response.json, units/...),
# <x|y|z>/ (surface.vtp with expected_resurfacing_pct and expected_resurfacing_se_pct,
# summary.json with 95 % intervals, resurfacing_map.png) and, across the three,
# orientations.csv/png, surface.vtp (probability of >= 3 % per facet) and
# resurfacing_probability.png. Reductions against the full study (apophis_2029_study.yaml),
# all stated:
#   - window -1.5 h .. +0.5 h around perigee (the seed finds motion mostly in the last half hour
#     before perigee), 60 s sync;
#   - one table of 48 patches instead of 655: one in each of the 44 bins the three orientations
#     occupy, and a second in the 4 largest (24 patches left most bins empty, the steep ones
#     included: docs/performance.md "The quick study"); 150 spheres in a 1.5 m box instead of
#     7141 in 8 m;
#   - tilt and settle 0.05 h each instead of 4 h and 2 h. The contact is the default patch's, the
#     seed's own (seed_table, dt 7.2 ms; until 12-20 the quick had the overlap rule at 0.002 m/s,
#     dt ~4 ms). The reductions' effects: docs/accuracy-vs-speed.md.
scenario:
  name: apophis_2029_reduced
  description: Reduced tidal resurfacing study of Apophis (3 orientations, one table of 48 small patches).

time:
  epoch: 2029-04-13T21:46:12.746 TDB   # t = 0 at perigee
  start: -1.5 h
  stop: 0.5 h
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
    patches: 48
    particles: 150
    box: 1.5 m
    tilt_time: 0.05 h
    settle_time: 0.05 h
    record_interval: 300 s
    cache_dir: ../out/bed_cache         # beds shared by every patch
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
