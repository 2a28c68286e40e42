# One DEM patch at the seed study's full size (7141 spheres, 8 x 8 m, 4 h tilt, 2 h settle, 6 h
# encounter), made affordable by the measured shortcuts and a softer contact:
#   - expected_speed 0.006 m/s: k_n 11 times lower and dt 3.3 times longer than
#     the overlap rule at 0.02 m/s (the patch's default until 12-20). On four reduced 300-grain beds
#     near failure (39.5-40.5 deg) 0.006 m/s moved 0 grains where 0.02 m/s moved 0, 0, 2 and
#     4: a comparison of beds that barely move, which does not validate it (issue 15 item 4
#     measures it on beds that move grains, bench/validation); 0.002 m/s (this scenario's value until 12-17, 10 times cheaper than 0.02) moved
#     fewer grains than the stiff contact on some beds and more on others (docs/notes/dem-measurements.md
#     "Contact stiffness"). The default patch, apophis_patch_full.yaml,
#     has the seed's own contact (seed_table, dt 7.2 ms: 5 times fewer steps than this one).
#     Measured on 12-17 (two cores, engine of f9486de): bed 6.6 min, tilt and settle ~61 min,
#     encounter 13.75-14.75 min (the skip integrated 14.6 % of it); a rerun that reused the
#     tilted bed 13 min 00 s in all; facet 3880: 3 grains moved, 0.051 % resurfaced
#     (docs/performance.md "One DEM patch").
#   - quiescent_skip 1e-4 with rest_acceleration 2e-5 in the encounter: on reduced 300-grain
#     beds at 0.002 m/s its moved counts were 7/0/0 against the full runs' 5/0/0 (38 deg, 3
#     seeds) and 2 against 2 (30 deg); at 0.02 m/s it moved 11 where the full run moved 2
#     (docs/dem.md "Shortcuts"). Not validated at this contact on beds that move grains.
#   - tilt_reuse 2 deg: a second facet of the same initial-slope bin starts from this one's
#     tilted and settled bed (in cache_dir), so it costs the encounter only.
# Wall times on the project machine are in docs/performance.md ("One DEM patch").
#   scripts/tidesurf run scenarios/apophis_2029_x.yaml      # the tape
#   scripts/tidesurf run scenarios/apophis_patch_full_fast.yaml
scenario:
  name: apophis_patch_full_fast

time: {start: 0 s, stop: 0 s}   # the patch runs on the tape's own clock

components:
  patch:
    type: dem.patch
    tape: ../out/apophis_2029_x/tape.bin
    facet: -1                    # the largest slope rise below 35 deg
    contact_law: constant_stiffness
    expected_speed: 0.006 m/s
    quiescent_skip: 1.0e-4
    rest_acceleration: 2.0e-5
    tilt_reuse: 2 deg
    snapshot_interval: -1 s      # particles.pvd at the encounter's start and end
    cache_dir: ../out/bed_cache
