#!/usr/bin/env bash
# Error and saving of the DEM shortcuts (quiescent skip, frozen substrate, tilted-bed reuse)
# against the full computation, on reduced patches driven by real facets of the x tape.
#
#   bench/shortcuts/real_facets.sh [BUILD_DIR] [OUT_DIR] [VARIANT ...]
#
# Needs out/apophis_2029_x/tape.bin (scripts/tidesurf run scenarios/apophis_2029_x.yaml).
# Every patch uses the full protocol lengths (4 h tilt, 2 h settle, the tape's 6 h) on the
# reduced bed of scenarios/apophis_patch.yaml (300 spheres, 2 m box, k_n from 0.002 m/s).
# Each (variant, facet) runs into OUT_DIR/<variant>/ and appends a row to OUT_DIR/results.csv:
#   variant,facet,initial_slope_deg,max_slope_change_deg,moved_count,counted_count,
#   resurfaced_pct,steps,skipped_time_s,frozen_count,wall_s
# Patches run two at a time (one thread each). Already finished rows are kept (rerun: delete).
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$here/build/release}"
out="${2:-$here/out/shortcuts}"
shift $(( $# > 2 ? 2 : $# )) || true
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(full skip skip_fine freeze tilt_reuse)
facets=(${FACETS:-2703 800 1494 3741})
bin="$build/tidesurf"
mkdir -p "$out"
csv="$out/results.csv"
[ -f "$csv" ] || echo "variant,facet,initial_slope_deg,max_slope_change_deg,moved_count,counted_count,resurfaced_pct,steps,skipped_time_s,frozen_count,wall_s" > "$csv"

options() {  # the --set options of a variant
  case "$1" in
    full)       ;;
    skip)       echo "--set components.patch.quiescent_skip=1e-3" ;;
    skip_fine)  echo "--set components.patch.quiescent_skip=1e-4 --set components.patch.rest_acceleration=2e-5" ;;
    freeze)     echo "--set components.patch.freeze_depth=0.2m" ;;
    tilt_reuse) echo "--set components.patch.tilt_reuse=2deg" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}

run_one() {  # variant facet
  local v="$1" f="$2" dir="$out/$1"
  if grep -q "^$v,$f," "$csv"; then return; fi
  local t0; t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$bin" run "$here/scenarios/apophis_patch.yaml" --out "$dir" --quiet \
    --set components.patch.facet="$f" --set "components.patch.tilt_time=4 h" \
    --set "components.patch.settle_time=2 h" --set "components.patch.snapshot_interval=0 s" \
    --set components.patch.threads=1 --set "components.patch.cache_dir=$out/bed_cache" \
    $(options "$v") > "$dir.$f.log" 2>&1 || { echo "$v $f failed: see $dir.$f.log" >&2; return 1; }
  local t1; t1=$(date +%s.%N)
  python3 - "$dir/patch_$f/result.json" "$v" "$f" "$(echo "$t1 - $t0" | bc)" >> "$csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(",".join(str(x) for x in [sys.argv[2], sys.argv[3], round(j["initial_slope_deg"], 3),
      round(j["max_slope_change_deg"], 3), j["moved_count"], j["counted_count"],
      round(j["resurfaced_pct"], 4), j["steps"], round(j.get("skipped_time_s", 0), 1),
      j.get("frozen_count", 0), round(float(sys.argv[4]), 1)]))
PY
}

for v in "${variants[@]}"; do mkdir -p "$out/$v"; done
# Build the shared bed once, then two patches at a time.
jobs=()
for v in "${variants[@]}"; do for f in "${facets[@]}"; do jobs+=("$v $f"); done; done
running=0
for j in "${jobs[@]}"; do
  if [ "${j%% *}" = tilt_reuse ]; then
    # In order, alone: a later facet of the same slope bin reuses the bed tilted for an
    # earlier one (2703 at 39.7 deg, then 800 at 39.1 deg share the 40 deg bin).
    wait; running=0
    run_one $j || true
    continue
  fi
  run_one $j &
  running=$((running + 1))
  if [ "$running" -ge 2 ]; then wait -n || true; running=$((running - 1)); fi
done
wait
column -s, -t < "$csv"
