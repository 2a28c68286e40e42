#!/usr/bin/env bash
# Error and saving of each DEM shortcut against the full computation (docs/accuracy-vs-speed.md):
# reduced patches under synthetic encounters that push the slope through the failure range
# (bench/shortcuts/shortcut_error.cpp says what each variant is).
#
#   bench/shortcuts/run.sh [OUT_DIR=out/shortcuts] [VARIANT ...]
#
# Env: SLOPES (default "36 38 40.5"), RISE (default 1.5), SEEDS (bed realisations, default 1;
# the spread between seeds of the full computation is the scale a shortcut's error is judged
# against); EXPECTED_SPEED, TILT_HOURS, SETTLE_HOURS pass through to shortcut_error (off their
# defaults the case names change, so such rows never pass for default ones, and this script
# does not see them as finished: bench/shortcuts/stiffness.sh does). Two runs at a time,
# one thread each.
# Rows go to OUT_DIR/synthetic.csv; finished (case, variant) rows are kept (delete to rerun).
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$here/out/shortcuts}"
shift $(( $# > 0 ? 1 : 0 ))
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(full skip skip_coarse freeze tilt_reuse)
slopes=(${SLOPES:-36 38 40.5})
rise="${RISE:-1.5}"
seeds=(${SEEDS:-1})
mkdir -p "$out"
build="${BUILD:-$here/build/release}"
cmake --build "$build" --target shortcut_error
tool="$build/bench/shortcut_error"
csv="$out/synthetic.csv"
# shortcut_error's row has 8 more columns since the stiffness study (bench/shortcuts/stiffness.sh);
# they come last, so a synthetic.csv begun with the older 11-column header still reads in table.py.
[ -f "$csv" ] || echo "case,variant,seed,initial_slope_deg,slope_rise_deg,moved,max_displacement_m,steps,skipped_s,frozen,wall_s,expected_speed_m_s,tilt_h,settle_h,dt_s,k_n,prep_wall_s,bed_steps,encounter_steps" > "$csv"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
# The shared beds first (one build each, then every run loads them).
for seed in "${seeds[@]}"; do SEED=$seed "$tool" bed 0 0 "$out/bed_cache" "$out/work" > /dev/null; done
running=0
for seed in "${seeds[@]}"; do
  for v in "${variants[@]}"; do
    for s in "${slopes[@]}"; do
      if grep -q "^${v}_${s}_${rise}_seed${seed}," "$csv"; then continue; fi
      ( SEED=$seed "$tool" "$v" "$s" "$rise" "$out/bed_cache" "$out/work" >> "$csv" 2> "$out/${v}_${s}_${seed}.log" ||
          echo "$v $s seed $seed failed: see $out/${v}_${s}_${seed}.log" >&2 ) &
      running=$((running + 1))
      if [ "$running" -ge 2 ]; then wait -n || true; running=$((running - 1)); fi
    done
  done
done
wait
column -s, -t < "$csv"
