# One DEM patch at the seed study's full size (7141 spheres, 8 x 8 m, 4 h tilt, 2 h settle, 6 h
# encounter), made affordable by the measured shortcuts and a softer contact:
#   - expected_speed 0.002 m/s: k_n 100 times lower and dt 10 times longer than
#     apophis_patch_full.yaml (the overlap rule at 0.02 m/s). NOT error-free near failure: on
#     reduced beds at 38-40.5 deg the soft contact moved fewer grains than the stiff one on some
#     beds and more on others (docs/dem.md "Contact stiffness"). Fine far from failure (this
#     facet starts at 11.7 deg); for slopes near 40 deg use apophis_patch_full.yaml.
#     Measured: the whole 12 h protocol in 1 h 51 min on one thread plus 13-14 min for the bed
#     (engine of 12-13; the binary of 12-14 05:00 UTC is ~2.5x faster per step: compacted and
#     vectorised contact loop, no -frounding-math; docs/performance.md, not re-run).
#   - quiescent_skip 1e-4 with rest_acceleration 2e-5 in the encounter: the setting whose moved
#     counts matched full runs near failure (docs/dem.md "Shortcuts").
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
    expected_speed: 0.002 m/s
    quiescent_skip: 1.0e-4
    rest_acceleration: 2.0e-5
    tilt_reuse: 2 deg
    snapshot_interval: -1 s      # particles.pvd at the encounter's start and end
    cache_dir: ../out/bed_cache
