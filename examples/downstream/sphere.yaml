# The downstream example's scenario: a 1 km icosahedron whose self-gravity is the
# gravity.uniform_sphere component of this folder (not a tidesurf component), with uniform spin.
# Run:   build/downstream/tidesurf-sphere run examples/downstream/sphere.yaml --out out/sphere
# Writes facets.csv (slope, gravity and potential per facet) and manifest.json.
scenario:
  name: downstream_sphere
  description: Static slopes of an icosahedron under a homogeneous-sphere field.

time:
  start: 0 s
  stop: 0 s        # a static scene: one sample at t = 0
  sync: 60 s

components:
  shape:
    type: body.shape
    file: icosahedron.obj
    unit: 1 km
    density: 2000 kg/m^3
  gravity:
    type: gravity.uniform_sphere   # registered by examples/downstream/uniform_sphere_gravity.cpp
    cache: false
  spin:
    type: spin.uniform
    period: 30.6 h
  surface:
    type: surface.acceleration
  table:
    type: output.facets_csv
