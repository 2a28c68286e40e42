#!/usr/bin/env bash
# The validation table of docs/accuracy-vs-speed.md ("Near failure"): every variant of
# patch_validation against the full computation on the same near-failure drive and bed seeds,
# JOBS (default 2) single-thread runs at once, one row each appended to
# bench/validation/results.csv (small, committed; a rerun skips the runs it holds with status ok,
# so a row marked stopped or superseded is run again).
#   bench/validation/run.sh [VARIANTS] [SEEDS]     e.g.  run.sh "full half_box" "1 2 3 4 5"
# Env: CONTACT (seed_table), PREP (poured), BOX (8), COUNT (7141), SLOPE (38), RISE (1.5),
# G (2.5e-5 m/s^2, the bed's gravity; the Apophis table's facets have 8.0-9.4e-5), JOBS, TOOL.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
variants=${1:-"full half_box tilt_reuse skip_fine short_prep"}
seeds=${2:-"1 2 3 4 5"}
contact=${CONTACT:-seed_table} prep=${PREP:-poured} box=${BOX:-8} count=${COUNT:-7141}
slope=${SLOPE:-38} rise=${RISE:-1.5} jobs=${JOBS:-2} g=${G:-2.5e-5}
# Rows of an earlier contact law (column law; components/dem/engine/contact_model.hpp) are not reused.
law=${LAW:-2}
# TOOL=<a copied patch_validation binary>: a queue of long runs keeps one engine while the tree
# is edited and rebuilt (otherwise the tool is built from the tree first).
if [[ -n ${TOOL:-} ]]; then
  tool=$TOOL
else
  "$root/scripts/build" patch_validation >&2
  tool="$root/build/release/bench/patch_validation"
fi
results="$root/bench/validation/results.csv"
logs="$root/out/validation/logs"
mkdir -p "$logs"
[[ -f "$results" ]] || echo "variant,contact,prep,box_m,grains,seed,slope_deg,rise_deg,g,moved,counted,resurfaced_pct,peak_moving,skipped_s,steps,wall_s,porosity,depth_m,status,engine,law,threads" >"$results"
running=0
for seed in $seeds; do
  for v in $variants; do
    # A row's box and grains are the variant's own (half_box: box/2, count/4, so a full row of
    # that box and count is the same bed's run and stands for it).
    rbox=$box rcount=$count
    if [[ $v == half_box ]]; then rbox=$(awk -v b="$box" 'BEGIN { print b / 2 }'); rcount=$((count / 4)); fi
    if awk -F, -v v="$v" -v c="$contact" -v p="$prep" -v s="$seed" -v sl="$slope" -v r="$rise" \
         -v law="$law" -v bx="$rbox" -v n="$rcount" -v g="$g" 'NR > 1 && ($1 == v || (v == "half_box" && $1 == "full")) && $2 == c && $3 == p && $4 + 0 == bx + 0 && $5 + 0 == n + 0 && $6 == s && $7 + 0 == sl + 0 && $8 + 0 == r + 0 && $9 + 0 == g + 0 && $19 == "ok" && $21 == law { f = 1 } END { exit !f }' "$results"; then
      continue
    fi
    log="$logs/${v}_${contact}_${prep}_${box}m_s${seed}_${slope}_${rise}${G:+_g$g}.log"
    echo "patch_validation: $v seed $seed -> $log" >&2
    "$tool" variant="$v" contact="$contact" prep="$prep" box="$box" count="$count" seed="$seed" \
      slope="$slope" rise="$rise" g="$g" out="$results" cache="$root/out/validation/beds" \
      work="$root/out/validation/work" >"$log" 2>&1 || true &
    running=$((running + 1))
    if (( running >= jobs )); then wait -n; running=$((running - 1)); fi
  done
done
wait
