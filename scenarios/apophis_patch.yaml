# One DEM patch, reduced to run in minutes: the facet of the x orientation with the largest
# slope rise below 35 deg, driven by its acceleration history from the dynamics tape.
# First run the dynamics once (it writes the tape):
#   scripts/tidesurf run scenarios/apophis_2029_x.yaml
#   scripts/tidesurf run scenarios/apophis_patch.yaml
# Writes out/apophis_patch/patch_<facet>/moved.csv (t_s,moved_count,max_displacement_m,
# kinetic_energy_J), particles.pvd (open in ParaView; colour by `moved` or `displacement_m`)
# and result.json (resurfaced area, bed porosity, depth, coordination, kinetic energies).
# Reductions against apophis_patch_full.yaml (the default patch): 300 spheres in a 2 m box, the
# overlap-rule contact at expected speed 0.002 m/s instead of the seed's (the engine tests and
# docs/accuracy-vs-speed.md measure this reduced patch with it), 0.1 h tilt and settle; the
# encounter is the tape's full 6 h.
scenario:
  name: apophis_patch

time: {start: 0 s, stop: 0 s}   # the patch runs on the tape's own clock

components:
  patch:
    type: dem.patch
    tape: ../out/apophis_2029_x/tape.bin
    facet: -1                    # the largest slope rise below 35 deg
    particles: 300
    box: 2 m
    contact_law: constant_stiffness
    expected_speed: 0.002 m/s
    tilt_time: 0.1 h
    settle_time: 0.1 h
    record_interval: 60 s
    snapshot_interval: 1800 s
    cache_dir: ../out/bed_cache
