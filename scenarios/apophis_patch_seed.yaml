# One DEM patch at the seed study's full size (7141 spheres, 8 x 8 m, 4 h tilt, 2 h settle, 6 h
# encounter) with the seed's own contact, contact_law: seed_table: k_n proportional to the
# reduced mass, which reproduces Kim et al. 2023 Table 1 (C_n = C_t in [9.78, 263] kg/s), so
# every pair has the same natural frequency (14.5 rad/s at this bed's grain density) and the
# step is 7.2 ms, 16 times the overlap-rule default's (docs/dem.md "The seed's contact").
# No shortcut is on: this is the full computation with the seed's contact.
# Its failure angle and its behaviour near failure against the overlap-rule contacts are being
# measured (bench/failure_angle, bench/validation; docs/dem.md "Failure angle at the seed's
# tilt rate"); it is not yet the default of the study.
#   scripts/tidesurf run scenarios/apophis_2029_x.yaml      # the tape
#   scripts/tidesurf run scenarios/apophis_patch_seed.yaml
scenario:
  name: apophis_patch_seed

time: {start: 0 s, stop: 0 s}   # the patch runs on the tape's own clock

components:
  patch:
    type: dem.patch
    tape: ../out/apophis_2029_x/tape.bin
    facet: -1                    # the largest slope rise below 35 deg
    contact_law: seed_table
    snapshot_interval: -1 s      # particles.pvd at the encounter's start and end
    cache_dir: ../out/bed_cache
