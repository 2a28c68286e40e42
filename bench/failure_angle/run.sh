#!/usr/bin/env bash
# The failure-angle table of docs/dem.md ("Failure angle at the seed's tilt rate"): runs
# failure_angle for each configuration and seed that results.csv does not hold yet, JOBS at a
# time (one thread each), appending one row per run to bench/failure_angle/results.csv (small,
# committed: a rerun skips what is there). Logs go to out/failure_angle/.
#   bench/failure_angle/run.sh [CONFIG_FILTER] [SEEDS]    e.g.  run.sh seed_table "1 2 3 4 5"
# CONFIG_FILTER: a whole configuration line below runs that line alone ("... carved 20 off 10"
# is not "... carved 20 off 100"); any other text runs every line that contains it.
# Configurations: "contact box count floor prep start sleep [pileG [pile]]" lines below (start: the
# slope reached fast before the seed's rate, failure_angle's start=; sleep: the active set,
# off/coarse/fine; carved beds: pileG, the pile collapses under that many times Newton's G, and
# pile, its grains, default 11000);
# JOBS (default 2) runs at once; TOOL=<a copied failure_angle binary> keeps one engine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
filter=${1:-}
seeds=${2:-"1 2 3 4 5"}
jobs=${JOBS:-2}
if [[ -n ${TOOL:-} ]]; then
  tool=$TOOL
else
  "$root/scripts/build" failure_angle >&2
  tool="$root/build/release/bench/failure_angle"
fi
results="$root/bench/failure_angle/results.csv"
logs="$root/out/failure_angle"
mkdir -p "$logs"
[[ -f "$results" ]] || echo "contact,box_m,grains,floor,seed,g,rate_deg_per_h,depth_m,porosity,coordination,k_n,dt_s,deg_2pct,deg_10pct,deg_50pct,wall_s,stopped,prep,start_deg,sleep,law,pile_grains,pile_g_scale" >"$results"
configs=(  # in the order they are worth running
  "seed_table 4 1785 flat poured 20 off"
  "seed_table 4 1785 flat poured 20 coarse"
  "seed_table 4 1785 flat poured 20 fine"
  "seed_table 4 1785 flat carved 20 off 100"
  "seed_table 4 1785 flat carved 20 off 10"
  "seed_table 2 446 flat carved 20 off 100 5000"
  "seed_table 2 446 flat carved 20 off 10 5000"
  "seed_table 2 446 flat carved 20 off 1 5000"
  "seed_table 4 1785 flat carved 20 off"
  "seed_table 4 1785 rough poured 20 off"
  "seed_table 4 5355 flat poured 20 off"
  "seed_table 4 1785 flat poured 0 off"
  "0.006 4 1785 flat poured 20 off"
  "seed_table 4 1785 rough carved 20 off"
  "seed_table 4 5355 rough poured 20 off"
  "0.02 4 1785 flat poured 20 off"
  "0.006 4 1785 rough poured 20 off"
  "seed_table 8 7141 flat poured 20 off"
)
# A carved bed holds k x k copies of a column, so its grain count may differ from the one asked
# for by rounding (1784 for 1785): within 1 % it is the same configuration.
done_already() {  # contact box grains floor seed prep start sleep pileG pile
  [[ -f "$results" ]] && awk -F, -v c="$1" -v b="$2" -v n="$3" -v f="$4" -v s="$5" -v p="$6" -v t="$7" -v z="$8" \
    -v G="$9" -v P="${10}" -v law="${LAW:-2}" 'NR > 1 && $1 == c && $2 + 0 == b + 0 && ($3 == n || (p == "carved" && ($3 - n) ^ 2 <= (n / 100) ^ 2)) && $4 == f && $5 == s && $18 == p && $19 + 0 == t + 0 && ($20 == "" ? "off" : $20) == z && $21 == law && (p != "carved" || (($22 == "" ? 11000 : $22) == P && ($23 == "" ? 1 : $23) + 0 == G + 0)) { found = 1 } END { exit !found }' "$results"
}
# A whole configuration line as the filter runs that line alone; any other text is a substring.
exact=0
[[ -n "$filter" ]] && printf '%s\n' "${configs[@]}" | grep -qxF -- "$filter" && exact=1
running=0
for cfg in "${configs[@]}"; do
  if (( exact )); then [[ "$cfg" == "$filter" ]] || continue
  elif [[ -n "$filter" && "$cfg" != *"$filter"* ]]; then continue; fi
  read -r contact box count floor prep start sleep pileG pile <<<"$cfg"
  pileG=${pileG:-1} pile=${pile:-11000}
  for seed in $seeds; do
    if done_already "$contact" "$box" "$count" "$floor" "$seed" "$prep" "$start" "$sleep" "$pileG" "$pile"; then continue; fi
    pile_tag=""
    [[ $prep == carved ]] && pile_tag="_pile${pile}_G$pileG"
    log="$logs/${contact}_${box}m_${count}_${floor}_${prep}${pile_tag}_from${start}_sleep-${sleep}_s${seed}.log"
    echo "failure_angle: $cfg seed $seed -> $log" >&2
    "$tool" contact="$contact" box="$box" count="$count" floor="$floor" seed="$seed" prep="$prep" start="$start" \
      sleep="$sleep" pile="$pile" pileG="$pileG" out="$results" cache="$root/out/failure_angle_beds" >"$log" 2>&1 &
    running=$((running + 1))
    if (( running >= jobs )); then wait -n; running=$((running - 1)); fi
  done
done
wait
