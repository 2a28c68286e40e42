# The Apophis 2029 response table computed here (issue 16): the seed's design (one table from
# the pooled facets of the 3 representative and 30 random orientations, maps for all 33) with
# the default patch of docs/dem.md "The default patch": the seed's contact (contact_law:
# seed_table, Kim et al. 2023 Table 1), the seed's protocol (4 h tilt, 2 h settle, 6 h
# encounter) and, of the shortcuts, only those whose difference from the full computation lay
# within the bed-to-bed spread on near-failure beds (5 seeds; docs/accuracy-vs-speed.md):
#   - 4 x 4 m patches of 1785 grains instead of the seed's 8 x 8 m (7141): 4 m beds under the
#     8 m drive resurfaced 2.54 +- 3.46 % (5 beds) against 8 m beds' 2.79 +- 1.82 % (5 beds,
#     Welch t -0.1; 3.81 +- 1.65 on the 3 of the switch, t -0.7): within the spread by the rule
#     on all five seeds; the difference's 95 % interval (-4.5 to +4.0 %) is wide, which the
#     table's docs carry;
#   - the active set (dem.patch's default): -0.57 +- 1.46 % against the full runs (5 beds, paired);
#   - five beds (bed_seeds: 5, the validation's beds 1-5): one bed would put its own bias
#     (0.13-8.41 % across the five under one drive) into every bin.
# Not taken though within the spread: the shortened preparation (it lowers the mean).
# A budget of 120 patches (the pilot takes two per bin with facets, the rest goes where the
# spread is largest); raising `patches` later keeps every patch already computed (the draw is
# nested). `tidesurf validate` projects 16.6-38 core-hours, so the table runs across sessions:
# every finished patch's result.json and moved.csv go to
# data/response/apophis_2029/<orientation>/patch_<facet>/ (patch_store, committed), and a
# rerun, in any session, computes only what is not there.
#   nohup build/release/tidesurf run scenarios/apophis_2029_table.yaml &     # one core
#   scripts/tidesurf run scenarios/apophis_2029_table.yaml --set components.study.unit_threads=2
# Provenance: data/response/apophis_2029/README.md.
scenario:
  name: apophis_2029_table
  description: The Apophis 2029 response table computed on this machine (seed contact, 4 x 4 m patches on five beds, active set), built across sessions.

time:
  epoch: 2029-04-13T21:46:12.746 TDB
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
    orientation: {earth_axis: x}
  surface:
    type: surface.acceleration
  study:
    type: study.resurfacing
    patches: 120
    unit_threads: 1
    particles: 1785      # 4 x 4 m (docs/accuracy-vs-speed.md, patch size)
    box: 4 m
    bed_seeds: 5
    contact_law: seed_table
    preparation: poured
    patch_store: ../data/response/apophis_2029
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
    random_0: {components.spin.orientation: {random_index: 0, random_seed: 2029}}
    random_1: {components.spin.orientation: {random_index: 1, random_seed: 2029}}
    random_2: {components.spin.orientation: {random_index: 2, random_seed: 2029}}
    random_3: {components.spin.orientation: {random_index: 3, random_seed: 2029}}
    random_4: {components.spin.orientation: {random_index: 4, random_seed: 2029}}
    random_5: {components.spin.orientation: {random_index: 5, random_seed: 2029}}
    random_6: {components.spin.orientation: {random_index: 6, random_seed: 2029}}
    random_7: {components.spin.orientation: {random_index: 7, random_seed: 2029}}
    random_8: {components.spin.orientation: {random_index: 8, random_seed: 2029}}
    random_9: {components.spin.orientation: {random_index: 9, random_seed: 2029}}
    random_10: {components.spin.orientation: {random_index: 10, random_seed: 2029}}
    random_11: {components.spin.orientation: {random_index: 11, random_seed: 2029}}
    random_12: {components.spin.orientation: {random_index: 12, random_seed: 2029}}
    random_13: {components.spin.orientation: {random_index: 13, random_seed: 2029}}
    random_14: {components.spin.orientation: {random_index: 14, random_seed: 2029}}
    random_15: {components.spin.orientation: {random_index: 15, random_seed: 2029}}
    random_16: {components.spin.orientation: {random_index: 16, random_seed: 2029}}
    random_17: {components.spin.orientation: {random_index: 17, random_seed: 2029}}
    random_18: {components.spin.orientation: {random_index: 18, random_seed: 2029}}
    random_19: {components.spin.orientation: {random_index: 19, random_seed: 2029}}
    random_20: {components.spin.orientation: {random_index: 20, random_seed: 2029}}
    random_21: {components.spin.orientation: {random_index: 21, random_seed: 2029}}
    random_22: {components.spin.orientation: {random_index: 22, random_seed: 2029}}
    random_23: {components.spin.orientation: {random_index: 23, random_seed: 2029}}
    random_24: {components.spin.orientation: {random_index: 24, random_seed: 2029}}
    random_25: {components.spin.orientation: {random_index: 25, random_seed: 2029}}
    random_26: {components.spin.orientation: {random_index: 26, random_seed: 2029}}
    random_27: {components.spin.orientation: {random_index: 27, random_seed: 2029}}
    random_28: {components.spin.orientation: {random_index: 28, random_seed: 2029}}
    random_29: {components.spin.orientation: {random_index: 29, random_seed: 2029}}
