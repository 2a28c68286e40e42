# The default DEM patch: the seed study's full parameters (Kim et al. 2023): 7141 spheres of
# 5.96-17.86 cm (cumulative slope -3) in an 8 x 8 m periodic box, eps_n = eps_t = 0.55,
# mu_s = 1.0, mu_r = 1.05, mu_t = 1.3, beta = 0.7, bulk density 2.2 g/cm^3, the seed's own
# contact (contact_law: seed_table, the default: k_n proportional to the reduced mass, which
# reproduces its Table 1, C_n = C_t in [9.78, 263] kg/s; dt 7.2 ms), 4 h tilt, 2 h settle, then
# the 6 h encounter; the active set its only shortcut (on by default since 12-21; against the full
# run on 5 near-failure 4 x 4 m beds its resurfaced % differs by -0.57 +- 1.46 %, beside the beds'
# sd of 3.46 %: docs/accuracy-vs-speed.md; sleep_speed: 0 m/s for the full computation). 6.0e6 steps (4.3e10
# particle-steps) if every step is integrated: ~2.3 h of one core on the present host (192 ns
# per particle-step, docs/performance.md); the active set slept 64-67 % of the grain-steps of
# 4 m near-failure patches (docs/accuracy-vs-speed.md). The stiffer overlap-rule contact at
# 0.02 m/s (--set components.patch.contact_law=constant_stiffness) takes 1e8 steps, ~13 h.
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
    contact_law: seed_table      # the default, written out
    snapshot_interval: 600 s
    cache_dir: ../out/bed_cache
