# One DEM patch with the seed study's full parameters (Kim et al. 2023): 7141 spheres of
# 5.96-17.86 cm (cumulative slope -3) in an 8 x 8 m periodic box, eps_n = eps_t = 0.55,
# mu_s = 1.0, mu_r = 1.05, mu_t = 1.3, beta = 0.7, bulk density 2.2 g/cm^3, 4 h tilt, 2 h settle,
# then the 6 h encounter. About 1e8 steps (7.2e11 particle-steps): ~13 h on one core, ~8-9 h on
# two at the engine's measured rate (15-16 M particle-steps/s per core, docs/performance.md) --
# an overnight job, not something to start on a laptop by accident.
#   scripts/tidesurf run scenarios/apophis_2029_x.yaml
#   scripts/tidesurf run scenarios/apophis_patch_full.yaml
# A killed run resumes from its last checkpoint (every 10 min of wall time).
scenario:
  name: apophis_patch_full

time: {start: 0 s, stop: 0 s}

components:
  patch:
    type: dem.patch
    tape: ../out/apophis_2029_x/tape.bin
    facet: -1
    snapshot_interval: 600 s
    cache_dir: ../out/bed_cache
