#!/usr/bin/env bash
# Does the soft contact of the reduced scenarios (expected_speed 0.002 m/s) change the moved
# count against a stiffer one (0.006, and 0.02 m/s, the patch's default contact until 12-20)?
# docs/notes/dem-measurements.md "Contact stiffness" has the results and what they say.
#
#   bench/shortcuts/stiffness.sh [OUT_DIR=out/stiffness]
#
# Every run: the reduced 300-grain bed of bench/shortcuts/shortcut_error.cpp, built once per
# seed at 0.002 m/s and switched to the run's stiffness before the tilt (the same grains at the
# same places for every stiffness); a shortened preparation alike for all (TILT_HOURS,
# SETTLE_HOURS: 1 h and 0.5 h, because the stiff full protocol costs ~50 min per run on one
# core); the 6 h synthetic encounter (slope + RISE as a 30 min Gaussian) with the skip_fine
# quiescent skip at every stiffness, so the contrast isolates the stiffness as far as the skip
# does not depend on it (checked: runs without the skip, some stopped early, see below).
#
# Env: RUNS, the run list, one "variant:speed:slope:seed[:encounter_hours]" entry each, run in
# this order. The default is what docs/notes/dem-measurements.md "Contact stiffness" reports, cheapest first:
# skip_fine at 0.002 and 0.006 m/s on 38 deg seeds 1-3, 30 deg and 40.5 deg seed 1; the soft
# full-encounter check at 38 deg; a soft slope scan (41-44 deg seed 1) for the failure angle at
# this preparation; the soft full check at 40.5 deg; skip_fine at 0.02 m/s on 38, 30 and
# 40.5 deg seed 1; full-encounter checks of the stiffer runs stopped 3.25 h in (every grain
# motion of their skip_fine runs was over by 2.85 h; the whole 6 h unskipped at 0.02 m/s would
# cost ~30 min each); last the stiff 38 deg extra seeds, which did not fit the CPU budget
# (a matrix cut short loses them first). RISE (1.5), TILT_HOURS (1), SETTLE_HOURS (0.5).
# Runs one at a time on one core (OMP_NUM_THREADS=1). Rows go to OUT_DIR/stiffness.csv (the 19
# columns of shortcut_error); a case already there is not run again (delete its row to rerun).
# Each run's stderr (progress: each simulated hour, and the moved count each encounter hour)
# goes to OUT_DIR/logs/<case>.log; the per-minute history to OUT_DIR/work/<case>/moved.csv.
# The tables: bench/shortcuts/stiffness_table.py OUT_DIR/stiffness.csv
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$here/out/stiffness}"
default_runs="
  skip_fine:0.002:38:1 skip_fine:0.002:30:1 skip_fine:0.002:38:2 skip_fine:0.002:38:3 skip_fine:0.002:40.5:1
  full:0.002:38:1
  skip_fine:0.006:38:1 skip_fine:0.006:30:1 skip_fine:0.006:38:2 skip_fine:0.006:38:3 skip_fine:0.006:40.5:1
  skip_fine:0.002:41:1 skip_fine:0.002:41.5:1 skip_fine:0.002:42:1 skip_fine:0.002:44:1
  full:0.002:40.5:1
  skip_fine:0.02:38:1 skip_fine:0.02:30:1 skip_fine:0.02:40.5:1
  full:0.02:38:1:3.25 full:0.006:40.5:1:3.25 full:0.02:40.5:1:3.25 full:0.006:30:1:3.25
  skip_fine:0.02:38:2 skip_fine:0.02:38:3"
runs=(${RUNS:-$default_runs})
rise="${RISE:-1.5}"
export TILT_HOURS="${TILT_HOURS:-1}" SETTLE_HOURS="${SETTLE_HOURS:-0.5}"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
mkdir -p "$out/logs" "$out/bed_cache"
# One copy of the tool for the whole run, named by the revision it was built from: the build
# folder may be rebuilt from edited sources while this runs for an hour or more, and every row
# must come from one engine. The revision goes to the log ("-dirty": uncommitted changes).
build="${BUILD:-$here/build/release}"
cmake --build "$build" --target shortcut_error
rev="$(git -C "$here" describe --always --dirty --abbrev=7 --exclude='*')"
tool="$out/shortcut_error.$rev"
cp "$build/bench/shortcut_error" "$tool"
echo "shortcut_error of $rev (build $build)" >&2
csv="$out/stiffness.csv"
[ -f "$csv" ] || echo "case,variant,seed,initial_slope_deg,slope_rise_deg,moved,max_displacement_m,steps,skipped_s,frozen,wall_s,expected_speed_m_s,tilt_h,settle_h,dt_s,k_n,prep_wall_s,bed_steps,encounter_steps" > "$csv"
# The soft beds of bench/shortcuts/run.sh, if it ran: files are named by the key of everything
# that determines them, so a copy is the bed a build here would make (builds are deterministic).
if [ -d "$here/out/shortcuts/bed_cache" ]; then cp -n "$here/out/shortcuts/bed_cache"/bed_*.bed "$out/bed_cache/" 2>/dev/null || true; fi

n=${#runs[@]}
i=0
start=$(date +%s)
for r in "${runs[@]}"; do
  i=$((i + 1))
  IFS=: read -r variant v slope seed stop <<< "$r"
  # The tool's case name (numbers as %g prints them: write 0.02, not 0.020).
  name="${variant}_${slope}_${rise}_seed${seed}_v${v}_tilt${TILT_HOURS}_settle${SETTLE_HOURS}${stop:+_stop$stop}"
  if grep -q "^${name}," "$csv"; then echo "[$i/$n] $name: done already" >&2; continue; fi
  echo "[$i/$n] $name: started $(date +%T), $(( $(date +%s) - start )) s into the matrix" >&2
  if EXPECTED_SPEED=$v SEED=$seed ENCOUNTER_HOURS=${stop:-6} "$tool" "$variant" "$slope" "$rise" "$out/bed_cache" "$out/work" \
      >> "$csv" 2> "$out/logs/$name.log"; then
    tail -n 1 "$csv" | cut -d, -f1,6,7,11 | sed 's/^/    -> /; s/,/  moved /; s/,/  max_d /; s/,/ m  wall /; s/$/ s/' >&2
  else
    echo "    -> failed: see $out/logs/$name.log" >&2
  fi
done
echo "matrix done in $(( $(date +%s) - start )) s" >&2
"$(dirname "$0")/stiffness_table.py" "$csv"
