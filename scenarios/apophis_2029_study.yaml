# The seed study (Kim et al. 2023) in its own design: ONE response table of 655 DEM patches of
# the full protocol, drawn from the pooled facets of the 3 representative and 30 random
# encounter orientations (allocated adaptively over the slope / slope-variation bins, with 95 %
# bootstrap intervals), mapped onto all 33 orientations; across them, per facet, the
# probability of >= 3 % resurfacing.
# Cost, as `tidesurf validate scenarios/apophis_2029_study.yaml --ranks 256` prints it: 655 units
# of 7141 grains (pilot 197, then 458), 1 base bed and 655 tilted beds (tilt_reuse 0: each patch
# tilts its own); 4 h tilt + 2 h settle + 6 h encounter, the default patch's contact (the seed's,
# contact_law: seed_table, dt 7.23e-3 s). PROJECTED from the engine's measured per-core rate
# on the present host (192 ns per particle-step, 12-21): 5.97e6 steps = 2.29 h a patch,
# 1,497 core-hours, 27.7 h of wall on 64 cores (--ranks 64), 7.1 h on 256 ranks. MEASURED on one
# full-size patch of this protocol (the Apophis table,
# data/response/apophis_2029/random_5/patch_2002, on the faster host of 12-18): 6.76e6 steps
# (5.97e6 estimated) in 4144 s = 69 min of one core beside another patch. With contact_law: constant_stiffness at
# 0.02 m/s (dt 4.29e-4 s) a patch is 1.01e8 steps = 13.0 core-hours, 8,528 for the table.
# MEASURED: the estimate's steps and rate on 4 real seed_table patches of 1785 grains (4 m box,
# bench/study_cost/four_patches.yaml): 117-122 s of CPU each against 131 s estimated, the steps
# exact (docs/performance.md "Cost estimate of a study"). One table for the 33 orientations is
# 33 times cheaper than one per orientation. The 33 dynamics cases are not counted (seconds to
# minutes each with their writers, docs/performance.md).
# A cluster job (the patches spread over the ranks; finished ones are never recomputed):
#   mpirun -np 256 build/release/tidesurf run scenarios/apophis_2029_study.yaml
# Slurm and mpirun host-list scripts, the rank limit and the resume: examples/cluster/README.md.
# Outputs: out/apophis_2029_study/response/ (patches.csv, bins.csv, response.json), per
# orientation <case>/ (summary.json, surface.vtp, resurfacing_map.png), and orientations.csv/png,
# surface.vtp and resurfacing_probability.png across them.
scenario:
  name: apophis_2029_study
  description: Full tidal resurfacing study of Apophis, one table of 655 patches from 33 orientations.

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
    patches: 655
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
