#!/usr/bin/env bash
# Issue 20 item 4 (docs/performance.md "Near failure, own tilt: one patch on two threads"): the
# default patch near failure (the validation drive 34.5 + 3 deg, the active set), two 4 x 4 m
# patches at once on one thread each, then the same two one after the other on two threads,
# then one 8 x 8 m patch on two threads. Every run tilts its own bed: a fresh cache holding only
# the base beds of out/validation/beds (built by bench/validation/run.sh) and a fresh work
# folder. Rows (column threads) go to bench/validation/throughput.csv. Run it with both cores
# free; ~40 min on this machine.
#   bench/validation/throughput.sh [SEED_A SEED_B [SEED_8M]]    (defaults 1 3 5)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
a=${1:-1} b=${2:-3} big=${3:-5}
if [[ -n ${TOOL:-} ]]; then
  tool=$TOOL
else
  scripts/build patch_validation >&2
  tool=build/release/bench/patch_validation
fi
out=bench/validation/throughput.csv
drive=(variant=active contact=seed_table prep=poured slope=34.5 rise=3 g=2.5e-5)
compgen -G "out/validation/beds/bed_*.bed" >/dev/null || {
  echo "throughput.sh: no base beds in out/validation/beds; build them with bench/validation/run.sh first" >&2
  exit 2
}
fresh() {  # a cache with only the base beds, so the patch tilts its own bed
  local d=out/throughput/$1
  rm -rf "$d"
  mkdir -p "$d/beds" "$d/work"
  cp out/validation/beds/bed_*.bed "$d/beds/"
  echo "$d"
}
run() {  # NAME BOX COUNT SEED THREADS [taskset CPU]
  local d
  d=$(fresh "$1")
  ${6:+taskset -c $6} "$tool" "${drive[@]}" box="$2" count="$3" seed="$4" threads="$5" cache="$d/beds" \
    work="$d/work" out="$out" >"$d/log" 2>&1
  tail -n 1 "$d/log" >&2
}
run two_at_once_s$a 4 1785 "$a" 1 0 &
run two_at_once_s$b 4 1785 "$b" 1 1 &
wait
run two_threads_s$a 4 1785 "$a" 2
run two_threads_s$b 4 1785 "$b" 2
run full_size_two_threads_s$big 8 7141 "$big" 2
