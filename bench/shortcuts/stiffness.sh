#!/usr/bin/env bash
# Does the soft contact of the reduced scenarios (expected_speed 0.002 m/s) change the moved
# count against a stiffer one (0.006, and 0.02 m/s as in scenarios/apophis_patch_full.yaml)?
# docs/dem.md "Contact stiffness" has the results and what they say.
#
#   bench/shortcuts/stiffness.sh [OUT_DIR=out/stiffness]
#
# Every run: the reduced 300-grain bed of bench/shortcuts/shortcut_error.cpp, built once per
# seed at 0.002 m/s and switched to the run's stiffness before the tilt (the same grains at the
# same places for every stiffness); a shortened preparation alike for all (TILT_HOURS,
# SETTLE_HOURS: 1 h and 0.5 h, because the stiff full protocol costs ~50 min per run on one
# core); the 6 h synthetic encounter (slope + RISE as a 30 min Gaussian) with the skip_fine
# quiescent skip at every stiffness, so the contrast isolates the stiffness. One soft `full`
# run (no skip) at 38 deg seed 1 checks skip_fine against the full encounter at this
# preparation.
#
# Env: SPEEDS (default "0.002 0.006 0.02", run in this order: cheapest first), CASES (slope:seed
# pairs, default "38:1 30:1 38:2 38:3 40.5:1"; in this order within each speed, so a cut-short
# matrix loses the 38 deg extra seeds and 40.5 deg of the stiff contact first), RISE (1.5),
# TILT_HOURS (1), SETTLE_HOURS (0.5), STIFF_CASES (cases for 0.02 m/s only; default CASES).
# Runs one at a time on one core (OMP_NUM_THREADS=1). Rows go to OUT_DIR/stiffness.csv
# (the 19 columns of shortcut_error); a (case) row already there is not run again (delete it to
# rerun). Each run's stderr (progress, one line per simulated hour) goes to OUT_DIR/logs/.
# The table: bench/shortcuts/stiffness_table.py OUT_DIR/stiffness.csv
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$here/out/stiffness}"
speeds=(${SPEEDS:-0.002 0.006 0.02})
cases=(${CASES:-38:1 30:1 38:2 38:3 40.5:1})
stiff_cases=(${STIFF_CASES:-${cases[@]}})
rise="${RISE:-1.5}"
export TILT_HOURS="${TILT_HOURS:-1}" SETTLE_HOURS="${SETTLE_HOURS:-0.5}"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
mkdir -p "$out/logs" "$out/bed_cache" "$here/build"
tool="$here/build/shortcut_error"
echo "compiling $tool (one job)" >&2
( cd "$here" && g++ -O3 -DNDEBUG -std=c++17 -fopenmp -I. -I/usr/include/eigen3 bench/shortcuts/shortcut_error.cpp \
    components/dem/{dem_params,dem_system,dem_shortcuts,dem_io,neighbor_list,bed_builder,patch_protocol,self_gravity}.cpp \
    framework/digest.cpp -lz -o "$tool" )
csv="$out/stiffness.csv"
[ -f "$csv" ] || echo "case,variant,seed,initial_slope_deg,slope_rise_deg,moved,max_displacement_m,steps,skipped_s,frozen,wall_s,expected_speed_m_s,tilt_h,settle_h,dt_s,k_n,prep_wall_s,bed_steps,encounter_steps" > "$csv"
# The soft beds of bench/shortcuts/run.sh, if it ran: files are named by the key of everything
# that determines them, so a copy is the bed a build here would make (builds are deterministic).
if [ -d "$here/out/shortcuts/bed_cache" ]; then cp -n "$here/out/shortcuts/bed_cache"/bed_*.bed "$out/bed_cache/" 2>/dev/null || true; fi

# The run list: (variant speed slope seed), cheapest stiffness first.
runs=()
for v in "${speeds[@]}"; do
  list=("${cases[@]}")
  [ "$v" = 0.02 ] && list=("${stiff_cases[@]}")
  for c in "${list[@]}"; do runs+=("skip_fine $v ${c%%:*} ${c##*:}"); done
  # The skip_fine check at this preparation: soft contact, 38 deg, seed 1, the full encounter.
  [ "$v" = 0.002 ] && runs+=("full 0.002 38 1")
done
n=${#runs[@]}
i=0
start=$(date +%s)
for r in "${runs[@]}"; do
  i=$((i + 1))
  read -r variant v slope seed <<< "$r"
  name="${variant}_${slope}_${rise}_seed${seed}_v${v}_tilt${TILT_HOURS}_settle${SETTLE_HOURS}"
  if grep -q "^${name}," "$csv"; then echo "[$i/$n] $name: done already" >&2; continue; fi
  echo "[$i/$n] $name: started $(date +%T), $(( $(date +%s) - start )) s into the matrix" >&2
  if EXPECTED_SPEED=$v SEED=$seed "$tool" "$variant" "$slope" "$rise" "$out/bed_cache" "$out/work" \
      >> "$csv" 2> "$out/logs/$name.log"; then
    tail -n 1 "$csv" | cut -d, -f1,6,7,11 | sed 's/^/    -> /; s/,/  moved /; s/,/  max_d /; s/,/ m  wall /; s/$/ s/' >&2
  else
    echo "    -> failed: see $out/logs/$name.log" >&2
  fi
done
echo "matrix done in $(( $(date +%s) - start )) s" >&2
"$(dirname "$0")/stiffness_table.py" "$csv"
